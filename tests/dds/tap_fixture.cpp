#include "tap_fixture.hpp"

#include "drone/remote_drone_interface.hpp"
#include "dds/cdr.hpp"
#include "dds/px4_wire.hpp"
#include "dds/wire.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>
#include <cmath>
#include <thread>

namespace flockxr::dds::test {
namespace {

using namespace std::chrono_literals;

/// Stands in for a drone actor: the link's samples are dropped.
actors::remote_drone_actor::behavior_type drop_all() {
  return {
      [](actors::odom_atom, const sim::DroneState&, double) {},
      [](actors::cloud_atom, const actors::Cloud&, const Eigen::Isometry3d&) {},
      [](actors::lost_atom) {},
      [](actors::command_atom, const sim::DroneCommand&) {},
  };
}

sim::DroneSpawn spawn(const std::string& id, sim::LinkProfile profile) {
  sim::DroneSpawn s;
  s.id = id;
  s.link = sim::DroneLink::kDds;
  auto& l = s.dds;
  l.profile = profile;
  l.ns = "/" + id;
  const bool px4 = profile == sim::LinkProfile::kPx4;
  l.odom_topic = px4 ? l.px4_topic("out/vehicle_odometry") : l.ns + "/odom";
  l.cmd_topic = px4 ? l.px4_topic("in/trajectory_setpoint") : l.ns + "/cmd";
  l.cloud_topic = l.ns + "/cloud";
  l.body_frame = id + "/base_link";
  return s;
}

bool matched_writer(dds_entity_t w) {
  dds_publication_matched_status_t st{};
  return dds_get_publication_matched_status(w, &st) == DDS_RETCODE_OK && st.current_count > 0;
}
bool matched_reader(dds_entity_t r) {
  dds_subscription_matched_status_t st{};
  return dds_get_subscription_matched_status(r, &st) == DDS_RETCODE_OK && st.current_count > 0;
}

/// The bytes of the first sample `reader` holds, taken serialized; empty when none.
std::vector<std::uint8_t> take_first_cdr(dds_entity_t reader) {
  ddsi_serdata* d = nullptr;
  dds_sample_info_t info;
  if (dds_takecdr(reader, &d, 1, &info, DDS_ANY_STATE) != 1) return {};
  std::vector<std::uint8_t> bytes = info.valid_data ? cdr_bytes(*d) : std::vector<std::uint8_t>{};
  ddsi_serdata_unref(d);
  return bytes;
}

}  // namespace

Result<std::unique_ptr<TapFixture>> TapFixture::open(int domain) {
  std::unique_ptr<TapFixture> f(new TapFixture());
  f->system_ = std::make_unique<caf::actor_system>(f->caf_config_);
  DdsLinkConfig config;
  config.domain = domain;
  config.verbose = false;
  auto opened = DdsLink::open(config);
  if (!opened) return opened.error();
  f->link_ = std::move(opened).value();
  TapFixture* self = f.get();
  f->link_->on_sample([self](const LinkSample& s) {
    std::lock_guard<std::mutex> lock(self->mutex_);
    self->samples_.push_back(s);
  });
  for (const auto& s : {spawn("drone0", sim::LinkProfile::kRos2), spawn("drone1", sim::LinkProfile::kPx4)}) {
    const auto added = f->link_->add_drone(s, [self](CommandSink sink) {
      self->sinks_.push_back(std::move(sink));
      self->actors_.push_back(self->system_->spawn(drop_all));
      return self->actors_.back();
    });
    if (!added) return added.error();
  }
  if (auto made = f->make_drone_side(domain); !made) return made.error();
  f->link_->start();
  return f;
}

TapFixture::~TapFixture() {
  if (link_) link_->stop();
  for (const auto& a : actors_) caf::anon_send_exit(a, caf::exit_reason::user_shutdown);
}

Result<void> TapFixture::make_drone_side(int domain) {
  auto p = make_participant(domain);
  if (!p) return p.error();
  drones_ = std::move(p).value();
  const dds_entity_t pp = drones_.get();
  odom0_ = make_writer(pp, odometry_type(), "rt/drone0/odom", Profile::kSensorData);
  cloud0_ = make_writer(pp, cloud_type(), "rt/drone0/cloud", Profile::kSensorData);
  cmd0_ = make_reader(pp, command_type(), "rt/drone0/cmd", Profile::kDefault);
  odom1_ = make_writer(pp, px4::odometry_type(), "rt/drone1/fmu/out/vehicle_odometry", Profile::kPx4Out);
  status1_ = make_writer(pp, px4::status_type(), "rt/drone1/fmu/out/vehicle_status", Profile::kPx4Out);
  ack1_ = make_writer(pp, px4::command_ack_type(), "rt/drone1/fmu/out/vehicle_command_ack", Profile::kPx4Out);
  setpoint1_ = make_reader(pp, px4::setpoint_type(), "rt/drone1/fmu/in/trajectory_setpoint", Profile::kSensorData);
  heartbeat1_ = make_reader(pp, px4::offboard_mode_type(), "rt/drone1/fmu/in/offboard_control_mode", Profile::kSensorData);
  command1_ = make_reader(pp, px4::vehicle_command_type(), "rt/drone1/fmu/in/vehicle_command", Profile::kSensorData);
  for (const dds_entity_t e : {odom0_, cloud0_, cmd0_, odom1_, status1_, ack1_, setpoint1_, heartbeat1_, command1_})
    if (e < 0) return Error{ErrorKind::kIo, std::string("the drones' side: ") + dds_strretcode(e)};
  return {};
}

Result<void> TapFixture::wait_matched(double timeout_s) const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    bool all = true;
    for (const dds_entity_t w : {odom0_, cloud0_, odom1_, status1_, ack1_}) all = all && matched_writer(w);
    for (const dds_entity_t r : {cmd0_, setpoint1_, heartbeat1_, command1_}) all = all && matched_reader(r);
    if (all) return {};
    if (std::chrono::steady_clock::now() > until) return Error{ErrorKind::kIo, "the link's readers and writers never matched"};
    std::this_thread::sleep_for(10ms);
  }
}

