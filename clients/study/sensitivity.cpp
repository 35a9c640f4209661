#include "sensitivity.hpp"

#include "study_report.hpp"
#include "study_scenario.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace flockxr::study {
namespace {

using Scn = sim::Scenario;
using Op = sim::PlanFollowingOperatorConfig;

/// eq. 3's F_s, on the migration point and in the planner's J_c alike (one profile).
void set_proximity_force(Scn& s, double f_s) {
  s.control.repulsion.max_force_n = f_s;
  s.planner.proximity.max_force_n = f_s;
}

/// The paper's two columns with a gap of `width` [m] centred where the paper's is (y = -0.1).
void set_gap(Scn& s, double width) {
  std::vector<sim::Box> boxes = s.world.boxes();
  if (boxes.size() != 2) return;
  const double centre = -0.1, column = 0.8;
  boxes[0].min.y() = centre + 0.5 * width;
  boxes[0].max.y() = centre + 0.5 * width + column;
  boxes[1].max.y() = centre - 0.5 * width;
  boxes[1].min.y() = centre - 0.5 * width - column;
  s.world = sim::World(boxes, s.world.cylinders(), s.world.has_floor());
}

/// Every force of the loop (pull, its cap, F_s, the admittance's M, D and K) times `k`:
/// eq. 4 is linear, so p_c moves exactly as before, while J_usr = rho_usr |F_usr| weighs k
/// times as much (J_c keeps its weight through rho_c / k).
void scale_forces(Scn& s, double k) {
  s.control.user.kp_n_per_m *= k;
  s.control.user.kd_n_s_per_m *= k;
  s.control.user.max_force_n *= k;
  set_proximity_force(s, s.control.repulsion.max_force_n * k);
  s.planner.rho_c /= k;
  s.control.admittance.mass_kg *= k;
  s.control.admittance.stiffness_n_per_m *= k;
  s.control.admittance.damping_min_n_s_per_m *= k;
  s.control.admittance.damping_max_n_s_per_m *= k;
}

}  // namespace

std::vector<Variant> paper_variants() {
  std::vector<Variant> v;
  auto add = [&](std::string name, std::string what, std::function<void(Scn&, Op&, bool&)> f) {
    v.push_back({std::move(name), std::move(what), std::move(f)});
  };
  add("reference", "paper.yaml, the operator model (lead 1.5 m, leash 2 m, Kp 6 N/m)", [](Scn&, Op&, bool&) {});
  add("lead 1.0 / leash 1.2", "the earlier, shorter hand", [](Scn&, Op& o, bool&) { o.lead_m = 1.0, o.leash_m = 1.2; });
  add("lead 2.0 / leash 2.5", "a longer hand", [](Scn&, Op& o, bool&) { o.lead_m = 2.0, o.leash_m = 2.5; });
  add("Kp 3", "pull gain halved (Kd 0.5)", [](Scn& s, Op&, bool&) { s.control.user.kp_n_per_m = 3, s.control.user.kd_n_s_per_m = 0.5; });
  add("Kp 10", "pull gain 10 N/m (Kd 1.7)", [](Scn& s, Op&, bool&) { s.control.user.kp_n_per_m = 10, s.control.user.kd_n_s_per_m = 1.7; });
  add("rho_usr 3.5", "the paper's product rho_usr x abs(F_usr) (35 x 0.38 N) at our ~4 N pull",
      [](Scn& s, Op&, bool&) { s.planner.rho_usr = 3.5; });
  add("rho_usr 10", "J_usr weighed less", [](Scn& s, Op&, bool&) { s.planner.rho_usr = 10; });
  add("rho_usr 100", "J_usr weighed more", [](Scn& s, Op&, bool&) { s.planner.rho_usr = 100; });
  add("F_s 10", "eq. 3's F_s 10 N on p_c and in J_c", [](Scn& s, Op&, bool&) { set_proximity_force(s, 10); });
  add("F_s 40", "eq. 3's F_s 40 N on p_c and in J_c", [](Scn& s, Op&, bool&) { set_proximity_force(s, 40); });
  add("gap 1.2", "the columns 1.2 m apart", [](Scn& s, Op&, bool&) { set_gap(s, 1.2); });
  add("gap 2.0", "the columns 2.0 m apart", [](Scn& s, Op&, bool&) { set_gap(s, 2.0); });
  add("gap 2.4", "the columns 2.4 m apart (wider than the safer route needs)", [](Scn& s, Op&, bool&) { set_gap(s, 2.4); });
  add("paper pull 0.4 N", "the paper's force scale by the pull alone: Kp 0.8, Kd 0.15 N s/m, F_s 25 N",
      [](Scn& s, Op&, bool&) { s.control.user.kp_n_per_m = 0.8, s.control.user.kd_n_s_per_m = 0.15; });
  add("paper force scale", "every force of the loop / 12 (Kp 0.5, F_s 2.1 N, M, D, K / 12): abs(F_usr) ~0.4 N, J_usr at the paper's product",
      [](Scn& s, Op&, bool&) { scale_forces(s, 1.0 / 12.0); });
  add("map of A_0 only", "the paper's perception: only drone A_0's camera fills the map",
      [](Scn&, Op&, bool& a0) { a0 = true; });
  return v;
}

