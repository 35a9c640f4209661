#pragma once

#include "common/core/result.hpp"
#include "map/core/map_config.hpp"
#include "planner/core/planner_config.hpp"
#include "sim/core/depth_sensor.hpp"
#include "sim/core/drone_dynamics.hpp"
#include "sim/core/scripted_operator.hpp"
#include "sim/core/world.hpp"
#include "sim/scenario/drone_link_profile.hpp"
#include "team/core/round_config.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace flockxr::sim {

/// How a drone reaches the server: simulated inside it, or over the DDS drone link
/// (flockxr-dronesim or a real drone; its profile and names in DroneSpawn::dds).
enum class DroneLink { kSim, kDds };

/// Where a drone takes off.
struct DroneSpawn {
  std::string id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
  double yaw_rad = 0.0;
  DroneLink link = DroneLink::kSim;  ///< `link: sim | dds`
  DdsDroneLink dds;                  ///< a `link: dds` drone's profile, topics and frames
};

/// Rates and limits of the closed loop (the team core's; `loop:` in the file).
using LoopConfig = team::LoopConfig;

/// Everything a run needs: the world, the team, the goal, the operator and every parameter.
struct Scenario {
  std::string name;
  World world;
  std::vector<DroneSpawn> drones;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  ///< final goal G [m]
  LoopConfig loop;
  map::MapConfig map;
  planner::PlannerConfig planner;
  team::ControlLoopConfig control;
  DroneDynamicsConfig dynamics;
  DepthSensorConfig sensor;
  OperatorScript operator_script;
};

/// The control round's configuration for a scenario's team: its laws, loop, goal, drones
/// and the planner's altitude band. The server's team actor and the experiment both use it.
team::RoundConfig round_config(const Scenario& scenario);

/// Reads a scenario from a YAML file, with its `base:` chain (see scenario_base.hpp), or the
/// Error that prevented it: unknown keys, wrong types and out-of-range values name the file,
/// the key's path and its line (kInvalidInput); a file that cannot be opened is kIo.
Result<Scenario> load_scenario(const std::string& path);
/// The same from YAML text (`origin` names it in errors; its directory resolves `base:`).
Result<Scenario> parse_scenario(const std::string& yaml_text, const std::string& origin = "<text>");

}  // namespace flockxr::sim
