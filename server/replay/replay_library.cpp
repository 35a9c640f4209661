#include "replay/replay_library.hpp"

#include "replay/replay_actor.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <vector>

namespace flockxr::replay {

Result<std::map<std::string, actors::session_actor>> spawn_replays(caf::actor_system& system, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> files;
  if (fs::is_directory(path, ec)) {
    for (const auto& entry : fs::directory_iterator(path, ec))
      if (entry.is_regular_file() && entry.path().extension() == ".mcap") files.push_back(entry.path());
    if (ec) return io_error(path + ": " + ec.message());
    if (files.empty()) return Error{ErrorKind::kNotFound, path + ": no recordings (.mcap files) in this directory"};
    std::sort(files.begin(), files.end());
  } else if (fs::is_regular_file(path, ec)) {
    files.push_back(path);
  } else {
    return Error{ErrorKind::kNotFound, path + ": no such file or directory"};
  }
  // Open them all first: a bad file refuses the whole replay before any actor runs.
  std::vector<std::pair<fs::path, std::shared_ptr<ReplayTimeline>>> opened;
  for (const auto& file : files) {
    auto timeline = ReplayTimeline::open(file.string());
    if (!timeline) return timeline.error();
    opened.emplace_back(file, std::shared_ptr<ReplayTimeline>(std::move(*timeline)));
  }
  std::map<std::string, actors::session_actor> out;
  for (auto& [file, timeline] : opened) {
    ReplayConfig config;
    config.name = file.stem().string();
    config.recording = file.filename().string();
    out[config.name] = spawn_replay(system, config, std::move(timeline));
  }
  return out;
}

}  // namespace flockxr::replay
