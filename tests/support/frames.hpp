#pragma once

#include "protocol/messages.hpp"

#include "flockxr_generated.h"

#include <vector>

namespace flockxr::test {

/// The envelopes among `frames` that hold a message of `type`, in arrival order.
inline std::vector<const wire::Envelope*> envelopes_of(const std::vector<protocol::Frame>& frames, wire::Message type) {
  std::vector<const wire::Envelope*> out;
  for (const auto& f : frames)
    if (wire::GetEnvelope(f->data())->message_type() == type) out.push_back(wire::GetEnvelope(f->data()));
  return out;
}

}  // namespace flockxr::test
