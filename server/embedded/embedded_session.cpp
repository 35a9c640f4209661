#include "embedded/embedded_session.hpp"

#include "drone/sim_drone_actor.hpp"
#include "map/map_actor.hpp"
#include "planner/planner_actor.hpp"
#include "team/team_actor.hpp"

#include <memory>

namespace flockxr::server {

std::vector<caf::actor_addr> EmbeddedSession::all() const {
  std::vector<caf::actor_addr> out{session.address(), team.address(), map.address(), planner.address()};
  for (const auto& d : drones) out.push_back(d.address());
  return out;
}

EmbeddedSession spawn_embedded_session(caf::actor_system& system, const sim::Scenario& sc,
                                       actors::SessionConfig session_config, const RemoteDroneSpawner& remote) {
  EmbeddedSession s;
  s.map = actors::spawn_map(system, actors::MapActorConfig{sc.map, 0.2});
  s.planner = actors::spawn_planner(system, sc.planner, s.map);

  s.team = actors::spawn_team(system, sim::round_config(sc), s.planner, s.map);
  if (!session_config.goal) session_config.goal = sc.goal;
  s.session = actors::spawn_session(system, std::move(session_config), s.team, s.map);
  caf::anon_send(s.team, actors::subscribe_atom::value, actors::frame_sink_actor(s.session));
  caf::anon_send(s.map, actors::subscribe_atom::value, actors::frame_sink_actor(s.session));

  const auto world = std::make_shared<const sim::World>(sc.world);
  for (std::size_t i = 0; i < sc.drones.size(); ++i) {
    if (sc.drones[i].link != sim::DroneLink::kSim) {
      if (!remote) continue;
      if (auto actor = remote(i, sc.drones[i], s.team, s.map)) s.drones.push_back(std::move(actor));
      continue;
    }
    actors::SimDroneConfig d;
    d.index = i;
    d.id = sc.drones[i].id;
    d.start.p = sc.drones[i].position;
    d.start.yaw_rad = sc.drones[i].yaw_rad;
    d.dynamics = sc.dynamics;
    d.sensor = sc.sensor;
    d.rate_hz = sc.loop.control_rate_hz;
    d.world = world;
    d.seed = static_cast<unsigned>(i + 1);
    s.drones.push_back(actors::spawn_sim_drone(system, d, s.team, s.map));
  }
  return s;
}

void stop(const EmbeddedSession& s) {
  for (const auto& a : s.all()) caf::anon_send_exit(a, caf::exit_reason::user_shutdown);
}

}  // namespace flockxr::server
