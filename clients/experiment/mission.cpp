#include "mission.hpp"

#include "map/core/occupancy_map.hpp"
#include "planner/core/planner.hpp"
#include "sim/core/depth_sensor.hpp"
#include "sim/core/drone_dynamics.hpp"
#include "sim/core/plan_autopilot.hpp"
#include "sim/scenario/scenario_run.hpp"
#include "team/core/control_round.hpp"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <random>

namespace flockxr::experiment {

const char* to_string(Condition c) {
  switch (c) {
    case Condition::kBaseline: return "baseline";
    case Condition::kShared: return "shared";
    case Condition::kAutonomous: return "autonomous";
  }
  return "unknown";
}

namespace {

/// The team counts as settled before the operator takes control when every drone is slower
/// than this, after at least kMinSettle_s and at most kMaxSettle_s of flight.
constexpr double kSettledSpeed_mps = 0.05;
constexpr double kMinSettle_s = 1.0;
constexpr double kMaxSettle_s = 10.0;

Eigen::Isometry3d body_pose(const sim::DroneState& d) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(d.p);
  T.rotate(Eigen::AngleAxisd(d.yaw_rad, Eigen::Vector3d::UnitZ()));
  return T;
}

/// The autopilot of an autonomous run: the lead and speed of the script's first follow_plan
/// step (the defaults of OperatorStep without one) and its leash.
sim::PlanAutopilot autopilot_of(const sim::OperatorScript& script) {
  sim::OperatorStep follow;
  for (const auto& step : script.steps)
    if (step.kind == sim::OperatorStep::Kind::kFollowPlan) {
      follow = step;
      break;
    }
  return sim::PlanAutopilot(follow.lead_m, follow.speed_mps, script.leash_m);
}

}  // namespace