bool TapFixture::take_link_writes() {
  const std::pair<const char*, dds_entity_t> readers[] = {{"/drone0/cmd", cmd0_},
                                                          {"/drone1/fmu/in/trajectory_setpoint", setpoint1_},
                                                          {"/drone1/fmu/in/offboard_control_mode", heartbeat1_},
                                                          {"/drone1/fmu/in/vehicle_command", command1_}};
  bool all = true;
  for (const auto& [topic, reader] : readers) {
    auto& bytes = wire_[topic];
    if (bytes.empty()) bytes = take_first_cdr(reader);
    all = all && !bytes.empty();
  }
  return all;
}

Result<void> TapFixture::send(dds_entity_t writer, const std::string& topic, const dds_topic_descriptor_t& type,
                              const void* sample) {
  if (const dds_return_t rc = dds_write(writer, sample); rc != DDS_RETCODE_OK)
    return Error{ErrorKind::kIo, "cannot write on " + topic + ": " + dds_strretcode(rc)};
  auto cdr = serialize_cdr(type, sample);
  if (!cdr) return cdr.error();
  sent_[topic].push_back(std::move(*cdr));
  return {};
}

std::vector<std::uint8_t> TapFixture::on_wire(const std::string& topic) const {
  const auto it = wire_.find(topic);
  return it == wire_.end() ? std::vector<std::uint8_t>{} : it->second;
}

std::vector<std::vector<std::uint8_t>> TapFixture::sent(const std::string& topic) const {
  const auto it = sent_.find(topic);
  return it == sent_.end() ? std::vector<std::vector<std::uint8_t>>{} : it->second;
}

Result<void> TapFixture::exchange(double timeout_s) {
  if (auto matched = wait_matched(timeout_s); !matched) return matched;
  // drone0: odometry, odometry with a NaN, a cloud.
  OdometryOut odom("map", "drone0/base_link");
  sim::DroneState state;
  state.p = kOdomPosition;
  auto bad = drone::encode_odometry(state, wall_now_s());
  bad.position.x() = NAN;
  CloudOut cloud("drone0/base_link");
  std::vector<Eigen::Vector3f> points;
  for (std::size_t i = 0; i < kCloudPoints; ++i) points.push_back(cloud_point(i));
  // drone1: PX4's odometry, status and an acknowledgement.
  drone::px4::OdometryView o;
  o.pose_frame = 1;  // NED
  o.velocity_frame = 1;
  o.position = kPx4Position.cast<double>();
  const auto px4_odom = px4::message(o, wall_now_s());
  px4::StatusMsg status{};
  status.timestamp = px4::micros(wall_now_s());
  status.arming_state = px4::kArmingStateArmed;
  status.nav_state = px4::kNavStateOffboard;
  px4::CommandAckMsg ack{};
  ack.timestamp = px4::micros(wall_now_s());
  ack.command = px4::kCmdComponentArmDisarm;
  const auto fresh = drone::encode_odometry(state, wall_now_s());
  if (auto r = send(odom0_, "/drone0/odom", odometry_type(), &odom.set(fresh)); !r) return r;
  if (auto r = send(odom0_, "/drone0/odom", odometry_type(), &odom.set(bad)); !r) return r;
  if (auto r = send(cloud0_, "/drone0/cloud", cloud_type(), &cloud.set(points, wall_now_s())); !r) return r;
  if (auto r = send(odom1_, "/drone1/fmu/out/vehicle_odometry", px4::odometry_type(), &px4_odom); !r) return r;
  if (auto r = send(status1_, "/drone1/fmu/out/vehicle_status", px4::status_type(), &status); !r) return r;
  if (auto r = send(ack1_, "/drone1/fmu/out/vehicle_command_ack", px4::command_ack_type(), &ack); !r) return r;
  // The link: a command to each drone, an arm to drone1.
  sim::DroneCommand c;
  c.p = kCommandPosition;
  c.v = kCommandVelocity;
  c.yaw_rad = kCommandYaw;
  for (const auto& sink : sinks_) sink(c);
  if (const auto armed = link_->px4_action("drone1", Px4Action::kArm); !armed) return armed.error();

  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const bool taken = take_link_writes();
    std::size_t seen = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      seen = samples_.size();
    }
    if (seen >= kReceived + kWritten && taken) return {};
    if (std::chrono::steady_clock::now() > until)
      return Error{ErrorKind::kIo, "the tap saw " + std::to_string(seen) + " samples of " + std::to_string(kReceived + kWritten)};
    std::this_thread::sleep_for(10ms);
  }
}

std::vector<LinkSample> TapFixture::samples() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return samples_;
}

}  // namespace flockxr::dds::test
