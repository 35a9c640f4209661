#include "map/core/occupancy_map.hpp"
#include "support/clouds.hpp"

#include <doctest/doctest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <random>

using flockxr::map::MapConfig;
using flockxr::map::Occupancy;
using flockxr::map::OccupancyMap;
using flockxr::map::VoxelKey;
using flockxr::test::pose;
using flockxr::test::to_body;
using Eigen::Vector3d;
using Eigen::Vector3f;


TEST_CASE("an empty map knows nothing and reports no obstacles") {
  OccupancyMap map;
  CHECK(map.version() == 0);
  CHECK(map.occupied_count() == 0);
  CHECK(map.occupancy_at(Vector3d(0, 0, 0)) == Occupancy::kUnknown);
  CHECK(map.occupied_within(Vector3d(0, 0, 1), 5.0).empty());
  CHECK_FALSE(map.nearest_occupied(Vector3d(0, 0, 1), 5.0).has_value());
  CHECK(map.sphere_is_free(Vector3d(0, 0, 1), 0.5, true));
  CHECK_FALSE(map.sphere_is_free(Vector3d(0, 0, 1), 0.5, false));
  const auto delta = map.changes_since(0);
  CHECK_FALSE(delta.snapshot_required);
  CHECK(delta.added.empty());
  CHECK(delta.removed.empty());
}

TEST_CASE("a cloud from a rotated and translated drone lands where the geometry says") {
  OccupancyMap map;
  // Drone at (1, 2, 1) yawed +90 deg: its body +x points along inertial +y.
  const auto T = pose(Vector3d(1, 2, 1), M_PI / 2);
  const std::vector<Vector3f> cloud{Vector3f(2.0f, 0.0f, 0.0f)};
  const auto report = map.insert_cloud(cloud, T);
  REQUIRE(report.ok());
  CHECK(map.occupancy_at(Vector3d(1.0, 4.0, 1.0)) == Occupancy::kOccupied);
  CHECK(map.occupancy_at(Vector3d(1.0, 3.0, 1.0)) == Occupancy::kFree);
  CHECK(map.occupancy_at(Vector3d(3.0, 2.0, 1.0)) == Occupancy::kUnknown);  // where an unrotated drone would put it

  // Pitched down 45 deg, yawed 180 deg from (0, 0, 2): body (sqrt 2, 0, 0) lands at (-1, 0, 1).
  OccupancyMap pitched;
  const auto T2 = pose(Vector3d(0, 0, 2), M_PI, M_PI / 4);
  REQUIRE(pitched.insert_cloud(std::vector<Vector3f>{Vector3f(std::sqrt(2.0f), 0, 0)}, T2).ok());
  CHECK(pitched.occupancy_at(Vector3d(-1.0 + 0.01, 0.01, 1.0 + 0.01)) == Occupancy::kOccupied);
  CHECK(pitched.occupied_count() == 1);
}

TEST_CASE("rays clear free space and a stale obstacle is cleared by later scans") {
  OccupancyMap map;
  const auto T = pose(Vector3d(0.1, 0.1, 1.1), 0.0);
  const std::vector<Vector3f> obstacle{Vector3f(2.0f, 0.0f, 0.0f)};
  for (int i = 0; i < 5; ++i) REQUIRE(map.insert_cloud(obstacle, T).ok());
  const Vector3d obstacle_I(2.1, 0.1, 1.1);
  REQUIRE(map.occupancy_at(obstacle_I) == Occupancy::kOccupied);
  const auto version_with_obstacle = map.version();

  // The obstacle moved away: returns now come from 2.6 m, through the old voxel.
  const std::vector<Vector3f> behind{Vector3f(2.6f, 0.0f, 0.0f)};
  int scans = 0;
  while (map.occupancy_at(obstacle_I) == Occupancy::kOccupied && scans < 50) {
    REQUIRE(map.insert_cloud(behind, T).ok());
    ++scans;
  }
  CHECK(map.occupancy_at(obstacle_I) == Occupancy::kFree);
  CHECK(scans > 1);   // one miss does not erase a confirmed obstacle
  CHECK(scans < 20);  // but repeated evidence does
  const auto delta = map.changes_since(version_with_obstacle);
  REQUIRE(delta.removed.size() == 1);
  CHECK(map.grid().center_of(delta.removed[0]).isApprox(Vector3d(2.1, 0.1, 1.1), 1e-9));
  REQUIRE(delta.added.size() == 1);
  CHECK(map.occupancy_at(Vector3d(2.7, 0.1, 1.1)) == Occupancy::kOccupied);
}

