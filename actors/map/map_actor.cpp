#include "map/map_actor.hpp"

#include "common/log/log.hpp"
#include "map/core/occupancy_map.hpp"
#include "protocol/codec.hpp"

#include <caf/actor_system.hpp>
#include <caf/stateful_actor.hpp>
#include <caf/typed_event_based_actor.hpp>

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

namespace flockxr::actors {
namespace {

/// (publish): time to publish what changed since the last publication (the actor's own timer).
using publish_atom = caf::atom_constant<caf::atom("mappublish")>;

/// The map actor as it is spawned: its interface and its own timer.
using map_impl = map_actor::extend<caf::reacts_to<publish_atom>>;

struct MapState {
  MapActorConfig config;
  std::optional<map::OccupancyMap> map;
  std::uint64_t published_version = 0;
  std::vector<frame_sink_actor> subscribers;
  std::size_t refused_clouds = 0;
};

std::chrono::milliseconds period(double s) { return std::chrono::milliseconds(static_cast<long>(s * 1000.0)); }

/// What changed since the last publication, to every subscriber (encoded once).
void publish(map_impl::stateful_pointer<MapState> self) {
  auto& s = self->state;
  if (s.map->version() == s.published_version || s.subscribers.empty()) return;
  const auto delta = s.map->changes_since(s.published_version);
  const WireFrame frame{delta.snapshot_required
                            ? protocol::encode_snapshot(s.map->version(), s.map->grid().resolution_m, s.map->occupied_voxels())
                            : protocol::encode_delta(delta, s.map->grid().resolution_m)};
  for (const auto& sub : s.subscribers) self->send(sub, broadcast_atom::value, frame);
  s.published_version = s.map->version();
}

map_impl::behavior_type map_impl_fn(map_impl::stateful_pointer<MapState> self, MapActorConfig config) {
  self->state.config = config;
  self->state.map.emplace(config.map);
  self->delayed_send(self, period(config.publish_period_s), publish_atom::value);
  return {
      [self](cloud_atom, const Cloud& cloud, const Eigen::Isometry3d& T_I_B) {
        if (!cloud) return;
        const auto report = self->state.map->insert_cloud(*cloud, T_I_B);
        if (!report.ok()) {
          ++self->state.refused_clouds;
          log::warn("map", "refused a cloud: " + report.error);
        }
      },
      [self](window_atom, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool unknown_free) -> Field {
        return std::make_shared<const map::DistanceField>(map::DistanceField::build(
            *self->state.map, lo, hi, unknown_free ? map::DistanceField::Unknown::kFree : map::DistanceField::Unknown::kOccupied));
      },
      [self](voxels_atom, const Eigen::Vector3d& center, double radius) -> Voxels {
        return std::make_shared<const std::vector<Eigen::Vector3d>>(self->state.map->occupied_within(center, radius));
      },
      [self](subscribe_atom, const frame_sink_actor& subscriber) { self->state.subscribers.push_back(subscriber); },
      [self](snapshot_atom) -> WireFrame {
        // Publish first: the snapshot is then at the published version, so the next delta
        // starts exactly where it ends (a snapshot between publications left the next delta
        // overlapping it: 88->90 after a snapshot at 89).
        publish(self);
        const auto& m = *self->state.map;
        return {protocol::encode_snapshot(m.version(), m.grid().resolution_m, m.occupied_voxels())};
      },
      [self](publish_atom) {
        publish(self);
        self->delayed_send(self, period(self->state.config.publish_period_s), publish_atom::value);
      },
  };
}

}  // namespace

map_actor spawn_map(caf::actor_system& system, MapActorConfig config) { return system.spawn(map_impl_fn, std::move(config)); }

}  // namespace flockxr::actors
