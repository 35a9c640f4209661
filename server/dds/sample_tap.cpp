#include "dds/sample_tap.hpp"

#include "dds/cdr.hpp"
#include "dds/ros2_definitions.hpp"

namespace flockxr::dds {

TapEndpoint::TapEndpoint(std::string drone, std::string ros_topic, const dds_topic_descriptor_t& t)
    : drone_id(std::move(drone)), topic(std::move(ros_topic)), type(ros2_type_name(t.m_typename)), descriptor(&t) {}

void TapSlot::set(SampleTap tap) {
  std::lock_guard<std::mutex> lock(mutex_);
  taps_.push_back(std::make_unique<const SampleTap>(std::move(tap)));
  current_.store(taps_.back().get(), std::memory_order_release);
}

std::uint64_t unix_now_ns() { return static_cast<std::uint64_t>(dds_time()); }

dds_return_t write_tapped(dds_entity_t writer, const void* sample, const TapEndpoint& endpoint, const TapSlot& slot) {
  const SampleTap* tap = slot.get();
  if (tap == nullptr) return dds_write(writer, sample);
  const std::uint64_t now = unix_now_ns();
  const dds_return_t rc = dds_write(writer, sample);
  if (rc != DDS_RETCODE_OK) return rc;
  // Serialized after the write: the write does not wait for the tap. A sample Cyclone could
  // write always serializes again.
  if (auto cdr = serialize_cdr(*endpoint.descriptor, sample); cdr.ok())
    (*tap)(LinkSample{endpoint.drone_id, endpoint.topic, endpoint.type, now, std::move(*cdr), true});
  return rc;
}

}  // namespace flockxr::dds
