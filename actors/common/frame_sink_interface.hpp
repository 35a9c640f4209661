#pragma once

#include "common/wire_frame.hpp"

#include <caf/atom.hpp>
#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace flockxr::actors {

/// (broadcast, WireFrame): a frame for every member of the session.
using broadcast_atom = caf::atom_constant<caf::atom("broadcast")>;
/// (subscribe, frame_sink_actor): from now on, publish your frames to this sink.
using subscribe_atom = caf::atom_constant<caf::atom("subscribe")>;

/// Who shows frames to a session's members: the session actor. The team (team state, plans)
/// and the map (deltas) publish to it; the server adds the drones' autopilot reports.
using frame_sink_actor = caf::typed_actor<caf::reacts_to<broadcast_atom, WireFrame>>;

}  // namespace flockxr::actors
