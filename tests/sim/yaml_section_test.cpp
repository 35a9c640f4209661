// The YAML section reader's refusal of unknown keys: the key's path, the nearest valid key and
// every valid key of its section, with the line (scenario files and the server's configuration).
#include "sim/scenario/yaml_section.hpp"

#include <doctest/doctest.h>

#include <string>

using flockxr::config::ConfigError;
using flockxr::config::Section;

namespace {

/// The error of reading `min` and `max` from the mapping `yaml` as the section `path`, or empty.
std::string box_error(const std::string& yaml, const std::string& path) {
  const YAML::Node node = YAML::Load(yaml);
  Section s(node, path);
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Ones();
  s.read("min", min);
  s.read("max", max);
  try {
    s.finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("an unknown key's error lists the valid keys of its section and the nearest one, with the line") {
  CHECK(box_error("min: [0, 0, 0]\nmax: [1, 1, 1]\n", "world.boxes[0]").empty());
  CHECK(box_error("min: [0, 0, 0]\nmx: [1, 1, 1]\n", "world.boxes[0]") ==
        "world.boxes[0].mx: is not a known key (did you mean max?); expected one of: max, min (line 2)");
  // Nothing near: only the list.
  CHECK(box_error("min: [0, 0, 0]\ncorner: [1, 1, 1]\n", "world.boxes[0]") ==
        "world.boxes[0].corner: is not a known key; expected one of: max, min (line 2)");
  // At the top level the path is the key alone.
  CHECK(box_error("{minimum: [0, 0, 0]}", "") == "minimum: is not a known key (did you mean min?); expected one of: max, min (line 1)");
}

TEST_CASE("the nearest key is the one fewest edits away, offered when it is close") {
  using flockxr::config::unknown_key_message;
  const std::set<std::string> planner{"tau_s", "rho", "rho_usr", "v_max_mps"};
  CHECK(unknown_key_message("tau", planner) == "is not a known key (did you mean tau_s?); expected one of: rho, rho_usr, tau_s, v_max_mps");
  CHECK(unknown_key_message("vmax_mps", planner).find("(did you mean v_max_mps?)") != std::string::npos);
  CHECK(unknown_key_message("rho_user", planner).find("(did you mean rho_usr?)") != std::string::npos);
  CHECK(unknown_key_message("speed", planner).find("did you mean") == std::string::npos);
  // Every letter different is not near, however short.
  CHECK(unknown_key_message("zz", {"id", "p"}) == "is not a known key; expected one of: id, p");
  CHECK(unknown_key_message("mx", {"max", "min"}).find("(did you mean max?)") != std::string::npos);
  CHECK(unknown_key_message("x", {}) == "is not a known key; this mapping takes no keys");
  CHECK(flockxr::config::edit_distance("planer", "planner") == 1);
  CHECK(flockxr::config::edit_distance("", "abc") == 3);
  CHECK(flockxr::config::edit_distance("kitten", "sitting") == 3);
}

TEST_CASE("a null value keeps the key's default, as if it were absent") {
  const YAML::Node node = YAML::Load("{v: ~, list: ~, name: ~}");
  Section s(node, "planner");
  double v = 1.5;
  s.read("v", v);
  CHECK(v == 1.5);
  std::string name = "paper";
  s.read("name", name);
  CHECK(name == "paper");
  int items = 0;
  s.for_each("list", [&](Section&) { ++items; });
  CHECK(items == 0);
  CHECK_THROWS_WITH_AS(s.require("v"), "planner.v: is required (line 1)", ConfigError);
  CHECK_NOTHROW(s.finish());
}
