#pragma once

// Little-endian serialization of MCAP's primitive types (spec "Serialization"): fixed-width
// integers, uint32-prefixed strings and byte arrays, uint64-prefixed byte arrays. The reader
// checks every length against what is left and never reads past its span.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flockxr::mcap {

/// Appends MCAP primitives to a byte vector (little-endian).
class ByteWriter {
 public:
  /// Appends to `out` (not owned; must outlive the writer).
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}

  /// One byte.
  void u8(std::uint8_t v) { out_.push_back(v); }
  /// 2 bytes, little-endian.
  void u16(std::uint16_t v) { le(v, 2); }
  /// 4 bytes, little-endian.
  void u32(std::uint32_t v) { le(v, 4); }
  /// 8 bytes, little-endian.
  void u64(std::uint64_t v) { le(v, 8); }
  /// Raw bytes, no prefix.
  void bytes(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  /// MCAP String: uint32 byte length, then the bytes.
  void string(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_.insert(out_.end(), s.begin(), s.end());
  }
  /// Current size of the output [bytes], e.g. to patch a length later.
  std::size_t size() const { return out_.size(); }
  /// Overwrites 4 bytes at `at` with `v` (little-endian), for a length known only afterwards.
  void patch_u32(std::size_t at, std::uint32_t v) { patch(at, v, 4); }
  /// Overwrites 8 bytes at `at` with `v` (little-endian).
  void patch_u64(std::size_t at, std::uint64_t v) { patch(at, v, 8); }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void patch(std::size_t at, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  std::vector<std::uint8_t>& out_;
};

/// Reads MCAP primitives from a span, bounds-checked: a read past the end sets `failed()` and
/// returns zero/empty values; the caller checks `failed()` once at the end of a record.
class ByteReader {
 public:
  /// Reads `data` (not owned).
  explicit ByteReader(std::span<const std::uint8_t> data) : data_(data) {}

  /// One byte.
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  /// 2 bytes, little-endian.
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  /// 4 bytes, little-endian.
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  /// 8 bytes, little-endian.
  std::uint64_t u64() { return le(8); }
  /// MCAP String (uint32 length prefix).
  std::string string() {
    const std::uint32_t n = u32();
    const auto b = take(n);
    return {reinterpret_cast<const char*>(b.data()), b.size()};
  }
  /// `n` raw bytes, borrowed from the underlying span (empty and failed when fewer remain).
  std::span<const std::uint8_t> take(std::uint64_t n) {
    if (failed_ || n > remaining()) {
      failed_ = true;
      return {};
    }
    auto out = data_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return out;
  }
  /// Bytes not yet read.
  std::size_t remaining() const { return data_.size() - pos_; }
  /// Offset of the next byte to read [bytes from the span's start].
  std::size_t position() const { return pos_; }
  /// True once any read ran past the end.
  bool failed() const { return failed_; }

 private:
  std::uint64_t le(std::size_t n) {
    if (failed_ || n > remaining()) {
      failed_ = true;
      return 0;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(data_[pos_ + i]) << (8 * i);
    pos_ += n;
    return v;
  }
  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

}  // namespace flockxr::mcap
