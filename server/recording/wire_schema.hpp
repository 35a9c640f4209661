#pragma once

#include <cstdint>
#include <span>

namespace flockxr::recording {

/// schema/flockxr.fbs compiled to a binary schema (`flatc --schema -b`, .bfbs) at build time:
/// what a recording's flatbuffers channels carry as their schema, so that Foxglove and other
/// readers decode them without our code.
std::span<const std::uint8_t> wire_binary_schema();

}  // namespace flockxr::recording
