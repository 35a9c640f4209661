// The whole actor pipeline under CAF's real scheduler: a member joins the embedded paper
// session as operator, takes control and holds the marker ahead of the team; the team must
// move toward it while the map fills. Bounded in time; the actors are stopped at the end.
#define CAF_SUITE embedded_session
#include "common/message_types.hpp"
#include "embedded/embedded_session.hpp"

#include <caf/test/unit_test_impl.hpp>

#include "flockxr_generated.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

using namespace flockxr;
namespace fb = flockxr::wire;

namespace {

struct Observed {
  std::mutex mutex;
  std::uint64_t epoch = 0;
  bool holder = false;
  Eigen::Vector3d barycenter = Eigen::Vector3d::Zero();
  std::size_t team_states = 0, plans = 0, map_frames = 0;
};

actors::member_actor::behavior_type observer(std::shared_ptr<Observed> seen) {
  return {[=](actors::deliver_atom, const actors::WireFrame& frame) {
    const auto* e = fb::GetEnvelope(frame.bytes->data());
    std::lock_guard<std::mutex> lock(seen->mutex);
    switch (e->message_type()) {
      case fb::Message::ControlStatus:
        seen->epoch = e->message_as_ControlStatus()->epoch();
        seen->holder = e->message_as_ControlStatus()->has_holder();
        break;
      case fb::Message::TeamState: {
        const auto* b = e->message_as_TeamState()->barycenter();
        seen->barycenter = Eigen::Vector3d(b->x(), b->y(), b->z());
        ++seen->team_states;
        break;
      }
      case fb::Message::PlanPath: ++seen->plans; break;
      case fb::Message::OccupancySnapshot:
      case fb::Message::OccupancyDelta: ++seen->map_frames; break;
      default: break;
    }
  }};
}

}  // namespace

CAF_TEST(an operator drags the embedded team toward the goal) {
  actors::ActorSystemConfig cfg;
  caf::actor_system system{cfg};
  const auto loaded = sim::load_scenario(FLOCKXR_SOURCE_DIR "/deploy/scenarios/paper.yaml");
  CAF_REQUIRE(loaded.ok());
  actors::SessionConfig session_config;
  session_config.name = "paper";
  const auto s = server::spawn_embedded_session(system, *loaded, session_config);

  auto seen = std::make_shared<Observed>();
  const auto member = system.spawn(observer, seen);
  caf::scoped_actor self{system};
  protocol::Hello hello;
  hello.session = "paper";
  hello.role = session::Role::kOperator;
  session::MemberId id = 0;
  self->request(s.session, std::chrono::seconds(5), actors::join_atom::value, member, hello)
      .receive([&](session::MemberId m) { id = m; }, [&](caf::error& e) { CAF_FAIL(system.render(e)); });
  CAF_REQUIRE_NOT_EQUAL(id, 0u);
  self->send(s.session, id, protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0});

  const auto start = std::chrono::steady_clock::now();
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  bool have_first = false;
  double progress = 0.0;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(12) && progress < 1.5) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::uint64_t epoch;
    Eigen::Vector3d bar;
    {
      std::lock_guard<std::mutex> lock(seen->mutex);
      epoch = seen->epoch;
      bar = seen->barycenter;
      if (!have_first && seen->team_states > 0) first = bar, have_first = true;
    }
    if (!have_first) continue;
    progress = bar.x() - first.x();
    self->send(s.session, id, protocol::TakeControl{protocol::ControlAction::kKeepAlive, epoch, 0});
    const Eigen::Vector3d marker = bar + Eigen::Vector3d(1.0, 0.0, 0.0);
    self->send(s.session, id, protocol::UserTarget{epoch, marker, Eigen::Vector3d(0.3, 0, 0)});
  }
  {
    std::lock_guard<std::mutex> lock(seen->mutex);
    CAF_CHECK(seen->holder);
    CAF_CHECK_GREATER(seen->team_states, 10u);
    CAF_CHECK_GREATER(seen->plans, 0u);
    CAF_CHECK_GREATER(seen->map_frames, 0u);
  }
  CAF_CHECK_GREATER(progress, 1.0);  // the team followed the pull
  server::stop(s);
  caf::anon_send_exit(member, caf::exit_reason::user_shutdown);
}
