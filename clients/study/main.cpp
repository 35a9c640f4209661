// flockxr-study: the paper's claim tested on a seeded family of scenes or on a scenario file's
// own scene, and the sensitivity of the paper's scene to the operator, the gains, rho_usr, F_s,
// the gap and the perception.
#include "sensitivity.hpp"
#include "study_report.hpp"
#include "study_runner.hpp"
#include "study_scenario.hpp"

#include "sim/core/scene_family.hpp"
#include "sim/scenario/scenario.hpp"

#include <CLI/CLI.hpp>

#include <array>
#include <cctype>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#ifndef FLOCKXR_DEFAULT_SCENARIO
#define FLOCKXR_DEFAULT_SCENARIO "deploy/scenarios/paper.yaml"
#endif

namespace {

using namespace flockxr;

std::string command_line(int argc, char** argv) {
  std::string s = "flockxr-study";
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

/// Prints every condition's success per scene class with its 95 % Wilson interval, and the
/// runs that failed or collided. Fails (exit 3) when shared control reached the goal in fewer
/// than `min_success` of its runs on some class, any run of any condition collided or had two
/// drones closer than the scenario's floor (a near collision, RunResult::near_collision), or a
/// shared-control run came closer to an obstacle than the planner's clearance minus the team's
/// spread (Metrics::min_clearance_margin_m below zero). The baseline's and the autonomous
/// team's rates are reported, never required.
int check(const std::vector<study::RunResult>& runs, double min_success) {
  int status = 0;
  for (const auto c : study::kConditions) {
    std::size_t n = 0, reached = 0, collided = 0, inside = 0, near = 0;
    for (const auto& r : runs) {
      if (r.condition != c) continue;
      ++n;
      reached += r.metrics.reached_goal > 0.5;
      collided += r.collided;
      if (r.collided)
        std::printf("  %s scene %zu (%s) seed %u collided: a drone %.3f m from an obstacle\n", experiment::to_string(c),
                    r.scene, sim::to_string(r.kind), r.seed, r.metrics.min_obstacle_distance_m);
      if (r.near_collision) {
        ++near;
        std::printf("  %s scene %zu (%s) seed %u: drones %zu and %zu %.3f m apart at %.1f s, below the floor %.2f m\n",
                    experiment::to_string(c), r.scene, sim::to_string(r.kind), r.seed, r.closest_pair_a, r.closest_pair_b,
                    r.metrics.min_inter_agent_distance_m, r.closest_pair_t_s, r.separation_floor_m);
      }
      if (r.metrics.min_clearance_margin_m < 0.0) {
        ++inside;
        if (c == experiment::Condition::kShared)
          std::printf("  %s scene %zu (%s) seed %u: a drone %.3f m inside the planner's clearance minus the team's spread\n",
                      experiment::to_string(c), r.scene, sim::to_string(r.kind), r.seed, -r.metrics.min_clearance_margin_m);
      }
      if (c == experiment::Condition::kShared && r.metrics.reached_goal < 0.5)
        std::printf("  %s scene %zu (%s) seed %u did not reach the goal in %.0f s (min obstacle %.2f m)\n",
                    experiment::to_string(c), r.scene, sim::to_string(r.kind), r.seed, r.metrics.time_to_goal_s,
                    r.metrics.min_obstacle_distance_m);
    }
    if (n == 0) continue;
    std::printf("%-10s reached the goal in %zu/%zu runs (%.0f %%), %zu with a collision, %zu inside the clearance margin, "
                "%zu with a drone-to-drone near collision\n",
                experiment::to_string(c), reached, n, 100.0 * static_cast<double>(reached) / static_cast<double>(n), collided,
                inside, near);
    for (const auto k : sim::kReportedClasses) {
      std::size_t kn = 0, kr = 0;
      for (const auto& r : runs)
        if (r.condition == c && r.kind == k) ++kn, kr += r.metrics.reached_goal > 0.5;
      if (kn == 0) continue;
      const auto w = study::wilson_interval(kr, kn);
      std::printf("  %-12s %zu/%zu [%.0f, %.0f] %%\n", sim::to_string(k), kr, kn, 100.0 * w.lo, 100.0 * w.hi);
      if (c == experiment::Condition::kShared && static_cast<double>(kr) + 1e-9 < min_success * static_cast<double>(kn))
        status = 3;
    }
    if (collided > 0 || near > 0 || (c == experiment::Condition::kShared && inside > 0)) status = 3;
  }
  if (status)
    std::printf("FAILED: shared control below %.0f %% success on a class, a collision, a near collision between "
                "drones, or shared control inside the clearance margin\n",
                100.0 * min_success);
  return status;
}

/// Reads flockxr-experiment's runs.csv and prints the paired differences shared - baseline
/// per seed of the six Table II metrics with their 95 % bootstrap intervals (seeds resampled).
int paired_experiment_runs(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "flockxr-study: cannot open " << path << "\n";
    return 2;
  }
  std::string line;
  std::getline(in, line);
  if (line.rfind("condition,seed,distance_traveled_m,time_to_goal_s,mean_velocity_mps,min_obstacle_distance_m,"
                 "min_inter_agent_distance_m,mean_user_force_n", 0) != 0) {
    std::cerr << "flockxr-study: " << path << " is not flockxr-experiment's runs.csv (header: " << line << ")\n";
    return 2;
  }
  std::map<unsigned, std::array<std::array<double, 6>, 2>> by_seed;
  std::map<unsigned, int> seen;
  for (int row = 2; std::getline(in, line); ++row) {
    std::stringstream fields(line);
    std::string condition, cell;
    std::getline(fields, condition, ',');
    std::getline(fields, cell, ',');
    unsigned seed = 0;
    std::array<double, 6> v{};
    try {
      seed = static_cast<unsigned>(std::stoul(cell));
      for (double& x : v) {
        std::getline(fields, cell, ',');
        x = std::stod(cell);
      }
    } catch (const std::exception&) {
      std::cerr << "flockxr-study: " << path << " line " << row << ": expected numbers\n";
      return 2;
    }
    if (condition != "baseline" && condition != "shared") {
      std::cerr << "flockxr-study: " << path << " line " << row << ": unknown condition " << condition << "\n";
      return 2;
    }
    by_seed[seed][condition == "shared"] = v;
    seen[seed] |= condition == "shared" ? 2 : 1;
  }
  std::printf("paired differences shared - baseline over the seeds of %s: mean [95 %% bootstrap interval]\n", path.c_str());
  for (std::size_t m = 0; m < 6; ++m) {
    std::vector<double> d;
    std::vector<std::size_t> cluster;
    for (const auto& [seed, v] : by_seed) {
      if (seen[seed] != 3) continue;
      d.push_back(v[1][m] - v[0][m]);
      cluster.push_back(seed);
    }
    const auto i = study::bootstrap_mean(d, cluster, 1 + static_cast<unsigned>(m));
    std::printf("  %-28s %s  (%zu seeds)\n", experiment::kMetricNames[m], study::fmt(i, 3).c_str(), i.n);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tests the paper's claim (baseline: J_usr off, shared control: J_usr on, beside an autonomous team "
               "with no operator) on a seeded family of scenes, and the paper's scene's sensitivity to its parameters."};
  std::string out_dir, scenario_path = FLOCKXR_DEFAULT_SCENARIO;
  int scenes = 0, seeds = 3, family_seed = 1, only_scene = -1, held_out = -1;
  unsigned jobs = std::max(2u, std::thread::hardware_concurrency());
  bool sensitivity = false, trace = false;
  double min_success = 0.0;
  std::string paired_runs;
  app.add_option("--out", out_dir, "Directory for the report (required unless --paired-runs)");
  app.add_option("--scenario", scenario_path,
                 "Base scenario: every parameter, the team and the operator's script; alone (without --family and "
                 "--sensitivity), its own world, start and goal are flown in every condition")
      ->capture_default_str();
  app.add_option("--family", scenes, "Scenes of the family to fly (0: none)")->check(CLI::Range(0, 1000));
  app.add_option("--seeds", seeds, "Seeds per scene and condition")->check(CLI::Range(1, 100))->capture_default_str();
  app.add_option("--family-seed", family_seed, "Seed that draws the family")->check(CLI::Range(0, 1 << 30))->capture_default_str();
  app.add_option("--held-out", held_out,
                 "Also draw and fly a second family of as many scenes with this family seed (DIR/held_out/), and write "
                 "DIR/families.md with both families side by side")
      ->check(CLI::Range(0, 1 << 30));
  app.add_option("--scene", only_scene, "Fly only this scene of the family (its index, as in runs.csv), to reproduce a run")
      ->check(CLI::Range(0, 999));
  app.add_option("--jobs", jobs, "Runs flown at once")->check(CLI::Range(1, 64))->capture_default_str();
  app.add_flag("--trace", trace, "Also write DIR/traces/<group>_<scene>_<condition>_<seed>.csv with every sample");
  app.add_flag("--sensitivity", sensitivity, "Also fly the sensitivity table on the scenario's own scene");
  app.add_option("--min-success", min_success,
                 "Exit 3 when shared control reaches the goal in fewer than this share of its runs on some scene class, any run "
                 "of any condition collides, or a shared-control run comes closer than the planner's clearance minus the "
                 "team's spread (the baseline's and the autonomous team's rates are reported, not required)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--paired-runs", paired_runs,
                 "Instead: print the paired differences with intervals of flockxr-experiment's runs.csv");
  CLI11_PARSE(app, argc, argv);
  if (held_out >= 0 && held_out == family_seed) {
    std::cerr << "flockxr-study: --held-out " << held_out << " is the development family's seed: a held-out family needs "
              << "another\n";
    return 2;
  }
  if (!paired_runs.empty()) return paired_experiment_runs(paired_runs);
  // Without a family or the sensitivity table, the scenario's own scene is flown.
  const bool own_scene = scenes == 0 && !sensitivity && app.count("--scenario") > 0;
  if (scenes == 0 && !sensitivity && !own_scene) {
    std::cerr << "flockxr-study: nothing to do: give --scenario FILE (its own scene), --family N and/or --sensitivity\n";
    return 2;
  }
  if (own_scene && (held_out >= 0 || only_scene >= 0)) {
    std::cerr << "flockxr-study: --held-out and --scene are for a family (--family N)\n";
    return 2;
  }
  if (out_dir.empty()) {
    std::cerr << "flockxr-study: --out DIR is required\n";
    return 2;
  }

  const auto loaded = sim::load_scenario(scenario_path);
  if (!loaded) {
    std::cerr << "flockxr-study: " << loaded.error().reason << "\n";
    return 2;
  }
  const sim::Scenario& base = *loaded;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << "flockxr-study: cannot create " << out_dir << ": " << ec.message() << "\n";
    return 2;
  }
  if (trace) std::filesystem::create_directories(out_dir + "/traces", ec);
  if (ec) {
    std::cerr << "flockxr-study: cannot create " << out_dir << "/traces: " << ec.message() << "\n";
    return 2;
  }
  // Names each job's trace file when traces are wanted.
  const auto name_traces = [&](std::vector<study::Job>& list, const std::string& dir) {
    if (!trace) return;
    for (auto& j : list) {
      std::string group = j.group;
      for (char& ch : group)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      j.trace_path = dir + "/traces/" + group + "_" + std::to_string(j.scene.index) + "_" +
                     experiment::to_string(j.condition) + "_" + std::to_string(j.seed) + ".csv";
    }
  };
  const auto trace_errors = [](const std::vector<study::RunResult>& runs) {
    for (const auto& r : runs)
      if (!r.error.empty()) {
        std::cerr << "flockxr-study: " << r.error << "\n";
        return true;
      }
    return false;
  };
  const std::string command = command_line(argc, argv);
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;

