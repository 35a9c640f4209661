#include "sim/core/depth_sensor.hpp"
#include "sim/core/drone_dynamics.hpp"
#include "sim/core/plan_following_operator.hpp"
#include "sim/core/scripted_operator.hpp"
#include "sim/core/world.hpp"
#include "admittance/core/repulsion.hpp"
#include "planner/core/cost_terms.hpp"
#include "sim/scenario/scenario.hpp"

#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

using namespace flockxr::sim;
using Eigen::Vector3d;

TEST_CASE("rays hit boxes, cylinders and the floor at the right range") {
  const World w({Box{Vector3d(2, -1, 0), Vector3d(3, 1, 2)}}, {Cylinder{Eigen::Vector2d(0, 3), 0.5, 0, 2}}, true);
  CHECK(*w.raycast(Vector3d(0, 0, 1), Vector3d::UnitX(), 5.0) == doctest::Approx(2.0));
  CHECK(*w.raycast(Vector3d(0, 0, 1), Vector3d::UnitY(), 5.0) == doctest::Approx(2.5));
  CHECK(*w.raycast(Vector3d(0, 0, 1), -Vector3d::UnitZ(), 5.0) == doctest::Approx(1.0));
  CHECK_FALSE(w.raycast(Vector3d(0, 0, 1), -Vector3d::UnitX(), 5.0).has_value());
  CHECK_FALSE(w.raycast(Vector3d(0, 0, 1), Vector3d::UnitX(), 1.5).has_value());  // beyond the range
  CHECK(w.distance_to_obstacles(Vector3d(1.5, 0, 1)) == doctest::Approx(0.5));
  CHECK(w.distance_to_obstacles(Vector3d(0, 2, 1)) == doctest::Approx(0.5));
  CHECK(w.inside_obstacle(Vector3d(2.5, 0, 1)));
}

TEST_CASE("the depth sensor sees a wall ahead in the body frame at D455-like density") {
  const World w({Box{Vector3d(2, -5, 0), Vector3d(3, 5, 5)}}, {}, false);
  const DepthSensor sensor;
  std::mt19937 rng(1);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Vector3d(0, 0, 1));
  T.rotate(Eigen::AngleAxisd(M_PI, Vector3d::UnitZ()));  // looking along -x: no wall there
  const auto away = sensor.scan(w, T, rng);
  CHECK(away.size() == 160u * 120u);  // misses reported at max range
  for (const auto& p : away) CHECK(p.norm() > 3.0f);
  const Eigen::Isometry3d ahead = Eigen::Translation3d(0, 0, 1) * Eigen::Isometry3d::Identity();
  const auto hits = sensor.scan(w, ahead, rng);
  std::size_t on_wall = 0;
  for (const auto& p : hits) on_wall += std::abs((ahead * p.cast<double>()).x() - 2.0) < 1e-6;
  CHECK(on_wall > 10000);
}

TEST_CASE("range noise is deterministic for a seed") {
  const World w({Box{Vector3d(2, -5, 0), Vector3d(3, 5, 5)}}, {}, false);
  DepthSensorConfig c;
  c.range_noise_m = 0.02;
  const DepthSensor sensor(c);
  std::mt19937 a(9), b(9);
  const Eigen::Isometry3d T = Eigen::Translation3d(0, 0, 1) * Eigen::Isometry3d::Identity();
  const auto first = sensor.scan(w, T, a), second = sensor.scan(w, T, b);
  REQUIRE(first.size() == second.size());
  CHECK(first[5000] == second[5000]);
  CHECK(std::abs(first[5000].norm() - std::sqrt(4.0f + first[5000].y() * first[5000].y() + first[5000].z() * first[5000].z())) < 0.5f);
}

TEST_CASE("drone dynamics track a command with a lag and respect their limits") {
  DroneDynamicsConfig c;
  DroneState s;
  s.p = Vector3d(0, 0, 1);
  const DroneCommand hover{Vector3d(1, 0, 1), Vector3d::Zero(), Vector3d::Zero(), std::nullopt};
  double fastest = 0.0;
  for (int i = 0; i < 50 * 10; ++i) {
    step_drone(s, hover, c, 0.02);
    fastest = std::max(fastest, s.v.norm());
    CHECK(s.a.norm() <= c.max_accel_mps2 + 1e-9);
  }
  CHECK((s.p - hover.p).norm() < 0.01);
  CHECK(fastest <= c.max_speed_mps + 1e-9);
  // One step after a step command, the achieved acceleration is still far from the demand.
  DroneState fresh;
  step_drone(fresh, hover, c, 0.02);
  CHECK(fresh.a.x() < 0.2 * c.position_gain);
  // A non-finite command holds the drone where it is.
  DroneState held = s;
  step_drone(held, DroneCommand{Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0), {}, {}, std::nullopt}, c, 0.02);
  CHECK(held.p.allFinite());
}

