#include "planner/core/planner.hpp"

#include "map/core/occupancy_map.hpp"
#include "planner/core/cost_terms.hpp"
#include "planner/core/heuristic.hpp"
#include "planner/core/reachable_space.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <limits>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <unordered_map>

namespace flockxr::planner {

Result<void> validate(const PlannerConfig& c) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!positive(c.horizon_m)) return invalid_input("horizon_m must be > 0");
  if (!positive(c.primitive_duration_s)) return invalid_input("primitive_duration_s must be > 0");
  if (c.input_levels < 3 || c.input_levels % 2 == 0 || c.input_levels > 9) return invalid_input("input_levels must be odd, 3..9");
  if (!positive(c.v_max_mps) || !positive(c.a_max_mps2) || !positive(c.j_max_mps3))
    return invalid_input("v_max_mps, a_max_mps2 and j_max_mps3 must be > 0");
  if (!non_negative(c.rho) || !non_negative(c.rho_c) || !non_negative(c.rho_usr))
    return invalid_input("rho, rho_c and rho_usr must be >= 0");
  if (!positive(c.tau_s)) return invalid_input("tau_s must be > 0");
  if (!positive(c.goal_tolerance_m)) return invalid_input("goal_tolerance_m must be > 0");
  if (!non_negative(c.robot_radius_m)) return invalid_input("robot_radius_m must be >= 0");
  if (const auto proximity = validate(c.proximity); !proximity) return proximity.error().with_context("proximity: ");
  if (!std::isfinite(c.z_min_m) || !std::isfinite(c.z_max_m) || !(c.z_min_m < c.z_max_m))
    return invalid_input("z_min_m must be below z_max_m");
  if (c.max_expansions == 0 || !positive(c.max_time_ms)) return invalid_input("max_expansions and max_time_ms must be > 0");
  return {};
}

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kInvalidRequest: return "invalid_request";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kPartial: return "partial";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Identity of a search state for duplicate detection. Velocity (acceleration control) and
/// acceleration (jerk control) are exact integer lattice indices relative to the start;
/// position (and velocity under jerk control) are rounded to a quarter voxel relative to the
/// start. From a start at rest, positions are exact multiples of u dt^2 / 2 (0.42 m at the
/// defaults), so rounding merges only true duplicates; otherwise it merges states closer than
/// the rounding, as MPL does. The depth is not part of the key: a place reached again later
/// is a duplicate, which keeps the search finite in clutter (J_usr's decay makes the cost to
/// go weakly time-dependent; the earlier, cheaper arrival is kept).
struct StateKey {
  std::array<std::int32_t, 9> c{};
  friend bool operator==(const StateKey&, const StateKey&) = default;
};

struct StateKeyHash {
  std::size_t operator()(const StateKey& k) const noexcept {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (std::int32_t v : k.c) {
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h * 0xBF58476D1CE4E5B9ull);
  }
};

struct Node {
  State state;
  std::int32_t depth = 0;
  Eigen::Vector3i lattice = Eigen::Vector3i::Zero();  // n_v (acceleration) or n_a (jerk) per axis
  double g = 0.0;
  double effort = 0.0, proximity = 0.0, user = 0.0;
  std::uint32_t parent = 0;
  std::int32_t input = -1;  // index into the input set; -1 for the start
  bool closed = false;
};

struct OpenEntry {
  double f;
  double g;
  std::uint32_t node;
  bool operator>(const OpenEntry& o) const { return f > o.f || (f == o.f && g < o.g); }
};

class Search {
 public:
  Search(const PlannerConfig& c, const ProximityTable& proximity, const PlanRequest& r,
         const map::DistanceField& field, Eigen::Vector3d goal)
      : c_(c), proximity_(proximity), r_(r), field_(field), goal_(std::move(goal)) {
    const int half = (c.input_levels - 1) / 2;
    const double u_max = c.control == ControlOrder::kAcceleration ? c.a_max_mps2 : c.j_max_mps3;
    for (int z = -half; z <= half; ++z)
      for (int y = -half; y <= half; ++y)
        for (int x = -half; x <= half; ++x) {
          steps_.emplace_back(x, y, z);
          inputs_.push_back(Eigen::Vector3d(x, y, z) * (u_max / half));
        }
    half_voxel_ = 0.5 * field.resolution_m();
    sample_spacing_ = half_voxel_;
    inv_position_quantum_ = 4.0 / field.resolution_m();
    const double dt = c.primitive_duration_s;
    inv_velocity_quantum_ = 4.0 / ((u_max / half) * dt * dt);
  }

