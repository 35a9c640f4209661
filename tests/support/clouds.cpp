#include "support/clouds.hpp"

namespace flockxr::test {

std::vector<Eigen::Vector3f> to_body(const std::vector<Eigen::Vector3d>& points_I, const Eigen::Isometry3d& T_I_B) {
  const Eigen::Isometry3d T_B_I = T_I_B.inverse();
  std::vector<Eigen::Vector3f> out;
  out.reserve(points_I.size());
  for (const auto& p : points_I) out.push_back((T_B_I * p).cast<float>());
  return out;
}

std::vector<Eigen::Vector3d> wall_x(double x_m, double y_min, double y_max, double z_min, double z_max, double step_m) {
  std::vector<Eigen::Vector3d> out;
  for (double y = y_min; y <= y_max + 1e-9; y += step_m)
    for (double z = z_min; z <= z_max + 1e-9; z += step_m) out.emplace_back(x_m, y, z);
  return out;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& t, double yaw_rad, double pitch_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(t);
  T.rotate(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  T.rotate(Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()));
  return T;
}

}  // namespace flockxr::test
