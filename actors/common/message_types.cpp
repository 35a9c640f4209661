#include "common/message_types.hpp"

#include "session/session_interface.hpp"

#include <caf/message.hpp>

#include <string>

namespace flockxr::actors {

void add_message_types(caf::actor_system_config& config) {
  config.add_message_type<WireFrame>("flockxr::actors::WireFrame")
      .add_message_type<protocol::Hello>("flockxr::protocol::Hello")
      .add_message_type<protocol::TakeControl>("flockxr::protocol::TakeControl")
      .add_message_type<protocol::UserTarget>("flockxr::protocol::UserTarget")
      .add_message_type<protocol::FinalGoal>("flockxr::protocol::FinalGoal")
      .add_message_type<protocol::MemberPose>("flockxr::protocol::MemberPose")
      .add_message_type<protocol::DroneAction>("flockxr::protocol::DroneAction")
      .add_message_type<protocol::ReplayControl>("flockxr::protocol::ReplayControl")
      .add_message_type<member_actor>("flockxr::actors::member_actor")
      .add_message_type<session_actor>("flockxr::actors::session_actor")
      .add_message_type<live_session_actor>("flockxr::actors::live_session_actor")
      .add_message_type<frame_sink_actor>("flockxr::actors::frame_sink_actor");
  config.add_error_category(kJoinRefusalCategory, [](std::uint8_t code, caf::atom_value, const caf::message& context) {
    std::string out = std::string("join refused: ") + to_string(static_cast<join_refusal>(code));
    if (context.size() == 1 && context.match_element<std::string>(0)) out += " (" + context.get_as<std::string>(0) + ")";
    return out;
  });
}

}  // namespace flockxr::actors
