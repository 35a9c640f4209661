#include "scenes.hpp"

#include "sim/core/depth_sensor.hpp"

#include <cmath>
#include <random>

namespace flockxr::bench {
namespace {

Eigen::Isometry3d pose(const Eigen::Vector3d& t, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(t);
  T.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return T;
}

}  // namespace

Scene paper_scene() {
  Scene s;
  s.name = "paper";
  s.world = sim::World({sim::Box{Eigen::Vector3d(2.4, 0.35, 0), Eigen::Vector3d(3.0, 1.15, 2.5)},
                        sim::Box{Eigen::Vector3d(2.4, -1.35, 0), Eigen::Vector3d(3.0, -0.55, 2.5)}},
                       {}, true);
  return s;
}

Scene random_scene(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(1.0, 6.0), y(-3.0, 3.0), size(0.3, 1.0), z(0.3, 2.0), coin(0.0, 1.0);
  std::vector<sim::Box> boxes;
  std::vector<sim::Cylinder> cylinders;
  const int obstacles = 10 + static_cast<int>(seed % 8);
  for (int i = 0; i < obstacles; ++i) {
    const Eigen::Vector2d c(x(rng), y(rng));
    const double r = 0.5 * size(rng);
    const double kind = coin(rng);
    if (kind < 0.4) {
      cylinders.push_back({c, r, 0.0, 3.0});
    } else if (kind < 0.8) {
      boxes.push_back({Eigen::Vector3d(c.x() - r, c.y() - r, 0.0), Eigen::Vector3d(c.x() + r, c.y() + r, 3.0)});
    } else {  // a floating block: the 3D part of the search
      const double zc = z(rng);
      boxes.push_back({Eigen::Vector3d(c.x() - r, c.y() - r, zc - r), Eigen::Vector3d(c.x() + r, c.y() + r, zc + r)});
    }
  }
  Scene s;
  s.name = "random_" + std::to_string(seed);
  s.world = sim::World(std::move(boxes), std::move(cylinders), true);
  std::uniform_real_distribution<double> goal_y(-2.0, 2.0), pull(-0.4, 0.4);
  s.goal = Eigen::Vector3d(7.0, goal_y(rng), 1.0);
  s.user_force_n = Eigen::Vector3d(0.2, pull(rng), 0.0);
  return s;
}

void build_map(Scene& scene) {
  scene.map = std::make_shared<map::OccupancyMap>();
  const sim::DepthSensor sensor;
  std::mt19937 rng(11);
  const Eigen::Vector3d offsets[] = {{-0.5, 0.0, 0.0}, {0.3, 0.7, 0.0}, {0.3, -0.7, 0.0}};
  for (const auto& offset : offsets)
    for (int k = 0; k < 8; ++k) {
      const auto T = pose(scene.start + offset, 2.0 * M_PI * k / 8.0);
      scene.map->insert_cloud(sensor.scan(scene.world, T, rng), T);
    }
}

const std::vector<Scene>& planner_scenes(int count) {
  static const std::vector<Scene> scenes = [count] {
    std::vector<Scene> out;
    out.push_back(paper_scene());
    for (int i = 1; i <= count; ++i) out.push_back(random_scene(static_cast<unsigned>(i)));
    for (Scene& s : out) {
      // Start in free space: nudge the start sideways out of any obstacle.
      while (s.world.distance_to_obstacles(s.start) < 0.6) s.start.y() += 0.2;
      build_map(s);
    }
    return out;
  }();
  return scenes;
}

std::vector<Frame> flight_frames(int count) {
  // A cluttered room 8 m x 6 m x 3 m: nearly every ray returns within the 3 m range.
  const Scene clutter = random_scene(42);
  std::vector<sim::Box> boxes = clutter.world.boxes();
  boxes.push_back({Eigen::Vector3d(-1.5, -3.2, 0), Eigen::Vector3d(7.5, -3.0, 3)});
  boxes.push_back({Eigen::Vector3d(-1.5, 3.0, 0), Eigen::Vector3d(7.5, 3.2, 3)});
  boxes.push_back({Eigen::Vector3d(-1.7, -3.2, 0), Eigen::Vector3d(-1.5, 3.2, 3)});
  boxes.push_back({Eigen::Vector3d(7.5, -3.2, 0), Eigen::Vector3d(7.7, 3.2, 3)});
  boxes.push_back({Eigen::Vector3d(-1.7, -3.2, 3.0), Eigen::Vector3d(7.7, 3.2, 3.2)});
  const sim::World world(std::move(boxes), clutter.world.cylinders(), true);
  sim::DepthSensorConfig config;
  config.range_noise_m = 0.01;
  const sim::DepthSensor sensor(config);
  std::mt19937 rng(5);
  std::vector<Frame> frames;
  frames.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) / count;
    Eigen::Vector3d p(0.5 + 6.0 * t, 1.5 * std::sin(6.0 * t), 1.0 + 0.3 * std::sin(11.0 * t));
    while (world.distance_to_obstacles(p) < 0.3) p.y() += 0.1;  // fly around, not through
    const auto T = pose(p, 0.8 * std::sin(9.0 * t));
    frames.push_back({sensor.scan(world, T, rng), T});
  }
  return frames;
}

}  // namespace flockxr::bench
