#include "map/map_actor.hpp"

#include "common/log/log.hpp"
#include "map/core/occupancy_map.hpp"
#include "protocol/codec.hpp"

#include <chrono>
#include <memory>
#include <vector>

namespace flockxr::actors {
namespace {

struct MapState {
  explicit MapState(const MapActorConfig& c) : config(c), map(c.map) {}
  MapActorConfig config;
  map::OccupancyMap map;
  std::uint64_t published_version = 0;
  std::vector<caf::actor> subscribers;
  std::size_t refused_clouds = 0;
};

std::chrono::milliseconds period(double s) { return std::chrono::milliseconds(static_cast<long>(s * 1000.0)); }

}  // namespace

caf::behavior map_actor(caf::event_based_actor* self, MapActorConfig config) {
  auto state = std::make_shared<MapState>(config);
  self->delayed_send(self, period(config.publish_period_s), tick_atom::value);
  // What changed since the last publication, to every subscriber (encoded once).
  auto publish = [=] {
    auto& s = *state;
    if (s.map.version() == s.published_version || s.subscribers.empty()) return;
    const auto delta = s.map.changes_since(s.published_version);
    const protocol::Frame frame =
        delta.snapshot_required
            ? protocol::encode_snapshot(s.map.version(), s.map.grid().resolution_m, s.map.occupied_voxels())
            : protocol::encode_delta(delta, s.map.grid().resolution_m);
    for (const auto& sub : s.subscribers) self->send(sub, frame_atom::value, frame);
    s.published_version = s.map.version();
  };
  return {
      [=](cloud_atom, const Cloud& cloud, const Eigen::Isometry3d& T_I_B) {
        if (!cloud) return;
        const auto report = state->map.insert_cloud(*cloud, T_I_B);
        if (!report.ok()) {
          ++state->refused_clouds;
          log::warn("map", "refused a cloud: " + report.error);
        }
      },
      [=](window_atom, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool unknown_free) -> Field {
        return std::make_shared<const map::DistanceField>(map::DistanceField::build(
            state->map, lo, hi, unknown_free ? map::DistanceField::Unknown::kFree : map::DistanceField::Unknown::kOccupied));
      },
      [=](voxels_atom, const Eigen::Vector3d& center, double radius) -> Voxels {
        return std::make_shared<const std::vector<Eigen::Vector3d>>(state->map.occupied_within(center, radius));
      },
      [=](subscribe_atom, const caf::actor& subscriber) { state->subscribers.push_back(subscriber); },
      [=](snapshot_atom) -> protocol::Frame {
        // Publish first: the snapshot is then at the published version, so the next delta
        // starts exactly where it ends (a snapshot between publications left the next delta
        // overlapping it: 88->90 after a snapshot at 89).
        publish();
        return protocol::encode_snapshot(state->map.version(), state->map.grid().resolution_m, state->map.occupied_voxels());
      },
      [=](tick_atom) {
        publish();
        self->delayed_send(self, period(state->config.publish_period_s), tick_atom::value);
      },
  };
}

}  // namespace flockxr::actors
