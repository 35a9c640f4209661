// flockxr-experiment: the paper's experiment (Section IV, Table II, Fig. 4) in simulation.
#include "from_recording.hpp"
#include "metrics.hpp"
#include "mission.hpp"
#include "report.hpp"
#include "sim/scenario/scenario.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#ifndef FLOCKXR_DEFAULT_SCENARIO
#define FLOCKXR_DEFAULT_SCENARIO "deploy/scenarios/paper.yaml"
#endif

int main(int argc, char** argv) {
  using namespace flockxr;
  CLI::App app{"Runs the paper's experiment: baseline (J_usr off) against shared control (J_usr on)."};
  std::string out_dir, scenario_path = FLOCKXR_DEFAULT_SCENARIO;
  int seeds = 1;
  bool trace = false;
  std::string recording_path;
  app.add_option("--out", out_dir, "Directory for table.csv, table.md, runs.csv and the SVG plots")->required();
  auto* scenario_option = app.add_option("--scenario", scenario_path,
                                         "Scenario file (YAML); with --from-recording only for a recording without its scenario")
                              ->capture_default_str();
  auto* seeds_option =
      app.add_option("--seeds", seeds, "Runs per condition, one per sensor-noise seed")->check(CLI::Range(1, 1000));
  app.add_flag("--trace", trace, "Also write DIR/trace_<condition>_<seed>.csv with every sample of every run");
  app.add_option("--from-recording", recording_path,
                 "Instead of simulating: Table II of a recorded session (flockxr-server --record), as flockxr-client "
                 "--metrics measures it, into DIR/table.csv, with DIR/trace.csv and the Fig. 4 plots of the run")
      ->excludes(seeds_option);
  CLI11_PARSE(app, argc, argv);

  if (!recording_path.empty()) {
    experiment::FromRecordingOptions options{recording_path, out_dir, std::nullopt};
    if (scenario_option->count() > 0) options.scenario_path = scenario_path;
    const auto report = experiment::analyse_recording(options);
    if (!report) {
      std::cerr << "flockxr-experiment: " << report.error().reason << "\n";
      return 2;
    }
    const auto& r = *report;
    const auto& m = r.metrics;
    if (r.scenario_path_ignored)
      std::printf("--scenario ignored: the recording carries the scenario the session ran\n");
    std::printf("recording %s: %zu team states, %zu while control was held (until the goal), %zu samples; scenario from %s "
                "(%s)\n",
                recording_path.c_str(), r.team_states, r.held_team_states, r.samples, r.scenario_source.c_str(),
                experiment::to_string(r.condition));
    std::printf("metrics: %zu samples, distance %.2f m, time %.1f s, min obstacle %.2f m, min inter-agent %.2f m, "
                "mean |F_usr| %.2f N, %s\n",
                r.samples, m.distance_traveled_m, m.time_to_goal_s, m.min_obstacle_distance_m, m.min_inter_agent_distance_m,
                m.mean_user_force_n, r.reached_goal ? "reached the goal" : "did NOT reach the goal");
    std::printf("wrote");
    for (const auto& f : r.files) std::printf(" %s/%s", out_dir.c_str(), f.c_str());
    std::printf("\n");
    return 0;
  }

  const auto loaded = sim::load_scenario(scenario_path);
  if (!loaded) {
    std::cerr << "flockxr-experiment: " << loaded.error().reason << "\n";
    return 2;
  }
  const sim::Scenario& scenario = *loaded;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << "flockxr-experiment: cannot create " << out_dir << ": " << ec.message() << "\n";
    return 2;
  }

  std::vector<experiment::Metrics> baseline, shared;
  experiment::RunLog first_baseline, first_shared;
  for (int seed = 1; seed <= seeds; ++seed) {
    for (const auto condition : {experiment::Condition::kBaseline, experiment::Condition::kShared}) {
      auto log = experiment::run_mission(scenario, condition, static_cast<unsigned>(seed));
      const auto m = experiment::compute_metrics(log);
      std::printf("seed %d/%d %-8s %s in %6.1f s  min obstacle %.2f m  min inter-agent %.2f m  mean |F_usr| %.2f N  "
                  "plans %zu (%zu failed, %.1f ms mean)  lateral: team %+.2f m, plan %+.2f m, pull offset <= %.2f m\n",
                  seed, seeds, experiment::to_string(condition), log.reached_goal ? "reached the goal" : "did NOT reach",
                  m.time_to_goal_s, m.min_obstacle_distance_m, m.min_inter_agent_distance_m, m.mean_user_force_n,
                  log.plans, log.failed_plans, log.plans ? log.plan_ms_total / static_cast<double>(log.plans) : 0.0,
                  m.bar_lateral_m, m.plan_lateral_m, m.max_pull_offset_m);
      std::fflush(stdout);
      if (trace) {
        const std::string path = out_dir + "/trace_" + experiment::to_string(condition) + "_" + std::to_string(seed) + ".csv";
        if (const auto written = experiment::write_trace(path, log); !written) {
          std::cerr << "flockxr-experiment: " << written.error().reason << "\n";
          return 1;
        }
      }
      (condition == experiment::Condition::kBaseline ? baseline : shared).push_back(m);
      if (seed == 1) (condition == experiment::Condition::kBaseline ? first_baseline : first_shared) = std::move(log);
    }
  }
  if (const auto written = experiment::write_tables(out_dir, baseline, shared); !written) {
    std::cerr << "flockxr-experiment: " << written.error().reason << "\n";
    return 1;
  }
  if (const auto written = experiment::write_plots(out_dir, scenario, first_baseline, first_shared); !written) {
    std::cerr << "flockxr-experiment: " << written.error().reason << "\n";
    return 1;
  }
  std::printf("wrote %s/table.csv, table.md, runs.csv, trajectories.svg, obstacle_distance.svg, inter_agent_distance.svg\n",
              out_dir.c_str());
  return 0;
}
