#pragma once

// CRC32 (ISO-HDLC, the zlib/PNG polynomial) as MCAP uses it, computed by zlib's crc32().

#include <cstdint>
#include <span>

namespace flockxr::mcap {

/// CRC32 of `data` continued from `crc` (0 to start a new one): crc32(a ++ b) == crc32_update(crc32_update(0, a), b).
std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::uint8_t> data);

/// CRC32 of `data`.
inline std::uint32_t crc32(std::span<const std::uint8_t> data) { return crc32_update(0, data); }

}  // namespace flockxr::mcap
