#pragma once

// Recovery of a torn or unindexed MCAP file (a recorder killed with -9, a disk that filled up,
// another writer's unindexed output): its data section is read record by record and every whole
// record up to the first truncated or corrupt one is rewritten into a new file, which is then
// closed as an indexed MCAP (message indexes, summary, footer) that Reader::open() accepts.

#include "common/core/result.hpp"

#include <cstdint>
#include <string>

namespace flockxr::mcap {

/// What recover() kept and dropped.
struct RecoverReport {
  std::uint64_t messages = 0;     ///< messages kept (in chunks or loose)
  std::uint64_t chunks = 0;       ///< chunks in the output file
  std::uint64_t schemas = 0;      ///< schemas kept
  std::uint64_t channels = 0;     ///< channels kept
  std::uint64_t attachments = 0;  ///< attachments kept
  std::uint64_t metadata = 0;     ///< metadata records kept
  std::uint64_t bytes_read = 0;   ///< bytes of the input up to the end of the last whole record used [bytes]
  std::uint64_t bytes_dropped = 0;  ///< bytes of the input's data section from the first truncated or
                                    ///< corrupt record to the end of the file; 0 when it was whole [bytes]
  bool data_end_found = false;    ///< the input's data section was whole (it reached Data End or a Footer)
  std::string stop_reason;        ///< why reading stopped early ("" when the data section was whole)
  std::uint64_t output_bytes = 0; ///< size of the output file [bytes]
};

/// Rewrites `in_path` (a torn or unindexed MCAP file, e.g. after kill -9) as a complete indexed
/// MCAP at `out_path` (created or truncated; it must not be `in_path`): the Header, then every
/// complete record of the data section up to the first truncated or corrupt one (chunks checked
/// by CRC, decompressed to rebuild their message indexes but copied as they are; loose messages
/// gathered into zstd chunks; old indexes and summaries dropped), then a new summary and footer.
/// Error when `in_path` does not start with the magic and a whole Header, or on an I/O error.
Result<RecoverReport> recover(const std::string& in_path, const std::string& out_path);

}  // namespace flockxr::mcap
