#include "study_scenario.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <tuple>

namespace flockxr::study {

Eigen::Vector3d formation_centre(const sim::Scenario& scenario) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& d : scenario.drones) c += d.position / static_cast<double>(scenario.drones.size());
  return c;
}

sim::PlanFollowingOperatorConfig operator_model(const sim::Scenario& scenario) {
  auto c = sim::operator_config_from_script(scenario.operator_script);
  c.route_clearance_m = scenario.planner.robot_radius_m;
  return c;
}

sim::Scenario scene_scenario(const sim::Scenario& base, const sim::Scene& scene) {
  sim::Scenario s = base;
  s.name = base.name + "/scene" + std::to_string(scene.index);
  s.world = scene.world;
  s.goal = scene.goal;
  const Eigen::Vector3d centre = formation_centre(base);
  const Eigen::Vector2d way = (scene.goal - scene.start).head<2>();
  const double heading = std::atan2(way.y(), way.x());
  const Eigen::AngleAxisd turn(heading, Eigen::Vector3d::UnitZ());
  for (auto& d : s.drones) {
    const Eigen::Vector3d offset = d.position - centre;
    d.position = scene.start + turn * Eigen::Vector3d(offset.x(), offset.y(), 0.0) + Eigen::Vector3d(0, 0, offset.z());
    d.yaw_rad += heading;
  }
  return s;
}

sim::Scene scene_of(const sim::Scenario& scenario) {
  sim::Scene scene;
  scene.world = scenario.world;
  scene.start = formation_centre(scenario);
  scene.goal = scenario.goal;
  std::tie(scene.area_min, scene.area_max) = sim::route_area(scene.start, scene.goal);
  scene.description = "the scenario " + scenario.name;
  return scene;
}

}  // namespace flockxr::study