  PlanResult run() {
    PlanResult result;
    result.virtual_goal = goal_;
    const auto t0 = Clock::now();
    Node start;
    start.state = r_.start;
    if (c_.control == ControlOrder::kAcceleration) start.state.a.setZero();
    start_clearance_ = exact_clearance(r_.start.p, c_.robot_radius_m);
    result.stats.start_in_collision = start_clearance_ < c_.robot_radius_m;
    nodes_.reserve(4096);
    nodes_.push_back(start);
    index_.reserve(8192);
    index_.emplace(StateKey{}, 0);
    open_.push({heuristic(start.state), 0.0, 0});

    PlanStats& st = result.stats;
    while (!open_.empty()) {
      const OpenEntry top = open_.top();
      open_.pop();
      Node& node = nodes_[top.node];
      if (node.closed || top.g > node.g) continue;
      node.closed = true;
      if ((node.state.p - goal_).norm() <= c_.goal_tolerance_m) {
        finish(result, top.node);
        end_at_goal(result);
        st.search_ms = ms_since(t0);
        return result;
      }
      note_closest(top.node);
      if (st.expansions >= c_.max_expansions) {
        return partial(result, "the goal was not reached within " + std::to_string(c_.max_expansions) + " expansions", t0);
      }
      if (c_.wall_clock_budget && (st.expansions & 31u) == 0 && ms_since(t0) > c_.max_time_ms) {
        return partial(result, "the goal was not reached within " + std::to_string(c_.max_time_ms) + " ms", t0);
      }
      ++st.expansions;
      expand(top.node, st);
    }
    return partial(result, "every state reachable by the primitives within the horizon was explored", t0);
  }

 private:
  /// The clearance J_c is charged on: from the centre of the voxel holding `p` (O(1), within
  /// about a voxel of the exact one; J_c is a soft cost).
  double clearance(const Eigen::Vector3d& p) const { return field_.distance_at(p) - half_voxel_; }
  /// The clearance the robot radius is checked against: from `p` itself to the nearest
  /// occupied voxel's surface, exact below the radius, so the radius holds at every sample.
  double exact_clearance(const Eigen::Vector3d& p, double within_m) const { return field_.surface_distance_at(p, within_m); }

  double heuristic(const State& s) const {
    const double t = min_time_to_goal(s.p, s.v, goal_, c_.goal_tolerance_m, c_.v_max_mps, c_.a_max_mps2);
    const double dt = c_.primitive_duration_s;
    return c_.rho * dt * std::ceil(t / dt - 1e-9);
  }

  StateKey key_of(const State& s, const Eigen::Vector3i& lattice) const {
    StateKey key;
    const Eigen::Vector3d dp = (s.p - r_.start.p) * inv_position_quantum_;
    for (int a = 0; a < 3; ++a) key.c[a] = static_cast<std::int32_t>(std::lround(dp[a]));
    if (c_.control == ControlOrder::kAcceleration) {
      for (int a = 0; a < 3; ++a) key.c[3 + a] = lattice[a];
    } else {
      const Eigen::Vector3d dv = (s.v - r_.start.v) * inv_velocity_quantum_;
      for (int a = 0; a < 3; ++a) {
        key.c[3 + a] = static_cast<std::int32_t>(std::lround(dv[a]));
        key.c[6 + a] = lattice[a];
      }
    }
    return key;
  }

