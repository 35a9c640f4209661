#pragma once

#include "common/messages.hpp"
#include "sim/scenario/scenario.hpp"

namespace flockxr::actors {

struct TeamActorConfig {
  team::ControlLoopConfig control;
  sim::LoopConfig loop;
  /// The planner's altitude band: a replan starts inside it.
  double z_min_m = 0.3;
  double z_max_m = 3.0;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  std::size_t drones = 3;
  std::vector<std::string> drone_ids;
  double publish_rate_hz = 50.0;   ///< TeamState frames to the session (every tick at 50 Hz)
  double voxel_refresh_s = 0.25;   ///< how often the local copy of the map near the team is renewed
  double voxel_radius_m = 6.0;     ///< its radius around the barycentre
  /// Drones silent for longer than this are lost [s]: the team goes on without them.
  double drone_timeout_s = 1.0;
};

/// The team actor: the paper's control loop at `loop.control_rate_hz`. It keeps each
/// drone's latest odometry, the operator's marker (none: hold) and the goal; every tick it
/// runs the ControlLoop core and commands each drone; it asks the planner for a new plan on the
/// replan period and early when the pull changes, and publishes TeamState and PlanPath frames
/// (encoded once) to the session that subscribed with (subscribe, session). A drone is out of
/// the team (and shown lost) after drone_timeout_s without odometry, or at once on
/// (lost, index) from its link; its next odometry brings it back.
caf::behavior team_actor(caf::event_based_actor* self, TeamActorConfig config, caf::actor planner, caf::actor map);

}  // namespace flockxr::actors