RunLog run_mission(const sim::Scenario& sc, Condition condition, unsigned seed, const MissionOptions& options) {
  RunLog log;
  log.condition = condition;
  log.seed = seed;
  log.goal = sc.goal;
  log.planner_clearance_m = sc.planner.robot_radius_m;

  planner::PlannerConfig planner_config = sc.planner;
  if (condition != Condition::kShared) planner_config.rho_usr = 0.0;
  // Offline, the search is bounded by its expansions alone: a run repeats under any load.
  planner_config.wall_clock_budget = false;
  const planner::Planner planner(planner_config);
  map::OccupancyMap map(sc.map);
  // The server's loop: the same round, its plans and its local copy of the map answered at once.
  team::ControlRound round(sim::round_config(sc));
  sim::PlanAutopilot autopilot = autopilot_of(sc.operator_script);
  const auto own = options.person || condition == Condition::kAutonomous ? nullptr : sim::scenario_operator(sc);
  sim::MarkerOperator& person = options.person                      ? *options.person
                                : condition == Condition::kAutonomous ? static_cast<sim::MarkerOperator&>(autopilot)
                                                                      : *own;
  const sim::DepthSensor sensor(sc.sensor);
  std::mt19937 rng(seed);

  std::vector<sim::DroneState> drones;
  for (const auto& spawn : sc.drones) {
    sim::DroneState d;
    d.p = spawn.position;
    d.yaw_rad = spawn.yaw_rad;
    drones.push_back(d);
  }
  const std::size_t n = drones.size();
  const double dt = round.period_s();
  const double cloud_period = 1.0 / sc.sensor.rate_hz;
  double sim_s = 0.0, next_cloud = 0.0;

  // The drones report, their cameras fill the map on the sensor's period.
  auto sense = [&] {
    for (std::size_t i = 0; i < n; ++i)
      round.report(i, team::DroneOdometry{drones[i].p, drones[i].v, drones[i].yaw_rad}, sim_s);
    if (sim_s + 1e-9 >= next_cloud) {
      for (const auto& d : drones) {
        if (options.map_from_first_drone_only && &d != &drones.front()) break;
        const auto T = body_pose(d);
        map.insert_cloud(sensor.scan(sc.world, T, rng), T);
      }
      next_cloud += cloud_period;
    }
  };
  // The round with its plan and map answered at once, then the drones fly its commands for dt.
  auto control_and_fly = [&](bool in_run) -> team::TeamReport {
    const auto needs = round.begin(dt);
    if (needs.voxels) round.accept_voxels(map.occupied_within(needs.voxels->center, needs.voxels->radius_m));
    if (needs.plan) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto result = planner.plan(*needs.plan, map);
      if (in_run) {
        log.plan_ms_total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ++log.plans;
        if (!result.has_trajectory()) ++log.failed_plans;  // the round keeps following the previous plan
      }
      round.accept_plan(result);
    }
    const auto& result = round.control();
    auto report = round.report();
    for (const auto& c : result.commands) {
      sim::step_drone(drones[c.slot], sim::DroneCommand{c.command.p, c.command.v, c.command.a, std::nullopt}, sc.dynamics, dt);
      sim::yaw_toward_velocity(drones[c.slot], dt);  // the camera turns toward the direction of travel
    }
    sim_s += dt;
    return report;
  };

  // As in a session, the team is up before the operator takes control: the server's team flies
  // from its start, an operator joins later. With nobody holding control the formation settles
  // from its start positions (the team law's spacing, not the scenario's) and the cameras look
  // around; the run, its clock and its metrics begin when the operator takes control.
  auto fly_unguided = [&] {
    sense();
    round.set_marker(std::nullopt);
    control_and_fly(false);
  };
  for (double settled = 0.0; settled < kMaxSettle_s; settled += dt) {
    fly_unguided();
    bool still = settled >= kMinSettle_s;
    for (const auto& d : drones) still = still && d.v.norm() < kSettledSpeed_mps;
    if (still) break;
  }
  // An operator takes control at a moment that has nothing to do with the team's replan clock,
  // and which rounds of the 2 s replan schedule see the pull decides a run (the plan that
  // answers a suggestion is asked 0-2 s after it). The moment is drawn per seed, uniform over
  // one replan period, as a client joining a server meets it; with a fixed moment every seed
  // met the schedule at the same phase and the runs' spread hid that.
  std::seed_seq timing_seed{seed, 1u};
  std::mt19937 timing_rng(timing_seed);
  log.takeover_delay_s = std::uniform_real_distribution<double>(0.0, sc.loop.replan_period_s)(timing_rng);
  for (double waited = 0.0; waited + dt / 2 < log.takeover_delay_s; waited += dt) fly_unguided();

  const double start = sim_s;
  const auto steps = static_cast<std::size_t>(std::ceil(sc.loop.max_duration_s / dt));
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = sim_s - start;
    sense();
    const Eigen::Vector3d p_bar = round.barycentre();
    if ((p_bar - sc.goal).norm() <= sc.loop.goal_tolerance_m) {
      log.reached_goal = true;
      log.time_to_goal_s = t;
      break;
    }
    log.time_to_goal_s = t;

    const auto plan_point = round.reference().point_ahead(person.current_lead_m());
    const Eigen::Vector3d marker = person.update(dt, p_bar, plan_point);
    round.set_marker(team::Marker{marker, person.velocity()});
    const auto report = control_and_fly(true);

    Sample s;
    s.t_s = t;
    s.p_bar = report.p_bar;
    s.p_r = report.p_r;
    s.p_c = report.p_c;
    s.marker = marker;
    s.user_force_n = report.user_force_n.norm();
    for (const auto& d : report.drones) s.drones.push_back(d.odometry.p);
    for (std::size_t i = 0; i < n; ++i) {
      s.obstacle_distance_m.push_back(sc.world.distance_to_obstacles(s.drones[i]));
      for (std::size_t j = i + 1; j < n; ++j) s.pair_distance_m.push_back((s.drones[i] - s.drones[j]).norm());
    }
    log.samples.push_back(std::move(s));
  }
  return log;
}

}  // namespace flockxr::experiment