TEST_CASE("the scripted operator waits on its leash and follows waypoints and the plan") {
  OperatorScript script;
  script.start_delay_s = 0.0;
  script.leash_m = 1.0;
  OperatorStep go;
  go.p = Vector3d(3, 0, 1);
  go.speed_mps = 1.0;
  script.steps.push_back(go);
  OperatorStep follow;
  follow.kind = OperatorStep::Kind::kFollowPlan;
  follow.duration_s = 5.0;
  follow.speed_mps = 1.0;
  script.steps.push_back(follow);
  ScriptedOperator person(script);
  const Vector3d team(0, 0, 1);
  for (int i = 0; i < 300; ++i) person.update(0.01, team);
  CHECK(person.position().x() == doctest::Approx(1.0).epsilon(0.02));  // held by the leash
  for (int i = 0; i < 300; ++i) person.update(0.01, Vector3d(2.5, 0, 1));  // the team caught up
  CHECK(person.position().x() == doctest::Approx(3.0));
  for (int i = 0; i < 50; ++i) person.update(0.01, Vector3d(2.5, 0, 1), Vector3d(3, 0.5, 1));
  CHECK(person.position().y() > 0.2);
  for (int i = 0; i < 400; ++i) person.update(0.01, Vector3d(2.5, 0, 1), Vector3d(3, 0.5, 1));
  CHECK(person.finished());
}

TEST_CASE("the paper's scenario file loads with its parameters") {
  const auto loaded = load_scenario(FLOCKXR_SOURCE_DIR "/deploy/scenarios/paper.yaml");
  REQUIRE_MESSAGE(loaded.ok(), loaded.error().reason);
  const Scenario& s = *loaded;
  CHECK(s.drones.size() == 3);
  CHECK(s.goal.isApprox(Vector3d(5.5, -0.1, 1.0)));
  CHECK(s.planner.horizon_m == 3.0);
  CHECK(s.planner.primitive_duration_s == 1.3);
  CHECK(s.planner.rho_usr == 35.0);
  CHECK(s.control.team.desired_distance_m == 1.5);
  CHECK(s.control.repulsion.max_force_n == 25.0);
  CHECK(s.loop.control_rate_hz == 50.0);
  // The paper replans every 2 s and on nothing else (Section III-B; docs/EXPERIMENT.md, cause 1).
  CHECK(s.loop.replan_period_s == 2.0);
  CHECK(s.loop.replan_force_angle_deg == 0.0);
  CHECK(s.loop.replan_force_change_n == 0.0);
  CHECK(s.map.resolution_m == 0.2);
  CHECK(s.world.boxes().size() == 2);
  CHECK_FALSE(s.operator_script.steps.empty());
}

TEST_CASE("the operator model's suggestion and the team's standoff are scenario keys, checked with reasons") {
  const std::string head = "goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\n";
  auto r = parse_scenario(head + "operator: {suggestion: {within_m: 0.9, ahead_m: 3.0, clearance_m: 0.8}}\n"
                                 "team: {obstacle_standoff_m: 0.3, standoff_brake_mps2: 0.5}\n");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const auto person = operator_config_from_script(r->operator_script);
  CHECK(person.suggest_within_m == 0.9);
  CHECK(person.suggest_ahead_m == 3.0);
  CHECK(person.safe_clearance_m == 0.8);
  CHECK(r->control.team.obstacle_standoff_m == 0.3);
  CHECK(r->control.team.standoff_brake_mps2 == 0.5);
  // Without them, the documented defaults
  r = parse_scenario(head);
  REQUIRE(r.ok());
  CHECK(operator_config_from_script(r->operator_script).suggest_within_m == 1.25);
  CHECK(r->control.team.obstacle_standoff_m == 0.2);
  r = parse_scenario(head + "operator: {suggestion: {within_m: 0}}\n");
  CHECK(r.error().reason.find("operator.suggestion.within_m: must be > 0") != std::string::npos);
  r = parse_scenario(head + "operator: {suggestion: {ahead_m: far}}\n");
  CHECK(r.error().reason.find("operator.suggestion.ahead_m: expected a number") != std::string::npos);
  r = parse_scenario(head + "operator: {suggestion: {clearance: 1.0}}\n");
  CHECK(r.error().reason.find("operator.suggestion.clearance: is not a known key") != std::string::npos);
  r = parse_scenario(head + "team: {standoff_brake_mps2: 5.0}\n");
  CHECK(r.error().reason.find("team: standoff_brake_mps2 must be > 0 and at most max_accel_mps2") != std::string::npos);
}

