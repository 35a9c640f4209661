#pragma once

// Chunk compression: zstd (libzstd) and the LZ4 frame format (liblz4's lz4frame, as the MCAP
// reference libraries use), or none. Decompression grows its output as data comes out, so a
// hostile chunk that claims a huge size costs only what it really decompresses to.

#include "common/core/result.hpp"
#include "mcap/records.hpp"

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace flockxr::mcap {

/// Largest uncompressed chunk a reader accepts, and so the largest message a Writer takes
/// [bytes] (256 MiB); larger ones are refused (kUnsupported) rather than allocated.
inline constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{256} << 20;
/// zstd level the writer uses: 1, its fastest standard level (a recorder runs live).
inline constexpr int kZstdLevel = 1;

/// Compresses chunks, keeping its zstd and lz4 contexts between calls. Not thread-safe.
class Compressor {
 public:
  /// No context yet: each is created on first use.
  Compressor();
  /// Frees the contexts.
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;

  /// Replaces `out` with `in` compressed by `c` (a copy for kNone). Error only if the library fails.
  Result<void> compress(Compression c, std::span<const std::uint8_t> in, std::vector<std::uint8_t>& out);

 private:
  void* zstd_ = nullptr;  // ZSTD_CCtx
  void* lz4_ = nullptr;   // LZ4F_cctx
};

/// Decompresses chunks, keeping its zstd and lz4 contexts between calls. Not thread-safe.
class Decompressor {
 public:
  /// No context yet: each is created on first use.
  Decompressor();
  /// Frees the contexts.
  ~Decompressor();
  Decompressor(const Decompressor&) = delete;
  Decompressor& operator=(const Decompressor&) = delete;

  /// The records of a chunk compressed with `compression` ("", "zstd", "lz4"), which must come
  /// out to exactly `uncompressed_size` bytes (at most kMaxChunkBytes). Error (kUnsupported) for
  /// another compression, (kInvalidInput) for corrupt data or a size that does not match.
  Result<std::vector<std::uint8_t>> decompress(std::string_view compression, std::span<const std::uint8_t> in,
                                               std::uint64_t uncompressed_size);

 private:
  Result<std::vector<std::uint8_t>> zstd(std::span<const std::uint8_t> in, std::uint64_t size);
  Result<std::vector<std::uint8_t>> lz4(std::span<const std::uint8_t> in, std::uint64_t size);
  void* zstd_ = nullptr;  // ZSTD_DCtx
  void* lz4_ = nullptr;   // LZ4F_dctx
};

/// A chunk's records, decompressed with `decompressor` and checked against its uncompressed_crc
/// (when not 0). Error for an unsupported compression, corrupt data or a CRC mismatch.
Result<std::vector<std::uint8_t>> chunk_records(const ChunkView& chunk, Decompressor& decompressor);

}  // namespace flockxr::mcap
