// flockxr_dds_command_probe: listens to one drone's command topic on a DDS domain beside the
// drone, as an independent reader of the wire, and checks the heading of every command. A
// trajectory_msgs/MultiDOFJointTrajectory (ros2, mavros): the rotation of transforms[0] is a
// unit quaternion about z; a px4_msgs/TrajectorySetpoint (px4): its yaw is finite. While the
// command moves the drone (horizontal speed above 0.3 m/s) the heading points along the
// commanded velocity (in NED for px4: atan2(east, north)). Prints the counts; exits 0 when at
// least <min moving> moving commands arrived and none broke the rule.
#include "dds/participant.hpp"
#include "dds/px4_wire.hpp"
#include "dds/wire.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace flockxr;

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: %s <domain> <DDS topic, e.g. rt/drone0/cmd> <seconds> <min moving> [px4]\n", argv[0]);
    return 2;
  }
  const bool px4 = argc == 6 && std::string(argv[5]) == "px4";
  const int domain = std::atoi(argv[1]);
  const std::string topic = argv[2];
  const double seconds = std::atof(argv[3]);
  const long min_moving = std::atol(argv[4]);
  auto p = dds::make_participant(domain);
  if (!p) {
    std::fprintf(stderr, "%s\n", p.error().reason.c_str());
    return 1;
  }
  const dds_entity_t pp = p->get();
  const dds_entity_t reader = px4 ? dds::make_reader(pp, dds::px4::setpoint_type(), topic, dds::Profile::kSensorData)
                                  : dds::make_reader(pp, dds::command_type(), topic, dds::Profile::kDefault);
  if (reader < 0) {
    std::fprintf(stderr, "cannot read %s: %s\n", topic.c_str(), dds_strretcode(reader));
    return 1;
  }
  const dds::Entity waitset(dds_create_waitset(pp));
  dds_waitset_attach(waitset.get(), dds_create_readcondition(reader, DDS_ANY_STATE), 0);
  long total = 0, moving = 0, not_about_z = 0, off_heading = 0;
  double yaw_min = INFINITY, yaw_max = -INFINITY;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds) {
    dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(100));
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    for (dds_return_t n; (n = dds_take(reader, samples, infos, 16, 16)) > 0;) {
      for (dds_return_t k = 0; k < n; ++k) {
        if (!infos[k].valid_data) continue;
        ++total;
        double yaw = 0.0;
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        if (px4) {
          const auto sp = dds::px4::view(*static_cast<const dds::px4::SetpointMsg*>(samples[k]));
          if (!std::isfinite(sp.yaw_rad)) {
            ++not_about_z;
            continue;
          }
          yaw = sp.yaw_rad;
          v = sp.velocity;
        } else {
          const auto view = dds::view(*static_cast<const dds::CommandMsg*>(samples[k]));
          const Eigen::Vector4d q = view.rotation_xyzw;
          if (view.transforms == 0 || std::abs(q.x()) > 1e-12 || std::abs(q.y()) > 1e-12 || std::abs(q.norm() - 1.0) > 1e-9) {
            ++not_about_z;
            continue;
          }
          yaw = drone::yaw_of(q);
          v = view.velocity.value_or(Eigen::Vector3d::Zero());
        }
        yaw_min = std::min(yaw_min, yaw);
        yaw_max = std::max(yaw_max, yaw);
        if (v.head<2>().norm() <= 0.3) continue;
        ++moving;
        // float32 on PX4's wire: a looser tolerance there.
        if (std::abs(std::remainder(yaw - std::atan2(v.y(), v.x()), 2.0 * M_PI)) > (px4 ? 1e-3 : 1e-6)) ++off_heading;
      }
      dds_return_loan(reader, samples, n);
    }
  }
  std::printf("command probe %s: %ld commands, %ld moving, %ld without a valid heading, %ld moving off their heading, yaw in [%.2f, %.2f] rad\n",
              topic.c_str(), total, moving, not_about_z, off_heading, total ? yaw_min : 0.0, total ? yaw_max : 0.0);
  return moving >= min_moving && not_about_z == 0 && off_heading == 0 ? 0 : 1;
}
