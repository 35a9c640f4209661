#pragma once

// The scenario's `drones:` list: each entry's spawn, and for a `link: dds` drone its link
// profile, topic names and frames (drone_link_profile.hpp). Internal to the scenario loader.

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/yaml_section.hpp"

#include <vector>

namespace flockxr::sim {

/// Reads the list at `drones` of `parent` into `drones`; throws config::ConfigError with the
/// key's path (drones[i].key) and a reason.
void read_drones(const YAML::Node& list, config::Section& parent, std::vector<DroneSpawn>& drones);

}  // namespace flockxr::sim
