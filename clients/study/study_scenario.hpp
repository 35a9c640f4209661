#pragma once

#include "sim/core/plan_following_operator.hpp"
#include "sim/core/scene_family.hpp"
#include "sim/scenario/scenario.hpp"

namespace flockxr::study {

/// The base scenario flown in a drawn scene: every parameter, the team's formation and the
/// operator's script stay the base's; the world and goal are the scene's, and the formation
/// is moved onto the scene's start and turned to face its goal.
sim::Scenario scene_scenario(const sim::Scenario& base, const sim::Scene& scene);

/// The operator model's parameters from a scenario, the same in every condition: its
/// operator script (sim::operator_config_from_script: lead, leash, speeds, the suggestion,
/// when it leads) and the planner's clearance (planner.robot_radius_m) for its true routes.
sim::PlanFollowingOperatorConfig operator_model(const sim::Scenario& scenario);

/// The centre of a scenario's drones at take-off [m].
Eigen::Vector3d formation_centre(const sim::Scenario& scenario);

/// The paper's scene (a scenario file's world, start and goal) as a scene of the family, so
/// the operator model and the report treat it like any other: class two columns, index 0.
sim::Scene scene_of(const sim::Scenario& scenario);

}  // namespace flockxr::study
