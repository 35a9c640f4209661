#include "team/core/control_loop.hpp"

namespace flockxr::team {

void VoxelList::occupied_within(const Eigen::Vector3d& center, double radius_m, std::vector<Eigen::Vector3d>& out) const {
  const double r2 = radius_m * radius_m;
  for (const auto& c : centers_)
    if ((c - center).squaredNorm() <= r2) out.push_back(c);
}

ControlLoop::ControlLoop(const ControlLoopConfig& config)
    : config_(config), admittance_(config.admittance), team_(config.team) {}

void ControlLoop::set_plan(const planner::Trajectory& plan, const Eigen::Vector3d& p_bar) {
  reference_.set_path(plan, p_bar);
  if (started_) admittance_.rebase(reference_.position());
}

void ControlLoop::clear_plan() {
  reference_.set_path(planner::Trajectory{}, admittance_.state().p_c);
  if (started_) admittance_.rebase(reference_.position());
}

Eigen::Vector3d ControlLoop::repulsion_at(const Eigen::Vector3d& p, const VoxelSource* voxels,
                                          const admittance::RepulsionConfig& law) {
  if (voxels == nullptr) return Eigen::Vector3d::Zero();
  scratch_.clear();
  voxels->occupied_within(p, law.horizon_m + law.voxel_size_m, scratch_);
  return admittance::repulsion_force(p, scratch_, law);
}

std::optional<NearestObstacle> ControlLoop::nearest_at(const Eigen::Vector3d& p, const VoxelSource* voxels) {
  const TeamConfig& t = config_.team;
  if (voxels == nullptr || !(t.obstacle_standoff_m > 0.0)) return std::nullopt;
  // Farther than a stop from full speed beyond the standoff, an obstacle cannot be reached.
  const double reach = t.obstacle_standoff_m + t.max_speed_mps * t.max_speed_mps / (2.0 * t.standoff_brake_mps2) + 0.1;
  const double voxel = config_.agent_repulsion.voxel_size_m;
  scratch_.clear();
  voxels->occupied_within(p, reach + voxel, scratch_);
  return nearest_obstacle(p, scratch_, voxel, config_.agent_repulsion.ground_height_m, reach);
}

ControlStep ControlLoop::step(std::span<const AgentState> agents, const std::optional<Marker>& marker,
                              const VoxelSource* voxels, double dt) {
  ControlStep out;
  if (agents.empty()) return out;
  for (const AgentState& a : agents) {
    out.p_bar += a.p;
    out.v_bar += a.v;
  }
  out.p_bar /= static_cast<double>(agents.size());
  out.v_bar /= static_cast<double>(agents.size());

  out.p_r = reference_.update(out.p_bar);
  if (!started_) {
    admittance_.reset(out.p_bar, out.p_r);
    team_.reset(agents);
    started_ = true;
  }
  const Eigen::Vector3d p_c = admittance_.state().p_c;
  out.repulsion_n = admittance::repulsion_across_plan(repulsion_at(p_c, voxels, config_.repulsion),
                                                      reference_.nearest_ahead(p_c), config_.plan_clearance_m);
  if (!marker) {
    holding_ = true;
    const auto& vac = admittance_.hold(dt);
    out.p_c = vac.p_c;
    out.v_c = vac.v_c;
  } else {
    if (holding_) {
      // Resume where the team was held: a team that braked past p_c moved p_r ahead of it.
      reference_.reanchor(p_c);
      out.p_r = reference_.position();
      admittance_.rebase(out.p_r);
      holding_ = false;
    }
    out.user_force_n = admittance::user_force(marker->p, marker->v, out.p_bar, out.v_bar, config_.user);
    const auto& vac = admittance_.step(out.p_r, reference_.direction(), out.user_force_n, out.repulsion_n, dt);
    out.p_c = vac.p_c;
    out.v_c = vac.v_c;
  }

  agent_repulsion_.resize(agents.size());
  nearest_.resize(agents.size());
  const auto previous = team_.commands();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    agent_repulsion_[i] = repulsion_at(agents[i].p, voxels, config_.agent_repulsion);
    // The standoff holds for the drone and for its command (the reference the law integrates):
    // the nearer of the two obstacles they see.
    nearest_[i] = nearest_at(agents[i].p, voxels);
    if (previous.size() == agents.size())
      if (auto o = nearest_at(previous[i].p, voxels); o && (!nearest_[i] || o->distance_m < nearest_[i]->distance_m))
        nearest_[i] = o;
  }
  out.commands = team_.step(agents, out.p_c, out.v_c, agent_repulsion_, dt, nearest_);
  return out;
}

}  // namespace flockxr::team