  /// Samples the primitive; false when it leaves the band, the horizon or the field, or
  /// comes closer to an obstacle than the robot radius. Accumulates J_c into `proximity`.
  bool check_path(const Primitive& m, const Eigen::Vector3d& end_p, bool first, double& proximity) const {
    const double reach = c_.horizon_m + c_.goal_tolerance_m + 1e-9;
    const double reach2 = reach * reach;
    auto inside = [&](const Eigen::Vector3d& p) {
      return p.z() >= c_.z_min_m && p.z() <= c_.z_max_m && (p - r_.start.p).squaredNorm() <= reach2;
    };
    if (!inside(end_p)) return false;  // cheap rejection before sampling
    const AxisPeaks peaks = axis_peaks(m);
    const double length_bound = peaks.speed.norm() * m.duration_s;
    const int n = std::max(2, static_cast<int>(std::ceil(length_bound / sample_spacing_)));
    const double step = m.duration_s / n;
    // The radius must hold between the samples too. Two samples at most `chord` apart whose
    // clearance is at least hypot(r, chord / 2) keep r along the segment between them (the
    // worst case is a cube's corner beside its middle: the distance to a cube is convex), and
    // the path bows off that segment by at most |a| step^2 / 8.
    const double chord = length_bound / n;
    const double bow = peaks.accel.norm() * step * step / 8.0;
    const double required = std::hypot(c_.robot_radius_m + bow, 0.5 * chord);
    for (int i = 1; i <= n; ++i) {
      const Eigen::Vector3d p = i == n ? end_p : m.position_at(i * step);
      // The reach ball lies inside the field's box, so distance_at needs no second check.
      if (!inside(p)) return false;
      const double exact = exact_clearance(p, required);
      // From a start inside the radius, the first primitive may only move away.
      if (exact < required && !(first && exact >= start_clearance_ - 1e-9)) return false;
      proximity += proximity_(clearance(p)) * step;
    }
    return true;
  }

