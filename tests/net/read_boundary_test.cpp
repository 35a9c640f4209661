#include "net/read_boundary.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

using flockxr::server::ReadBoundary;
using flockxr::server::StreamUnits;
using Bytes = std::vector<std::uint8_t>;

namespace {

/// A masked client frame's header for a payload of `length` bytes, with the 4-byte mask key.
Bytes ws_header(std::uint64_t length) {
  Bytes h{0x82};
  if (length < 126) {
    h.push_back(static_cast<std::uint8_t>(0x80 | length));
  } else if (length < 65536) {
    h.insert(h.end(), {0x80 | 126, static_cast<std::uint8_t>(length >> 8), static_cast<std::uint8_t>(length)});
  } else {
    h.push_back(0x80 | 127);
    for (int shift = 56; shift >= 0; shift -= 8) h.push_back(static_cast<std::uint8_t>(length >> shift));
  }
  h.insert(h.end(), {1, 2, 3, 4});
  return h;
}

/// Reads `stream` through `boundary` with reads of at most `wanted` bytes; returns each read's size.
std::vector<std::size_t> reads(ReadBoundary& boundary, const Bytes& stream, std::size_t wanted) {
  std::vector<std::size_t> sizes;
  for (std::size_t at = 0; at < stream.size();) {
    const std::size_t n = std::min(boundary.limit(wanted), stream.size() - at);
    boundary.advance(std::span(stream).subspan(at, n));
    sizes.push_back(n);
    at += n;
  }
  return sizes;
}

}  // namespace

TEST_CASE("read boundary: plain bytes are read as far as the reader wants") {
  ReadBoundary b;
  CHECK(b.limit(4096) == 4096);
  CHECK(b.limit(0) == 0);
}

TEST_CASE("read boundary: no read passes the end of a WebSocket frame, whatever its length field") {
  for (const std::uint64_t payload : {0ull, 5ull, 125ull, 126ull, 3000ull, 70000ull}) {
    CAPTURE(payload);
    Bytes stream = ws_header(payload);
    const std::size_t first = stream.size() + payload;
    stream.resize(first, 'x');
    const Bytes next = ws_header(1);
    stream.insert(stream.end(), next.begin(), next.end());
    stream.push_back('y');
    ReadBoundary b(StreamUnits::kWebSocketFrames);
    const auto sizes = reads(b, stream, 1536);
    // The reads that cover the first frame end exactly at its last byte.
    std::size_t at = 0, i = 0;
    while (at < first) at += sizes[i++];
    CHECK(at == first);
    CHECK(b.at_unit_start());  // the whole stream was complete frames
    // A small frame takes two reads: the 2 bytes that hold its length, then mask key and payload.
    CHECK(sizes[i] == 2);
    CHECK(sizes[i + 1] == 5);
  }
}

TEST_CASE("read boundary: a frame's header read byte by byte still stops at the frame's end") {
  Bytes stream = ws_header(200);
  stream.resize(stream.size() + 200, 'x');
  stream.push_back(0x82);
  ReadBoundary b(StreamUnits::kWebSocketFrames);
  const auto sizes = reads(b, stream, 1);
  CHECK(sizes.size() == stream.size());
  CHECK_FALSE(b.at_unit_start());  // the second frame's first byte arrived
  CHECK(b.limit(100) == 1);        // its 7-bit length is the next byte
}

TEST_CASE("read boundary: TLS records are read header first, then the body, never past it") {
  Bytes stream{0x17, 0x03, 0x03, 0x01, 0x00};  // application data, 256 bytes
  stream.resize(5 + 256, 0xab);
  stream.insert(stream.end(), {0x17, 0x03, 0x03, 0x00, 0x02, 0xcd, 0xcd});
  ReadBoundary b(StreamUnits::kTlsRecords);
  CHECK(reads(b, stream, 17 * 1024) == std::vector<std::size_t>{5, 256, 5, 2});
  CHECK(b.at_unit_start());
}

TEST_CASE("read boundary: bytes given in one piece across units are followed all the same") {
  Bytes stream = ws_header(3);
  stream.insert(stream.end(), {'a', 'b', 'c'});
  const Bytes second = ws_header(126);
  stream.insert(stream.end(), second.begin(), second.begin() + 4);  // the next frame's length, not its mask key
  ReadBoundary b(StreamUnits::kWebSocketFrames);
  b.advance(stream);
  CHECK_FALSE(b.at_unit_start());
  CHECK(b.limit(1000) == 4 + 126);  // the mask key and the payload
}