std::vector<Job> sensitivity_jobs(const sim::Scenario& scenario, const std::vector<Variant>& variants, unsigned seeds) {
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    Job base;
    base.group = variants[i].name;
    base.scenario = scenario;
    base.person = operator_model(scenario);
    variants[i].apply(base.scenario, base.person, base.map_from_first_drone_only);
    base.scene = scene_of(base.scenario);
    base.scene.index = i;
    for (unsigned seed = 1; seed <= seeds; ++seed)
      for (const auto c : {experiment::Condition::kBaseline, experiment::Condition::kShared}) {
        Job j = base;
        j.condition = c;
        j.seed = seed;
        jobs.push_back(std::move(j));
      }
  }
  return jobs;
}

std::string write_sensitivity_report(const std::string& dir, const std::vector<Variant>& variants,
                                     const std::vector<RunResult>& runs, const std::string& command) {
  {
    std::ofstream csv(dir + "/sensitivity_runs.csv");
    csv << runs_csv_header() << "\n";
    for (const Pair& p : pair_runs(runs))
      for (const RunResult* r : {p.baseline, p.shared}) csv << runs_csv_line(*r, p.route_gap_m) << "\n";
    if (!csv) return "cannot write " + dir + "/sensitivity_runs.csv";
  }
  std::ostringstream md;
  std::ofstream csv(dir + "/sensitivity.csv");
  csv << "variant,condition,runs,reached,collided,round_a_column,time_to_goal_s,min_obstacle_distance_m,"
         "min_inter_agent_distance_m,mean_user_force_n,strained_s\n";
  md << "# Sensitivity on the paper's scene\n\n`" << command << "`\n\n"
     << "Per row both conditions with the operator model, the same seeds. `round`: runs whose barycentre went more than "
        "1.6 m off the line (round a column, not through the gap). Means over the runs (time over those that reached "
        "the goal); `strained`: seconds with |F_usr| above 8 N.\n\n"
     << "| variant | what | condition | reached | collided | round | time [s] | min obst. [m] | min inter-agent [m] | "
        "mean abs(F_usr) [N] | strained [s] |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Variant& v : variants) {
    for (const auto c : {experiment::Condition::kBaseline, experiment::Condition::kShared}) {
      std::size_t n = 0, reached = 0, collided = 0, round = 0;
      double time = 0.0, obstacle = 0.0, pair = 0.0, force = 0.0, strained = 0.0;
      for (const RunResult& r : runs) {
        if (r.group != v.name || r.condition != c) continue;
        ++n;
        const bool ok = r.metrics.reached_goal > 0.5;
        reached += ok;
        collided += r.collided;
        round += std::abs(r.metrics.bar_lateral_m) > 1.6;
        if (ok) time += r.metrics.time_to_goal_s;
        obstacle += r.metrics.min_obstacle_distance_m;
        pair += r.metrics.min_inter_agent_distance_m;
        force += r.metrics.mean_user_force_n;
        strained += r.strained_s;
      }
      if (n == 0) continue;
      const double k = static_cast<double>(n);
      const std::string t = reached ? fmt(time / static_cast<double>(reached), 1) : "-";
      md << "| " << (c == experiment::Condition::kBaseline ? v.name : "") << " | "
         << (c == experiment::Condition::kBaseline ? v.what : "") << " | " << experiment::to_string(c) << " | " << reached
         << "/" << n << " | " << collided << " | " << round << " | " << t << " | " << fmt(obstacle / k) << " | "
         << fmt(pair / k) << " | " << fmt(force / k) << " | " << fmt(strained / k, 1) << " |\n";
      csv << v.name << "," << experiment::to_string(c) << "," << n << "," << reached << "," << collided << "," << round
          << "," << t << "," << fmt(obstacle / k, 4) << "," << fmt(pair / k, 4) << "," << fmt(force / k, 4) << ","
          << fmt(strained / k, 2) << "\n";
    }
  }
  if (!csv) return "cannot write " + dir + "/sensitivity.csv";
  std::ofstream out(dir + "/sensitivity.md");
  out << md.str();
  return out ? "" : "cannot write " + dir + "/sensitivity.md";
}

}  // namespace flockxr::study
