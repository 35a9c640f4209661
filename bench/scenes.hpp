#pragma once

#include "map/core/occupancy_map.hpp"
#include "sim/core/world.hpp"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace flockxr::bench {

/// A benchmark scene: a world, where the team starts, where it goes and how hard the user
/// pulls, plus the map the team's sensors have built at the start.
struct Scene {
  std::string name;
  sim::World world;
  Eigen::Vector3d start = Eigen::Vector3d(0, 0, 1);
  Eigen::Vector3d goal = Eigen::Vector3d(5.5, -0.1, 1);
  Eigen::Vector3d user_force_n = Eigen::Vector3d(0.2, 0.3, 0);
  std::shared_ptr<map::OccupancyMap> map;
};

/// The paper's scene: two obstacles with a gap on the straight line to G = [5.5, -0.1].
Scene paper_scene();

/// A seeded random cluttered scene: boxes and cylinders, floor to ceiling and floating,
/// in the 8 m x 6 m corridor between start and goal.
Scene random_scene(unsigned seed);

/// The paper's scene followed by `count` random scenes (seeds 1 .. count).
const std::vector<Scene>& planner_scenes(int count = 24);

/// Scans `scene.world` from three drones around the start at eight headings each and
/// stores the fused map in `scene.map`.
void build_map(Scene& scene);

/// D455-like depth frames (about 19k points each) along a flight through a random scene,
/// with their poses.
struct Frame {
  std::vector<Eigen::Vector3f> points_body;
  Eigen::Isometry3d T_I_B;
};
std::vector<Frame> flight_frames(int count);

}  // namespace flockxr::bench
