#include "map/core/change_journal.hpp"

#include <doctest/doctest.h>

using flockxr::map::ChangeJournal;
using flockxr::map::VoxelKey;

TEST_CASE("a delta collapses repeated flips to the net change") {
  ChangeJournal journal(100);
  const VoxelKey a{1, 2, 3}, b{4, 5, 6}, c{7, 8, 9};
  journal.record(1, a, true);
  journal.record(1, b, true);
  journal.record(2, a, false);  // a appeared and vanished again
  journal.record(2, c, true);
  journal.record(3, b, false);

  const auto all = journal.since(0, 3);
  CHECK_FALSE(all.snapshot_required);
  REQUIRE(all.added.size() == 1);
  CHECK(all.added[0] == c);
  CHECK(all.removed.empty());  // b was not there at version 0 either

  const auto from1 = journal.since(1, 3);
  REQUIRE(from1.added.size() == 1);
  CHECK(from1.added[0] == c);
  REQUIRE(from1.removed.size() == 2);  // a and b were occupied at version 1

  const auto none = journal.since(3, 3);
  CHECK(none.added.empty());
  CHECK(none.removed.empty());
  CHECK(journal.since(4, 3).snapshot_required);  // a version from the future
}

TEST_CASE("a journal over capacity drops whole old versions and asks for a snapshot") {
  ChangeJournal journal(4);
  for (std::uint16_t v = 1; v <= 4; ++v) {
    journal.record(v, VoxelKey{v, 0, 0}, true);
    journal.record(v, VoxelKey{v, 1, 0}, true);
  }
  CHECK(journal.size() <= 4);
  CHECK(journal.oldest_answerable_version() == 2);
  CHECK(journal.since(1, 4).snapshot_required);
  const auto recent = journal.since(2, 4);
  CHECK_FALSE(recent.snapshot_required);
  CHECK(recent.added.size() == 4);  // versions 3 and 4, two voxels each
}
