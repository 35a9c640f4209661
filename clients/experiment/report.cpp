#include "report.hpp"

#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace flockxr::experiment {
namespace {

std::string fmt(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// The paper's Table II (baseline, shared control); reached_goal is not in the paper.
constexpr double kPaper[7][2] = {{6.8, 6.9}, {51, 48}, {0.133, 0.144}, {0.07, 0.67}, {0.68, 0.77}, {0.38, 0.39}, {1, 1}};
constexpr const char* kLabels[7] = {"Average distance traveled [m]", "Time to reach the goal [s]", "Mean velocity [m/s]",
                                    "Min. distance to obstacles [m]", "Min. distance inter-agent [m]",
                                    "Average user force [N]", "Reached the goal"};

/// Moving average over `window` samples (the paper's figures smooth over 50).
std::vector<double> smooth(const std::vector<double>& v, std::size_t window) {
  std::vector<double> out(v.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    if (i >= window) sum -= v[i - window];
    out[i] = sum / static_cast<double>(std::min(i + 1, window));
  }
  return out;
}

/// Every how many samples a plot takes one, so that a figure stays near 600 points a line.
std::size_t plot_stride(const RunLog& log) { return std::max<std::size_t>(1, log.samples.size() / 600); }

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

}  // namespace

Result<void> write_trace(const std::string& path, const RunLog& log) {
  std::ofstream out(path);
  out << "t_s,bar_x,bar_y,ref_x,ref_y,pc_x,pc_y,marker_x,marker_y,user_force_n,min_obstacle_m,min_pair_m";
  const std::size_t drones = log.samples.empty() ? 0 : log.samples.front().drones.size();
  for (std::size_t i = 0; i < drones; ++i) out << ",d" << i << "_x,d" << i << "_y,d" << i << "_z";
  out << "\n";
  for (const Sample& s : log.samples) {
    double obstacle = 1e9, pair = 1e9;
    for (double d : s.obstacle_distance_m) obstacle = std::min(obstacle, d);
    for (double d : s.pair_distance_m) pair = std::min(pair, d);
    out << fmt(s.t_s, 2) << "," << fmt(s.p_bar.x()) << "," << fmt(s.p_bar.y()) << "," << fmt(s.p_r.x()) << ","
        << fmt(s.p_r.y()) << "," << fmt(s.p_c.x()) << "," << fmt(s.p_c.y()) << "," << fmt(s.marker.x()) << ","
        << fmt(s.marker.y()) << "," << fmt(s.user_force_n) << "," << fmt(obstacle) << "," << fmt(pair);
    for (const auto& p : s.drones) out << "," << fmt(p.x()) << "," << fmt(p.y()) << "," << fmt(p.z());
    out << "\n";
  }
  if (!out) return io_error("cannot write " + path);
  return {};
}

Result<void> write_tables(const std::string& dir, const std::vector<Metrics>& baseline, const std::vector<Metrics>& shared) {
  const MetricSummary b = summarize(baseline), s = summarize(shared);
  std::ofstream csv(dir + "/table.csv");
  csv << "metric,baseline,shared\n";
  for (std::size_t i = 0; i < kMetricNames.size(); ++i)
    csv << kMetricNames[i] << "," << fmt(b.mean[i], 4) << "," << fmt(s.mean[i], 4) << "\n";
  if (!csv) return io_error("cannot write " + dir + "/table.csv");

  std::ofstream runs(dir + "/runs.csv");
  runs << "condition,seed";
  for (const char* name : kMetricNames) runs << "," << name;
  runs << ",bar_lateral_m,plan_lateral_m,max_pull_offset_m,min_clearance_margin_m,takeover_delay_s\n";
  for (std::size_t r = 0; r < baseline.size() + shared.size(); ++r) {
    const bool is_base = r < baseline.size();
    const Metrics& m = is_base ? baseline[r] : shared[r - baseline.size()];
    runs << (is_base ? "baseline" : "shared") << "," << (is_base ? r : r - baseline.size()) + 1;
    for (double v : values(m)) runs << "," << fmt(v, 4);
    runs << "," << fmt(m.bar_lateral_m, 4) << "," << fmt(m.plan_lateral_m, 4) << "," << fmt(m.max_pull_offset_m, 4) << ","
         << fmt(m.min_clearance_margin_m, 4) << "," << fmt(m.takeover_delay_s, 3) << "\n";
  }
  if (!runs) return io_error("cannot write " + dir + "/runs.csv");

  std::ofstream md(dir + "/table.md");
  const bool several = baseline.size() > 1;
  md << "| Metric | Baseline (ours) | Shared control (ours) | Baseline (paper) | Shared control (paper) |\n";
  md << "|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < kMetricNames.size(); ++i) {
    const int digits = i == 1 ? 1 : (i == 6 ? 0 : 2);
    auto cell = [&](const MetricSummary& m) {
      return fmt(m.mean[i], digits) + (several ? " ± " + fmt(m.stddev[i], digits) : "");
    };
    md << "| " << kLabels[i] << " | " << cell(b) << " | " << cell(s) << " | " << fmt(kPaper[i][0], digits) << " | "
       << fmt(kPaper[i][1], digits) << " |\n";
  }
  md << "\n" << baseline.size() << " run(s) per condition" << (several ? " (mean ± standard deviation over seeds of sensor noise)" : "")
     << ". Paper: one run each, one real and two simulated drones.\n";
  if (!md) return io_error("cannot write " + dir + "/table.md");
  return {};
}

