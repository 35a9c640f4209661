#include "common/message_types.hpp"

#include "common/frame_sink_interface.hpp"
#include "common/wire_frame.hpp"

namespace flockxr::actors {

void add_message_types(caf::actor_system_config& config) {
  config.add_message_type<WireFrame>("flockxr::actors::WireFrame")
      .add_message_type<frame_sink_actor>("flockxr::actors::frame_sink_actor");
}

}  // namespace flockxr::actors
