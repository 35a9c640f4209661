#include "study_report.hpp"

#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

namespace flockxr::study {

using experiment::Condition;
using experiment::kMetricNames;

std::string fmt(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string fmt(const Interval& i, int digits) {
  if (i.n == 0) return "-";
  std::string s = i.mean >= 0 ? "+" : "";
  s += fmt(i.mean, digits);
  s += " [" + fmt(i.lo, digits);
  s += ", " + fmt(i.hi, digits);
  return s + "]";
}

double route_gap_m(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  if (a.empty() || b.empty()) return 0.0;
  auto directed = [](const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to) {
    double worst = 0.0;
    for (const auto& p : from) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& q : to) best = std::min(best, (p - q).squaredNorm());
      worst = std::max(worst, best);
    }
    return std::sqrt(worst);
  };
  return std::max(directed(a, b), directed(b, a));
}

std::vector<Pair> pair_runs(const std::vector<RunResult>& runs) {
  std::map<std::tuple<std::string, std::size_t, unsigned>, Pair> by_key;
  for (const RunResult& r : runs) {
    auto& p = by_key[{r.group, r.scene, r.seed}];
    switch (r.condition) {
      case Condition::kBaseline: p.baseline = &r; break;
      case Condition::kShared: p.shared = &r; break;
      case Condition::kAutonomous: p.autonomous = &r; break;
    }
  }
  std::vector<Pair> pairs;
  for (auto& [key, p] : by_key) {
    if (!p.baseline || !p.shared) continue;
    p.route_gap_m = route_gap_m(p.baseline->path, p.shared->path);
    pairs.push_back(p);
  }
  return pairs;
}

bool counts_for(std::size_t metric, const Pair& pair) {
  const bool censored = metric <= 2;  // distance traveled, time to goal, mean velocity
  return !censored || (pair.baseline->metrics.reached_goal > 0.5 && pair.shared->metrics.reached_goal > 0.5);
}

bool one_scene(const std::vector<Pair>& pairs) {
  if (pairs.empty()) return false;
  for (const Pair& p : pairs)
    if (p.shared->scene != pairs.front().shared->scene) return false;
  return true;
}

Interval paired_difference(const std::vector<Pair>& pairs, std::size_t metric, unsigned bootstrap_seed) {
  std::vector<double> d;
  std::vector<std::size_t> cluster;
  const bool by_seed = one_scene(pairs);
  for (const Pair& p : pairs) {
    if (!counts_for(metric, p)) continue;
    d.push_back(experiment::values(p.shared->metrics)[metric] - experiment::values(p.baseline->metrics)[metric]);
    cluster.push_back(by_seed ? p.shared->seed : p.shared->scene);
  }
  return bootstrap_mean(d, cluster, bootstrap_seed + static_cast<unsigned>(metric));
}

std::string runs_csv_header() {
  std::string h = "group,scene,class,condition,seed";
  for (const char* name : kMetricNames) h += std::string(",") + name;
  return h + ",collided,suggested_at_s,plans,failed_plans,bar_lateral_m,peak_user_force_n,strained_s,route_gap_m,"
             "min_clearance_margin_m,takeover_delay_s,leads,first_led_at_s,led_s";
}

std::string runs_csv_line(const RunResult& r, double route_gap) {
  std::ostringstream line;
  line << r.group << "," << r.scene << "," << sim::to_string(r.kind) << "," << experiment::to_string(r.condition) << ","
       << r.seed;
  for (double v : experiment::values(r.metrics)) line << "," << fmt(v, 4);
  line << "," << (r.collided ? 1 : 0) << "," << fmt(r.suggested_at_s, 2) << "," << r.plans << "," << r.failed_plans << ","
       << fmt(r.metrics.bar_lateral_m, 3) << "," << fmt(r.peak_user_force_n, 2) << "," << fmt(r.strained_s, 2) << ","
       << fmt(route_gap, 3) << "," << fmt(r.metrics.min_clearance_margin_m, 3) << "," << fmt(r.metrics.takeover_delay_s, 3)
       << "," << r.leads << "," << fmt(r.first_led_at_s, 2) << "," << fmt(r.led_s, 2);
  return line.str();
}

