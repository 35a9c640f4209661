#pragma once

#include "common/local_payloads.hpp"
#include "sim/core/drone_dynamics.hpp"

#include <caf/allowed_unsafe_message_type.hpp>
#include <caf/atom.hpp>
#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace flockxr::actors {

/// (command, DroneCommand): the team's set-point for this drone [m, m/s, m/s^2, rad].
using command_atom = caf::atom_constant<caf::atom("command")>;

/// A drone as the team sees it: it takes the team's set-points (a simulated drone flies toward
/// the last one; a remote one writes it to its link). It reports to the team itself.
using drone_actor = caf::typed_actor<caf::reacts_to<command_atom, sim::DroneCommand>>;

}  // namespace flockxr::actors

/// Local to the session's node (common/local_payloads.hpp).
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::sim::DroneCommand)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::sim::DroneState)
