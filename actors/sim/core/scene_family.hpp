#pragma once

#include "sim/core/world.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flockxr::sim {

/// The kinds of scene a lab would set up between a team and its goal.
enum class SceneClass {
  kTwoColumns,  ///< two columns with a gap of any width in the range, at any lateral offset
  kColumnRow,   ///< three to five columns in a row across the way, gaps in the range
  kDoorway,     ///< a wall across the way with one doorway off the straight line
  kClutter,     ///< a field of thin columns and small boxes
  // Scenes that defeat a planner which looks only as far as its horizon toward the goal:
  kPocket,        ///< a cul-de-sac (a U) open toward the start, on or near the straight line
  kWideWall,      ///< a wall across the way, its end farther than the planning horizon off the line
  kDeadEnd,       ///< two corridors through a barrier: the one on the line is closed at its far end
  kSBend,         ///< two offset walls, the first open on one side, the second on the other
  kOwnScene,      ///< a scenario file's own world, start and goal (flockxr-study --scenario); never drawn
};
inline constexpr std::array<SceneClass, 8> kSceneClasses = {
    SceneClass::kTwoColumns, SceneClass::kColumnRow, SceneClass::kDoorway, SceneClass::kClutter,
    SceneClass::kPocket,     SceneClass::kWideWall,  SceneClass::kDeadEnd, SceneClass::kSBend};
/// How many classes there are: scene i of a family is of class kSceneClasses[i % kSceneClassCount].
inline constexpr std::size_t kSceneClassCount = kSceneClasses.size();
/// Every class a report names, in order: the drawn classes, then a scenario's own scene.
inline constexpr std::array<SceneClass, kSceneClassCount + 1> kReportedClasses = {
    SceneClass::kTwoColumns, SceneClass::kColumnRow, SceneClass::kDoorway, SceneClass::kClutter, SceneClass::kPocket,
    SceneClass::kWideWall,   SceneClass::kDeadEnd,   SceneClass::kSBend,   SceneClass::kOwnScene};
const char* to_string(SceneClass c);

/// What a family draws from; the defaults are the paper's team and planner.
struct SceneFamilyConfig {
  double clearance_m = 0.5;        ///< a scene keeps a route of this true clearance start -> goal [m] (the planner's radius)
  double flight_height_m = 1.0;    ///< the team's height; routes are checked there [m]
  double gap_min_m = 1.2;          ///< narrowest gap or doorway [m]
  double gap_max_m = 2.2;          ///< widest gap or doorway [m]
  double obstacle_height_m = 2.5;  ///< every obstacle stands on the floor up to this height [m]
  double team_radius_m = 0.87;     ///< drones at take-off lie within this of the start [m]
  double goal_tolerance_m = 0.5;   ///< obstacles keep clear of the goal by this plus the clearance [m]
  double check_cell_m = 0.05;      ///< cell of the solvability check's grid [m]
  /// The planner's horizon [m]: a wide wall's open end lies this to 0.5 m more off the line.
  double horizon_m = 3.0;
  int max_draws = 100;             ///< redraws of an unsolvable scene before giving up (> 0)
};

/// One drawn scene: the world, where the team starts and where it goes.
struct Scene {
  std::size_t index = 0;
  SceneClass kind = SceneClass::kTwoColumns;
  World world;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< the formation's centre at take-off [m]
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();   ///< final goal [m]
  Eigen::Vector2d area_min = Eigen::Vector2d::Zero();  ///< the region routes are searched in [m]
  Eigen::Vector2d area_max = Eigen::Vector2d::Zero();
  /// The true clearance of the widest route start -> goal inside the area [m].
  double widest_clearance_m = 0.0;
  /// What was drawn, e.g. "gap 1.43 m, centre +0.62 m off the line".
  std::string description;
  int draws = 1;  ///< draws it took to get a solvable scene
};

/// The rectangle a scene's routes are searched in [m]: the box of start and goal grown by
/// 1.5 m along x (the way scenes are drawn) and 4 m across.
std::pair<Eigen::Vector2d, Eigen::Vector2d> route_area(const Eigen::Vector3d& start, const Eigen::Vector3d& goal);

/// Draws scene `index` of the family `family_seed`: its class is kSceneClasses[index % 8],
/// its geometry, start and goal come from a generator seeded by (family_seed, index) alone,
/// so a scene never depends on how many others are drawn. A scene is solvable by
/// construction: a route keeping `clearance_m` from the true geometry joins start and goal
/// inside the area, checked on a grid, or the scene is drawn again (Scene::draws).
/// None when max_draws draws gave no solvable scene.
std::optional<Scene> draw_scene(std::size_t index, unsigned family_seed, const SceneFamilyConfig& config);

/// Scenes 0 .. count-1 of a family (the classes in turn), or the reason one could not be drawn.
struct SceneFamily {
  std::vector<Scene> scenes;
  std::string error;  ///< empty when every scene was drawn
};
SceneFamily draw_family(std::size_t count, unsigned family_seed, const SceneFamilyConfig& config = {});

}  // namespace flockxr::sim
