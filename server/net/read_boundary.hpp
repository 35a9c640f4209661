#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace flockxr::server {

/// What a byte stream is cut into, for ReadBoundary.
enum class StreamUnits {
  kBytes,            ///< nothing: reads go as far as they like
  kWebSocketFrames,  ///< RFC 6455 frames (2-14 header bytes, then the payload)
  kTlsRecords,       ///< TLS records (5 header bytes, then the body)
};

/// Follows the units of a byte stream as it is read, so that no read goes past the end of the
/// current unit. The layer above then holds no bytes of the next unit when it finishes this
/// one: the next unit's first bytes come out of a read of their own, made after the layer
/// above asked for them, so they can start the next unit's deadline (see ObservedStream).
/// Only read sizes are limited; the bytes are never changed. Pure (no Beast, no sockets).
class ReadBoundary {
 public:
  explicit ReadBoundary(StreamUnits units = StreamUnits::kBytes) : units_(units) {}

  /// How many of the `wanted` bytes the next read may take: at least 1 when `wanted` > 0, at
  /// most the rest of the current unit's header, or of the unit once its length is known.
  std::size_t limit(std::size_t wanted) const;

  /// Takes the bytes just read, in order (any number, also across units).
  void advance(std::span<const std::uint8_t> bytes);

  /// Whether the stream is between units (the last unit is complete, no byte of the next yet).
  bool at_unit_start() const { return header_bytes_ == 0 && !length_known_; }

 private:
  /// Header bytes needed before the unit's length is known (with what has arrived so far).
  std::size_t length_header_size() const;
  /// After the header's length bytes: the rest of the unit (WebSocket: the mask key, payload).
  std::uint64_t rest_after_length() const;

  StreamUnits units_;
  std::array<std::uint8_t, 10> header_{};  ///< the header up to and with its length field
  std::size_t header_bytes_ = 0;
  bool length_known_ = false;
  std::uint64_t unit_left_ = 0;  ///< bytes of the current unit still to come, once its length is known
};

}  // namespace flockxr::server
