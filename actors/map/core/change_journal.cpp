#include "map/core/change_journal.hpp"

#include <algorithm>
#include <unordered_map>

namespace flockxr::map {

void ChangeJournal::record(std::uint64_t version, const VoxelKey& key, bool occupied_now) {
  entries_.push_back({version, key, occupied_now});
  if (entries_.size() > capacity_) trim();
}

void ChangeJournal::trim() {
  // Drop whole versions from the front until the journal fits again; a version that is
  // only partly retained could not answer a delta correctly.
  while (entries_.size() > capacity_ && !entries_.empty()) {
    const std::uint64_t dropped = entries_.front().version;
    while (!entries_.empty() && entries_.front().version == dropped) entries_.pop_front();
    oldest_answerable_ = dropped;
  }
}

void ChangeJournal::clear(std::uint64_t current_version) {
  entries_.clear();
  oldest_answerable_ = current_version;
}

MapDelta ChangeJournal::since(std::uint64_t from_version, std::uint64_t current_version) const {
  MapDelta delta;
  delta.from_version = from_version;
  delta.to_version = current_version;
  if (from_version < oldest_answerable_ || from_version > current_version) {
    delta.snapshot_required = true;
    return delta;
  }
  const auto first = std::upper_bound(entries_.begin(), entries_.end(), from_version,
                                      [](std::uint64_t v, const Entry& e) { return v < e.version; });
  struct Net {
    bool occupied_before;
    bool occupied_after;
  };
  std::unordered_map<VoxelKey, Net, VoxelKeyHash> net;
  net.reserve(static_cast<std::size_t>(std::distance(first, entries_.end())));
  for (auto it = first; it != entries_.end(); ++it) {
    auto [pos, inserted] = net.try_emplace(it->key, Net{!it->occupied_now, it->occupied_now});
    if (!inserted) pos->second.occupied_after = it->occupied_now;
  }
  for (const auto& [key, change] : net) {
    if (change.occupied_before == change.occupied_after) continue;
    (change.occupied_after ? delta.added : delta.removed).push_back(key);
  }
  return delta;
}

}  // namespace flockxr::map
