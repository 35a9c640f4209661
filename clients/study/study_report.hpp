#pragma once

#include "paired_stats.hpp"
#include "study_runner.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace flockxr::study {

/// The largest distance from a point of either path to the other path's nearest point (the
/// symmetric Hausdorff distance of the two sampled paths) [m]: how far apart two routes went.
double route_gap_m(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b);

/// Routes farther apart than this took different ways round the obstacles [m].
inline constexpr double kDifferentRouteM = 0.8;

/// A baseline run and the shared run of the same group, scene and seed, and the autonomous
/// run of that scene and seed when there is one.
struct Pair {
  const RunResult* baseline = nullptr;
  const RunResult* shared = nullptr;
  const RunResult* autonomous = nullptr;
  double route_gap_m = 0.0;
};

/// Pairs the runs by (group, scene, seed); a baseline or shared run without its partner is
/// left out (an autonomous run joins its pair when there is one).
std::vector<Pair> pair_runs(const std::vector<RunResult>& runs);

/// Which pairs a paired difference of metric `metric` (an index of experiment::kMetricNames)
/// is over: distance, time and velocity only where both reached the goal (elsewhere they
/// are cut at the time-out); the rest over every pair.
bool counts_for(std::size_t metric, const Pair& pair);

/// True when every pair is of one scene (a scenario's own scene, or --scene N).
bool one_scene(const std::vector<Pair>& pairs);

/// Mean paired difference shared - baseline of `metric` over `pairs` with its 95 % bootstrap
/// interval, resampling scenes, or seeds when every pair is of one scene (seed `bootstrap_seed`).
Interval paired_difference(const std::vector<Pair>& pairs, std::size_t metric, unsigned bootstrap_seed);

/// Writes the family study's report into `dir` (or, when every scene is a scenario's own, the
/// same report on that one scene): runs.csv (every run), table.csv and
/// table.md (per condition; per scene class and condition the success rate with its 95 %
/// Wilson interval, time, pull and Table II; paired differences shared - baseline with 95 %
/// bootstrap intervals overall, per scene class and by route; per scene), success.svg (the
/// rates per class and condition), paired_<metric>.svg (shared against baseline, a dot per
/// scene and seed) and scenes.svg (every scene with each condition's path, first seed).
/// `command` is printed in table.md. Returns an empty string or why a file could not be written.
std::string write_family_report(const std::string& dir, const std::vector<sim::Scene>& scenes,
                                const std::vector<RunResult>& runs, const std::string& command,
                                unsigned bootstrap_seed);

/// A family's name and its runs, for write_families_table.
struct FamilyRuns {
  std::string name;
  const std::vector<RunResult>* runs = nullptr;
};

/// Writes `path` (markdown): for each scene class and condition, each family's success rate
/// with its 95 % Wilson interval, mean time to goal (runs that reached) and mean user force,
/// side by side; then every condition over all classes, and the paired differences shared -
/// baseline of obstacle and inter-agent distance and pull per family. `command` is printed.
std::string write_families_table(const std::string& path, const std::vector<FamilyRuns>& families,
                                 const std::string& command);

/// runs.csv's header and one run's line (shared with the sensitivity report).
std::string runs_csv_header();
std::string runs_csv_line(const RunResult& r, double route_gap);

/// "%.*f" of v.
std::string fmt(double v, int digits = 2);
/// "mean [lo, hi]" of an interval.
std::string fmt(const Interval& i, int digits = 2);

}  // namespace flockxr::study
