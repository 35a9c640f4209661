#include "sim/scenario/scenario.hpp"

#include "map/core/occupancy_map.hpp"
#include "sim/scenario/scenario_base.hpp"
#include "sim/scenario/drone_entry.hpp"
#include "sim/scenario/yaml_section.hpp"
#include "team/core/team_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace flockxr::sim {
namespace {

using config::ConfigError;
using config::require_positive;
using config::Section;

void read_world(Section s, World& world) {
  bool floor = true;
  s.read("floor", floor);
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  s.for_each("boxes", [&](Section& b) {
    Box box;
    b.require("min");
    b.require("max");
    b.read("min", box.min);
    b.read("max", box.max);
    if ((box.max.array() <= box.min.array()).any()) b.fail("max", "must exceed min on every axis");
    boxes.push_back(box);
  });
  s.for_each("cylinders", [&](Section& c) {
    Cylinder cyl;
    c.require("center");
    c.require("radius_m");
    c.read("center", cyl.center_xy);
    c.read("radius_m", cyl.radius_m);
    c.read("z_min_m", cyl.z_min_m);
    cyl.z_max_m = 3.0;
    c.read("z_max_m", cyl.z_max_m);
    require_positive(c, "radius_m", cyl.radius_m);
    if (!(cyl.z_max_m > cyl.z_min_m)) c.fail("z_max_m", "must exceed z_min_m");
    cylinders.push_back(cyl);
  });
  s.finish();
  world = World(std::move(boxes), std::move(cylinders), floor);
}

void read_loop(Section s, LoopConfig& c) {
  s.read("control_rate_hz", c.control_rate_hz);
  s.read("replan_period_s", c.replan_period_s);
  s.read("replan_force_angle_deg", c.replan_force_angle_deg);
  s.read("replan_force_change_n", c.replan_force_change_n);
  s.read("replan_from_team_m", c.replan_from_team_m);
  s.read("max_duration_s", c.max_duration_s);
  s.read("goal_tolerance_m", c.goal_tolerance_m);
  require_positive(s, "control_rate_hz", c.control_rate_hz);
  require_positive(s, "replan_period_s", c.replan_period_s);
  require_positive(s, "max_duration_s", c.max_duration_s);
  require_positive(s, "goal_tolerance_m", c.goal_tolerance_m);
  s.finish();
}

void read_map(Section s, map::MapConfig& c) {
  s.read("resolution_m", c.resolution_m);
  s.read("max_range_m", c.max_range_m);
  s.read("prob_hit", c.prob_hit);
  s.read("prob_miss", c.prob_miss);
  s.finish();
  if (const auto valid = map::validate(c); !valid) s.fail("", valid.error().reason);
}

void read_planner(Section s, planner::PlannerConfig& c) {
  s.read("horizon_m", c.horizon_m);
  s.read("primitive_duration_s", c.primitive_duration_s);
  std::string control = c.control == planner::ControlOrder::kAcceleration ? "acceleration" : "jerk";
  s.read("control", control);
  if (control == "acceleration") c.control = planner::ControlOrder::kAcceleration;
  else if (control == "jerk") c.control = planner::ControlOrder::kJerk;
  else s.fail("control", "expected acceleration or jerk");
  s.read("input_levels", c.input_levels);
  s.read("v_max_mps", c.v_max_mps);
  s.read("a_max_mps2", c.a_max_mps2);
  s.read("j_max_mps3", c.j_max_mps3);
  s.read("rho", c.rho);
  s.read("rho_c", c.rho_c);
  s.read("rho_usr", c.rho_usr);
  s.read("tau_s", c.tau_s);
  s.read("goal_tolerance_m", c.goal_tolerance_m);
  s.read("robot_radius_m", c.robot_radius_m);
  s.read("z_min_m", c.z_min_m);
  s.read("z_max_m", c.z_max_m);
  s.read("unknown_is_free", c.unknown_is_free);
  s.read("max_expansions", c.max_expansions);
  s.read("max_time_ms", c.max_time_ms);
  s.finish();
  if (const auto valid = planner::validate(c); !valid) s.fail("", valid.error().reason);
}

void read_repulsion(Section s, admittance::RepulsionConfig& r) {
  s.read("max_force_n", r.max_force_n);
  s.read("decay_per_m", r.decay_per_m);
  s.read("horizon_m", r.horizon_m);
  s.read("ground_height_m", r.ground_height_m);
  std::string mode = r.aggregation == admittance::RepulsionAggregation::kNearest     ? "nearest"
                     : r.aggregation == admittance::RepulsionAggregation::kSumCapped ? "sum_capped"
                                                                                     : "nearest_per_direction";
  s.read("aggregation", mode);
  if (mode == "nearest_per_direction") r.aggregation = admittance::RepulsionAggregation::kNearestPerDirection;
  else if (mode == "nearest") r.aggregation = admittance::RepulsionAggregation::kNearest;
  else if (mode == "sum_capped") r.aggregation = admittance::RepulsionAggregation::kSumCapped;
  else s.fail("aggregation", "expected nearest_per_direction, nearest or sum_capped");
  s.finish();
  if (const auto valid = planner::validate(static_cast<const planner::RepulsionProfile&>(r)); !valid) s.fail("", valid.error().reason);
}

void read_control(Section& root, team::ControlLoopConfig& c) {
  {
    Section s(root.get("admittance"), "admittance");
    auto& a = c.admittance;
    s.read("mass_kg", a.mass_kg);
    s.read("stiffness_n_per_m", a.stiffness_n_per_m);
    s.read("damping_min_n_s_per_m", a.damping_min_n_s_per_m);
    s.read("damping_max_n_s_per_m", a.damping_max_n_s_per_m);
    s.read("max_speed_mps", a.max_speed_mps);
    s.read("max_accel_mps2", a.max_accel_mps2);
    s.read("max_offset_m", a.max_offset_m);
    for (double v : {a.mass_kg, a.stiffness_n_per_m, a.damping_min_n_s_per_m, a.max_speed_mps, a.max_accel_mps2,
                     a.max_offset_m})
      if (!(v > 0.0)) s.fail("", "mass, stiffness, damping and limits must be > 0");
    if (a.damping_max_n_s_per_m < a.damping_min_n_s_per_m) s.fail("damping_max_n_s_per_m", "must be >= damping_min_n_s_per_m");
    s.finish();
  }
  {
    Section s(root.get("user_force"), "user_force");
    s.read("kp_n_per_m", c.user.kp_n_per_m);
    s.read("kd_n_s_per_m", c.user.kd_n_s_per_m);
    s.read("max_force_n", c.user.max_force_n);
    require_positive(s, "max_force_n", c.user.max_force_n);
    s.finish();
  }
  read_repulsion(Section(root.get("repulsion"), "repulsion"), c.repulsion);
  read_repulsion(Section(root.get("agent_repulsion"), "agent_repulsion"), c.agent_repulsion);
  {
    Section s(root.get("team"), "team");
    auto& t = c.team;
    s.read("desired_distance_m", t.desired_distance_m);
    s.read("interaction_radius_m", t.interaction_radius_m);
    s.read("cohesion_gain", t.cohesion_gain);
    s.read("consensus_gain", t.consensus_gain);
    s.read("tracking_kp", t.tracking_kp);
    s.read("tracking_kv", t.tracking_kv);
    s.read("sigma_epsilon", t.sigma_epsilon);
    s.read("bump_h", t.bump_h);
    s.read("max_accel_mps2", t.max_accel_mps2);
    s.read("max_speed_mps", t.max_speed_mps);
    s.read("agent_mass_kg", t.agent_mass_kg);
    s.read("obstacle_standoff_m", t.obstacle_standoff_m);
    s.read("standoff_brake_mps2", t.standoff_brake_mps2);
    s.read("drone_radius_m", t.drone_radius_m);
    s.read("separation_margin_m", t.separation_margin_m);
    s.read("separation_tracking_m", t.separation_tracking_m);
    s.finish();
    if (const auto valid = team::validate(t); !valid) s.fail("", valid.error().reason);
  }
}

void read_dynamics(Section s, DroneDynamicsConfig& c) {
  s.read("position_gain", c.position_gain);
  s.read("velocity_gain", c.velocity_gain);
  s.read("response_time_s", c.response_time_s);
  s.read("max_accel_mps2", c.max_accel_mps2);
  s.read("max_speed_mps", c.max_speed_mps);
  for (double v : {c.position_gain, c.velocity_gain, c.response_time_s, c.max_accel_mps2, c.max_speed_mps})
    if (!(v > 0.0)) s.fail("", "gains, response time and limits must be > 0");
  s.finish();
}

void read_sensor(Section s, DepthSensorConfig& c) {
  s.read("horizontal_fov_deg", c.horizontal_fov_deg);
  s.read("vertical_fov_deg", c.vertical_fov_deg);
  s.read("width_px", c.width_px);
  s.read("height_px", c.height_px);
  s.read("max_range_m", c.max_range_m);
  s.read("range_noise_m", c.range_noise_m);
  s.read("report_misses_at_max_range", c.report_misses_at_max_range);
  s.read("rate_hz", c.rate_hz);
  if (c.width_px <= 0 || c.height_px <= 0 || std::int64_t{c.width_px} * c.height_px > 1'000'000)
    s.fail("width_px", "resolution must be positive and at most 1e6 pixels");
  require_positive(s, "max_range_m", c.max_range_m);
  require_positive(s, "rate_hz", c.rate_hz);
  if (c.range_noise_m < 0.0) s.fail("range_noise_m", "must be >= 0");
  s.finish();
}

void read_operator(Section s, OperatorScript& c) {
  s.read("start_delay_s", c.start_delay_s);
  s.read("leash_m", c.leash_m);
  require_positive(s, "leash_m", c.leash_m);
  {
    Section suggestion(s.get("suggestion"), s.child("suggestion"));
    suggestion.read("within_m", c.suggestion.within_m);
    suggestion.read("ahead_m", c.suggestion.ahead_m);
    suggestion.read("clearance_m", c.suggestion.clearance_m);
    require_positive(suggestion, "within_m", c.suggestion.within_m);
    require_positive(suggestion, "ahead_m", c.suggestion.ahead_m);
    require_positive(suggestion, "clearance_m", c.suggestion.clearance_m);
    suggestion.finish();
  }
  {
    Section lead(s.get("lead"), s.child("lead"));
    lead.read("stall_s", c.lead.stall_s);
    lead.read("stall_m", c.lead.stall_m);
    lead.read("away_s", c.lead.away_s);
    lead.read("release_m", c.lead.release_m);
    lead.read("ahead_m", c.lead.ahead_m);
    require_positive(lead, "stall_s", c.lead.stall_s);
    require_positive(lead, "stall_m", c.lead.stall_m);
    require_positive(lead, "away_s", c.lead.away_s);
    require_positive(lead, "release_m", c.lead.release_m);
    require_positive(lead, "ahead_m", c.lead.ahead_m);
    lead.finish();
  }
  s.for_each("steps", [&](Section& w) {
    OperatorStep step;
    std::string kind = "waypoint";
    w.read("kind", kind);
    if (kind == "waypoint") {
      step.kind = OperatorStep::Kind::kWaypoint;
      w.require("p");
    } else if (kind == "follow_plan") {
      step.kind = OperatorStep::Kind::kFollowPlan;
    } else {
      w.fail("kind", "expected waypoint or follow_plan");
    }
    w.read("p", step.p);
    w.read("speed_mps", step.speed_mps);
    w.read("hold_s", step.hold_s);
    w.read("lead_m", step.lead_m);
    w.read("duration_s", step.duration_s);
    require_positive(w, "speed_mps", step.speed_mps);
    require_positive(w, "lead_m", step.lead_m);
    require_positive(w, "duration_s", step.duration_s);
    c.steps.push_back(step);
  });
  s.finish();
}

Scenario parse_root(const YAML::Node& root_node) {
  Scenario sc;
  Section root(root_node, "");
  root.get("base");  // merged in by load_layers
  root.read("name", sc.name);
  root.require("goal");
  root.read("goal", sc.goal);
  read_drones(root.require("drones"), root, sc.drones);
  read_world(Section(root.get("world"), "world"), sc.world);
  read_loop(Section(root.get("loop"), "loop"), sc.loop);
  read_map(Section(root.get("map"), "map"), sc.map);
  read_planner(Section(root.get("planner"), "planner"), sc.planner);
  read_control(root, sc.control);
  read_dynamics(Section(root.get("dynamics"), "dynamics"), sc.dynamics);
  read_sensor(Section(root.get("sensor"), "sensor"), sc.sensor);
  read_operator(Section(root.get("operator"), "operator"), sc.operator_script);
  root.finish();
  // One profile for eq. 3: the planner's J_c uses the migration point's F_rep profile.
  sc.planner.proximity = sc.control.repulsion;
  sc.control.repulsion.voxel_size_m = sc.map.resolution_m;
  sc.control.agent_repulsion.voxel_size_m = sc.map.resolution_m;
  // One clearance: the plans keep the planner's robot radius, eq. 3 on p_c relies on it.
  sc.control.plan_clearance_m = sc.planner.robot_radius_m;
  for (const auto& d : sc.drones)
    if (sc.world.inside_obstacle(d.position)) throw ConfigError("drones: '" + d.id + "' starts inside an obstacle");
  return sc;
}

}  // namespace

team::RoundConfig round_config(const Scenario& sc) {
  team::RoundConfig c;
  c.control = sc.control;
  c.loop = sc.loop;
  c.z_min_m = sc.planner.z_min_m;
  c.z_max_m = sc.planner.z_max_m;
  c.goal = sc.goal;
  c.drones = sc.drones.size();
  for (const auto& d : sc.drones) c.drone_ids.push_back(d.id);
  return c;
}

Result<Scenario> parse_scenario(const std::string& text, const std::string& origin) {
  LayeredDocument doc;
  try {
    doc = load_layers(text, origin);
  } catch (const ConfigError& e) {
    return invalid_input(e.what());  // names the file whose `base:` failed
  } catch (const YAML::Exception& e) {
    return invalid_input(origin + ": " + e.what());
  }
  try {
    return parse_root(doc.root);
  } catch (const ConfigError& e) {
    return invalid_input(doc.origin_of(e.node) + ": " + e.what());
  } catch (const YAML::Exception& e) {
    return invalid_input(origin + ": " + e.what());
  }
}

Result<Scenario> load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) return io_error(path + ": cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path);
}

}  // namespace flockxr::sim
