#pragma once

#include "sim/core/world.hpp"

#include <Eigen/Geometry>

#include <random>
#include <vector>

namespace flockxr::sim {

/// A forward-looking depth camera like an Intel RealSense D455, downsampled. The body frame
/// is FLU (x forward, y left, z up); the optical axis is body +x.
struct DepthSensorConfig {
  double horizontal_fov_deg = 87.0;  ///< D455 depth FOV 87 x 58 deg
  double vertical_fov_deg = 58.0;
  int width_px = 160;   ///< 160 x 120 = 19,200 rays a frame (848 x 480 downsampled)
  int height_px = 120;
  double max_range_m = 3.0;  ///< the paper's perception range
  /// Standard deviation of the range noise [m] at 1 m; grows with range squared as a
  /// stereo camera's does.
  double range_noise_m = 0.0;
  /// Rays without a return up to max range: true reports a point at max range (it clears
  /// free space in the map, which then cuts it without marking it occupied).
  bool report_misses_at_max_range = true;
  double rate_hz = 10.0;  ///< frames per second
};

/// Ray-casts a depth frame into the world. Deterministic for a given random generator.
class DepthSensor {
 public:
  explicit DepthSensor(const DepthSensorConfig& config = {});

  /// Points in the body frame [m] seen from pose `T_I_B` (body to inertial).
  std::vector<Eigen::Vector3f> scan(const World& world, const Eigen::Isometry3d& T_I_B, std::mt19937& rng) const;

  const DepthSensorConfig& config() const { return config_; }

 private:
  DepthSensorConfig config_;
  std::vector<Eigen::Vector3d> rays_body_;  ///< unit ray directions, body frame
};

}  // namespace flockxr::sim
