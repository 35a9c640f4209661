#include "net/read_boundary.hpp"

#include <algorithm>
#include <limits>

namespace flockxr::server {
namespace {

constexpr std::size_t kTlsHeaderBytes = 5;      // type, version (2), length (2)
constexpr std::size_t kWsBaseHeaderBytes = 2;   // FIN/opcode, MASK/7-bit length
constexpr std::size_t kWsMaskKeyBytes = 4;

std::uint64_t big_endian(const std::uint8_t* bytes, std::size_t count) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < count; ++i) value = (value << 8) | bytes[i];
  return value;
}

}  // namespace

std::size_t ReadBoundary::length_header_size() const {
  if (units_ == StreamUnits::kTlsRecords) return kTlsHeaderBytes;
  if (header_bytes_ < kWsBaseHeaderBytes) return kWsBaseHeaderBytes;
  const std::uint8_t length7 = header_[1] & 0x7f;
  return kWsBaseHeaderBytes + (length7 == 126 ? 2 : length7 == 127 ? 8 : 0);
}

std::uint64_t ReadBoundary::rest_after_length() const {
  if (units_ == StreamUnits::kTlsRecords) return big_endian(&header_[3], 2);
  const std::uint8_t length7 = header_[1] & 0x7f;
  const std::uint64_t payload =
      length7 == 126 ? big_endian(&header_[2], 2) : length7 == 127 ? big_endian(&header_[2], 8) : length7;
  const std::uint64_t mask = (header_[1] & 0x80) ? kWsMaskKeyBytes : 0;
  // A 64-bit length near the top is nonsense that the WebSocket layer refuses; no wrap-around here.
  return payload > std::numeric_limits<std::uint64_t>::max() - mask ? payload : payload + mask;
}

std::size_t ReadBoundary::limit(std::size_t wanted) const {
  if (units_ == StreamUnits::kBytes || wanted == 0) return wanted;
  const std::uint64_t left = length_known_ ? unit_left_ : length_header_size() - header_bytes_;
  return static_cast<std::size_t>(std::min<std::uint64_t>(wanted, std::max<std::uint64_t>(left, 1)));
}

void ReadBoundary::advance(std::span<const std::uint8_t> bytes) {
  if (units_ == StreamUnits::kBytes) return;
  while (!bytes.empty()) {
    if (length_known_) {
      const auto taken = static_cast<std::size_t>(std::min<std::uint64_t>(unit_left_, bytes.size()));
      unit_left_ -= taken;
      bytes = bytes.subspan(taken);
    } else {
      header_[header_bytes_++] = bytes.front();
      bytes = bytes.subspan(1);
      if (header_bytes_ < length_header_size()) continue;
      length_known_ = true;
      unit_left_ = rest_after_length();
    }
    if (length_known_ && unit_left_ == 0) {  // the unit is complete: the next byte starts another
      length_known_ = false;
      header_bytes_ = 0;
    }
  }
}

}  // namespace flockxr::server
