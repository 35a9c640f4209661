#include "dds/dds_link.hpp"

#include "common/log/log.hpp"
#include "dds/profile.hpp"
#include "dds/px4_wire.hpp"
#include "dds/wire.hpp"

#include <caf/send.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

namespace flockxr::dds {
namespace {

constexpr dds_attach_t kStop = -1;
/// Waitset attachments per drone: odometry, cloud, PX4's acks, PX4's status.
constexpr dds_attach_t kPerDrone = 4;

const char* px4_result(std::uint8_t r) {
  static const char* names[] = {"accepted", "temporarily rejected", "denied", "unsupported", "failed", "in progress", "cancelled"};
  return r < 7 ? names[r] : "answered";
}
const char* px4_command_name(std::uint32_t c) {
  return c == dds::px4::kCmdComponentArmDisarm ? "arm/disarm" : c == dds::px4::kCmdDoSetMode ? "mode change" : "a command";
}
std::string px4_nav_state(std::uint8_t n) {
  switch (n) {
    case dds::px4::kNavStateOffboard: return "offboard";
    case dds::px4::kNavStateAutoLoiter: return "hold";
    case 0: return "manual";
    case 1: return "altitude";
    case 2: return "position";
    case 5: return "return";
    case 18: return "land";
    default: return "mode " + std::to_string(n);
  }
}

double steady_now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

Result<std::unique_ptr<DdsLink>> DdsLink::open(const DdsLinkConfig& config) {
  auto p = make_participant(config.domain, config.discovery);
  if (!p) return p.error();
  return std::unique_ptr<DdsLink>(new DdsLink(config, std::move(p).value()));
}

DdsLink::DdsLink(const DdsLinkConfig& config, Entity participant)
    : config_(config), participant_(std::move(participant)), waitset_(dds_create_waitset(participant_.get())) {
  guard_ = dds_create_guardcondition(participant_.get());
  dds_waitset_attach(waitset_.get(), guard_, kStop);
}

DdsLink::~DdsLink() { stop(); }

Result<void> DdsLink::add_drone(const sim::DroneSpawn& spawn, const std::function<actors::remote_drone_actor(CommandSink)>& spawn_actor) {
  if (thread_.joinable()) return Error{ErrorKind::kRefused, "the DDS link is already running"};
  const std::string& id = spawn.id;
  const auto& link = spawn.dds;
  auto d = std::make_unique<Drone>();
  d->id = id;
  d->link = link;
  d->inbox = drone::DroneInbox(config_.limits, frame_rules(link));
  d->commands_written = std::make_shared<std::atomic<std::uint64_t>>(0);
  d->command_errors = std::make_shared<std::atomic<std::uint64_t>>(0);
  const dds_entity_t pp = participant_.get();
  const bool px4 = link.profile == sim::LinkProfile::kPx4;
  // Readers best effort: they match best-effort and reliable writers alike.
  d->odom = px4 ? make_reader(pp, px4::odometry_type(), dds_topic(link.odom_topic), Profile::kSensorData)
                : make_reader(pp, odometry_type(), dds_topic(link.odom_topic), Profile::kSensorData);
  d->cloud = make_reader(pp, cloud_type(), dds_topic(link.cloud_topic), Profile::kSensorData);
  d->cmd = px4 ? make_writer(pp, px4::setpoint_type(), dds_topic(link.cmd_topic), Profile::kDefault)
               : make_writer(pp, command_type(), dds_topic(link.cmd_topic), Profile::kDefault);
  std::vector<dds_entity_t> made{d->odom, d->cloud, d->cmd};
  if (px4) {
    d->px4_heartbeat = make_writer(pp, px4::offboard_mode_type(), dds_topic(link.px4_topic("in/offboard_control_mode")), Profile::kDefault);
    d->px4_command = make_writer(pp, px4::vehicle_command_type(), dds_topic(link.px4_topic("in/vehicle_command")), Profile::kDefault);
    d->px4_ack = make_reader(pp, px4::command_ack_type(), dds_topic(link.px4_topic("out/vehicle_command_ack")), Profile::kSensorData);
    d->px4_status = make_reader(pp, px4::status_type(), dds_topic(link.px4_topic("out/vehicle_status")), Profile::kSensorData);
    made.insert(made.end(), {d->px4_heartbeat, d->px4_command, d->px4_ack, d->px4_status});
  }
  for (dds_entity_t e : made)
    if (e < 0) return io_error("drone '" + id + "': cannot create its DDS reader or writer: " + dds_strretcode(e));
  d->odom_tap = TapEndpoint(id, link.odom_topic, px4 ? px4::odometry_type() : odometry_type());
  d->cloud_tap = TapEndpoint(id, link.cloud_topic, cloud_type());
  d->cmd_tap = TapEndpoint(id, link.cmd_topic, px4 ? px4::setpoint_type() : command_type());
  if (px4) {
    d->heartbeat_tap = TapEndpoint(id, link.px4_topic("in/offboard_control_mode"), px4::offboard_mode_type());
    d->command_tap = TapEndpoint(id, link.px4_topic("in/vehicle_command"), px4::vehicle_command_type());
    d->ack_tap = TapEndpoint(id, link.px4_topic("out/vehicle_command_ack"), px4::command_ack_type());
    d->status_tap = TapEndpoint(id, link.px4_topic("out/vehicle_status"), px4::status_type());
  }
  const auto base = kPerDrone * static_cast<dds_attach_t>(drones_.size());
  dds_waitset_attach(waitset_.get(), dds_create_readcondition(d->odom, DDS_ANY_STATE), base);
  dds_waitset_attach(waitset_.get(), dds_create_readcondition(d->cloud, DDS_ANY_STATE), base + 1);
  if (px4) {
    dds_waitset_attach(waitset_.get(), dds_create_readcondition(d->px4_ack, DDS_ANY_STATE), base + 2);
    dds_waitset_attach(waitset_.get(), dds_create_readcondition(d->px4_status, DDS_ANY_STATE), base + 3);
  }

  CommandSink sink;
  if (px4) {
    sink = [writer = d->cmd, heartbeat = d->px4_heartbeat, written = d->commands_written, errors = d->command_errors,
            tap = tap_, setpoint_tap = d->cmd_tap, heartbeat_tap = d->heartbeat_tap](const sim::DroneCommand& c) {
      const double now = wall_now_s();
      const auto setpoint = px4::message(drone::px4::to_setpoint(c), now);
      const auto mode = px4::offboard_heartbeat(now);
      if (write_tapped(heartbeat, &mode, heartbeat_tap, *tap) == DDS_RETCODE_OK &&
          write_tapped(writer, &setpoint, setpoint_tap, *tap) == DDS_RETCODE_OK)
        ++*written;
      else ++*errors;
    };
  } else {
    sink = [writer = d->cmd, out = std::make_shared<CommandOut>(id, link.odom_frame), mutex = std::make_shared<std::mutex>(),
            written = d->commands_written, errors = d->command_errors, tap = tap_,
            cmd_tap = d->cmd_tap](const sim::DroneCommand& c) {
      std::lock_guard<std::mutex> lock(*mutex);  // one message buffer per drone
      if (write_tapped(writer, &out->set(c, wall_now_s()), cmd_tap, *tap) == DDS_RETCODE_OK) ++*written;
      else ++*errors;
    };
  }
  d->actor = spawn_actor(std::move(sink));
  drones_.push_back(std::move(d));
  return {};
}

Result<void> DdsLink::px4_action(const std::string& id, Px4Action action) {
  const auto it = std::find_if(drones_.begin(), drones_.end(), [&](const auto& d) { return d->id == id; });
  if (it == drones_.end()) return Error{ErrorKind::kNotFound, "no drone '" + id + "' on the DDS link"};
  const Drone& d = **it;
  if (d.link.profile != sim::LinkProfile::kPx4) return Error{ErrorKind::kRefused, "drone '" + id + "' is not a px4 drone"};
  px4::VehicleCommandMsg m{};
  const double now = wall_now_s();
  switch (action) {
    case Px4Action::kArm: m = px4::vehicle_command(px4::kCmdComponentArmDisarm, 1.0f, 0.0f, d.link.px4_system_id, now); break;
    case Px4Action::kDisarm: m = px4::vehicle_command(px4::kCmdComponentArmDisarm, 0.0f, 0.0f, d.link.px4_system_id, now); break;
    case Px4Action::kOffboard:
      m = px4::vehicle_command(px4::kCmdDoSetMode, 1.0f, px4::kCustomMainModeOffboard, d.link.px4_system_id, now);
      break;
    case Px4Action::kHold:  // PX4_CUSTOM_MAIN_MODE_AUTO (4), sub mode LOITER (3)
      m = px4::vehicle_command(px4::kCmdDoSetMode, 1.0f, 4.0f, d.link.px4_system_id, now);
      m.param3 = 3.0f;
      break;
  }
  if (const dds_return_t rc = write_tapped(d.px4_command, &m, d.command_tap, *tap_); rc != DDS_RETCODE_OK)
    return io_error("drone '" + id + "': cannot write its VehicleCommand: " + dds_strretcode(rc));
  return {};
}

void DdsLink::start() {
  if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
}

void DdsLink::stop() {
  if (!thread_.joinable()) return;
  stop_ = true;
  dds_set_guardcondition(guard_, true);
  thread_.join();
}

void DdsLink::accept_odometry(std::size_t i, const drone::OdometryView& odom, double wall) {
  Drone& d = *drones_[i];
  const auto got = d.inbox.on_odometry(odom, steady_now_s(), wall);
  if (!got) return;
  const double age_ms = std::max(0.0, 1e3 * (wall - odom.stamp_s));
  ++odometry_age_[std::min(odometry_age_.size() - 1, static_cast<std::size_t>(age_ms / kAgeBinMs))];
  if (config_.verbose && got->presence != drone::Presence::kUnchanged)
    log::writef(log::Level::kInfo, "dds", "drone '%s' %s", d.id.c_str(),
                got->presence == drone::Presence::kJoined ? "joined" : "rejoined");
  caf::anon_send(d.actor, actors::odom_atom::value, got->state, got->stamp_steady_s);
}

void DdsLink::take_odometry(std::size_t i) {
  const Drone& d = *drones_[i];
  take_tapped<OdometryMsg>(d.odom, d.odom_tap, *tap_, [&](const OdometryMsg& m) { accept_odometry(i, view(m), wall_now_s()); });
}

void DdsLink::take_px4_odometry(std::size_t i) {
  Drone& d = *drones_[i];
  take_tapped<px4::OdometryMsg>(d.odom, d.odom_tap, *tap_, [&](const px4::OdometryMsg& m) {
    // PX4 stamps in its boot clock: the sample is stamped on arrival (the agent runs on the
    // drone's computer, a few ms away), so clouds pair with it by the wall clock.
    const double wall = wall_now_s();
    const auto converted = drone::px4::to_enu(px4::view(m), wall);
    if (!converted.odometry) {
      d.inbox.count_refusal(converted.refusal);
      return;
    }
    accept_odometry(i, *converted.odometry, wall);
  });
}

void DdsLink::take_px4_reports(std::size_t i) {
  Drone& d = *drones_[i];
  const auto report = [&](const std::string& text) {
    if (config_.verbose) log::writef(log::Level::kInfo, "dds", "drone '%s': %s", d.id.c_str(), text.c_str());
    if (px4_reports_) px4_reports_(d.id, text);
  };
  take_tapped<px4::CommandAckMsg>(d.px4_ack, d.ack_tap, *tap_, [&](const px4::CommandAckMsg& m) {
    report(std::string("PX4 ") + px4_result(m.result) + " " + px4_command_name(m.command));
  });
  take_tapped<px4::StatusMsg>(d.px4_status, d.status_tap, *tap_, [&](const px4::StatusMsg& m) {
    if (m.arming_state == d.px4_arming && m.nav_state == d.px4_nav) return;
    d.px4_arming = m.arming_state;
    d.px4_nav = m.nav_state;
    report(std::string("PX4 ") + (m.arming_state == px4::kArmingStateArmed ? "armed" : "disarmed") + ", mode " +
           px4_nav_state(m.nav_state));
  });
}

void DdsLink::take_clouds(std::size_t i) {
  Drone& d = *drones_[i];
  std::vector<drone::PointFieldView> fields;
  take_tapped<CloudMsg>(d.cloud, d.cloud_tap, *tap_, [&](const CloudMsg& m) {
    auto got = d.inbox.on_cloud(view(m, fields), seconds(m.header.stamp), frame_id(m));
    if (!got) return;
    caf::anon_send(d.actor, actors::cloud_atom::value,
                   actors::Cloud{std::make_shared<const std::vector<Eigen::Vector3f>>(std::move(got->points))}, got->pose);
  });
}

void DdsLink::run() {
  std::vector<dds_attach_t> triggered(static_cast<std::size_t>(kPerDrone) * drones_.size() + 1);
  double next_check = steady_now_s();
  while (!stop_) {
    const dds_return_t n = dds_waitset_wait(waitset_.get(), triggered.data(), triggered.size(),
                                            static_cast<dds_duration_t>(config_.watchdog_period_s * 1e9));
    for (dds_return_t k = 0; k < n && !stop_; ++k) {
      if (triggered[static_cast<std::size_t>(k)] == kStop) continue;
      const auto a = static_cast<std::size_t>(triggered[static_cast<std::size_t>(k)]);
      const std::size_t i = a / kPerDrone;
      switch (a % kPerDrone) {
        case 0:
          if (drones_[i]->link.profile == sim::LinkProfile::kPx4) take_px4_odometry(i);
          else take_odometry(i);
          break;
        case 1: take_clouds(i); break;
        default: take_px4_reports(i); break;
      }
    }
    const double now = steady_now_s();
    for (auto& d : drones_) {
      if (config_.verbose) {
        if (const auto r = d->inbox.last_refusal(); r && !d->reported[static_cast<std::size_t>(*r)]) {
          d->reported[static_cast<std::size_t>(*r)] = true;
          log::writef(log::Level::kWarn, "dds", "drone '%s': refused a sample (%s); further ones are counted", d->id.c_str(),
                      drone::to_string(*r));
        }
      }
    }
    if (now < next_check) continue;
    next_check = now + config_.watchdog_period_s;
    for (auto& d : drones_) {
      if (d->inbox.check(now) != drone::Presence::kLost) continue;
      if (config_.verbose)
        log::writef(log::Level::kWarn, "dds", "drone '%s' lost (silent for %.2f s)", d->id.c_str(), config_.limits.lost_after_s);
      caf::anon_send(d->actor, actors::lost_atom::value);
    }
  }
}

drone::LinkCounters DdsLink::totals() const {
  drone::LinkCounters t;
  for (const auto& d : drones_) {
    t += d->inbox.counters();
    t.commands += d->commands_written->load();
  }
  return t;
}

std::string DdsLink::summary() const {
  std::ostringstream s;
  for (const auto& d : drones_) {
    const auto& c = d->inbox.counters();
    s << "dds: drone '" << d->id << "': odometry " << c.odometry << ", clouds " << c.clouds << " (" << c.dropped_points
      << " non-finite points dropped), commands " << d->commands_written->load() << " (" << d->command_errors->load()
      << " failed), refused " << c.refused_total();
    bool first = true;
    for (std::size_t k = 0; k < drone::kRefusalKinds; ++k)
      if (c.refused[k] > 0) s << (first ? " (" : ", ") << drone::to_string(static_cast<drone::Refusal>(k)) << " " << c.refused[k], first = false;
    s << (first ? "" : ")") << "\n";
  }
  std::uint64_t total = 0;
  for (auto c : odometry_age_) total += c;
  const auto quantile = [&](double q) {
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < odometry_age_.size(); ++b)
      if ((seen += odometry_age_[b]) > q * static_cast<double>(total)) return (static_cast<double>(b) + 0.5) * kAgeBinMs;
    return 0.0;
  };
  char line[160];
  std::snprintf(line, sizeof line, "dds: odometry age at the server p50 %.2f ms, p99 %.2f ms over %llu samples\n",
                quantile(0.5), quantile(0.99), static_cast<unsigned long long>(total));
  s << line;
  return s.str();
}

}  // namespace flockxr::dds
