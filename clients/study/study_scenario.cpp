#include "study_scenario.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace flockxr::study {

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

}  // namespace flockxr::study
