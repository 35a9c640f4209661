// flockxr_dds_bad_samples: writes malformed samples for one drone on a DDS domain, between
// valid odometry that keeps the drone alive: NaN, a zero quaternion and absurd positions in
// odometry; clouds too short for their header, too large, without z, with float64 fields,
// big-endian, and a cloud stamped far from any odometry. Each kind is written several times
// (best effort may drop one). Exits 0 once all are written.
#include "dds/participant.hpp"
#include "dds/wire.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

using namespace flockxr;
using namespace std::chrono_literals;

namespace {

bool wait_matched(dds_entity_t writer) {
  for (int i = 0; i < 200; ++i) {
    dds_publication_matched_status_t st{};
    if (dds_get_publication_matched_status(writer, &st) == DDS_RETCODE_OK && st.current_count > 0) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s <domain> <drone id> <cloud points over the limit>\n", argv[0]);
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const std::string id = argv[2];
  const auto big = static_cast<std::uint32_t>(std::atoi(argv[3]));
  auto p = dds::make_participant(domain);
  if (!p) {
    std::fprintf(stderr, "%s\n", p.error().reason.c_str());
    return 1;
  }
  const dds_entity_t pp = p->get();
  const dds_entity_t odom = dds::make_writer(pp, dds::odometry_type(), dds::topic_name(id, "odom"), dds::Profile::kSensorData);
  const dds_entity_t cloud = dds::make_writer(pp, dds::cloud_type(), dds::topic_name(id, "cloud"), dds::Profile::kSensorData);
  if (odom < 0 || cloud < 0 || !wait_matched(odom) || !wait_matched(cloud)) {
    std::fprintf(stderr, "no server reads %s's topics\n", id.c_str());
    return 1;
  }
  std::this_thread::sleep_for(200ms);  // the reader's side of the match, too

  dds::OdometryOut o("map", id + "/base_link");
  dds::CloudOut c(id + "/base_link");
  sim::DroneState state;
  state.p = {0.0, 0.0, 1.0};
  const auto good_odom = [&] {
    dds_write(odom, &o.set(drone::encode_odometry(state, dds::wall_now_s())));
  };
  const std::vector<Eigen::Vector3f> points(100, Eigen::Vector3f(1.f, 0.f, 0.f));
  const std::vector<Eigen::Vector3f> huge(big, Eigen::Vector3f(1.f, 0.f, 0.f));

  // The reader keeps the last 5 samples of a burst (sensor QoS): a pause after each cloud lets
  // the server's link take every one, so each kind of refusal is seen.
  const auto write_cloud = [&](const auto* sample) {
    dds_write(cloud, sample);
    std::this_thread::sleep_for(5ms);
  };
  for (int round = 0; round < 5; ++round) {
    good_odom();
    auto bad = drone::encode_odometry(state, dds::wall_now_s());
    bad.position.x() = NAN;
    dds_write(odom, &o.set(bad));
    bad = drone::encode_odometry(state, dds::wall_now_s());
    bad.orientation_xyzw.setZero();
    dds_write(odom, &o.set(bad));
    bad = drone::encode_odometry(state, dds::wall_now_s());
    bad.position.z() = 1e12;
    dds_write(odom, &o.set(bad));
    good_odom();

    const double now = dds::wall_now_s();
    auto m = c.set(points, now);  // a copy to corrupt; its pointers still reach c's buffers
    m.width = 200;  // claims more points than the data holds
    write_cloud(&m);
    m = c.set(huge, now);
    write_cloud(&m);
    m = c.set(points, now);
    m.fields._length = 2;  // no z
    write_cloud(&m);
    m = c.set(points, now);
    m.is_bigendian = true;
    write_cloud(&m);
    c.set(points, now);
    c.fields[0].datatype = 8;  // x as float64
    write_cloud(&c.msg);
    c.fields[0].datatype = drone::kFloat32;
    write_cloud(&c.set(points, now - 100.0));  // no odometry near its stamp
    m = c.set(points, now);
    m.row_step = 1;  // shorter than width x point_step
    write_cloud(&m);
    std::this_thread::sleep_for(100ms);
  }
  good_odom();
  dds_write(cloud, &c.set(points, dds::wall_now_s()));  // and a good cloud at the end
  std::this_thread::sleep_for(300ms);
  std::printf("bad samples written for %s\n", id.c_str());
  return 0;
}
