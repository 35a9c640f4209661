#pragma once

#include "sim/core/plan_following_operator.hpp"
#include "sim/core/scene_family.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_run.hpp"

namespace flockxr::study {

/// The base scenario flown in a drawn scene: every parameter, the team's formation and the
/// operator's script stay the base's; the world and goal are the scene's, and the formation
/// is moved onto the scene's start and turned to face its goal.
sim::Scenario scene_scenario(const sim::Scenario& base, const sim::Scene& scene);

/// The operator model's parameters from a scenario, the centre of its drones and its own
/// scene (sim/scenario/scenario_run.hpp).
using sim::formation_centre;
using sim::operator_model;
using sim::scene_of;

}  // namespace flockxr::study