TEST_CASE("two drones' clouds fuse into one map") {
  OccupancyMap map;
  const auto wall = flockxr::test::wall_x(3.05, -2.0, 2.0, 0.45, 1.55, 0.05);
  std::vector<Vector3d> left, right;
  for (const auto& p : wall) (p.y() < 0 ? right : left).push_back(p);
  const auto Ta = pose(Vector3d(0.5, -1.0, 1.0), 0.1);
  const auto Tb = pose(Vector3d(1.0, 1.2, 1.0), -0.2);
  REQUIRE(map.insert_cloud(to_body(right, Ta), Ta).ok());
  const auto after_a = map.occupied_count();
  REQUIRE(map.insert_cloud(to_body(left, Tb), Tb).ok());
  // The wall x = 3.05 lies in voxel column 15 (3.0 .. 3.2): 20 columns in y (-2 .. 2) by 6 rows
  // in z (0.4 .. 1.6), only where each drone's range reaches.
  CHECK(after_a > 0);
  CHECK(map.occupied_count() > after_a);
  for (const auto& key : map.occupied_voxels()) CHECK(map.grid().center_of(key).x() == doctest::Approx(3.1));
  CHECK(map.occupancy_at(Vector3d(3.05, -0.5, 1.0)) == Occupancy::kOccupied);
  CHECK(map.occupancy_at(Vector3d(3.05, 0.5, 1.0)) == Occupancy::kOccupied);
}

TEST_CASE("voxel boundaries follow OctoMap's keys, negative coordinates included") {
  OccupancyMap map;
  const auto& grid = map.grid();
  CHECK(grid.key_of(Vector3d(0.0, 0.0, 0.0)).x == 32768);
  CHECK(grid.key_of(Vector3d(-1e-6, 0.0, 0.0)).x == 32767);
  CHECK(grid.key_of(Vector3d(0.2, 0.0, 0.0)).x == 32769);
  CHECK(grid.key_of(Vector3d(0.19999, 0.0, 0.0)).x == 32768);
  CHECK(grid.center_of(grid.key_of(Vector3d(-0.3, 0.0, 0.0))).x() == doctest::Approx(-0.3));

  const auto T = pose(Vector3d(0.5, 0.5, 1.0), 0.0);
  REQUIRE(map.insert_cloud(std::vector<Vector3f>{Vector3f(1.0f, 0, 0)}, T).ok());  // hits (1.5, 0.5, 1.0)
  // (1.5, 0.5, 1.0) is on the lower face of voxel [1.4, 1.6) x [0.4, 0.6) x [1.0, 1.2).
  CHECK(map.occupancy_at(Vector3d(1.4 + 1e-9, 0.4 + 1e-9, 1.0)) == Occupancy::kOccupied);
  CHECK(map.occupancy_at(Vector3d(1.5999, 0.5999, 1.1999)) == Occupancy::kOccupied);
  CHECK(map.occupancy_at(Vector3d(1.6, 0.5, 1.1)) != Occupancy::kOccupied);
  CHECK(map.occupancy_at(Vector3d(1.5, 0.5, 0.9999)) != Occupancy::kOccupied);
  // Queries: the voxel cube is 0.1 m from (1.7, 0.5, 1.1) along x.
  const auto nearest = map.nearest_occupied(Vector3d(1.7, 0.5, 1.1), 0.5);
  REQUIRE(nearest.has_value());
  CHECK(nearest->distance_m == doctest::Approx(0.1));
  CHECK(map.occupied_within(Vector3d(1.7, 0.5, 1.1), 0.1).size() == 1);
  CHECK(map.occupied_within(Vector3d(1.7, 0.5, 1.1), 0.0999).empty());
  CHECK_FALSE(map.sphere_is_free(Vector3d(1.7, 0.5, 1.1), 0.15));
  CHECK(map.sphere_is_free(Vector3d(1.7, 0.5, 1.1), 0.05));
}

TEST_CASE("points beyond the max range clear space up to the range and mark nothing occupied") {
  OccupancyMap map;
  const auto T = pose(Vector3d(0.1, 0.1, 1.1), 0.0);
  const auto report = map.insert_cloud(std::vector<Vector3f>{Vector3f(5.0f, 0, 0)}, T);
  REQUIRE(report.ok());
  CHECK(report.scan.points_truncated == 1);
  CHECK(map.occupied_count() == 0);
  CHECK(map.occupancy_at(Vector3d(2.9, 0.1, 1.1)) == Occupancy::kFree);
  CHECK(map.occupancy_at(Vector3d(3.3, 0.1, 1.1)) == Occupancy::kUnknown);
  CHECK(map.version() == 0);  // nothing became occupied
}

