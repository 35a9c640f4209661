#pragma once

// Reads the user_target commands of a recording (topic /flockxr/commands, schema
// flockxr.wire.RecordedCommand: a RecordedCommand table as the buffer's root, the member's
// command an Envelope inside it).

#include "common/core/result.hpp"
#include "sample_selection.hpp"

#include <cstdint>
#include <optional>
#include <span>

namespace flockxr::experiment {

/// The user_target in one recorded command: none when the command is another kind (take
/// control, final goal, drone action). Error for a buffer the flatbuffers Verifier rejects, a
/// command without its envelope or table, or a position that is not finite.
Result<std::optional<RecordedUserTarget>> decode_recorded_user_target(std::span<const std::uint8_t> bytes);

}  // namespace flockxr::experiment
