#pragma once

// What the DDS drone link shows a recorder (DdsLink::on_sample): each sample as its bytes
// crossed the wire, named as ROS 2 names it. No Cyclone here: a recorder needs only this.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace flockxr::dds {

/// One sample as it crossed the drone link, for recordings.
struct LinkSample {
  std::string drone_id;
  std::string topic;        ///< as ROS 2 shows it: "/drone0/odom" (the DDS "rt/" prefix removed)
  std::string type;         ///< ROS 2 type name, e.g. "nav_msgs/msg/Odometry"
  std::uint64_t unix_ns;    ///< when the link took or wrote it [ns since 1970, system clock]
  /// Encapsulation header + CDR body (XCDR1 little endian: 00 01 00 <pad>, then the body and
  /// <pad> zero bytes to a multiple of 4; dds/cdr.hpp), as rosbag2 stores a ROS 2 message.
  std::vector<std::uint8_t> cdr;
  bool outgoing;            ///< written by the server (commands) rather than received
};

/// Sees every sample of the link; see DdsLink::on_sample for its threads.
using SampleTap = std::function<void(const LinkSample&)>;

}  // namespace flockxr::dds