namespace {

constexpr const char* kLabels[7] = {"distance traveled [m]", "time to goal [s]", "mean velocity [m/s]",
                                    "min. distance to obstacles [m]", "min. distance inter-agent [m]",
                                    "mean user force [N]", "reached the goal"};
/// One colour per class of sim::kReportedClasses.
const char* kClassColour[sim::kReportedClasses.size()] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b",
                                                          "#e377c2", "#7f7f7f", "#bcbd22", "#ff7f0e"};
/// One colour per condition in every plot: baseline, shared, autonomous.
const char* kConditionColour[3] = {"#1f77b4", "#d62728", "#17becf"};

std::size_t condition_index(Condition c) {
  return static_cast<std::size_t>(std::find(kConditions.begin(), kConditions.end(), c) - kConditions.begin());
}

std::size_t class_index(sim::SceneClass c) {
  return static_cast<std::size_t>(std::find(sim::kReportedClasses.begin(), sim::kReportedClasses.end(), c) -
                                  sim::kReportedClasses.begin());
}

/// The classes a report shows for `kinds`: every drawn class when any is drawn (a family),
/// and the own scene's when any is a scenario's own.
std::vector<sim::SceneClass> shown_classes(const std::vector<sim::SceneClass>& kinds) {
  std::vector<sim::SceneClass> shown;
  const auto own = [](sim::SceneClass k) { return k == sim::SceneClass::kOwnScene; };
  if (!std::all_of(kinds.begin(), kinds.end(), own)) shown.assign(sim::kSceneClasses.begin(), sim::kSceneClasses.end());
  if (std::any_of(kinds.begin(), kinds.end(), own)) shown.push_back(sim::SceneClass::kOwnScene);
  return shown;
}
std::vector<sim::SceneClass> shown_classes(const std::vector<RunResult>& runs) {
  std::vector<sim::SceneClass> kinds;
  for (const RunResult& r : runs) kinds.push_back(r.kind);
  return shown_classes(kinds);
}

/// Mean and sample standard deviation of one metric over a condition's runs (censored
/// metrics over the runs that reached the goal).
std::pair<double, double> mean_sd(const std::vector<const RunResult*>& runs, std::size_t metric) {
  std::vector<double> v;
  for (const RunResult* r : runs)
    if (metric > 2 || r->metrics.reached_goal > 0.5) v.push_back(experiment::values(r->metrics)[metric]);
  if (v.empty()) return {0.0, 0.0};
  double m = 0.0, s = 0.0;
  for (double x : v) m += x / static_cast<double>(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return {m, v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0};
}

struct ConditionSummary {
  std::size_t runs = 0, reached = 0, collided = 0, near_collided = 0;
  /// The run whose two closest drones came closest to each other.
  const RunResult* closest_pair = nullptr;
  double worst_clearance_m = std::numeric_limits<double>::infinity();
  /// The smallest Metrics::min_clearance_margin_m of any run [m].
  double worst_margin_m = std::numeric_limits<double>::infinity();
};

ConditionSummary summarize(const std::vector<const RunResult*>& runs) {
  ConditionSummary s;
  for (const RunResult* r : runs) {
    ++s.runs;
    s.reached += r->metrics.reached_goal > 0.5;
    s.collided += r->collided;
    s.near_collided += r->near_collision;
    if (!s.closest_pair || r->metrics.min_inter_agent_distance_m < s.closest_pair->metrics.min_inter_agent_distance_m)
      s.closest_pair = r;
    s.worst_clearance_m = std::min(s.worst_clearance_m, r->metrics.min_obstacle_distance_m);
    s.worst_margin_m = std::min(s.worst_margin_m, r->metrics.min_clearance_margin_m);
  }
  return s;
}

/// "0.41 m (drones 0-2 at 12.3 s, two_columns 20, seed 3)" for the closest pair of `s`.
std::string closest_pair_cell(const ConditionSummary& s) {
  if (!s.closest_pair) return "-";
  const RunResult& r = *s.closest_pair;
  return fmt(r.metrics.min_inter_agent_distance_m) + " m (drones " + std::to_string(r.closest_pair_a) + "-" +
         std::to_string(r.closest_pair_b) + " at " + fmt(r.closest_pair_t_s, 1) + " s, " + sim::to_string(r.kind) + " " +
         std::to_string(r.scene) + ", seed " + std::to_string(r.seed) + ")";
}

std::string write_paired_plots(const std::string& dir, const std::vector<Pair>& pairs) {
  for (std::size_t m = 0; m < 6; ++m) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Pair& p : pairs) {
      if (!counts_for(m, p)) continue;
      for (const RunResult* r : {p.baseline, p.shared}) {
        lo = std::min(lo, experiment::values(r->metrics)[m]);
        hi = std::max(hi, experiment::values(r->metrics)[m]);
      }
    }
    if (!(hi >= lo)) lo = 0.0, hi = 1.0;
    const double pad = std::max(1e-3, 0.05 * (hi - lo));
    const Eigen::Vector2d range(lo - pad, hi + pad);
    plot::Figure fig(560, 500, std::string("Paired runs: ") + kLabels[m]);
    auto& panel = fig.add(plot::Panel(70, 50, 400, 380, "one dot per scene and seed; above the line: shared larger",
                                      range, range, std::string("baseline: ") + kLabels[m],
                                      std::string("shared: ") + kLabels[m]));
    panel.polyline({Eigen::Vector2d(range.x(), range.x()), Eigen::Vector2d(range.y(), range.y())}, "#888888", 1.0);
    for (const Pair& p : pairs) {
      if (!counts_for(m, p)) continue;
      panel.dot(Eigen::Vector2d(experiment::values(p.baseline->metrics)[m], experiment::values(p.shared->metrics)[m]),
                kClassColour[class_index(p.shared->kind)]);
    }
    std::vector<sim::SceneClass> kinds;
    for (const Pair& p : pairs) kinds.push_back(p.shared->kind);
    for (const auto k : shown_classes(kinds)) panel.legend(sim::to_string(k), kClassColour[class_index(k)]);
    const std::string path = dir + "/paired_" + kMetricNames[m] + ".svg";
    if (!fig.write(path)) return "cannot write " + path;
  }
  return "";
}

