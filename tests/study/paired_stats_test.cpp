#include "paired_stats.hpp"
#include "study_report.hpp"

#include <doctest/doctest.h>

using namespace flockxr::study;
using flockxr::experiment::Condition;

TEST_CASE("the bootstrap interval holds the mean, is deterministic for a seed and narrows with more clusters") {
  std::vector<double> few, many;
  std::vector<std::size_t> few_c, many_c;
  for (std::size_t i = 0; i < 10; ++i) few.push_back(static_cast<double>(i % 5)), few_c.push_back(i);
  for (std::size_t i = 0; i < 200; ++i) many.push_back(static_cast<double>(i % 5)), many_c.push_back(i);
  const auto a = bootstrap_mean(few, few_c, 3), b = bootstrap_mean(few, few_c, 3), m = bootstrap_mean(many, many_c, 3);
  CHECK(a.mean == doctest::Approx(2.0));
  CHECK(a.lo <= a.mean);
  CHECK(a.hi >= a.mean);
  CHECK(a.lo == b.lo);
  CHECK(a.hi == b.hi);
  CHECK(a.clusters == 10);
  CHECK(m.hi - m.lo < a.hi - a.lo);
  // A constant difference has a zero-width interval; no input gives n = 0.
  const auto c = bootstrap_mean({0.5, 0.5, 0.5}, {0, 1, 2}, 1);
  CHECK(c.lo == doctest::Approx(0.5));
  CHECK(c.hi == doctest::Approx(0.5));
  CHECK(bootstrap_mean({}, {}, 1).n == 0);
  CHECK(bootstrap_mean({1.0}, {}, 1).n == 0);  // mismatched clusters are refused
}

TEST_CASE("clusters are resampled whole: seeds of one scene move together") {
  // Two scenes, each with three identical seeds: the interval is that of two values, not six.
  const auto two = bootstrap_mean({0, 0, 0, 1, 1, 1}, {0, 0, 0, 1, 1, 1}, 5);
  CHECK(two.clusters == 2);
  CHECK(two.lo == doctest::Approx(0.0));
  CHECK(two.hi == doctest::Approx(1.0));
}

TEST_CASE("runs pair by group, scene and seed, and the route gap tells apart the ways round") {
  std::vector<RunResult> runs(5);
  for (std::size_t i = 0; i < 4; ++i) {
    runs[i].group = "family";
    runs[i].scene = i / 2;
    runs[i].condition = i % 2 ? Condition::kShared : Condition::kBaseline;
    runs[i].metrics.min_obstacle_distance_m = 0.5 + 0.1 * static_cast<double>(i % 2);
    runs[i].metrics.reached_goal = 1.0;
    runs[i].path = {Eigen::Vector2d(0, 0), Eigen::Vector2d(3, i == 3 ? 2.0 : 0.0), Eigen::Vector2d(6, 0)};
  }
  runs[4].group = "family";
  runs[4].scene = 7;  // no partner: left out
  const auto pairs = pair_runs(runs);
  REQUIRE(pairs.size() == 2);
  CHECK(pairs[0].route_gap_m == doctest::Approx(0.0));
  CHECK(pairs[1].route_gap_m > kDifferentRouteM);
  const auto d = paired_difference(pairs, 3, 1);  // min obstacle distance
  CHECK(d.n == 2);
  CHECK(d.mean == doctest::Approx(0.1));
  // Time is compared only where both reached the goal.
  runs[0].metrics.reached_goal = 0.0;
  const auto censored = pair_runs(runs);
  CHECK(paired_difference(censored, 1, 1).n == 1);
  CHECK(paired_difference(censored, 3, 1).n == 2);
}

TEST_CASE("the Wilson interval of a success rate: known values, inside 0 to 1, not empty at the ends") {
  // 8 of 10: the textbook 95 % Wilson interval is [0.490, 0.943].
  const auto p = wilson_interval(8, 10);
  CHECK(p.rate == doctest::Approx(0.8));
  CHECK(p.lo == doctest::Approx(0.4902).epsilon(1e-3));
  CHECK(p.hi == doctest::Approx(0.9433).epsilon(1e-3));
  const auto all = wilson_interval(20, 20), none = wilson_interval(0, 20);
  CHECK(all.hi == doctest::Approx(1.0));
  CHECK(all.lo == doctest::Approx(0.8389).epsilon(1e-3));
  CHECK(none.lo == doctest::Approx(0.0));
  CHECK(none.hi == doctest::Approx(0.1611).epsilon(1e-3));
  const auto empty = wilson_interval(0, 0);
  CHECK(empty.lo == 0.0);
  CHECK(empty.hi == 1.0);
}
