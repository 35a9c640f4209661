#pragma once

#include "map/core/map_config.hpp"
#include "planner/core/planner_config.hpp"
#include "sim/core/depth_sensor.hpp"
#include "sim/core/drone_dynamics.hpp"
#include "sim/core/scripted_operator.hpp"
#include "sim/core/world.hpp"
#include "sim/scenario/drone_link_profile.hpp"
#include "team/core/control_loop.hpp"

#include <Eigen/Core>

#include <optional>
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

/// Rates and limits of the closed loop.
struct LoopConfig {
  double control_rate_hz = 50.0;   ///< team loop (paper: 50 Hz)
  double replan_period_s = 2.0;    ///< planner period (paper: every 2 s)
  /// Replan early when the user force's direction turns by more than this [deg] or its
  /// magnitude changes by more than replan_force_change_n since the last plan; 0 switches a
  /// trigger off.
  double replan_force_angle_deg = 30.0;
  double replan_force_change_n = 0.5;
  /// A replan starts on the current plan at p_r (continuous plans) unless the barycentre is
  /// farther than this from it; then it starts from the barycentre [m].
  double replan_from_team_m = 1.0;
  double max_duration_s = 180.0;   ///< a run gives up after this [s]
  double goal_tolerance_m = 0.5;   ///< the barycentre within this of the goal ends a run [m]
};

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

/// A scenario or the reason it could not be read (file, line and key).
struct ScenarioResult {
  std::optional<Scenario> scenario;
  std::string error;
};

/// Reads a scenario from a YAML file. Unknown keys, wrong types and out-of-range values are
/// errors that name the key.
ScenarioResult load_scenario(const std::string& path);
/// The same from YAML text (`origin` names it in errors).
ScenarioResult parse_scenario(const std::string& yaml_text, const std::string& origin = "<text>");

}  // namespace flockxr::sim
