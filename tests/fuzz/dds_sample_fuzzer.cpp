// libFuzzer target: the DDS drone link's receive path for raw CDR samples. The first byte
// picks the topic (odometry, cloud, command); the rest is the serialized sample as it
// arrives from the wire (encapsulation header and body). It runs what a reader does with it
// (Cyclone's normalize and read, cdr_sample.hpp), then what FlockXR does: the copies of
// server/dds/wire.cpp into the link core's views and the core's validation
// (actors/drone/core: link_codec, drone_inbox). Cyclone itself is Debian's build, not
// instrumented: the coverage that guides the fuzzer is FlockXR's.
#include "cdr_sample.hpp"
#include "dds/wire.hpp"
#include "drone/core/drone_inbox.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string_view>
#include <vector>

using namespace flockxr;

namespace {

void odometry(const dds::OdometryMsg& m) {
  drone::DroneInbox inbox;
  const auto got = inbox.on_odometry(dds::view(m), 100.0, dds::seconds(m.header.stamp));
  if (got && !(got->state.p.allFinite() && got->state.v.allFinite() && std::isfinite(got->state.yaw_rad))) std::abort();
  if (!got && inbox.counters().refused_total() != 1) std::abort();  // every refusal is counted
}

void cloud(const dds::CloudMsg& m) {
  drone::DroneInbox inbox;
  const double stamp = dds::seconds(m.header.stamp);
  drone::OdometryView pose;
  pose.stamp_s = stamp;
  if (!inbox.on_odometry(pose, 100.0, stamp)) std::abort();
  std::vector<drone::PointFieldView> fields;
  const auto got = inbox.on_cloud(dds::view(m, fields), stamp);
  if (!got && inbox.counters().refused_total() != 1) std::abort();
  if (got && got->points.size() + inbox.counters().dropped_points != std::uint64_t{m.width} * m.height) std::abort();
}

void command(const dds::CommandMsg& m) {
  const auto got = drone::decode_command(dds::view(m), drone::LinkLimits{});
  if (got.command && !(got.command->p.allFinite() && got.command->v.allFinite() && got.command->a.allFinite())) std::abort();
}

// XCDR2 samples reach a known bug of Cyclone 0.10.2 (cdr_sample.hpp) that FlockXR cannot fix;
// FLOCKXR_FUZZ_XCDR2=1 lets them through, to replay tests/fuzz/upstream/.
const bool kXcdr2 = std::getenv("FLOCKXR_FUZZ_XCDR2") != nullptr && std::string_view(std::getenv("FLOCKXR_FUZZ_XCDR2")) == "1";

template <typename Msg>
void run(std::span<const std::uint8_t> cdr, const dds_topic_descriptor_t& type, void (*check)(const Msg&)) {
  fuzz::CdrSample sample(type);
  if (sample.read(cdr, kXcdr2)) check(sample.as<Msg>());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::span<const std::uint8_t> cdr(data + 1, size - 1);
  switch (data[0] % 3) {
    case 0: run<dds::OdometryMsg>(cdr, dds::odometry_type(), odometry); break;
    case 1: run<dds::CloudMsg>(cdr, dds::cloud_type(), cloud); break;
    default: run<dds::CommandMsg>(cdr, dds::command_type(), command); break;
  }
  return 0;
}
