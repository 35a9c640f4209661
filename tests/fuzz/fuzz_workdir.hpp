#pragma once

// A scratch folder for the fuzz targets that need files (the server configuration, the web
// root): made once per process under the system's temporary folder, removed at exit.

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace flockxr::fuzz {

/// The process's scratch folder, `<tmp>/flockxr-fuzz-<name>-<pid>`, empty at first use.
inline const std::filesystem::path& workdir(const std::string& name) {
  static const std::filesystem::path dir = [&] {
    auto d = std::filesystem::temp_directory_path() / ("flockxr-fuzz-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    std::atexit([] {  // the static is set by then: workdir() returns it whatever the name
      std::error_code ec;
      std::filesystem::remove_all(workdir(""), ec);
    });
    return d;
  }();
  return dir;
}

}  // namespace flockxr::fuzz