  if (scenes > 0) {
    if (only_scene >= scenes) {
      std::cerr << "flockxr-study: --scene " << only_scene << " is not in a family of " << scenes << " scenes\n";
      return 2;
    }
    sim::SceneFamilyConfig family_config;
    family_config.clearance_m = base.planner.robot_radius_m;
    family_config.flight_height_m = study::formation_centre(base).z();
    family_config.goal_tolerance_m = base.loop.goal_tolerance_m;
    family_config.horizon_m = base.planner.horizon_m;
    const auto person = study::operator_model(base);
    // One family: drawn from its seed, flown in every condition, reported into `dir`.
    const auto fly_family = [&](unsigned seed_of_family, const std::string& dir,
                                std::vector<study::RunResult>& runs) -> int {
      const auto family = sim::draw_family(static_cast<std::size_t>(scenes), seed_of_family, family_config);
      if (!family.error.empty()) {
        std::cerr << "flockxr-study: family seed " << seed_of_family << ": " << family.error << "\n";
        return 2;
      }
      std::vector<sim::Scene> flown;
      for (const auto& scene : family.scenes)
        if (only_scene < 0 || scene.index == static_cast<std::size_t>(only_scene)) flown.push_back(scene);
      std::vector<study::Job> list;
      for (const auto& scene : flown)
        for (int seed = 1; seed <= seeds; ++seed)
          for (const auto c : study::kConditions)
            list.push_back({"family", scene, study::scene_scenario(base, scene), person, c, static_cast<unsigned>(seed), false, ""});
      name_traces(list, dir);
      runs = study::fly_all(list, jobs, "family " + std::to_string(seed_of_family));
      if (trace_errors(runs)) return 1;
      if (auto e = study::write_family_report(dir, flown, runs, command, 1); !e.empty()) {
        std::cerr << "flockxr-study: " << e << "\n";
        return 1;
      }
      std::printf("family seed %u:\n", seed_of_family);
      const int checked = check(runs, min_success);
      std::printf("wrote %s/table.md, table.csv, runs.csv, success.svg, scenes.svg, paired_*.svg\n", dir.c_str());
      return checked;
    };
    std::vector<study::RunResult> development, held;
    if (const int e = fly_family(static_cast<unsigned>(family_seed), out_dir, development); e == 1 || e == 2) return e;
    else status = std::max(status, e);
    if (held_out >= 0) {
      const std::string dir = out_dir + "/held_out";
      std::filesystem::create_directories(trace ? dir + "/traces" : dir, ec);
      if (ec) {
        std::cerr << "flockxr-study: cannot create " << dir << ": " << ec.message() << "\n";
        return 2;
      }
      if (const int e = fly_family(static_cast<unsigned>(held_out), dir, held); e == 1 || e == 2) return e;
      else status = std::max(status, e);
      const std::vector<study::FamilyRuns> both{
          {"development (family seed " + std::to_string(family_seed) + ")", &development},
          {"held out (family seed " + std::to_string(held_out) + ")", &held}};
      if (auto e = study::write_families_table(out_dir + "/families.md", both, command); !e.empty()) {
        std::cerr << "flockxr-study: " << e << "\n";
        return 1;
      }
      std::printf("wrote %s/families.md (both families side by side)\n", out_dir.c_str());
    }
  }
  if (own_scene) {
    // The scenario's own world, start and goal, the operator model in every condition (its
    // script's parameters, never its steps): the family's jobs, runner and report on one scene.
    const std::vector<sim::Scene> flown{study::scene_of(base)};
    const auto person = study::operator_model(base);
    std::vector<study::Job> list;
    for (int seed = 1; seed <= seeds; ++seed)
      for (const auto c : study::kConditions)
        list.push_back({"scene", flown.front(), base, person, c, static_cast<unsigned>(seed), false, ""});
    name_traces(list, out_dir);
    const auto runs = study::fly_all(list, jobs, base.name.empty() ? std::string("own scene") : base.name);
    if (trace_errors(runs)) return 1;
    if (auto e = study::write_family_report(out_dir, flown, runs, command, 1); !e.empty()) {
      std::cerr << "flockxr-study: " << e << "\n";
      return 1;
    }
    status = check(runs, min_success);
    std::printf("wrote %s/table.md, table.csv, runs.csv, success.svg, scenes.svg, paired_*.svg\n", out_dir.c_str());
  }
  if (sensitivity) {
    const auto variants = study::paper_variants();
    auto list = study::sensitivity_jobs(base, variants, static_cast<unsigned>(seeds));
    name_traces(list, out_dir);
    const auto runs = study::fly_all(list, jobs, "sensitivity");
    if (trace_errors(runs)) return 1;
    if (auto e = study::write_sensitivity_report(out_dir, variants, runs, command); !e.empty()) {
      std::cerr << "flockxr-study: " << e << "\n";
      return 1;
    }
    std::printf("wrote %s/sensitivity.md, sensitivity.csv, sensitivity_runs.csv\n", out_dir.c_str());
  }
  std::printf("%.0f s with %u jobs\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), jobs);
  return status;
}
