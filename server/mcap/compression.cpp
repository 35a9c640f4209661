#include "mcap/compression.hpp"

#include "mcap/crc32.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <string>

namespace flockxr::mcap {

namespace {

ZSTD_CCtx* zc(void* p) { return static_cast<ZSTD_CCtx*>(p); }
ZSTD_DCtx* zd(void* p) { return static_cast<ZSTD_DCtx*>(p); }
LZ4F_cctx* lc(void* p) { return static_cast<LZ4F_cctx*>(p); }
LZ4F_dctx* ld(void* p) { return static_cast<LZ4F_dctx*>(p); }

/// First output capacity: the declared size when small, else a guess that grows [bytes].
std::size_t initial_capacity(std::size_t in_size, std::uint64_t declared) {
  const std::uint64_t guess = std::max<std::uint64_t>(std::uint64_t{64} << 10, std::uint64_t{in_size} * 4);
  return static_cast<std::size_t>(std::min(declared, guess));
}

/// Makes room in `out` when it is full: doubles it, never beyond `declared` [bytes].
void grow_if_full(std::vector<std::uint8_t>& out, std::size_t produced, std::uint64_t declared) {
  if (produced < out.size() || out.size() >= declared) return;
  out.resize(static_cast<std::size_t>(std::min<std::uint64_t>(declared, std::uint64_t{out.size()} * 2 + 1)));
}

/// The error for a decompression that stopped making progress.
Error stalled(std::string_view what, std::size_t produced, std::uint64_t declared) {
  if (produced >= declared) {
    return invalid_input(std::string(what) + " chunk decompresses to more than its uncompressed_size " +
                         std::to_string(declared));
  }
  return invalid_input(std::string(what) + " chunk: truncated frame after " + std::to_string(produced) + " bytes");
}

Error size_mismatch(std::string_view what, std::size_t produced, std::uint64_t declared) {
  return invalid_input(std::string(what) + " chunk decompresses to " + std::to_string(produced) +
                       " bytes, its uncompressed_size says " + std::to_string(declared));
}

}  // namespace

Compressor::Compressor() = default;

Compressor::~Compressor() {
  if (zstd_ != nullptr) ZSTD_freeCCtx(zc(zstd_));
  if (lz4_ != nullptr) LZ4F_freeCompressionContext(lc(lz4_));
}

Result<void> Compressor::compress(Compression c, std::span<const std::uint8_t> in, std::vector<std::uint8_t>& out) {
  switch (c) {
    case Compression::kNone:
      out.assign(in.begin(), in.end());
      return {};
    case Compression::kZstd: {
      if (zstd_ == nullptr) zstd_ = ZSTD_createCCtx();
      if (zstd_ == nullptr) return Error{ErrorKind::kIo, "zstd: cannot create a compression context"};
      out.resize(ZSTD_compressBound(in.size()));
      const std::size_t n = ZSTD_compressCCtx(zc(zstd_), out.data(), out.size(), in.data(), in.size(), kZstdLevel);
      if (ZSTD_isError(n) != 0U) return Error{ErrorKind::kIo, std::string("zstd: ") + ZSTD_getErrorName(n)};
      out.resize(n);
      return {};
    }
    case Compression::kLz4: {
      if (lz4_ == nullptr) {
        LZ4F_cctx* ctx = nullptr;
        if (LZ4F_isError(LZ4F_createCompressionContext(&ctx, LZ4F_VERSION)) != 0U) {
          return Error{ErrorKind::kIo, "lz4: cannot create a compression context"};
        }
        lz4_ = ctx;
      }
      LZ4F_preferences_t prefs{};
      prefs.frameInfo.contentSize = in.size();  // lets a reader know the size from the frame header
      out.resize(LZ4F_HEADER_SIZE_MAX + LZ4F_compressBound(in.size(), &prefs));
      std::size_t n = LZ4F_compressBegin(lc(lz4_), out.data(), out.size(), &prefs);
      if (LZ4F_isError(n) == 0U) {
        const std::size_t body = LZ4F_compressUpdate(lc(lz4_), out.data() + n, out.size() - n, in.data(), in.size(), nullptr);
        n = LZ4F_isError(body) != 0U ? body : n + body;
      }
      if (LZ4F_isError(n) == 0U) {
        const std::size_t end = LZ4F_compressEnd(lc(lz4_), out.data() + n, out.size() - n, nullptr);
        n = LZ4F_isError(end) != 0U ? end : n + end;
      }
      if (LZ4F_isError(n) != 0U) {
        const std::string reason = std::string("lz4: ") + LZ4F_getErrorName(n);
        LZ4F_freeCompressionContext(lc(lz4_));  // its state is undefined after an error
        lz4_ = nullptr;
        return Error{ErrorKind::kIo, reason};
      }
      out.resize(n);
      return {};
    }
  }
  return Error{ErrorKind::kUnsupported, "unknown compression"};
}

Decompressor::Decompressor() = default;

Decompressor::~Decompressor() {
  if (zstd_ != nullptr) ZSTD_freeDCtx(zd(zstd_));
  if (lz4_ != nullptr) LZ4F_freeDecompressionContext(ld(lz4_));
}

Result<std::vector<std::uint8_t>> Decompressor::decompress(std::string_view compression,
                                                           std::span<const std::uint8_t> in,
                                                           std::uint64_t uncompressed_size) {
  if (uncompressed_size > kMaxChunkBytes) {
    return Error{ErrorKind::kUnsupported, "chunk of " + std::to_string(uncompressed_size) +
                                              " bytes uncompressed is over this reader's limit of " +
                                              std::to_string(kMaxChunkBytes)};
  }
  const auto c = parse_compression(compression);
  if (!c) return Error{ErrorKind::kUnsupported, "unsupported chunk compression '" + std::string(compression) + "'"};
  if (*c == Compression::kNone || (in.empty() && uncompressed_size == 0)) {
    if (in.size() != uncompressed_size) {
      return invalid_input("uncompressed chunk holds " + std::to_string(in.size()) + " bytes, its uncompressed_size says " +
                           std::to_string(uncompressed_size));
    }
    return std::vector<std::uint8_t>(in.begin(), in.end());
  }
  return *c == Compression::kZstd ? zstd(in, uncompressed_size) : lz4(in, uncompressed_size);
}

Result<std::vector<std::uint8_t>> Decompressor::zstd(std::span<const std::uint8_t> in, std::uint64_t size) {
  if (zstd_ == nullptr) zstd_ = ZSTD_createDCtx();
  if (zstd_ == nullptr) return Error{ErrorKind::kIo, "zstd: cannot create a decompression context"};
  ZSTD_DCtx_reset(zd(zstd_), ZSTD_reset_session_only);
  const unsigned long long declared = ZSTD_getFrameContentSize(in.data(), in.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) return invalid_input("zstd chunk: not a zstd frame");
  if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared > size) return size_mismatch("zstd", declared, size);

