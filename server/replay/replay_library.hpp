#pragma once

#include "common/core/result.hpp"

#include "session/session_interface.hpp"

#include <caf/fwd.hpp>

#include <map>
#include <string>

namespace flockxr::replay {

/// The recordings at `path` (one .mcap file, or every .mcap file in a directory), each opened
/// and served by its own replay actor (detached: it reads the file), by the name viewers join:
/// the file's stem. An unreadable file is refused with its name and why (a torn one with the
/// hint to recover it); a directory without recordings too.
Result<std::map<std::string, actors::session_actor>> spawn_replays(caf::actor_system& system, const std::string& path);

}  // namespace flockxr::replay
