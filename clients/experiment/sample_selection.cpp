#include "sample_selection.hpp"

#include <type_traits>

namespace flockxr::experiment {

SampleSelector::SampleSelector(const Eigen::Vector3d& goal, double goal_tolerance_m)
    : goal_(goal), tolerance_m_(goal_tolerance_m) {}

std::optional<WireSample> SampleSelector::feed(const RecordedEvent& event) {
  return std::visit(
      [&](const auto& m) -> std::optional<WireSample> {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, protocol::ControlStatus>) {
          // As the client: control is held from the status that names a holder until one that names none.
          holder_ = m.lease.holder;
          ever_held_ = ever_held_ || holder_.has_value();
          return std::nullopt;
        } else if constexpr (std::is_same_v<T, RecordedUserTarget>) {
          if (m.accepted) markers_[m.member_id] = m.position;
          return std::nullopt;
        } else {
          ++team_states_;
          if (!holder_ || reached_) return std::nullopt;
          ++held_team_states_;
          // The client checks the goal on every held team state, then adds it if it has drones.
          reached_ = (m.barycenter - goal_).norm() <= tolerance_m_;
          if (m.drones.empty()) return std::nullopt;
          WireSample s;
          s.time_s = m.time_s;
          s.drones.reserve(m.drones.size());
          for (const auto& d : m.drones) s.drones.push_back(d.position);
          s.p_bar = m.barycenter;
          s.p_c = m.migration_point;
          const auto marker = markers_.find(*holder_);
          s.marker = marker == markers_.end() ? m.barycenter : marker->second;
          s.user_force_n = m.user_force_n.norm();
          s.holder = *holder_;
          return s;
        }
      },
      event);
}

std::vector<WireSample> select_samples(const std::vector<RecordedEvent>& events, const Eigen::Vector3d& goal,
                                       double goal_tolerance_m) {
  SampleSelector selector(goal, goal_tolerance_m);
  std::vector<WireSample> out;
  for (const auto& e : events)
    if (auto s = selector.feed(e)) out.push_back(std::move(*s));
  return out;
}

}  // namespace flockxr::experiment
