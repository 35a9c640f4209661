// The sample selection of `flockxr-experiment --from-recording`: which recorded team states are
// the run's samples (as flockxr-client --metrics takes them) and which marker each carries.
#include "sample_selection.hpp"

#include <doctest/doctest.h>

using namespace flockxr;
using experiment::RecordedEvent;
using experiment::RecordedUserTarget;
using Eigen::Vector3d;

namespace {

const Vector3d kGoal(4, 0, 1);
constexpr double kTolerance = 0.5;

/// A team state at team time `t` [s], its barycentre at x [m] with two drones around it.
protocol::TeamState team_at(double t, double x) {
  protocol::TeamState s;
  s.time_s = t;
  s.barycenter = Vector3d(x, 0, 1);
  s.migration_point = Vector3d(x + 0.3, 0, 1);
  s.user_force_n = Vector3d(3, 4, 0);  // |F_usr| 5 N
  s.drones = {{"d0", Vector3d(x, 0.5, 1), Vector3d::Zero(), 0.0, false}, {"d1", Vector3d(x, -0.5, 1), Vector3d::Zero(), 0.0, false}};
  return s;
}

protocol::ControlStatus held_by(std::optional<std::uint64_t> holder) {
  protocol::ControlStatus c;
  c.lease.holder = holder;
  c.lease.epoch = holder ? 1 : 0;
  return c;
}

std::vector<double> times(const std::vector<experiment::WireSample>& samples) {
  std::vector<double> out;
  for (const auto& s : samples) out.push_back(s.time_s);
  return out;
}

}  // namespace

TEST_CASE("the samples are the team states while control is held, up to and including the first at the goal") {
  const std::vector<RecordedEvent> events = {
      team_at(0.0, 0.0),                 // nobody holds control yet
      held_by(std::nullopt), team_at(0.1, 0.0),
      held_by(7),            team_at(0.2, 0.0), team_at(0.3, 1.0),
      held_by(7),            team_at(0.4, 2.0),  // the 1 Hz repeat changes nothing
      team_at(0.5, 3.5),                         // 0.5 m from the goal, within (as the client): the last sample
      team_at(0.6, 4.0),        held_by(7), team_at(0.7, 4.0)};
  experiment::SampleSelector selector(kGoal, kTolerance);
  std::vector<experiment::WireSample> taken;
  for (const auto& e : events)
    if (auto s = selector.feed(e)) taken.push_back(*s);
  CHECK(times(taken) == std::vector<double>{0.2, 0.3, 0.4, 0.5});
  CHECK(selector.reached_goal());
  CHECK(selector.team_states() == 8);
  CHECK(selector.held_team_states() == 4);
  CHECK(selector.control_ever_held());
  // What RunRecorder::add takes, from the team state as decoded.
  const auto& s = taken[1];
  CHECK(s.p_bar == Vector3d(1, 0, 1));
  CHECK(s.p_c == Vector3d(1.3, 0, 1));
  CHECK(s.user_force_n == doctest::Approx(5.0));
  REQUIRE(s.drones.size() == 2);
  CHECK(s.drones[1] == Vector3d(1, -0.5, 1));
  CHECK(s.holder == 7);
  CHECK(experiment::select_samples(events, kGoal, kTolerance).size() == 4);
}

TEST_CASE("team states while control is free are skipped, and taking control again resumes the run") {
  const std::vector<RecordedEvent> events = {held_by(3), team_at(1.0, 0.0), team_at(1.1, 0.1), held_by(std::nullopt),
                                             team_at(1.2, 0.2), team_at(1.3, 0.3), held_by(4), team_at(1.4, 0.4)};
  const auto taken = experiment::select_samples(events, kGoal, kTolerance);
  CHECK(times(taken) == std::vector<double>{1.0, 1.1, 1.4});
  CHECK(taken.back().holder == 4);
}

TEST_CASE("a recording where nobody took control gives no sample") {
  experiment::SampleSelector selector(kGoal, kTolerance);
  for (const RecordedEvent& e : std::vector<RecordedEvent>{team_at(0, 0), held_by(std::nullopt), team_at(0.1, 4.0)})
    CHECK_FALSE(selector.feed(e).has_value());
  CHECK(selector.team_states() == 2);
  CHECK(selector.held_team_states() == 0);
  CHECK_FALSE(selector.control_ever_held());
  CHECK_FALSE(selector.reached_goal());  // the barycentre passed the goal, but not under control
}

TEST_CASE("the marker is the holder's last accepted user_target before the team state, else the barycentre") {
  const std::vector<RecordedEvent> events = {
      held_by(7),
      team_at(0.0, 0.0),                                   // no user_target yet: the barycentre
      RecordedUserTarget{7, true, Vector3d(1, 0, 1)},   //
      team_at(0.1, 0.1),                                   // (1, 0, 1)
      RecordedUserTarget{7, false, Vector3d(9, 9, 9)},  // refused: not the marker
      RecordedUserTarget{8, true, Vector3d(8, 8, 8)},   // another member's
      team_at(0.2, 0.2),                                   // still (1, 0, 1)
      RecordedUserTarget{7, true, Vector3d(1.5, 0, 1)}, RecordedUserTarget{7, true, Vector3d(2, 0, 1)},
      team_at(0.3, 0.3),                                   // the last one: (2, 0, 1)
      held_by(8),
      team_at(0.4, 0.4)};                                  // member 8 holds: its own last one
  const auto taken = experiment::select_samples(events, kGoal, kTolerance);
  REQUIRE(taken.size() == 5);
  CHECK(taken[0].marker == Vector3d(0, 0, 1));
  CHECK(taken[1].marker == Vector3d(1, 0, 1));
  CHECK(taken[2].marker == Vector3d(1, 0, 1));
  CHECK(taken[3].marker == Vector3d(2, 0, 1));
  CHECK(taken[4].marker == Vector3d(8, 8, 8));
}

TEST_CASE("a held team state without drones is no sample, but one at the goal still ends the run (as the client)") {
  auto empty_at_goal = team_at(0.2, 4.0);
  empty_at_goal.drones.clear();
  const std::vector<RecordedEvent> events = {held_by(1), team_at(0.1, 3.0), empty_at_goal, team_at(0.3, 4.0)};
  experiment::SampleSelector selector(kGoal, kTolerance);
  std::vector<experiment::WireSample> taken;
  for (const auto& e : events)
    if (auto s = selector.feed(e)) taken.push_back(*s);
  CHECK(times(taken) == std::vector<double>{0.1});
  CHECK(selector.reached_goal());
}
