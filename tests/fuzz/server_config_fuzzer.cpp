// libFuzzer target: the server's configuration loader (server/config), YAML file to a
// ServerConfig or an error naming the key. The input is written as server.yaml into a scratch
// folder whose scenarios/ is the repository's deploy/scenarios, so that sessions naming
// scenarios/paper.yaml load the real scenarios too.
#include "config/server_config.hpp"
#include "fuzz_workdir.hpp"

#include <cstdint>
#include <cstdlib>
#include <fstream>

namespace {

std::filesystem::path config_file;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto& dir = flockxr::fuzz::workdir("server-config");
  std::filesystem::create_directory_symlink(std::filesystem::path(FLOCKXR_SOURCE_DIR) / "deploy" / "scenarios",
                                            dir / "scenarios");
  config_file = dir / "server.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(config_file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const auto result = flockxr::server::load_server_config(config_file.string());
  if (!result.ok() && result.error().reason.empty()) std::abort();  // an error always says why
  return 0;
}