/// success.svg: per scene class the share of runs that reached the goal in each condition, a
/// bar with its 95 % Wilson interval.
std::string write_success_plot(const std::string& dir, const std::vector<RunResult>& runs) {
  const auto shown = shown_classes(runs);
  const double classes = static_cast<double>(shown.size());
  plot::Figure fig(900, 420, "Reached the goal per scene class: baseline (blue), shared (red), autonomous (teal)");
  auto& panel = fig.add(plot::Panel(70, 50, 780, 300, "bars: share of runs; whiskers: 95 % Wilson interval",
                                    Eigen::Vector2d(0.0, classes), Eigen::Vector2d(0.0, 1.05), "scene class (in order)",
                                    "reached the goal"));
  for (std::size_t k = 0; k < shown.size(); ++k) {
    for (std::size_t c = 0; c < kConditions.size(); ++c) {
      std::size_t n = 0, reached = 0;
      for (const RunResult& r : runs)
        if (r.kind == shown[k] && r.condition == kConditions[c]) ++n, reached += r.metrics.reached_goal > 0.5;
      if (n == 0) continue;
      const auto w = wilson_interval(reached, n);
      const double x0 = static_cast<double>(k) + 0.12 + 0.26 * static_cast<double>(c), x1 = x0 + 0.22, mid = 0.5 * (x0 + x1);
      if (w.rate > 0.0) panel.rect(Eigen::Vector2d(x0, 0.0), Eigen::Vector2d(x1, w.rate), kConditionColour[c]);
      panel.polyline({Eigen::Vector2d(mid, w.lo), Eigen::Vector2d(mid, w.hi)}, "#000000", 1.0);
    }
  }
  for (std::size_t k = 0; k < shown.size(); ++k)
    panel.legend(std::to_string(k) + ": " + sim::to_string(shown[k]), kClassColour[class_index(shown[k])]);
  const std::string path = dir + "/success.svg";
  return fig.write(path) ? "" : "cannot write " + path;
}

