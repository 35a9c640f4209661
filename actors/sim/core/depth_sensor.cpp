#include "sim/core/depth_sensor.hpp"

#include <cmath>

namespace flockxr::sim {

DepthSensor::DepthSensor(const DepthSensorConfig& config) : config_(config) {
  const double deg = M_PI / 180.0;
  const double tan_h = std::tan(0.5 * config.horizontal_fov_deg * deg);
  const double tan_v = std::tan(0.5 * config.vertical_fov_deg * deg);
  rays_body_.reserve(static_cast<std::size_t>(config.width_px) * config.height_px);
  for (int r = 0; r < config.height_px; ++r) {
    const double v = tan_v * (1.0 - 2.0 * (r + 0.5) / config.height_px);
    for (int c = 0; c < config.width_px; ++c) {
      const double u = tan_h * (1.0 - 2.0 * (c + 0.5) / config.width_px);
      rays_body_.push_back(Eigen::Vector3d(1.0, u, v).normalized());
    }
  }
}

std::vector<Eigen::Vector3f> DepthSensor::scan(const World& world, const Eigen::Isometry3d& T_I_B,
                                               std::mt19937& rng) const {
  std::vector<Eigen::Vector3f> points;
  points.reserve(rays_body_.size());
  const Eigen::Matrix3d R = T_I_B.linear();
  const Eigen::Vector3d origin = T_I_B.translation();
  std::normal_distribution<double> noise(0.0, 1.0);
  for (const Eigen::Vector3d& ray : rays_body_) {
    const auto hit = world.raycast(origin, R * ray, config_.max_range_m);
    if (!hit) {
      if (config_.report_misses_at_max_range)
        points.push_back((ray * (config_.max_range_m * 1.01)).cast<float>());
      continue;
    }
    double range = *hit;
    if (config_.range_noise_m > 0.0) range = std::max(0.05, range + noise(rng) * config_.range_noise_m * range * range);
    points.push_back((ray * range).cast<float>());
  }
  return points;
}

}  // namespace flockxr::sim