  std::vector<std::uint8_t> out(initial_capacity(in.size(), size));
  ZSTD_inBuffer input{in.data(), in.size(), 0};
  std::size_t produced = 0;
  // Each pass consumes input or produces output (both bounded), or the loop ends.
  for (;;) {
    grow_if_full(out, produced, size);
    ZSTD_outBuffer output{out.data(), out.size(), produced};
    const std::size_t before = input.pos;
    const std::size_t hint = ZSTD_decompressStream(zd(zstd_), &output, &input);
    if (ZSTD_isError(hint) != 0U) return invalid_input(std::string("zstd chunk: ") + ZSTD_getErrorName(hint));
    const bool progress = output.pos != produced || input.pos != before;
    produced = output.pos;
    if (hint == 0 && input.pos == input.size) break;  // the last frame is complete
    if (!progress) return stalled("zstd", produced, size);
  }
  if (produced != size) return size_mismatch("zstd", produced, size);
  out.resize(produced);
  return out;
}

Result<std::vector<std::uint8_t>> Decompressor::lz4(std::span<const std::uint8_t> in, std::uint64_t size) {
  if (lz4_ == nullptr) {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION)) != 0U) {
      return Error{ErrorKind::kIo, "lz4: cannot create a decompression context"};
    }
    lz4_ = ctx;
  }
  LZ4F_resetDecompressionContext(ld(lz4_));
  std::vector<std::uint8_t> out(initial_capacity(in.size(), size));
  std::size_t consumed = 0;
  std::size_t produced = 0;
  for (;;) {
    grow_if_full(out, produced, size);
    std::size_t dst = out.size() - produced;
    std::size_t src = in.size() - consumed;
    const std::size_t hint = LZ4F_decompress(ld(lz4_), out.data() + produced, &dst, in.data() + consumed, &src, nullptr);
    if (LZ4F_isError(hint) != 0U) {
      LZ4F_resetDecompressionContext(ld(lz4_));
      return invalid_input(std::string("lz4 chunk: ") + LZ4F_getErrorName(hint));
    }
    consumed += src;
    produced += dst;
    if (hint == 0 && consumed == in.size()) break;  // the last frame is complete
    if (src == 0 && dst == 0) return stalled("lz4", produced, size);
  }
  if (produced != size) return size_mismatch("lz4", produced, size);
  out.resize(produced);
  return out;
}

Result<std::vector<std::uint8_t>> chunk_records(const ChunkView& chunk, Decompressor& decompressor) {
  auto records = decompressor.decompress(chunk.compression, chunk.records, chunk.uncompressed_size);
  if (!records) return records.error();
  if (chunk.uncompressed_crc != 0) {
    const std::uint32_t crc = crc32(records.value());
    if (crc != chunk.uncompressed_crc) {
      return invalid_input("chunk CRC mismatch (corrupt data): records have CRC32 " + std::to_string(crc) +
                           ", the chunk says " + std::to_string(chunk.uncompressed_crc));
    }
  }
  return records;
}

}  // namespace flockxr::mcap
