#include "mcap/crc32.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstddef>

namespace flockxr::mcap {

std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::uint8_t> data) {
  uLong c = crc;
  // zlib takes a uInt length: feed spans beyond 4 GiB in pieces.
  constexpr std::size_t kPiece = std::size_t{1} << 30;
  for (std::size_t at = 0; at < data.size(); at += kPiece) {
    const std::size_t n = std::min(kPiece, data.size() - at);
    c = ::crc32(c, data.data() + at, static_cast<uInt>(n));
  }
  return static_cast<std::uint32_t>(c);
}

}  // namespace flockxr::mcap