TEST_CASE("when the operator model leads is a scenario key, operator.lead, checked with reasons") {
  const std::string head = "goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\n";
  auto r = parse_scenario(head + "operator: {lead: {stall_s: 4, stall_m: 0.3, away_s: 2, release_m: 1.5, ahead_m: 2}}\n");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const auto person = operator_config_from_script(r->operator_script);
  CHECK(person.lead.stall_s == 4.0);
  CHECK(person.lead.stall_m == 0.3);
  CHECK(person.lead.away_s == 2.0);
  CHECK(person.lead.release_m == 1.5);
  CHECK(person.lead.ahead_m == 2.0);
  r = parse_scenario(head);
  REQUIRE(r.ok());
  CHECK(operator_config_from_script(r->operator_script).lead.stall_s == 6.0);
  r = parse_scenario(head + "operator: {lead: {away_s: 0}}\n");
  CHECK(r.error().reason.find("operator.lead.away_s: must be > 0") != std::string::npos);
  r = parse_scenario(head + "operator: {lead: {stall: 3}}\n");
  CHECK(r.error().reason.find("operator.lead.stall: is not a known key") != std::string::npos);
}

TEST_CASE("the drone radius and the separation margin are scenario keys: the floor between drones, checked with reasons") {
  const std::string head = "goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\n";
  auto r = parse_scenario(head + "team: {drone_radius_m: 0.25, separation_margin_m: 0.05}\n");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->control.team.drone_radius_m == 0.25);
  CHECK(flockxr::team::separation_floor_m(r->control.team) == doctest::Approx(0.55));
  r = parse_scenario(head);
  REQUIRE(r.ok());
  CHECK(flockxr::team::separation_floor_m(r->control.team) == doctest::Approx(0.4));
  r = parse_scenario(head + "team: {drone_radius_m: -0.1}\n");
  CHECK(r.error().reason.find("team: drone_radius_m, separation_margin_m and separation_tracking_m must be >= 0") !=
        std::string::npos);
  r = parse_scenario(head + "team: {drone_radius_m: 0.7, separation_margin_m: 0.2}\n");
  CHECK(r.error().reason.find("must be below desired_distance_m") != std::string::npos);
}

TEST_CASE("a drone's link is sim by default or dds, and a DDS drone's id must name topics") {
  auto r = parse_scenario("goal: [1, 2, 3]\ndrones: [{id: a, position: [0, 0, 1]}, {id: b, position: [1, 0, 1], link: dds}]\n");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->drones[0].link == DroneLink::kSim);
  CHECK(r->drones[1].link == DroneLink::kDds);
  r = parse_scenario("goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1], link: radio}]\n");
  CHECK(r.error().reason.find("drones[0].link: expected sim or dds") != std::string::npos);
  r = parse_scenario("goal: [1, 2, 3]\ndrones: [{id: a/b, position: [0, 0, 1], link: dds}]\n");
  CHECK(r.error().reason.find("drones[0].id: 'a/b' is not a ROS 2 name") != std::string::npos);
}

TEST_CASE("scenario errors name the key and the reason") {
  auto r = parse_scenario("goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\nplanner: {v_max_mps: fast}\n");
  CHECK_FALSE(r.ok());
  CHECK(r.error().reason.find("planner.v_max_mps: expected a number") != std::string::npos);
  r = parse_scenario("goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\nplaner: {}\n");
  CHECK(r.error().reason.find("planer: is not a known key (did you mean planner?); expected one of: admittance, agent_repulsion, base,") !=
        std::string::npos);
  r = parse_scenario("drones: [{position: [0, 0, 1]}]\n");
  CHECK(r.error().reason.find("goal: is required") != std::string::npos);
  r = parse_scenario("goal: [1, 2]\ndrones: [{position: [0, 0, 1]}]\n");
  CHECK(r.error().reason.find("list of 3 numbers") != std::string::npos);
  r = parse_scenario("goal: [1, 2, 3]\ndrones: [{id: a, position: [0, 0, 1]}, {id: a, position: [1, 0, 1]}]\n");
  CHECK(r.error().reason.find("used twice") != std::string::npos);
  r = parse_scenario("goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\nworld: {boxes: [{min: [-1, -1, 0], max: [1, 1, 2]}]}\n");
  CHECK(r.error().reason.find("inside an obstacle") != std::string::npos);
  r = parse_scenario("goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\nplanner: {input_levels: 4}\n");
  CHECK(r.error().reason.find("input_levels") != std::string::npos);
  // 65536 x 65536 pixels overflowed int (undefined; wraps to 0 and passed): UBSan in the scenario fuzz target.
  r = parse_scenario("goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\nsensor: {width_px: 65536, height_px: 65536}\n");
  CHECK(r.error().reason.find("sensor.width_px: resolution must be positive and at most 1e6 pixels") != std::string::npos);
  r = parse_scenario("goal: [1, 2, 3\n");
  CHECK_FALSE(r.error().reason.empty());
  CHECK(load_scenario("/nonexistent.yaml").error().reason.find("cannot be opened") != std::string::npos);
}