  void expand(std::uint32_t parent_index, PlanStats& st) {
    const Node parent = nodes_[parent_index];  // copy: nodes_ may reallocate below
    const bool first = parent.depth == 0;
    const bool pulled = c_.rho_usr > 0.0 && r_.user_force_n.squaredNorm() > 0.0;
    const auto& decay = pulled ? decay_at(parent.depth) : no_decay_;
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      ++st.generated;
      Primitive m{parent.state, inputs_[i], c_.primitive_duration_s, c_.control};
      if (!is_feasible(m, c_.v_max_mps, c_.a_max_mps2)) {
        ++st.rejected_limits;
        continue;
      }
      const State end = m.end();
      double proximity = 0.0;
      if (!check_path(m, end.p, first, proximity)) {
        ++st.rejected_collision;
        continue;
      }
      const double effort = control_effort(m);
      const double user = pulled ? user_alignment(m, r_.user_force_n, decay) : 0.0;
      const double g = parent.g + effort + c_.rho * m.duration_s + c_.rho_c * proximity + c_.rho_usr * user;
      const Eigen::Vector3i lattice = parent.lattice + steps_[i];
      const StateKey key = key_of(end, lattice);
      const auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(nodes_.size()));
      if (!inserted) {
        Node& existing = nodes_[it->second];
        if (existing.closed || existing.g <= g) continue;
      } else {
        nodes_.emplace_back();
      }
      Node& child = nodes_[it->second];
      child.state = end;
      child.depth = parent.depth + 1;
      child.lattice = lattice;
      child.g = g;
      child.effort = parent.effort + effort;
      child.proximity = parent.proximity + proximity;
      child.user = parent.user + user;
      child.parent = parent_index;
      child.input = static_cast<std::int32_t>(i);
      open_.push({g + heuristic(child.state), g, it->second});
    }
  }

  void finish(PlanResult& result, std::uint32_t goal_index) const {
    std::vector<Primitive> primitives;
    for (std::uint32_t i = goal_index; nodes_[i].input >= 0; i = nodes_[i].parent) {
      const Node& n = nodes_[i];
      primitives.push_back({nodes_[n.parent].state, inputs_[static_cast<std::size_t>(n.input)], c_.primitive_duration_s,
                            c_.control});
    }
    std::reverse(primitives.begin(), primitives.end());
    const Node& goal = nodes_[goal_index];
    result.status = PlanStatus::kOk;
    result.trajectory = Trajectory(std::move(primitives));
    PlanStats& st = result.stats;
    st.effort = goal.effort;
    st.duration_s = result.trajectory.duration_s();
    st.proximity = goal.proximity;
    st.user_alignment = goal.user;
    st.total_cost = goal.g;
  }

  /// A plan that reached the final goal within the tolerance goes on to the goal itself and
  /// stops there: two primitives of one duration T per axis (accelerate, then brake to rest
  /// at the goal), the shortest T of 0.5 dt, dt, ..., 4 dt that keeps the limits and the
  /// clearance. Without it a plan may end up to goal_tolerance_m short, the team settles
  /// there a little off, outside the loop's own tolerance of the goal, and every replan from a
  /// start within the tolerance returns an empty plan: the run stalls. Only under
  /// acceleration control and when the goal searched is the final goal (not a virtual goal on
  /// the horizon, nor one moved because it was unreachable); otherwise the plan is unchanged.
  void end_at_goal(PlanResult& result) const {
    if (c_.control != ControlOrder::kAcceleration || (goal_ - r_.final_goal).norm() > 1e-9) return;
    const bool empty = result.trajectory.empty();
    State from = empty ? r_.start : result.trajectory.at(result.trajectory.duration_s());
    from.a.setZero();
    if ((from.p - goal_).norm() < 1e-6 && from.v.norm() < 1e-6) return;
    for (int k = 1; k <= 8; ++k) {
      const double T = 0.5 * k * c_.primitive_duration_s;
      // Per axis: v1 = dp / T - v0 / 2 reaches the goal at rest after the second primitive.
      const Eigen::Vector3d v1 = (goal_ - from.p) / T - 0.5 * from.v;
      const Primitive first{from, (v1 - from.v) / T, T, ControlOrder::kAcceleration};
      const Primitive second{first.end(), -v1 / T, T, ControlOrder::kAcceleration};
      if (!is_feasible(first, c_.v_max_mps, c_.a_max_mps2) || !is_feasible(second, c_.v_max_mps, c_.a_max_mps2)) continue;
      double proximity = 0.0;
      if (!check_path(first, first.end().p, empty, proximity) || !check_path(second, goal_, false, proximity)) continue;
      std::vector<Primitive> primitives = result.trajectory.primitives();
      primitives.push_back(first);
      primitives.push_back(second);
      result.trajectory = Trajectory(std::move(primitives));
      PlanStats& st = result.stats;
      const double effort = control_effort(first) + control_effort(second);
      st.effort += effort;
      st.duration_s = result.trajectory.duration_s();
      st.proximity += proximity;
      st.total_cost += effort + c_.rho * 2.0 * T + c_.rho_c * proximity;
      return;
    }
  }

  /// The weights of eq. 2 for primitives leaving a state at `depth`, computed once per depth.
  const std::array<double, kAlignmentNodes>& decay_at(int depth) {
    while (static_cast<int>(decay_.size()) <= depth) {
      const double t_offset = static_cast<double>(decay_.size()) * c_.primitive_duration_s;
      decay_.push_back(alignment_weights(c_.primitive_duration_s, t_offset, c_.tau_s));
    }
    return decay_[static_cast<std::size_t>(depth)];
  }

  void note_closest(std::uint32_t index) {
    const Node& n = nodes_[index];
    const double d = (n.state.p - goal_).norm();
    if (n.input >= 0 && (d < closest_distance_ || (d == closest_distance_ && n.g < nodes_[closest_].g))) {
      closest_distance_ = d;
      closest_ = index;
    }
  }

  /// Ends the search without reaching the goal: the plan to the explored state nearest it,
  /// or no path when no primitive left the start.
  PlanResult& partial(PlanResult& result, std::string reason, Clock::time_point t0) const {
    if (closest_ == 0) {
      result.status = PlanStatus::kNoPath;
      result.reason = "no primitive from the start is free and within the limits";
    } else {
      finish(result, closest_);
      result.status = PlanStatus::kPartial;
      char tail[96];
      std::snprintf(tail, sizeof tail, "; the partial plan ends %.2f m from the virtual goal", closest_distance_);
      result.reason = std::move(reason) + tail;
    }
    result.stats.search_ms = ms_since(t0);
    return result;
  }

  const PlannerConfig& c_;
  const ProximityTable& proximity_;
  const PlanRequest& r_;
  const map::DistanceField& field_;
  Eigen::Vector3d goal_;
  std::vector<Eigen::Vector3i> steps_;
  std::vector<Eigen::Vector3d> inputs_;
  double half_voxel_ = 0.1;
  double sample_spacing_ = 0.1;
  double start_clearance_ = 0.0;
  double inv_position_quantum_ = 20.0;
  double inv_velocity_quantum_ = 1.0;
  std::vector<std::array<double, kAlignmentNodes>> decay_;
  const std::array<double, kAlignmentNodes> no_decay_{};
  std::uint32_t closest_ = 0;
  double closest_distance_ = std::numeric_limits<double>::infinity();
  std::vector<Node> nodes_;
  std::unordered_map<StateKey, std::uint32_t, StateKeyHash> index_;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open_;
};

