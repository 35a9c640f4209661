# The drone link's pure core: validation and conversion of the link's samples (ROS 2 messages
# reduced to views), the server's per-drone inbox (pose pairing, silence watchdog, counters)
# and the drone's command failsafe. Knows neither DDS nor CAF.
flockxr_add_core(drone
  SOURCES core/link_codec.cpp core/drone_inbox.cpp core/failsafe.cpp core/heading.cpp core/px4_frames.cpp core/frames.cpp
  DEPENDS flockxr::sim)
