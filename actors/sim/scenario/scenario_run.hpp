#pragma once

#include "sim/core/marker_operator.hpp"
#include "sim/core/plan_following_operator.hpp"
#include "sim/core/scene_family.hpp"
#include "sim/scenario/scenario.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>

namespace flockxr::sim {

// What a run of a scenario file derives from it: the name of its session, its own scene and
// its own operator.

/// The session a scenario file is flown in when nothing else names one (flockxr-server
/// --scenario without --config, flockxr-client --script without --session): its `name:`, else
/// the stem of `path` (my-room.yaml: my-room).
std::string default_session_name(const Scenario& scenario, const std::string& path);

/// The centre of a scenario's drones at take-off [m].
Eigen::Vector3d formation_centre(const Scenario& scenario);

/// A scenario file's own scene (its world, the formation's centre as start, its goal, the
/// route area around them) as a scene of the family, so that the operator model and the
/// study's report treat it like any other: class kOwnScene, index 0.
Scene scene_of(const Scenario& scenario);

/// The operator model's parameters from a scenario, the same in every condition: its
/// operator script (operator_config_from_script: lead, leash, speeds, the suggestion, when it
/// leads) and the planner's clearance (planner.robot_radius_m) for its true routes.
PlanFollowingOperatorConfig operator_model(const Scenario& scenario);

/// True when the scenario's operator script has steps to play.
bool has_operator_script(const Scenario& scenario);

/// The scenario's own operator: the scripted operator when its script has steps, else the
/// operator model (PlanFollowingOperator with operator_model's parameters) on the scenario's
/// own scene. What flockxr-client --script and flockxr-experiment fly.
std::unique_ptr<MarkerOperator> scenario_operator(const Scenario& scenario);

}  // namespace flockxr::sim
