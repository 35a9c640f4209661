// docs/SCENARIOS.md lists every key the scenario loader reads, under its section (each section
// is given an unknown key, and the valid keys its error lists must all be rows of the page's
// table for that section), and the example of a room of one's own is what the page says.
#include "sim/core/plan_following_operator.hpp"
#include "sim/core/scripted_operator.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_run.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using flockxr::sim::parse_scenario;

namespace {

/// The page's text between the heading "### `section`" (or "### top level") and the next heading.
std::string section_of(const std::string& page, const std::string& section) {
  const std::string heading = section.empty() ? "### top level\n" : "### `" + section + "`\n";
  const auto start = page.find(heading);
  if (start == std::string::npos) return "";
  const auto end = page.find("\n### ", start + heading.size());
  return page.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

/// The keys after "expected one of: " in `error`, up to " (line".
std::vector<std::string> listed_keys(const std::string& error) {
  std::vector<std::string> keys;
  const auto from = error.find("expected one of: ");
  if (from == std::string::npos) return keys;
  const auto to = error.find(" (line", from);
  std::stringstream list(error.substr(from + 17, to - from - 17));
  for (std::string key; std::getline(list, key, ',');) keys.push_back(key.substr(key.find_first_not_of(' ')));
  return keys;
}

}  // namespace

TEST_CASE("docs/SCENARIOS.md documents every key of every section the scenario loader reads") {
  std::ifstream in(FLOCKXR_SOURCE_DIR "/docs/SCENARIOS.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str();
  const std::string head = "goal: [1, 2, 3]\n";
  const std::string drone = "drones: [{position: [0, 0, 1]}]\n";
  const std::string dds = "drones: [{position: [0, 0, 1], link: dds, ";
  // Each section, as the page names it, with an unknown key in it.
  const std::vector<std::pair<std::string, std::string>> sections = {
      {"", drone + "zz_unknown: 1\n"},
      {"world", drone + "world: {zz_unknown: 1}\n"},
      {"world.boxes[]", drone + "world: {boxes: [{min: [5, 5, 0], max: [6, 6, 1], zz_unknown: 1}]}\n"},
      {"world.cylinders[]", drone + "world: {cylinders: [{center: [5, 5], radius_m: 0.1, zz_unknown: 1}]}\n"},
      {"drones[]", "drones: [{position: [0, 0, 1], zz_unknown: 1}]\n"},
      {"drones[].topics", dds + "topics: {zz_unknown: 1}}]\n"},
      {"drones[].frames", dds + "frames: {zz_unknown: 1}}]\n"},
      {"drones[].frames.clouds[]", dds + "frames: {clouds: [{frame_id: cam, zz_unknown: 1}]}}]\n"},
      {"loop", drone + "loop: {zz_unknown: 1}\n"},
      {"map", drone + "map: {zz_unknown: 1}\n"},
      {"planner", drone + "planner: {zz_unknown: 1}\n"},
      {"admittance", drone + "admittance: {zz_unknown: 1}\n"},
      {"user_force", drone + "user_force: {zz_unknown: 1}\n"},
      {"repulsion", drone + "repulsion: {zz_unknown: 1}\n"},
      {"agent_repulsion", drone + "agent_repulsion: {zz_unknown: 1}\n"},
      {"team", drone + "team: {zz_unknown: 1}\n"},
      {"dynamics", drone + "dynamics: {zz_unknown: 1}\n"},
      {"sensor", drone + "sensor: {zz_unknown: 1}\n"},
      {"operator", drone + "operator: {zz_unknown: 1}\n"},
      {"operator.suggestion", drone + "operator: {suggestion: {zz_unknown: 1}}\n"},
      {"operator.lead", drone + "operator: {lead: {zz_unknown: 1}}\n"},
      {"operator.steps[]", drone + "operator: {steps: [{kind: follow_plan, zz_unknown: 1}]}\n"},
  };
  for (const auto& [section, body] : sections) {
    CAPTURE(section);
    const auto r = parse_scenario(head + body);
    REQUIRE(r.error().reason.find("zz_unknown: is not a known key") != std::string::npos);
    const auto keys = listed_keys(r.error().reason);
    REQUIRE(!keys.empty());
    const std::string documented = section_of(page, section);
    REQUIRE_MESSAGE(!documented.empty(), "docs/SCENARIOS.md has no section for " << section);
    for (const auto& key : keys)
      CHECK_MESSAGE(documented.find("`" + key + "`") != std::string::npos,
                    "docs/SCENARIOS.md does not document " << section << " " << key);
  }
}

TEST_CASE("room.yaml shows every kind of shape and, without a script, is flown by the operator model") {
  const auto r = flockxr::sim::load_scenario(FLOCKXR_SOURCE_DIR "/deploy/scenarios/room.yaml");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const auto& room = *r;
  CHECK(room.name == "room");
  CHECK(room.world.has_floor());
  CHECK(room.world.boxes().size() >= 2);
  REQUIRE(room.world.cylinders().size() >= 2);
  bool hangs = false;
  for (const auto& c : room.world.cylinders()) hangs |= c.z_min_m > 0.0;
  CHECK(hangs);
  CHECK_FALSE(flockxr::sim::has_operator_script(room));
  const auto person = flockxr::sim::scenario_operator(room);
  CHECK(dynamic_cast<const flockxr::sim::PlanFollowingOperator*>(person.get()) != nullptr);
  const auto scene = flockxr::sim::scene_of(room);
  CHECK(scene.kind == flockxr::sim::SceneClass::kOwnScene);
  CHECK(scene.goal == room.goal);
  // paper.yaml keeps its script, and its tuned parameters reach room.yaml through base:.
  const auto paper = flockxr::sim::load_scenario(FLOCKXR_SOURCE_DIR "/deploy/scenarios/paper.yaml");
  REQUIRE(paper.ok());
  CHECK(dynamic_cast<const flockxr::sim::ScriptedOperator*>(flockxr::sim::scenario_operator(*paper).get()) != nullptr);
  CHECK(room.planner.v_max_mps == paper->planner.v_max_mps);
}