std::string write_scene_plot(const std::string& dir, const std::vector<sim::Scene>& scenes, const std::vector<Pair>& pairs) {
  const std::size_t cols = 5, rows = (scenes.size() + cols - 1) / cols;
  const double w = 260, h = 230;
  plot::Figure fig(cols * (w + 60) + 40, rows * (h + 70) + 60,
                   "Scenes and barycentre paths, first seed: baseline (blue), shared (red), autonomous (teal); the operator's safer route and suggestion (orange)");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const sim::Scene& s = scenes[i];
    const Pair* pair = nullptr;
    for (const Pair& p : pairs)
      if (p.shared->scene == s.index && (!pair || p.shared->seed < pair->shared->seed)) pair = &p;
    std::string title = std::to_string(s.index) + " " + sim::to_string(s.kind);
    if (pair) {
      title += std::string(": ") + (pair->baseline->metrics.reached_goal > 0.5 ? "B ok" : "B FAIL") +
               (pair->shared->metrics.reached_goal > 0.5 ? ", S ok" : ", S FAIL");
      if (pair->autonomous) title += pair->autonomous->metrics.reached_goal > 0.5 ? ", A ok" : ", A FAIL";
    }
    // A square view round start and goal.
    const Eigen::Vector2d centre = 0.5 * (s.start + s.goal).head<2>();
    const double half = 0.5 * (s.goal - s.start).head<2>().norm() + 1.5;
    auto& panel = fig.add(plot::Panel(50 + static_cast<double>(i % cols) * (w + 60), 60 + static_cast<double>(i / cols) * (h + 70),
                                      w, h, title, Eigen::Vector2d(centre.x() - half, centre.x() + half),
                                      Eigen::Vector2d(centre.y() - half * h / w, centre.y() + half * h / w), "x [m]", "y [m]"));
    const Eigen::Vector2d view_min(centre.x() - half, centre.y() - half * h / w),
        view_max(centre.x() + half, centre.y() + half * h / w);
    for (const auto& b : s.world.boxes()) {
      const Eigen::Vector2d lo = b.min.head<2>().cwiseMax(view_min), hi = b.max.head<2>().cwiseMin(view_max);
      if ((hi - lo).minCoeff() > 0.0) panel.rect(lo, hi, "#999999");
    }
    for (const auto& c : s.world.cylinders())
      if ((c.center_xy.array() > view_min.array()).all() && (c.center_xy.array() < view_max.array()).all())
        panel.circle(c.center_xy, c.radius_m, "#999999");
    if (pair) {
      panel.polyline(pair->shared->safer_route, "#ff7f0e", 1.0);
      if (pair->autonomous) panel.polyline(pair->autonomous->path, kConditionColour[2], 1.5);
      panel.polyline(pair->baseline->path, kConditionColour[0], 1.5);
      panel.polyline(pair->shared->path, kConditionColour[1], 1.5);
      if (pair->shared->suggestion) panel.dot(*pair->shared->suggestion, "#ff7f0e");
    }
    panel.dot(s.start.head<2>(), "#000000");
    panel.dot(s.goal.head<2>(), "#2ca02c");
  }
  const std::string path = dir + "/scenes.svg";
  return fig.write(path) ? "" : "cannot write " + path;
}

}  // namespace

