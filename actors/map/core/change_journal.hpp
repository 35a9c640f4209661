#pragma once

#include "map/core/voxel_key.hpp"

#include <cstdint>
#include <deque>
#include <vector>

namespace flockxr::map {

/// The occupied voxels that appeared and disappeared between two map versions.
struct MapDelta {
  std::uint64_t from_version = 0;
  std::uint64_t to_version = 0;
  /// True when `from_version` is older than the journal holds: the caller needs a snapshot.
  bool snapshot_required = false;
  std::vector<VoxelKey> added;
  std::vector<VoxelKey> removed;
};

/// A bounded log of occupancy flips, one entry per voxel whose occupied state changed in a
/// version. Deltas between any retained version and now collapse repeated flips to the net
/// change, so a voxel that appears and vanishes again is in neither list.
class ChangeJournal {
 public:
  /// `capacity`: entries kept; the oldest versions are dropped whole beyond it.
  explicit ChangeJournal(std::size_t capacity) : capacity_(capacity) {}

  /// Records that `key` became occupied (true) or stopped being occupied (false) in
  /// `version`. Versions must not decrease.
  void record(std::uint64_t version, const VoxelKey& key, bool occupied_now);

  /// Net change from `from_version` to `current_version`.
  MapDelta since(std::uint64_t from_version, std::uint64_t current_version) const;

  /// The oldest version from which a delta can still be computed.
  std::uint64_t oldest_answerable_version() const { return oldest_answerable_; }

  std::size_t size() const { return entries_.size(); }
  void clear(std::uint64_t current_version);

 private:
  struct Entry {
    std::uint64_t version;
    VoxelKey key;
    bool occupied_now;
  };
  void trim();

  std::size_t capacity_;
  std::deque<Entry> entries_;
  std::uint64_t oldest_answerable_ = 0;
};

}  // namespace flockxr::map
