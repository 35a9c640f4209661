#include "config/scenario_text.hpp"

#include "sim/scenario/scenario_base.hpp"
#include "sim/scenario/yaml_section.hpp"

#include <fstream>
#include <sstream>

namespace flockxr::server {

Result<std::string> resolved_scenario_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) return io_error(path + ": cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  try {
    const auto doc = sim::load_layers(text.str(), path);
    YAML::Emitter out;
    out << doc.root;
    if (!out.good()) return invalid_input(path + ": " + out.GetLastError());
    return std::string("# ") + path + " with its base chain merged in (flockxr-server)\n" + out.c_str() + "\n";
  } catch (const config::ConfigError& e) {
    return invalid_input(e.what());
  } catch (const YAML::Exception& e) {
    return invalid_input(path + ": " + e.what());
  }
}

}  // namespace flockxr::server
