#pragma once

// An encoded server frame as a CAF message element: the bytes are shared (one encoding for every
// member), never copied between actors of one process; serialized (a presence flag, then the
// bytes) when it crosses a process boundary.

#include "protocol/messages.hpp"

#include <caf/meta/type_name.hpp>

#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace flockxr::actors {

/// A frame for members' sockets (flatbuffers bytes of protocol/codec.hpp); empty: no frame.
struct WireFrame {
  protocol::Frame bytes;
};

/// The same bytes (or both empty); two encodings of one message compare equal.
inline bool operator==(const WireFrame& a, const WireFrame& b) {
  if (!a.bytes || !b.bytes) return !a.bytes && !b.bytes;
  return a.bytes == b.bytes || *a.bytes == *b.bytes;
}

/// Saving: whether there are bytes, then the bytes (read in place, never copied).
template <class Inspector>
std::enable_if_t<Inspector::reads_state, typename Inspector::result_type> inspect(Inspector& f, WireFrame& x) {
  bool present = static_cast<bool>(x.bytes);
  if (!present) return f(caf::meta::type_name("WireFrame"), present);
  // A saving inspector only reads: the cast spares a copy of the frame.
  return f(caf::meta::type_name("WireFrame"), present, const_cast<std::vector<std::uint8_t>&>(*x.bytes));
}

/// Loading: into a new shared buffer.
template <class Inspector>
std::enable_if_t<Inspector::writes_state, typename Inspector::result_type> inspect(Inspector& f, WireFrame& x) {
  bool present = false;
  if (auto err = f(caf::meta::type_name("WireFrame"), present)) return err;
  x.bytes.reset();
  if (!present) return {};
  auto bytes = std::make_shared<std::vector<std::uint8_t>>();
  if (auto err = f(*bytes)) return err;
  x.bytes = std::move(bytes);
  return {};
}

}  // namespace flockxr::actors
