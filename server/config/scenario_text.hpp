#pragma once

#include "common/core/result.hpp"

#include <string>

namespace flockxr::server {

/// The scenario at `path` as one self-contained YAML document: its `base:` chain merged in
/// (sim/scenario/scenario_base.hpp), so that a recording can carry it and a reader load it with
/// sim::parse_scenario alone.
Result<std::string> resolved_scenario_yaml(const std::string& path);

}  // namespace flockxr::server
