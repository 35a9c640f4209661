#include "member_machine.hpp"

#include "admittance/core/path_reference.hpp"
#include "sim/scenario/scenario_run.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <type_traits>
#include <utility>

namespace flockxr::client {

namespace {

/// printf into a string of any length.
[[gnu::format(printf, 1, 2)]] std::string formatted(const char* format, ...) {
  std::va_list args, size_args;
  va_start(args, format);
  va_copy(size_args, args);
  const int n = std::vsnprintf(nullptr, 0, format, size_args);
  va_end(size_args);
  std::string out(static_cast<std::size_t>(std::max(n, 0)), '\0');
  std::vsnprintf(out.data(), out.size() + 1, format, args);
  va_end(args);
  return out;
}

}  // namespace

std::optional<Eigen::Vector3d> plan_point(const std::vector<Eigen::Vector3d>& plan, const Eigen::Vector3d& p, double lead_m) {
  if (plan.empty()) return std::nullopt;
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < plan.size(); ++i)
    if ((plan[i] - p).squaredNorm() < (plan[nearest] - p).squaredNorm()) nearest = i;
  return admittance::point_ahead(plan.size() - nearest, [&](std::size_t i) { return plan[nearest + i]; }, plan[nearest], lead_m);
}

MemberMachine::MemberMachine(MemberPlan plan, const sim::Scenario* script, Clock::time_point start)
    : plan_(std::move(plan)), script_(script), start_(start), next_keep_alive_(start), next_status_(start) {
  if (script_) person_ = sim::scenario_operator(*script_);
}

Reaction MemberMachine::on_frame(const protocol::ServerFrame& frame) {
  ++counts_.frames;
  marker_moved_ = false;
  return std::visit(
      [&](const auto& m) -> Reaction {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, protocol::Welcome>) {
          return on_welcome(m);
        } else if constexpr (std::is_same_v<T, protocol::TeamState>) {
          return on_team_state(m);
        } else if constexpr (std::is_same_v<T, protocol::ControlStatus>) {
          return on_control_status(m);
        } else if constexpr (std::is_same_v<T, protocol::ProtocolError>) {
          return on_error(m);
        } else if constexpr (std::is_same_v<T, protocol::DroneReport>) {
          return {{}, {"drone report: " + m.drone_id + ": " + m.text}};
        } else if constexpr (std::is_same_v<T, protocol::OccupancySnapshot>) {
          counts_.voxels = m.voxels.size();
          return {};
        } else if constexpr (std::is_same_v<T, protocol::OccupancyDelta>) {
          counts_.voxels += m.added.size();
          counts_.voxels -= std::min(counts_.voxels, m.removed.size());
          return {};
        } else if constexpr (std::is_same_v<T, protocol::PlanPath>) {
          plan_points_ = m.points;
          return {};
        } else {
          return {};  // goals, pongs, members and replay status: nothing to do
        }
      },
      frame);
}

void MemberMachine::on_bad_frame() {
  ++counts_.frames;
  ++counts_.bad_frames;
  marker_moved_ = false;
}

Reaction MemberMachine::on_welcome(const protocol::Welcome& w) {
  joined_ = true;
  member_ = w.member_id;
  Reaction r;
  r.lines.push_back("joined session '" + plan_.hello.session + "' as " + plan_.role_name + " (member " +
                    std::to_string(member_) + ")");
  if (plan_.take_control) r.send.emplace_back(protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0});
  for (const auto& a : plan_.drone_actions) r.send.emplace_back(a);
  return r;
}

Reaction MemberMachine::on_team_state(const protocol::TeamState& t) {
  ++counts_.team_states;
  bar_ = t.barycenter;
  const double dt = last_team_t_ < 0 ? 0.05 : std::max(1e-3, t.time_s - last_team_t_);
  last_team_t_ = t.time_s;
  Reaction r;
  if (person_ && holding_) {
    marker_ = person_->update(dt, bar_, plan_point(plan_points_, bar_, person_->current_lead_m()));
    marker_moved_ = true;
    r.send.emplace_back(protocol::UserTarget{epoch_, marker_, person_->velocity()});
    reached_ = (bar_ - script_->goal).norm() <= script_->loop.goal_tolerance_m;
  }
  return r;
}

Reaction MemberMachine::on_control_status(const protocol::ControlStatus& s) {
  const auto& lease = s.lease;
  holding_ = lease.holder && *lease.holder == member_;
  if (holding_) epoch_ = lease.epoch;
  const std::string line = "control: " + (lease.holder ? "held by " + s.holder_name : std::string("free")) + " (epoch " +
                           std::to_string(lease.epoch) + ")" + (lease.takeover_requester ? ", takeover requested" : "");
  Reaction r;
  if (!plan_.quiet && line != last_control_) r.lines.push_back(line);  // the 1 Hz repeats are not news
  last_control_ = line;
  return r;
}

Reaction MemberMachine::on_error(const protocol::ProtocolError& e) {
  ++counts_.errors;
  // Before the Welcome the member has sent only its hello: these two refuse it.
  if (!joined_ && (e.code == protocol::ErrorCode::kUnauthorized || e.code == protocol::ErrorCode::kVersionMismatch))
    refusal_ = e;
  return {{}, {"error " + protocol::error_code_name(e.code) + ": " + e.reason}};
}

Reaction MemberMachine::on_time(Clock::time_point now) {
  Reaction r;
  if (holding_ && now >= next_keep_alive_) {
    r.send.emplace_back(protocol::TakeControl{protocol::ControlAction::kKeepAlive, epoch_, 0});
    next_keep_alive_ = now + kKeepAlivePeriod;
  }
  if (!plan_.quiet && now >= next_status_) {
    r.lines.push_back(formatted("t=%5.1f s  barycentre (%.2f, %.2f, %.2f)  map %zu voxels  plan %zu points%s",
                                std::chrono::duration<double>(now - start_).count(), bar_.x(), bar_.y(), bar_.z(),
                                counts_.voxels, plan_points_.size(), holding_ ? "  [in control]" : ""));
    next_status_ = now + kStatusPeriod;
  }
  return r;
}

void MemberMachine::on_connection_lost() {
  joined_ = false;
  holding_ = false;
}

Reaction MemberMachine::on_leave() const {
  Reaction r;
  if (holding_) r.send.emplace_back(protocol::TakeControl{protocol::ControlAction::kRelease, epoch_, 0});
  return r;
}

std::string MemberMachine::summary(std::size_t reconnections, bool closed) const {
  const char* end = reached_  ? "reached the goal"
                    : refusal_ ? "refused by the server"
                    : closed   ? "the server closed the connection"
                               : "time is up";
  return formatted("summary: %zu frames (%zu failed verification), %zu team states, %zu errors, %zu reconnections, map "
                   "%zu voxels, %s",
                   counts_.frames, counts_.bad_frames, counts_.team_states, counts_.errors, reconnections, counts_.voxels, end);
}

}  // namespace flockxr::client
