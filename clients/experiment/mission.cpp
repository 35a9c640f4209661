#include "mission.hpp"

#include "admittance/core/admittance_controller.hpp"
#include "map/core/occupancy_map.hpp"
#include "planner/core/planner.hpp"
#include "sim/core/depth_sensor.hpp"
#include "sim/core/drone_dynamics.hpp"
#include "sim/core/scripted_operator.hpp"
#include "team/core/control_loop.hpp"
#include "team/core/replanning.hpp"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <random>

namespace flockxr::experiment {

const char* to_string(Condition c) { return c == Condition::kBaseline ? "baseline" : "shared"; }

namespace {

/// The fused map as the control loop's voxel source.
class MapVoxels final : public team::VoxelSource {
 public:
  explicit MapVoxels(const map::OccupancyMap& map) : map_(map) {}
  void occupied_within(const Eigen::Vector3d& c, double r, std::vector<Eigen::Vector3d>& out) const override {
    const auto found = map_.occupied_within(c, r);
    out.insert(out.end(), found.begin(), found.end());
  }

 private:
  const map::OccupancyMap& map_;
};

Eigen::Isometry3d body_pose(const sim::DroneState& d) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(d.p);
  T.rotate(Eigen::AngleAxisd(d.yaw_rad, Eigen::Vector3d::UnitZ()));
  return T;
}

/// The camera turns toward the direction of travel at a bounded yaw rate.
void turn_toward_motion(sim::DroneState& d, double dt) {
  const Eigen::Vector2d v = d.v.head<2>();
  if (v.norm() < 0.1) return;
  constexpr double kYawRate = M_PI / 3.0;  // 60 deg/s
  const double error = std::remainder(std::atan2(v.y(), v.x()) - d.yaw_rad, 2.0 * M_PI);
  d.yaw_rad += std::clamp(error, -kYawRate * dt, kYawRate * dt);
}

}  // namespace

RunLog run_mission(const sim::Scenario& sc, Condition condition, unsigned seed, const MissionOptions& options) {
  RunLog log;
  log.condition = condition;
  log.seed = seed;
  log.goal = sc.goal;

  planner::PlannerConfig planner_config = sc.planner;
  if (condition == Condition::kBaseline) planner_config.rho_usr = 0.0;
  const planner::Planner planner(planner_config);
  map::OccupancyMap map(sc.map);
  const MapVoxels voxels(map);
  team::ControlLoop control(sc.control);
  sim::ScriptedOperator scripted(sc.operator_script);
  sim::MarkerOperator& person = options.person ? *options.person : scripted;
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
  std::vector<team::AgentState> agents(n);
  const double dt = 1.0 / sc.loop.control_rate_hz;
  const double cloud_period = 1.0 / sc.sensor.rate_hz;
  double next_cloud = 0.0, next_plan = 0.0;
  Eigen::Vector3d planned_force = Eigen::Vector3d::Zero();
  const auto steps = static_cast<std::size_t>(std::ceil(sc.loop.max_duration_s / dt));

  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    Eigen::Vector3d p_bar = Eigen::Vector3d::Zero(), v_bar = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      agents[i] = {drones[i].p, drones[i].v};
      p_bar += drones[i].p / static_cast<double>(n);
      v_bar += drones[i].v / static_cast<double>(n);
    }
    if ((p_bar - sc.goal).norm() <= sc.loop.goal_tolerance_m) {
      log.reached_goal = true;
      log.time_to_goal_s = t;
      break;
    }
    log.time_to_goal_s = t;

    if (t + 1e-9 >= next_cloud) {
      for (const auto& d : drones) {
        if (options.map_from_first_drone_only && &d != &drones.front()) break;
        const auto T = body_pose(d);
        map.insert_cloud(sensor.scan(sc.world, T, rng), T);
      }
      next_cloud += cloud_period;
    }

    const auto plan_point = control.reference().point_ahead(person.current_lead_m());
    const Eigen::Vector3d& marker = person.update(dt, p_bar, plan_point);
    const Eigen::Vector3d pull = admittance::user_force(marker, person.velocity(), p_bar, v_bar, sc.control.user);
    if (t + 1e-9 >= next_plan ||
        team::pull_changed(pull, planned_force, sc.loop.replan_force_angle_deg, sc.loop.replan_force_change_n)) {
      planner::PlanRequest request;
      request.start = team::replan_start(control.reference(), p_bar, v_bar, sc.loop.replan_from_team_m);
      request.start.p.z() = std::clamp(request.start.p.z(), planner_config.z_min_m, planner_config.z_max_m);
      request.final_goal = sc.goal;
      request.user_force_n = pull;
      const auto t0 = std::chrono::steady_clock::now();
      const auto result = planner.plan(request, map);
      log.plan_ms_total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ++log.plans;
      if (result.has_trajectory()) {
        control.set_plan(result.trajectory, p_bar);
      } else {
        ++log.failed_plans;  // keep following the previous plan
      }
      planned_force = pull;
      next_plan = t + sc.loop.replan_period_s;
    }

    const auto step = control.step(agents, team::Marker{marker, person.velocity()}, &voxels, dt);

    Sample s;
    s.t_s = t;
    s.p_bar = p_bar;
    s.p_r = step.p_r;
    s.p_c = step.p_c;
    s.marker = marker;
    s.user_force_n = step.user_force_n.norm();
    for (std::size_t i = 0; i < n; ++i) {
      s.drones.push_back(drones[i].p);
      s.obstacle_distance_m.push_back(sc.world.distance_to_obstacles(drones[i].p));
      for (std::size_t j = i + 1; j < n; ++j) s.pair_distance_m.push_back((drones[i].p - drones[j].p).norm());
    }
    log.samples.push_back(std::move(s));

    for (std::size_t i = 0; i < n; ++i) {
      const auto& c = step.commands[i];
      sim::step_drone(drones[i], sim::DroneCommand{c.p, c.v, c.a}, sc.dynamics, dt);
      turn_toward_motion(drones[i], dt);
    }
  }
  return log;
}

}  // namespace flockxr::experiment
