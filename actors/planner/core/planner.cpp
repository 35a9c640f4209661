#include "planner/core/planner.hpp"

#include "map/core/occupancy_map.hpp"
#include "planner/core/cost_terms.hpp"
#include "planner/core/heuristic.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <unordered_map>

namespace flockxr::planner {

std::string validate(const PlannerConfig& c) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!positive(c.horizon_m)) return "horizon_m must be > 0";
  if (!positive(c.primitive_duration_s)) return "primitive_duration_s must be > 0";
  if (c.input_levels < 3 || c.input_levels % 2 == 0 || c.input_levels > 9) return "input_levels must be odd, 3..9";
  if (!positive(c.v_max_mps) || !positive(c.a_max_mps2) || !positive(c.j_max_mps3))
    return "v_max_mps, a_max_mps2 and j_max_mps3 must be > 0";
  if (!non_negative(c.rho) || !non_negative(c.rho_c) || !non_negative(c.rho_usr))
    return "rho, rho_c and rho_usr must be >= 0";
  if (!positive(c.tau_s)) return "tau_s must be > 0";
  if (!positive(c.goal_tolerance_m)) return "goal_tolerance_m must be > 0";
  if (!non_negative(c.robot_radius_m)) return "robot_radius_m must be >= 0";
  if (!non_negative(c.proximity_force_n) || !non_negative(c.proximity_decay_per_m) || !positive(c.proximity_range_m))
    return "proximity_force_n and proximity_decay_per_m must be >= 0, proximity_range_m > 0";
  if (!std::isfinite(c.z_min_m) || !std::isfinite(c.z_max_m) || !(c.z_min_m < c.z_max_m))
    return "z_min_m must be below z_max_m";
  if (c.max_expansions == 0 || !positive(c.max_time_ms)) return "max_expansions and max_time_ms must be > 0";
  return {};
}

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kInvalidRequest: return "invalid_request";
    case PlanStatus::kGoalBlocked: return "goal_blocked";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kExpansionBudget: return "expansion_budget";
    case PlanStatus::kTimeBudget: return "time_budget";
  }
  return "unknown";
}

namespace {

const PlannerConfig& checked(const PlannerConfig& c) {
  if (const std::string why = validate(c); !why.empty()) throw std::invalid_argument(why);
  return c;
}

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Exact lattice coordinates of a state relative to the start (see Planner's doc).
struct LatticeKey {
  std::int32_t depth = 0;
  std::array<std::int32_t, 9> c{};  // position, velocity, acceleration indices per axis
  friend bool operator==(const LatticeKey&, const LatticeKey&) = default;
};

struct LatticeKeyHash {
  std::size_t operator()(const LatticeKey& k) const noexcept {
    std::uint64_t h = 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(k.depth);
    for (std::int32_t v : k.c) {
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h * 0xBF58476D1CE4E5B9ull);
  }
};

struct Node {
  State state;
  LatticeKey key;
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
  Search(const PlannerConfig& c, const PlanRequest& r, const map::DistanceField& field, Eigen::Vector3d goal)
      : c_(c), r_(r), field_(field), goal_(std::move(goal)) {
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
  }

  PlanResult run() {
    PlanResult result;
    result.virtual_goal = goal_;
    const auto t0 = Clock::now();
    Node start;
    start.state = r_.start;
    if (c_.control == ControlOrder::kAcceleration) start.state.a.setZero();
    start_clearance_ = clearance(r_.start.p);
    result.stats.start_in_collision = start_clearance_ < c_.robot_radius_m;
    nodes_.reserve(4096);
    nodes_.push_back(start);
    index_.reserve(8192);
    index_.emplace(start.key, 0);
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
        st.search_ms = ms_since(t0);
        return result;
      }
      if (st.expansions >= c_.max_expansions) {
        return fail(result, PlanStatus::kExpansionBudget,
                    "no plan within " + std::to_string(c_.max_expansions) + " expansions", t0);
      }
      if ((st.expansions & 31u) == 0 && ms_since(t0) > c_.max_time_ms) {
        return fail(result, PlanStatus::kTimeBudget, "no plan within " + std::to_string(c_.max_time_ms) + " ms", t0);
      }
      ++st.expansions;
      expand(top.node, st);
    }
    return fail(result, PlanStatus::kNoPath, "every reachable state within the horizon was explored", t0);
  }

 private:
  double clearance(const Eigen::Vector3d& p) const { return field_.distance_at(p) - half_voxel_; }

  double heuristic(const State& s) const {
    const double t = min_time_to_goal(s.p, s.v, goal_, c_.goal_tolerance_m, c_.v_max_mps, c_.a_max_mps2);
    const double dt = c_.primitive_duration_s;
    return c_.rho * dt * std::ceil(t / dt - 1e-9);
  }

  LatticeKey child_key(const LatticeKey& k, const Eigen::Vector3i& m) const {
    LatticeKey out;
    out.depth = k.depth + 1;
    for (int a = 0; a < 3; ++a) {
      const std::int32_t np = k.c[a], nv = k.c[3 + a], na = k.c[6 + a];
      if (c_.control == ControlOrder::kAcceleration) {
        out.c[a] = np + 2 * nv + m[a];
        out.c[3 + a] = nv + m[a];
      } else {
        out.c[a] = np + 3 * nv + 3 * na + m[a];
        out.c[3 + a] = nv + 2 * na + m[a];
        out.c[6 + a] = na + m[a];
      }
    }
    return out;
  }