Result<void> write_plots(const std::string& dir, const sim::Scenario& sc, const RunLog& base, const RunLog& shared) {
  const RunLog* runs[2] = {&base, &shared};
  const char* names[2] = {"baseline (J_usr off)", "shared control (J_usr on)"};

  // Trajectories, coloured by |F_usr| on a common scale.
  double fmax = 0.1;
  Eigen::Vector2d lo(sc.goal.x(), sc.goal.y()), hi = lo;
  for (const RunLog* r : runs)
    for (const Sample& s : r->samples) {
      fmax = std::max(fmax, s.user_force_n);
      for (const auto& p : s.drones) {
        lo = lo.cwiseMin(p.head<2>());
        hi = hi.cwiseMax(p.head<2>());
      }
    }
  for (const auto& b : sc.world.boxes()) {
    lo = lo.cwiseMin(b.min.head<2>());
    hi = hi.cwiseMax(b.max.head<2>());
  }
  lo -= Eigen::Vector2d::Constant(0.5);
  hi += Eigen::Vector2d::Constant(0.5);
  const double panel_w = 420, panel_h = panel_w * (hi.y() - lo.y()) / (hi.x() - lo.x());
  plot::Figure traj(2 * panel_w + 200, panel_h + 110, "Drone trajectories coloured by |F_usr| [N]");
  for (int c = 0; c < 2; ++c) {
    auto& p = traj.add(plot::Panel(60 + c * (panel_w + 90), 50, panel_w, panel_h, std::string(c ? "(b) " : "(a) ") + names[c],
                                   Eigen::Vector2d(lo.x(), hi.x()), Eigen::Vector2d(lo.y(), hi.y()), "x [m]", "y [m]"));
    for (const auto& b : sc.world.boxes()) p.rect(b.min.head<2>(), b.max.head<2>(), "#999");
    for (const auto& cyl : sc.world.cylinders()) p.circle(cyl.center_xy, cyl.radius_m, "#999");
    const std::size_t n = runs[c]->samples.empty() ? 0 : runs[c]->samples.front().drones.size();
    const auto& samples = runs[c]->samples;
    const std::size_t stride = plot_stride(*runs[c]);
    std::vector<double> force;
    for (std::size_t k = 0; k < samples.size(); k += stride) force.push_back(samples[k].user_force_n);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<Eigen::Vector2d> pts;
      for (std::size_t k = 0; k < samples.size(); k += stride) pts.push_back(samples[k].drones[i].head<2>());
      p.colored_polyline(pts, force, 0.0, fmax);
    }
    std::vector<Eigen::Vector2d> marker;
    for (std::size_t k = 0; k < samples.size(); k += stride) marker.push_back(samples[k].marker.head<2>());
    p.polyline(marker, "#e41a1c", 0.8);
    p.legend("marker p_u", "#e41a1c");
    p.dot(sc.goal.head<2>(), "#000", "G");
    if (c == 1) p.colorbar(0.0, fmax, "|F_usr| [N]");
  }
  if (!traj.write(dir + "/trajectories.svg")) return io_error("cannot write " + dir + "/trajectories.svg");

  // Distances over time.
  auto time_plot = [&](const std::string& file, const std::string& title, bool pairs, double reference,
                       const std::string& reference_label) -> Result<void> {
    double tmax = 1.0, vmax = 0.5;
    for (const RunLog* r : runs)
      for (const Sample& s : r->samples) {
        tmax = std::max(tmax, s.t_s);
        for (double d : pairs ? s.pair_distance_m : s.obstacle_distance_m)
          if (std::isfinite(d)) vmax = std::max(vmax, d);
      }
    vmax = std::min(vmax * 1.1, 6.0);
    plot::Figure fig(2 * 440 + 120, 330, title);
    for (int c = 0; c < 2; ++c) {
      auto& p = fig.add(plot::Panel(60 + c * 480, 50, 420, 230, std::string(c ? (pairs ? "(f) " : "(d) ") : (pairs ? "(e) " : "(c) ")) + names[c],
                                    Eigen::Vector2d(0, tmax), Eigen::Vector2d(0, vmax), "t [s]", pairs ? "d_ij [m]" : "d_i,obs [m]"));
      const auto& samples = runs[c]->samples;
      const std::size_t series = samples.empty() ? 0 : (pairs ? samples.front().pair_distance_m.size() : samples.front().drones.size());
      for (std::size_t k = 0; k < series; ++k) {
        std::vector<double> v;
        for (const Sample& s : samples) v.push_back(std::min(pairs ? s.pair_distance_m[k] : s.obstacle_distance_m[k], 1e3));
        v = smooth(v, 50);
        std::vector<Eigen::Vector2d> pts;
        for (std::size_t j = 0; j < samples.size(); j += plot_stride(*runs[c]))
          pts.emplace_back(samples[j].t_s, std::min(v[j], vmax));
        p.polyline(pts, kPalette[k % 6]);
        p.legend(pairs ? "pair " + std::to_string(k) : "drone " + std::to_string(k), kPalette[k % 6]);
      }
      if (reference > 0) p.hline(reference, "#555", reference_label);
    }
    if (!fig.write(dir + "/" + file)) return io_error("cannot write " + dir + "/" + file);
    return {};
  };
  if (auto written = time_plot("obstacle_distance.svg", "Distance of each drone to the nearest obstacle (smoothed over 50 samples)",
                               false, 0.0, "");
      !written)
    return written;
  return time_plot("inter_agent_distance.svg", "Inter-agent distances (smoothed over 50 samples)", true,
                   sc.control.team.desired_distance_m, "d_ref");
}

}  // namespace flockxr::experiment
