#include "study_runner.hpp"

#include "report.hpp"
#include "sim/core/plan_autopilot.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <limits>
#include <mutex>
#include <thread>

namespace flockxr::study {

RunResult fly(const Job& job) {
  sim::PlanFollowingOperator person(job.person, job.scene.world, job.scene.start, job.scene.goal, job.scene.area_min,
                                    job.scene.area_max);
  // The team alone: an autopilot with the operator model's lead, speed and leash drags the
  // marker along the plan (it never suggests nor leads).
  sim::PlanAutopilot autopilot(job.person.lead_m, job.person.follow_speed_mps, job.person.leash_m);
  experiment::MissionOptions options;
  options.person = job.condition == experiment::Condition::kAutonomous ? static_cast<sim::MarkerOperator*>(&autopilot)
                                                                       : &person;
  options.map_from_first_drone_only = job.map_from_first_drone_only;
  const auto log = experiment::run_mission(job.scenario, job.condition, job.seed, options);

  RunResult r;
  if (!job.trace_path.empty())
    if (const auto written = experiment::write_trace(job.trace_path, log); !written) r.error = written.error().reason;
  r.group = job.group;
  r.scene = job.scene.index;
  r.kind = job.scene.kind;
  r.condition = job.condition;
  r.seed = job.seed;
  r.metrics = experiment::compute_metrics(log);
  r.collided = r.metrics.min_obstacle_distance_m < kCollisionDistanceM;
  r.separation_floor_m = team::separation_floor_m(job.scenario.control.team);
  r.near_collision = r.metrics.min_inter_agent_distance_m < r.separation_floor_m;
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& s : log.samples) {
    // pair_distance_m lists (0,1), (0,2), ..., (1,2), ...
    std::size_t k = 0;
    for (std::size_t a = 0; a < s.drones.size(); ++a)
      for (std::size_t b = a + 1; b < s.drones.size(); ++b, ++k)
        if (k < s.pair_distance_m.size() && s.pair_distance_m[k] < closest) {
          closest = s.pair_distance_m[k];
          r.closest_pair_a = a;
          r.closest_pair_b = b;
          r.closest_pair_t_s = s.t_s;
        }
  }
  r.suggested_at_s = person.suggested_at_s();
  r.leads = person.leads();
  r.first_led_at_s = person.first_led_at_s();
  r.led_s = person.led_s();
  if (person.safer_route()) r.safer_route = person.safer_route()->points;
  if (person.suggestion()) r.suggestion = person.suggestion()->head<2>();
  r.plans = log.plans;
  r.failed_plans = log.failed_plans;
  double next = 0.0;
  for (std::size_t k = 0; k < log.samples.size(); ++k) {
    const auto& s = log.samples[k];
    r.peak_user_force_n = std::max(r.peak_user_force_n, s.user_force_n);
    if (s.user_force_n > 8.0 && k > 0) r.strained_s += s.t_s - log.samples[k - 1].t_s;
    if (s.t_s + 1e-9 >= next) {
      r.path.push_back(s.p_bar.head<2>());
      next += 0.5;
    }
  }
  if (!log.samples.empty()) r.path.push_back(log.samples.back().p_bar.head<2>());
  return r;
}

std::vector<RunResult> fly_all(const std::vector<Job>& jobs, unsigned workers, const std::string& label) {
  std::vector<RunResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex progress;
  std::size_t done = 0, failed = 0, collided = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto work = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      results[i] = fly(jobs[i]);
      const std::lock_guard<std::mutex> lock(progress);
      ++done;
      failed += results[i].metrics.reached_goal < 0.5;
      collided += results[i].collided;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double left = elapsed / static_cast<double>(done) * static_cast<double>(jobs.size() - done);
      std::fprintf(stderr, "\r%s: %zu/%zu runs, %zu did not reach the goal, %zu collided, %.0f s, about %.0f s left   ",
                   label.c_str(), done, jobs.size(), failed, collided, elapsed, left);
      std::fflush(stderr);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < std::max(1u, workers); ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  std::fprintf(stderr, "\n");
  return results;
}

}  // namespace flockxr::study