  /// Samples the primitive; false when it leaves the band, the horizon or the field, or
  /// comes closer to an obstacle than the robot radius. Accumulates J_c into `proximity`.
  bool check_path(const Primitive& m, bool first, double& proximity) const {
    const AxisPeaks peaks = axis_peaks(m);
    const double length_bound = peaks.speed.norm() * m.duration_s;
    const int n = std::max(2, static_cast<int>(std::ceil(length_bound / sample_spacing_)));
    const double step = m.duration_s / n;
    const double reach = c_.horizon_m + c_.goal_tolerance_m + 1e-9;
    for (int i = 1; i <= n; ++i) {
      const Eigen::Vector3d p = m.at(i * step).p;
      if (p.z() < c_.z_min_m || p.z() > c_.z_max_m) return false;
      if ((p - r_.start.p).squaredNorm() > reach * reach) return false;
      if (!field_.contains(p)) return false;
      const double d = clearance(p);
      // From a start inside the radius, the first primitive may only move away.
      if (d < c_.robot_radius_m && !(first && d >= start_clearance_ - 1e-9)) return false;
      proximity += proximity_density(d, c_) * step;
    }
    return true;
  }

  void expand(std::uint32_t parent_index, PlanStats& st) {
    const Node parent = nodes_[parent_index];  // copy: nodes_ may reallocate below
    const double t_offset = parent.key.depth * c_.primitive_duration_s;
    const bool first = parent.key.depth == 0;
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      ++st.generated;
      Primitive m{parent.state, inputs_[i], c_.primitive_duration_s, c_.control};
      if (!is_feasible(m, c_.v_max_mps, c_.a_max_mps2)) {
        ++st.rejected_limits;
        continue;
      }
      double proximity = 0.0;
      if (!check_path(m, first, proximity)) {
        ++st.rejected_collision;
        continue;
      }
      const double effort = control_effort(m);
      const double user = c_.rho_usr > 0.0 ? user_alignment(m, t_offset, r_.user_force_n, c_.tau_s) : 0.0;
      const double g = parent.g + effort + c_.rho * m.duration_s + c_.rho_c * proximity + c_.rho_usr * user;
      const LatticeKey key = child_key(parent.key, steps_[i]);
      const auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(nodes_.size()));
      if (!inserted) {
        Node& existing = nodes_[it->second];
        if (existing.closed || existing.g <= g) continue;
      } else {
        nodes_.emplace_back();
      }
      Node& child = nodes_[it->second];
      child.state = m.end();
      child.key = key;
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

  PlanResult& fail(PlanResult& result, PlanStatus status, std::string reason, Clock::time_point t0) const {
    result.status = status;
    result.reason = std::move(reason);
    result.stats.search_ms = ms_since(t0);
    return result;
  }

  const PlannerConfig& c_;
  const PlanRequest& r_;
  const map::DistanceField& field_;
  Eigen::Vector3d goal_;
  std::vector<Eigen::Vector3i> steps_;
  std::vector<Eigen::Vector3d> inputs_;
  double half_voxel_ = 0.1;
  double sample_spacing_ = 0.1;
  double start_clearance_ = 0.0;
  std::vector<Node> nodes_;
  std::unordered_map<LatticeKey, std::uint32_t, LatticeKeyHash> index_;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open_;
};

bool finite(const State& s) { return s.p.allFinite() && s.v.allFinite() && s.a.allFinite(); }

}  // namespace

Planner::Planner(const PlannerConfig& config) : config_(checked(config)) {}

std::pair<Eigen::Vector3d, Eigen::Vector3d> Planner::search_window(const Eigen::Vector3d& start_p) const {
  const double margin = config_.robot_radius_m + 0.5;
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

  // Is any voxel centre within the tolerance of the virtual goal clear for the robot?
  const double res = field.resolution_m();
  const int cells = static_cast<int>(std::ceil(config_.goal_tolerance_m / res));
  bool goal_reachable = false;
  for (int z = -cells; z <= cells && !goal_reachable; ++z)
    for (int y = -cells; y <= cells && !goal_reachable; ++y)
      for (int x = -cells; x <= cells && !goal_reachable; ++x) {
        const Eigen::Vector3d q = goal + Eigen::Vector3d(x, y, z) * res;
        if ((q - goal).norm() > config_.goal_tolerance_m || q.z() < config_.z_min_m || q.z() > config_.z_max_m) continue;
        if (field.contains(q) && field.distance_at(q) - 0.5 * res >= config_.robot_radius_m) goal_reachable = true;
      }
  if (!goal_reachable) {
    result.status = PlanStatus::kGoalBlocked;
    result.reason = "no free space for the robot within the goal tolerance of the virtual goal";
    return result;
  }
  return Search(config_, request, field, goal).run();
}

}  // namespace flockxr::planner