std::string write_family_report(const std::string& dir, const std::vector<sim::Scene>& scenes,
                                const std::vector<RunResult>& runs, const std::string& command, unsigned bootstrap_seed) {
  const auto pairs = pair_runs(runs);
  std::vector<const RunResult*> by_condition[kConditions.size()];
  for (const RunResult& r : runs) by_condition[condition_index(r.condition)].push_back(&r);

  {
    std::ofstream csv(dir + "/runs.csv");
    csv << runs_csv_header() << "\n";
    for (const Pair& p : pairs)
      for (const RunResult* r : {p.baseline, p.shared, p.autonomous})
        if (r) csv << runs_csv_line(*r, p.route_gap_m) << "\n";
    if (!csv) return "cannot write " + dir + "/runs.csv";
  }

  // Scopes of the paired differences: every pair, each class, then by route.
  struct Scope {
    std::string name;
    std::vector<Pair> pairs;
  };
  std::vector<Scope> scopes{{"all", pairs}};
  for (const auto c : shown_classes(runs)) {
    Scope s{sim::to_string(c), {}};
    for (const Pair& p : pairs)
      if (p.shared->kind == c) s.pairs.push_back(p);
    scopes.push_back(std::move(s));
  }
  Scope apart{"routes_differ", {}}, same{"same_route", {}};
  for (const Pair& p : pairs) (p.route_gap_m > kDifferentRouteM ? apart : same).pairs.push_back(p);
  scopes.push_back(std::move(apart));
  scopes.push_back(std::move(same));

  std::vector<std::vector<Interval>> diff(scopes.size(), std::vector<Interval>(7));
  for (std::size_t s = 0; s < scopes.size(); ++s)
    for (std::size_t m = 0; m < 7; ++m) diff[s][m] = paired_difference(scopes[s].pairs, m, bootstrap_seed);

  {
    std::ofstream csv(dir + "/table.csv");
    csv << "scope,metric,pairs,baseline_mean,shared_mean,difference,ci95_lo,ci95_hi\n";
    for (std::size_t s = 0; s < scopes.size(); ++s) {
      for (std::size_t m = 0; m < 7; ++m) {
        double b = 0.0, sh = 0.0;
        std::size_t n = 0;
        for (const Pair& p : scopes[s].pairs) {
          if (!counts_for(m, p)) continue;
          b += experiment::values(p.baseline->metrics)[m];
          sh += experiment::values(p.shared->metrics)[m];
          ++n;
        }
        const double k = n ? static_cast<double>(n) : 1.0;
        csv << scopes[s].name << "," << kMetricNames[m] << "," << n << "," << fmt(b / k, 4) << "," << fmt(sh / k, 4) << ","
            << fmt(diff[s][m].mean, 4) << "," << fmt(diff[s][m].lo, 4) << "," << fmt(diff[s][m].hi, 4) << "\n";
      }
    }
    if (!csv) return "cannot write " + dir + "/table.csv";
  }

  std::ostringstream md;
  ConditionSummary sums[kConditions.size()];
  for (std::size_t c = 0; c < kConditions.size(); ++c) sums[c] = summarize(by_condition[c]);
  const bool own = !scenes.empty() && std::all_of(scenes.begin(), scenes.end(), [](const sim::Scene& s) {
    return s.kind == sim::SceneClass::kOwnScene;
  });
  if (own)
    md << "# A scenario's own scene\n\n`" << command << "`\n\nScene: " << scenes.front().description
       << " (its world, start and goal), flown by the operator model in every condition; " << pairs.size()
       << " pairs of runs";
  else
    md << "# Scene family study\n\n`" << command << "`\n\n" << scenes.size() << " scenes, " << pairs.size()
       << " pairs of runs";
  md << " (baseline: J_usr off; shared: J_usr on; the same scene, operator model and seed), and the "
        "autonomous team (no operator: an autopilot drags the marker along the plan, J_usr off) on the same scenes and "
        "seeds.\n"
     << "Collision: a drone centre closer than " << fmt(kCollisionDistanceM, 2)
     << " m to the true surface. Near collision: two drone centres closer than the scenario's floor, "
        "2 team.drone_radius_m + team.separation_margin_m. Success intervals: 95 % Wilson score.\n\n"
     << "## Per condition\n\n| | baseline | shared | autonomous |\n|---|---|---|---|\n";
  auto row = [&](const std::string& name, auto cell) {
    md << "| " << name << " |";
    for (std::size_t c = 0; c < kConditions.size(); ++c) md << " " << (sums[c].runs ? cell(c) : std::string("-")) << " |";
    md << "\n";
  };
  auto rate = [](std::size_t k, std::size_t n) {
    const auto w = wilson_interval(k, n);
    return std::to_string(k) + "/" + std::to_string(n) + " [" + fmt(100.0 * w.lo, 0) + ", " + fmt(100.0 * w.hi, 0) + "] %";
  };
  row("reached the goal", [&](std::size_t c) { return rate(sums[c].reached, sums[c].runs); });
  row("runs with a collision", [&](std::size_t c) { return std::to_string(sums[c].collided); });
  row("runs with a drone-to-drone near collision (< " + fmt(runs.empty() ? 0.0 : runs.front().separation_floor_m) + " m)",
      [&](std::size_t c) { return std::to_string(sums[c].near_collided); });
  row("closest two drones in any run, centre to centre", [&](std::size_t c) { return closest_pair_cell(sums[c]); });
  row("smallest distance to obstacles in any run [m]", [&](std::size_t c) { return fmt(sums[c].worst_clearance_m); });
  row("smallest margin over the planner's clearance minus the team's spread in any run [m]",
      [&](std::size_t c) { return fmt(sums[c].worst_margin_m); });
  for (std::size_t m = 0; m < 6; ++m)
    row(std::string(kLabels[m]) + (m <= 2 ? " (runs that reached)" : ""), [&](std::size_t c) {
      const auto v = mean_sd(by_condition[c], m);
      return fmt(v.first) + " ± " + fmt(v.second);
    });
  row("the operator led, share of runs", [&](std::size_t c) {
    std::size_t led = 0;
    for (const RunResult* r : by_condition[c]) led += r->leads > 0;
    return kConditions[c] == Condition::kAutonomous ? std::string("-") : std::to_string(led) + "/" + std::to_string(sums[c].runs);
  });

  md << "\n### Per scene class and condition\n\nTime, distance to obstacles and between drones, pull: mean over the "
        "class's runs (time over those that reached the goal). `led`: mean time the operator spent leading along the "
        "true route.\n\n| class | condition | reached [95 % Wilson] | time to goal [s] | mean user force [N] | "
        "min. obstacle [m] | min. inter-agent [m] | closest [m] | collisions | led [s] |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto k : sim::kReportedClasses)
    for (std::size_t c = 0; c < kConditions.size(); ++c) {
      std::vector<const RunResult*> in;
      for (const RunResult* r : by_condition[c])
        if (r->kind == k) in.push_back(r);
      if (in.empty()) continue;
      const auto sk = summarize(in);
      double led = 0.0;
      for (const RunResult* r : in) led += r->led_s / static_cast<double>(in.size());
      const auto time = mean_sd(in, 1);
      md << "| " << sim::to_string(k) << " | " << experiment::to_string(kConditions[c]) << " | " << rate(sk.reached, sk.runs)
         << " | " << (sk.reached ? fmt(time.first, 1) : std::string("-")) << " | " << fmt(mean_sd(in, 5).first) << " | "
         << fmt(mean_sd(in, 3).first) << " | " << fmt(mean_sd(in, 4).first) << " | " << fmt(sk.worst_clearance_m) << " | "
         << sk.collided << " | " << (kConditions[c] == Condition::kAutonomous ? std::string("-") : fmt(led, 1)) << " |\n";
    }
  md << "\n## Paired differences, shared minus baseline: mean [95 % bootstrap interval]\n\n"
     << (one_scene(pairs) ? "Seeds" : "Scenes") << " resampled with replacement (2000 resamples, seed " << bootstrap_seed
     << "); distance, time and velocity over the pairs where both reached the goal, the rest over every pair. "
     << "`routes_differ`: the two barycentre paths were more than " << fmt(kDifferentRouteM, 1)
     << " m apart somewhere (they went different ways).\n\n| metric |";
  for (const auto& s : scopes) md << " " << s.name << " |";
  md << "\n|---|";
  for (std::size_t s = 0; s < scopes.size(); ++s) md << "---|";
  md << "\n| pairs |";
  for (const auto& s : scopes) md << " " << s.pairs.size() << " |";
  md << "\n";
  for (std::size_t m : {6u, 0u, 1u, 2u, 3u, 4u, 5u}) {
    md << "| " << kLabels[m] << " |";
    for (std::size_t s = 0; s < scopes.size(); ++s) md << " " << fmt(diff[s][m]) << " |";
    md << "\n";
  }
  md << "\n## Per scene (first seed)\n\n| scene | class | drawn | baseline | shared | autonomous | route gap [m] | "
        "suggested at [s] | shared: led from [s] |\n|---|---|---|---|---|---|---|---|---|\n";
  auto run_cell = [](const RunResult& r) {
    return std::string(r.metrics.reached_goal > 0.5 ? "goal in " + fmt(r.metrics.time_to_goal_s, 1) + " s"
                                                     : "TIMEOUT") +
           ", min obst. " + fmt(r.metrics.min_obstacle_distance_m) + ", inter-agent " +
           fmt(r.metrics.min_inter_agent_distance_m) + ", F_usr " + fmt(r.metrics.mean_user_force_n, 1) + " N" +
           (r.collided ? ", COLLISION" : "");
  };
  for (const sim::Scene& sc : scenes) {
    const Pair* pair = nullptr;
    for (const Pair& p : pairs)
      if (p.shared->scene == sc.index && (!pair || p.shared->seed < pair->shared->seed)) pair = &p;
    if (!pair) continue;
    md << "| " << sc.index << " | " << sim::to_string(sc.kind) << " | " << sc.description << " | "
       << run_cell(*pair->baseline) << " | " << run_cell(*pair->shared) << " | "
       << (pair->autonomous ? run_cell(*pair->autonomous) : std::string("-")) << " | " << fmt(pair->route_gap_m) << " | "
       << (pair->shared->suggested_at_s >= 0 ? fmt(pair->shared->suggested_at_s, 1) : "never") << " | "
       << (pair->shared->first_led_at_s >= 0 ? fmt(pair->shared->first_led_at_s, 1) + " (" + fmt(pair->shared->led_s, 1) + " s)"
                                             : std::string("never"))
       << " |\n";
  }
  md << "\nPlots: `success.svg` (rates per class and condition), `paired_<metric>.svg` (shared against baseline per "
        "pair), `scenes.svg` (paths).\n";
  {
    std::ofstream out(dir + "/table.md");
    out << md.str();
    if (!out) return "cannot write " + dir + "/table.md";
  }
  if (auto e = write_paired_plots(dir, pairs); !e.empty()) return e;
  if (auto e = write_success_plot(dir, runs); !e.empty()) return e;
  return write_scene_plot(dir, scenes, pairs);
}