bool finite(const State& s) { return s.p.allFinite() && s.v.allFinite() && s.a.allFinite(); }

}  // namespace

Planner::Planner(const PlannerConfig& config) : config_(valid_or_throw(config)), proximity_(config_) {}

std::pair<Eigen::Vector3d, Eigen::Vector3d> Planner::search_window(const Eigen::Vector3d& start_p) const {
  // Beyond the reach, only the robot radius and a voxel matter for collisions; J_c sees
  // obstacles up to this margin outside the reach.
  const double margin = config_.robot_radius_m + 2.0 * map::VoxelGrid{}.resolution_m;
  const double reach = config_.horizon_m + config_.goal_tolerance_m + margin;
  Eigen::Vector3d lo = start_p - Eigen::Vector3d::Constant(reach);
  Eigen::Vector3d hi = start_p + Eigen::Vector3d::Constant(reach);
  lo.z() = std::max(lo.z(), config_.z_min_m - margin);
  hi.z() = std::min(hi.z(), config_.z_max_m + margin);
  hi.z() = std::max(hi.z(), lo.z());
  return {lo, hi};
}

Eigen::Vector3d Planner::virtual_goal(const Eigen::Vector3d& start_p, const Eigen::Vector3d& final_goal) const {
  Eigen::Vector3d goal = final_goal;
  const Eigen::Vector3d delta = final_goal - start_p;
  const double distance = delta.norm();
  if (distance > config_.horizon_m) goal = start_p + delta * (config_.horizon_m / distance);
  goal.z() = std::clamp(goal.z(), config_.z_min_m, config_.z_max_m);
  return goal;
}

PlanResult Planner::plan(const PlanRequest& request, const map::OccupancyMap& map) const {
  if (!request.start.p.allFinite()) {
    PlanResult result;
    result.reason = "start position is not finite";
    return result;
  }
  const auto t0 = Clock::now();
  const auto [lo, hi] = search_window(request.start.p);
  const map::DistanceField field = map::DistanceField::build(
      map, lo, hi, config_.unknown_is_free ? map::DistanceField::Unknown::kFree : map::DistanceField::Unknown::kOccupied);
  const double field_ms = ms_since(t0);
  PlanResult result = plan(request, field);
  result.stats.field_ms = field_ms;
  return result;
}

PlanResult Planner::plan(const PlanRequest& request, const map::DistanceField& field) const {
  PlanResult result;
  if (!finite(request.start) || !request.final_goal.allFinite() || !request.user_force_n.allFinite()) {
    result.reason = "start state, final goal and user force must be finite";
    return result;
  }
  if (request.start.p.z() < config_.z_min_m || request.start.p.z() > config_.z_max_m) {
    result.reason = "start altitude is outside [z_min_m, z_max_m]";
    return result;
  }
  if (!field.contains(request.start.p)) {
    result.reason = "the distance field does not cover the start";
    return result;
  }
  const Eigen::Vector3d goal = virtual_goal(request.start.p, request.final_goal);
  result.virtual_goal = goal;

  const ReachableSpace reachable(field, request.start.p,
                                 {config_.robot_radius_m, config_.horizon_m + config_.goal_tolerance_m,
                                  config_.z_min_m, config_.z_max_m});
  Eigen::Vector3d goal_to_search = goal;
  double goal_moved = 0.0;
  if (!reachable.reachable_within(goal, config_.goal_tolerance_m)) {
    // Inside or behind an obstacle, or enclosed: aim for the nearest place the robot can get to.
    // The start's cell is always reached, so there is a nearest cell.
    const Eigen::Vector3d nearest = reachable.nearest_reachable(goal).value_or(request.start.p);
    goal_moved = (nearest - goal).norm();
    if ((nearest - request.start.p).norm() <= config_.goal_tolerance_m) {
      result.status = PlanStatus::kNoPath;
      result.reason = "no free space toward the goal is reachable from the start";
      result.stats.goal_moved_m = goal_moved;
      result.stats.reachable_cells = reachable.reached_cells();
      return result;
    }
    goal_to_search = nearest;
  }
  result = Search(config_, proximity_, request, field, goal_to_search).run();
  result.stats.goal_moved_m = goal_moved;
  result.stats.reachable_cells = reachable.reached_cells();
  return result;
}

}  // namespace flockxr::planner