namespace {

/// A directory of scenario files for one test, removed at the end.
struct ScenarioDir {
  explicit ScenarioDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("flockxr_sim_test_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~ScenarioDir() { std::filesystem::remove_all(path); }
  std::string write(const std::string& file, const std::string& text) const {
    std::ofstream(path / file) << text;
    return (path / file).string();
  }
  std::filesystem::path path;
};

const char* const kBase =
    "name: base\n"
    "goal: [5, 0, 1]\n"
    "drones:\n"
    "  - {id: a, position: [0, 0, 1]}\n"
    "  - {id: b, position: [0, 1.5, 1], yaw_deg: 90}\n"
    "world:\n"
    "  boxes:\n"
    "    - {min: [2, 1, 0], max: [3, 2, 2]}\n"
    "    - {min: [2, -2, 0], max: [3, -1, 2]}\n"
    "planner:\n"
    "  rho_usr: 35.0\n"
    "  v_max_mps: 0.6\n";

}  // namespace

TEST_CASE("the deploy scenarios derive from paper.yaml and differ from it only by their drones' links") {
  const auto paper = load_scenario(FLOCKXR_SOURCE_DIR "/deploy/scenarios/paper.yaml");
  REQUIRE_MESSAGE(paper.ok(), paper.error().reason);
  for (const auto& [file, dds] : {std::pair<std::string, std::size_t>{"fleet.yaml", 3}, {"mixed.yaml", 1}}) {
    CAPTURE(file);
    const auto derived = load_scenario(FLOCKXR_SOURCE_DIR "/deploy/scenarios/" + file);
    REQUIRE_MESSAGE(derived.ok(), derived.error().reason);
    const Scenario& p = *paper;
    const Scenario& d = *derived;
    REQUIRE(d.drones.size() == p.drones.size());
    for (std::size_t i = 0; i < p.drones.size(); ++i) {
      CHECK(d.drones[i].id == p.drones[i].id);
      CHECK(d.drones[i].position == p.drones[i].position);
      CHECK(d.drones[i].yaw_rad == p.drones[i].yaw_rad);
      CHECK(d.drones[i].link == (i < dds ? DroneLink::kDds : DroneLink::kSim));
    }
    CHECK(d.name == p.name);
    CHECK(d.goal == p.goal);
    CHECK(d.world.boxes().size() == p.world.boxes().size());
    CHECK(d.planner.rho_usr == p.planner.rho_usr);
    CHECK(d.loop.replan_period_s == p.loop.replan_period_s);
    CHECK(d.control.repulsion.max_force_n == p.control.repulsion.max_force_n);
    CHECK(d.operator_script.steps.size() == p.operator_script.steps.size());
  }
}

TEST_CASE("a scenario with a base: mappings merge, lists replace, drones merge by id and new ones are appended") {
  const ScenarioDir dir("merge");
  dir.write("base.yaml", kBase);
  const auto path = dir.write("derived.yaml",
                              "base: base.yaml\n"
                              "planner: {rho_usr: 0.0}\n"
                              "world: {boxes: [{min: [2, 3, 0], max: [3, 4, 2]}]}\n"
                              "drones:\n"
                              "  - {id: b, link: dds}\n"
                              "  - {id: c, position: [-1, 0, 1]}\n");
  const auto r = load_scenario(path);
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const Scenario& s = *r;
  CHECK(s.name == "base");
  CHECK(s.planner.rho_usr == 0.0);     // overridden
  CHECK(s.planner.v_max_mps == 0.6);   // kept from the base
  REQUIRE(s.world.boxes().size() == 1);  // the list replaced
  CHECK(s.world.boxes()[0].min.y() == 3.0);
  REQUIRE(s.drones.size() == 3);
  CHECK(s.drones[0].id == "a");
  CHECK(s.drones[0].link == DroneLink::kSim);
  CHECK(s.drones[1].id == "b");
  CHECK(s.drones[1].link == DroneLink::kDds);
  CHECK(s.drones[1].position.isApprox(Vector3d(0, 1.5, 1)));  // merged, not replaced
  CHECK(s.drones[1].yaw_rad == doctest::Approx(M_PI / 2));
  CHECK(s.drones[2].id == "c");  // appended

  // A base of a base: the chain merges from the deepest.
  const auto chained = load_scenario(dir.write("chained.yaml", "base: derived.yaml\nplanner: {v_max_mps: 0.4}\n"));
  REQUIRE_MESSAGE(chained.ok(), chained.error().reason);
  CHECK(chained->planner.v_max_mps == 0.4);
  CHECK(chained->planner.rho_usr == 0.0);
  CHECK(chained->drones.size() == 3);
}

TEST_CASE("errors in a scenario with a base name the file that holds the key, the key's path and its line") {
  const ScenarioDir dir("errors");
  std::string base = kBase;
  base += "  robot_radius_m: wide\n";  // line 13 of base.yaml
  const auto base_path = dir.write("base.yaml", base);
  const auto path = dir.write("derived.yaml", "base: base.yaml\nplanner: {rho_usr: 0.0}\n");
  auto r = load_scenario(path);
  CHECK(r.error().reason == base_path + ": planner.robot_radius_m: expected a number (line 13)");

  dir.write("base.yaml", kBase);
  r = load_scenario(dir.write("derived.yaml", "base: base.yaml\nplanner:\n  rho_usr: 0.0\n  tau: 1\n"));
  CHECK(r.error().reason.rfind(path + ": planner.tau: is not a known key (did you mean tau_s?); expected one of: a_max_mps2, control, ", 0) == 0);
  CHECK(r.error().reason.find(", v_max_mps, z_max_m, z_min_m (line 4)") != std::string::npos);

  r = load_scenario(dir.write("derived.yaml", "# a comment\nbase: nope.yaml\n"));
  CHECK(r.error().reason.find(path + ": base: '") == 0);
  CHECK(r.error().reason.find("nope.yaml' cannot be opened (line 2)") != std::string::npos);

  r = load_scenario(dir.write("derived.yaml", "base: base.yaml\ndrones: [{position: [0, 0, 1]}]\n"));
  CHECK(r.error().reason == path + ": drones[0].id: is required (line 2)");

  dir.write("loop_a.yaml", "base: loop_b.yaml\n");
  dir.write("loop_b.yaml", "base: loop_a.yaml\n");
  r = load_scenario((dir.path / "loop_a.yaml").string());
  CHECK(r.error().reason.find("a cycle") != std::string::npos);

  dir.write("broken.yaml", "goal: [1, 2\n");
  r = load_scenario(dir.write("derived.yaml", "base: broken.yaml\n"));
  CHECK(r.error().reason.find((dir.path / "broken.yaml").string() + ": ") == 0);

  // A base name the file system refuses (longer than NAME_MAX): an error, not an exception
  // (the scenario fuzzer's crash of 2026-12-18).
  r = load_scenario(dir.write("derived.yaml", "base: /tmp/" + std::string(300, 'x') + "/paper.yaml\n"));
  CHECK(r.error().reason.find("cannot be opened") != std::string::npos);
}

TEST_CASE("a scenario's repulsion block sets eq. 3's profile of both F_rep and the planner's J_c") {
  const auto r = parse_scenario("goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\n"
                                "repulsion: {max_force_n: 12.0, decay_per_m: 0.9, horizon_m: 2.0}\n");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const Scenario& s = *r;
  CHECK(s.planner.proximity.max_force_n == 12.0);
  CHECK(s.planner.proximity.decay_per_m == 0.9);
  CHECK(s.planner.proximity.horizon_m == 2.0);
  const flockxr::planner::ProximityTable j_c(s.planner);
  for (const double d : {0.0, 0.3, 1.0, 1.9, 2.0, 2.5}) {
    CAPTURE(d);
    CHECK(flockxr::planner::proximity_density(d, s.planner) == doctest::Approx(flockxr::admittance::voxel_repulsion(d, s.control.repulsion)));
    CHECK(j_c(d) == doctest::Approx(flockxr::admittance::voxel_repulsion(d, s.control.repulsion)).epsilon(0.01));
  }
  CHECK(flockxr::planner::proximity_density(1.0, s.planner) < 12.0);
  CHECK(flockxr::planner::proximity_density(2.0, s.planner) == 0.0);
  // The profile's limits are checked where it is written.
  const auto bad = parse_scenario("goal: [1, 2, 3]\ndrones: [{position: [0, 0, 1]}]\nrepulsion: {horizon_m: 0}\n");
  CHECK(bad.error().reason.find("repulsion: horizon_m must be finite and > 0") != std::string::npos);
}
