#pragma once

// Why a session refused a member's hello: the code of the caf::error a join is answered with
// (its context holds the reason text), and the Error frame the member's edge turns it into.

#include "protocol/messages.hpp"

#include <caf/atom.hpp>
#include <caf/error.hpp>
#include <caf/make_message.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace flockxr::actors {

/// The error category of join refusals (registered with its renderer in add_message_types()).
inline constexpr caf::atom_value kJoinRefusalCategory = caf::atom("joinrefuse");

/// Why a hello was refused.
enum class join_refusal : std::uint8_t {
  version_mismatch = 1,  ///< the hello's protocol version is not the server's
  no_such_session = 2,   ///< the hello names another session
  unauthorized = 3,      ///< the role's token is wrong or missing
};

/// "version_mismatch", "no_such_session", "unauthorized".
const char* to_string(join_refusal refusal);

/// The Error frame's code a member gets for `refusal`.
protocol::ErrorCode error_code_of(join_refusal refusal);

/// A refusal without a reason text.
inline caf::error make_error(join_refusal refusal) {
  return {static_cast<std::uint8_t>(refusal), kJoinRefusalCategory};
}

/// A refusal and the reason a person reads (the Error frame's text).
inline caf::error make_error(join_refusal refusal, std::string reason) {
  return {static_cast<std::uint8_t>(refusal), kJoinRefusalCategory, caf::make_message(std::move(reason))};
}

/// A join refusal and its reason, read back from an error; none: `error` is another error.
struct JoinRefused {
  join_refusal refusal;
  std::string reason;
};
std::optional<JoinRefused> join_refused(const caf::error& error);

}  // namespace flockxr::actors