TEST_CASE("bad input is refused or skipped with a reason and never corrupts the map") {
  MapConfig config;
  config.max_points_per_cloud = 10;
  OccupancyMap map(config);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Vector3f> cloud{Vector3f(nan, 0, 0), Vector3f(1, 0, 0), Vector3f(0, 0, 0),
                                    Vector3f(std::numeric_limits<float>::infinity(), 0, 0)};
  const auto report = map.insert_cloud(cloud, pose(Vector3d(0.1, 0.1, 1.1), 0.0));
  REQUIRE(report.ok());
  CHECK(report.scan.points_rejected == 3);
  CHECK(map.occupied_count() == 1);

  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  const auto refused = map.insert_cloud(cloud, bad);
  CHECK_FALSE(refused.ok());
  CHECK(refused.error.find("not finite") != std::string::npos);

  const auto far = map.insert_cloud(cloud, pose(Vector3d(1e5, 0, 0), 0.0));
  CHECK_FALSE(far.ok());
  CHECK(far.error.find("bounds") != std::string::npos);

  const std::vector<Vector3f> big(11, Vector3f(1, 0, 0));
  const auto oversized = map.insert_cloud(big, pose(Vector3d(0, 0, 1), 0.0));
  CHECK_FALSE(oversized.ok());
  CHECK(oversized.error.find("limit of 10") != std::string::npos);
  CHECK(map.occupied_count() == 1);
  CHECK(map.occupancy_at(Vector3d(1e9, 0, 0)) == Occupancy::kUnknown);

  MapConfig broken;
  broken.resolution_m = -1.0;
  CHECK_THROWS_AS(OccupancyMap{broken}, std::invalid_argument);
}

TEST_CASE("insertion matches OctoMap's own discretised insertPointCloud") {
  std::mt19937 rng(7);
  // Within the range: beyond it OctoMap cuts the ray toward the end voxel's centre and we
  // cut it along the measured ray, which may end one voxel apart.
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), range(0.3f, 2.6f);
  std::vector<Vector3f> cloud;
  for (int i = 0; i < 5000; ++i) {
    const Vector3f dir = Vector3f(std::abs(u(rng)) + 0.2f, u(rng), 0.5f * u(rng)).normalized();
    cloud.push_back(dir * range(rng));
  }
  const auto T = pose(Vector3d(0.37, -0.21, 1.13), 0.4, 0.1);

  OccupancyMap ours;
  REQUIRE(ours.insert_cloud(cloud, T).ok());

  octomap::OcTree reference(0.2);
  octomap::Pointcloud pc;
  for (const auto& p : cloud) pc.push_back(p.x(), p.y(), p.z());
  const auto t = T.translation();
  const Eigen::Quaterniond q(T.linear());
  reference.insertPointCloud(pc, octomap::point3d(0, 0, 0),
                             octomap::pose6d(octomath::Vector3(t.x(), t.y(), t.z()),
                                             octomath::Quaternion(q.w(), q.x(), q.y(), q.z())),
                             3.0, false, true);
  std::size_t reference_occupied = 0, agree = 0, reference_known = 0;
  for (auto it = reference.begin_leafs(), end = reference.end_leafs(); it != end; ++it) {
    // Leaves may be pruned: walk each voxel they cover.
    const double size = it.getSize();
    const int cells = static_cast<int>(std::lround(size / 0.2));
    const auto c = it.getCoordinate();
    for (int dz = 0; dz < cells; ++dz)
      for (int dy = 0; dy < cells; ++dy)
        for (int dx = 0; dx < cells; ++dx) {
          const Vector3d p(c.x() - size / 2 + (dx + 0.5) * 0.2, c.y() - size / 2 + (dy + 0.5) * 0.2,
                           c.z() - size / 2 + (dz + 0.5) * 0.2);
          const bool occupied = reference.isNodeOccupied(*it);
          ++reference_known;
          reference_occupied += occupied;
          const auto state = ours.occupancy_at(p);
          agree += (state == (occupied ? Occupancy::kOccupied : Occupancy::kFree));
        }
  }
  CHECK(reference_occupied == ours.occupied_count());
  CHECK(std::abs(static_cast<long>(reference_known) - static_cast<long>(ours.known_count())) <= 5);
  // Exact ties at voxel corners may be broken differently; allow a handful.
  CHECK(agree >= reference_known - 5);
}
