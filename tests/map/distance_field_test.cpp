#include "map/core/distance_field.hpp"
#include "map/core/occupancy_map.hpp"
#include "support/clouds.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using flockxr::map::DistanceField;
using flockxr::map::OccupancyMap;
using flockxr::test::pose;
using Eigen::Vector3d;
using Eigen::Vector3f;

TEST_CASE("the distance field equals brute-force distances between voxel centres") {
  OccupancyMap map;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Vector3f> cloud;
  for (int i = 0; i < 40; ++i) cloud.push_back(Vector3f(1.0f + std::abs(u(rng)) * 1.5f, u(rng) * 1.5f, u(rng)));
  const auto T = pose(Vector3d(0.05, 0.05, 1.05), 0.0);
  REQUIRE(map.insert_cloud(cloud, T).ok());
  const auto occupied = map.occupied_voxels();
  REQUIRE(occupied.size() > 10);

  const auto field = DistanceField::build(map, Vector3d(-1, -2, 0), Vector3d(3, 2, 2));
  CHECK(field.occupied_cells() == occupied.size());
  std::uniform_real_distribution<double> x(-1, 3), y(-2, 2), z(0, 2);
  for (int i = 0; i < 300; ++i) {
    const Vector3d p(x(rng), y(rng), z(rng));
    const Vector3d c = map.grid().center_of(map.grid().key_of(p));
    double best = INFINITY;
    for (const auto& k : occupied) best = std::min(best, (map.grid().center_of(k) - c).norm());
    CHECK(field.distance_at(p) == doctest::Approx(best).epsilon(1e-5));
  }
}

TEST_CASE("a distance field without obstacles is infinite inside and zero outside") {
  OccupancyMap map;
  const auto field = DistanceField::build(map, Vector3d(-1, -1, 0), Vector3d(1, 1, 1));
  CHECK(std::isinf(field.distance_at(Vector3d(0, 0, 0.5))));
  CHECK(field.distance_at(Vector3d(5, 0, 0.5)) == 0.0);
  CHECK_FALSE(field.contains(Vector3d(5, 0, 0.5)));
  CHECK(field.gradient_at(Vector3d(0, 0, 0.5)).isZero());
}

TEST_CASE("unknown space can be treated as occupied") {
  OccupancyMap map;
  // One ray along +x clears a corridor of free voxels at y = z = 0.1.
  REQUIRE(map.insert_cloud(std::vector<Vector3f>{Vector3f(2.0f, 0, 0)}, pose(Vector3d(0.1, 0.1, 0.1), 0.0)).ok());
  const auto pessimistic =
      DistanceField::build(map, Vector3d(-1, -1, -1), Vector3d(3, 1, 1), DistanceField::Unknown::kOccupied);
  CHECK(pessimistic.distance_at(Vector3d(1.1, 0.1, 0.1)) == doctest::Approx(0.2));  // free, next to unknown
  CHECK(pessimistic.distance_at(Vector3d(1.1, 0.5, 0.1)) == 0.0);                  // unknown
  const auto optimistic = DistanceField::build(map, Vector3d(-1, -1, -1), Vector3d(3, 1, 1));
  CHECK(optimistic.distance_at(Vector3d(1.1, 0.5, 0.1)) == doctest::Approx(std::hypot(1.0, 0.4)));
  // The gradient points away from the obstacle voxel at (2.1, 0.1, 0.1).
  CHECK(optimistic.gradient_at(Vector3d(1.5, 0.1, 0.1)).x() < 0.0);
}
