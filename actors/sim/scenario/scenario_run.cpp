#include "sim/scenario/scenario_run.hpp"

#include "sim/core/scripted_operator.hpp"

#include <filesystem>
#include <tuple>

namespace flockxr::sim {

std::string default_session_name(const Scenario& scenario, const std::string& path) {
  if (!scenario.name.empty()) return scenario.name;
  const std::string stem = std::filesystem::path(path).stem().string();
  return stem.empty() ? "scenario" : stem;
}

Eigen::Vector3d formation_centre(const Scenario& scenario) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& d : scenario.drones) c += d.position / static_cast<double>(scenario.drones.size());
  return c;
}

Scene scene_of(const Scenario& scenario) {
  Scene scene;
  scene.kind = SceneClass::kOwnScene;
  scene.world = scenario.world;
  scene.start = formation_centre(scenario);
  scene.goal = scenario.goal;
  std::tie(scene.area_min, scene.area_max) = route_area(scene.start, scene.goal);
  scene.description = "the scenario " + scenario.name;
  return scene;
}

PlanFollowingOperatorConfig operator_model(const Scenario& scenario) {
  auto c = operator_config_from_script(scenario.operator_script);
  c.route_clearance_m = scenario.planner.robot_radius_m;
  return c;
}

bool has_operator_script(const Scenario& scenario) { return !scenario.operator_script.steps.empty(); }

std::unique_ptr<MarkerOperator> scenario_operator(const Scenario& scenario) {
  if (has_operator_script(scenario)) return std::make_unique<ScriptedOperator>(scenario.operator_script);
  const Scene scene = scene_of(scenario);
  return std::make_unique<PlanFollowingOperator>(operator_model(scenario), scene.world, scene.start, scene.goal,
                                                 scene.area_min, scene.area_max);
}

}  // namespace flockxr::sim