std::string write_families_table(const std::string& path, const std::vector<FamilyRuns>& families,
                                 const std::string& command) {
  std::ostringstream md;
  md << "# Families side by side\n\n`" << command << "`\n\nEach cell: reached the goal k/n [95 % Wilson interval]; "
     << "time to goal [s] (mean over the runs that reached); mean user force [N].\n\n| class | condition |";
  for (const auto& f : families) md << " " << f.name << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < families.size(); ++i) md << "---|";
  md << "\n";
  auto cell = [](const std::vector<const RunResult*>& in) {
    if (in.empty()) return std::string("-");
    const auto s = summarize(in);
    const auto w = wilson_interval(s.reached, s.runs);
    return std::to_string(s.reached) + "/" + std::to_string(s.runs) + " [" + fmt(100.0 * w.lo, 0) + ", " +
           fmt(100.0 * w.hi, 0) + "] %; " + (s.reached ? fmt(mean_sd(in, 1).first, 1) + " s" : std::string("-")) + "; " +
           fmt(mean_sd(in, 5).first) + " N";
  };
  auto select = [](const std::vector<RunResult>& runs, std::optional<sim::SceneClass> k, Condition c) {
    std::vector<const RunResult*> in;
    for (const RunResult& r : runs)
      if (r.condition == c && (!k || r.kind == *k)) in.push_back(&r);
    return in;
  };
  std::vector<std::optional<sim::SceneClass>> scopes;
  for (const auto k : sim::kSceneClasses) scopes.emplace_back(k);
  scopes.emplace_back(std::nullopt);
  for (const auto& k : scopes)
    for (const auto c : kConditions) {
      md << "| " << (k ? sim::to_string(*k) : "all") << " | " << experiment::to_string(c) << " |";
      for (const auto& f : families) md << " " << cell(select(*f.runs, k, c)) << " |";
      md << "\n";
    }
  md << "\nPaired differences shared - baseline over every pair, mean [95 % bootstrap interval, scenes resampled]:\n\n"
     << "| metric |";
  for (const auto& f : families) md << " " << f.name << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < families.size(); ++i) md << "---|";
  md << "\n";
  for (std::size_t m : {3u, 4u, 5u}) {
    md << "| " << kLabels[m] << " |";
    for (const auto& f : families) md << " " << fmt(paired_difference(pair_runs(*f.runs), m, 1)) << " |";
    md << "\n";
  }
  std::ofstream out(path);
  out << md.str();
  return out ? "" : "cannot write " + path;
}

}  // namespace flockxr::study
