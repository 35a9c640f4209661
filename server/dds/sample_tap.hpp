#pragma once

// The DDS link's tap (DdsLink::on_sample) on its readers and writers: without a tap the
// readers take on Cyclone's loan and the writers dds_write, exactly as before; with one,
// readers take the serialized samples (dds_takecdr) and writers serialize what they wrote.

#include "dds/link_sample.hpp"
#include "dds/take.hpp"

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace flockxr::dds {

/// Who a reader or writer is, as its samples name it.
struct TapEndpoint {
  TapEndpoint() = default;
  /// `ros_topic` without DDS's "rt/" ("/drone0/odom"); the type's ROS 2 name from its idlc descriptor.
  TapEndpoint(std::string drone, std::string ros_topic, const dds_topic_descriptor_t& type);
  std::string drone_id, topic, type;
  const dds_topic_descriptor_t* descriptor = nullptr;
};

/// Holds the tap for the link's thread and its command sinks (any thread): set() and get()
/// are safe from any thread at any time. A tap set once is kept until the slot is destroyed,
/// so a caller of get() may use it while another is set.
class TapSlot {
 public:
  /// Replaces the tap; an empty one turns tapping off.
  void set(SampleTap tap);
  /// The tap, or nullptr when none is set (one atomic load).
  const SampleTap* get() const {
    const SampleTap* t = current_.load(std::memory_order_acquire);
    return t != nullptr && *t ? t : nullptr;
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<const SampleTap>> taps_;
  std::atomic<const SampleTap*> current_{nullptr};
};

/// The wall clock [ns since 1970].
std::uint64_t unix_now_ns();

/// dds_write(writer, sample) (a C struct of endpoint.descriptor) and its return code; when
/// `slot` holds a tap and the write succeeded, the tap sees the sample's CDR as an outgoing
/// LinkSample stamped just before the write (serialize_cdr: a second serialization, only then).
dds_return_t write_tapped(dds_entity_t writer, const void* sample, const TapEndpoint& endpoint, const TapSlot& slot);

/// Takes every sample of `reader` (of Msg) calling f(const Msg&) with each valid one; when
/// `slot` holds a tap, through take_all_cdr, the tap seeing each valid sample's bytes as
/// received (before f, whatever f makes of it) as an incoming LinkSample.
template <typename Msg, typename F>
void take_tapped(dds_entity_t reader, const TapEndpoint& endpoint, const TapSlot& slot, F&& f) {
  const SampleTap* tap = slot.get();
  if (tap == nullptr) return take_all_of<Msg>(reader, f);
  take_all_cdr(
      reader,
      [&](std::vector<std::uint8_t>&& cdr) {
        (*tap)(LinkSample{endpoint.drone_id, endpoint.topic, endpoint.type, unix_now_ns(), std::move(cdr), false});
      },
      [&](const void* sample) { f(*static_cast<const Msg*>(sample)); });
}

}  // namespace flockxr::dds
