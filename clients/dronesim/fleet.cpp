#include "fleet.hpp"

#include "common/log/log.hpp"
#include "dds/profile.hpp"
#include "dds/px4_wire.hpp"
#include "dds/take.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <thread>

namespace flockxr::dronesim {
namespace {

using Clock = std::chrono::steady_clock;
/// Waitset attachments per drone: commands, and for px4 the heartbeat and VehicleCommand.
constexpr dds_attach_t kPerDrone = 3;
constexpr double kPx4StatusPeriodS = 0.2;  // PX4 v1.14's uXRCE-DDS rate limit for vehicle_status

double steady_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))];
}

}  // namespace

Result<std::unique_ptr<Fleet>> Fleet::open(FleetConfig config) {
  auto p = dds::make_participant(config.domain);
  if (!p) return p.error();
  std::unique_ptr<Fleet> fleet(new Fleet(std::move(config), std::move(p).value()));
  for (const std::size_t i : fleet->config_.drones)
    if (const auto added = fleet->add(fleet->config_.scenario.drones.at(i), i); !added) return added.error();
  return fleet;
}

Result<void> Fleet::add(const sim::DroneSpawn& spawn, std::size_t index) {
  const dds_entity_t pp = participant_.get();
  const auto& link = spawn.dds;
  sim::DroneState start;
  start.p = spawn.position;
  start.yaw_rad = spawn.yaw_rad;
  // Clouds go out in the entry's first cloud frame (a camera's optical frame), else the body.
  const std::string cloud_frame = link.cloud_frames.empty() ? link.body_frame : link.cloud_frames.front().frame_id;
  auto d = std::unique_ptr<Drone>(new Drone{spawn.id, link, start, sim::DepthSensor(config_.scenario.sensor),
                                            std::mt19937(static_cast<unsigned>(index + 1)),
                                            drone::CommandFailsafe(config_.failsafe_timeout_s),
                                            Px4Vehicle(config_.failsafe_timeout_s, config_.px4_preflight_done), 0, 0, 0,
                                            0, 0, 0, 0, dds::OdometryOut(link.odom_frame, link.body_frame),
                                            dds::CloudOut(cloud_frame), Eigen::Isometry3f::Identity(), {}, {}, true,
                                            false, 0.0, 0.0});
  if (!link.cloud_frames.empty()) d->body_to_cloud = link.cloud_frames.front().to_body.cast<float>().inverse();
  const bool px4 = link.profile == sim::LinkProfile::kPx4;
  std::vector<dds_entity_t> made;
  if (px4) {
    d->odom = dds::make_writer(pp, dds::px4::odometry_type(), dds::dds_topic(link.odom_topic), dds::Profile::kPx4Out);
    d->cmd = dds::make_reader(pp, dds::px4::setpoint_type(), dds::dds_topic(link.cmd_topic), dds::Profile::kSensorData);
    d->px4_heartbeat = dds::make_reader(pp, dds::px4::offboard_mode_type(), dds::dds_topic(link.px4_topic("in/offboard_control_mode")),
                                        dds::Profile::kSensorData);
    d->px4_command = dds::make_reader(pp, dds::px4::vehicle_command_type(), dds::dds_topic(link.px4_topic("in/vehicle_command")),
                                      dds::Profile::kSensorData);
    d->px4_ack = dds::make_writer(pp, dds::px4::command_ack_type(), dds::dds_topic(link.px4_topic("out/vehicle_command_ack")),
                                  dds::Profile::kPx4Out);
    d->px4_status = dds::make_writer(pp, dds::px4::status_type(), dds::dds_topic(link.px4_topic("out/vehicle_status")),
                                     dds::Profile::kPx4Out);
    made = {d->odom, d->cmd, d->px4_heartbeat, d->px4_command, d->px4_ack, d->px4_status};
  } else {
    // MAVROS publishes odometry with the sensor-data QoS and reads set-points reliable.
    d->odom = dds::make_writer(pp, dds::odometry_type(), dds::dds_topic(link.odom_topic), dds::Profile::kSensorData);
    d->cmd = dds::make_reader(pp, dds::command_type(), dds::dds_topic(link.cmd_topic), dds::Profile::kDefault);
    made = {d->odom, d->cmd};
  }
  d->cloud = dds::make_writer(pp, dds::cloud_type(), dds::dds_topic(link.cloud_topic), dds::Profile::kSensorData);
  made.push_back(d->cloud);
  for (dds_entity_t e : made)
    if (e < 0) return io_error("drone '" + spawn.id + "': cannot create its DDS reader or writer: " + dds_strretcode(e));
  const auto base = kPerDrone * static_cast<dds_attach_t>(drones_.size());
  dds_waitset_attach(waitset_.get(), dds_create_readcondition(d->cmd, DDS_ANY_STATE), base);
  if (px4) {
    dds_waitset_attach(waitset_.get(), dds_create_readcondition(d->px4_heartbeat, DDS_ANY_STATE), base + 1);
    dds_waitset_attach(waitset_.get(), dds_create_readcondition(d->px4_command, DDS_ANY_STATE), base + 2);
  }
  drones_.push_back(std::move(d));
  return {};
}

Fleet::Fleet(FleetConfig config, dds::Entity participant)
    : config_(std::move(config)), participant_(std::move(participant)), waitset_(dds_create_waitset(participant_.get())) {}

Fleet::~Fleet() = default;

void Fleet::take_commands(Drone& d, double now_s) {
  const bool px4 = d.link.profile == sim::LinkProfile::kPx4;
  const double wall = dds::wall_now_s();
  dds::take_all(d.cmd, [&](const void* sample) {
    drone::CommandResult c;
    double stamp_s = wall;
    if (px4) {
      const auto& m = *static_cast<const dds::px4::SetpointMsg*>(sample);
      c = drone::px4::from_setpoint(dds::px4::view(m), config_.limits);
      stamp_s = 1e-6 * static_cast<double>(m.timestamp);
    } else {
      const auto view = dds::view(*static_cast<const dds::CommandMsg*>(sample));
      c = drone::decode_command(view, config_.limits);
      stamp_s = view.stamp_s;
    }
    if (!c.command) {
      ++d.counters.refused[static_cast<std::size_t>(c.refusal)];
      return;
    }
    ++d.counters.commands;
    if (px4) d.px4.on_setpoint(*c.command);
    else d.failsafe.on_command(*c.command, now_s);
    d.latency_ms.push_back(1e3 * std::max(0.0, wall - stamp_s));
  });
}

void Fleet::take_px4_inputs(Drone& d, double now_s) {
  dds::take_all(d.px4_heartbeat, [&](const void*) { d.px4.on_heartbeat(now_s); });
  dds::take_all(d.px4_command, [&](const void* sample) {
    const auto& m = *static_cast<const dds::px4::VehicleCommandMsg*>(sample);
    if (m.target_system != d.link.px4_system_id) return;  // for another vehicle
    const auto answer = d.px4.on_command(m.command, m.param1, m.param2, now_s);
    if (config_.verbose)
      log::writef(log::Level::kInfo, "px4", "'%s' PX4 command %u: %s", d.id.c_str(), m.command, answer.why.c_str());
    dds::px4::CommandAckMsg ack{};
    ack.timestamp = dds::px4::micros(dds::wall_now_s());
    ack.command = m.command;
    ack.result = answer.result;
    ack.target_system = m.source_system;
    ack.target_component = m.source_component;
    dds_write(d.px4_ack, &ack);
    publish_px4_status(d);
  });
}

void Fleet::publish_px4_status(Drone& d) {
  dds::px4::StatusMsg m{};
  m.timestamp = dds::px4::micros(dds::wall_now_s());
  m.arming_state = d.px4.armed() ? dds::px4::kArmingStateArmed : 1;
  m.nav_state = m.nav_state_user_intention = d.px4.nav_state();
  m.system_id = d.link.px4_system_id;
  m.component_id = 1;
  m.vehicle_type = 1;  // rotary wing
  m.pre_flight_checks_pass = true;
  dds_write(d.px4_status, &m);
}

void Fleet::step(double dt_s, double now_s) {
  const double wall = dds::wall_now_s();
  for (auto& dp : drones_) {
    Drone& d = *dp;
    const bool px4 = d.link.profile == sim::LinkProfile::kPx4;
    const sim::DroneCommand command = px4 ? d.px4.active(now_s, d.state) : d.failsafe.active(now_s, d.state);
    if (px4) {
      if (config_.verbose && d.was_offboard && !d.px4.offboard())
        log::writef(log::Level::kWarn, "px4",
                    "'%s' PX4 left offboard: no OffboardControlMode for %.2f s, holding at (%.2f, %.2f, %.2f), "
                    "wall clock %.3f s",
                    d.id.c_str(), config_.failsafe_timeout_s, command.p.x(), command.p.y(), command.p.z(), wall);
      if (d.was_offboard != d.px4.offboard() || now_s >= d.next_status_s) {
        publish_px4_status(d);
        d.next_status_s = now_s + kPx4StatusPeriodS;
      }
      d.was_offboard = d.px4.offboard();
    } else {
      if (config_.verbose && d.failsafe.engaged() && !d.was_engaged)
        log::writef(log::Level::kWarn, "fleet",
                    "'%s' failsafe: no command for %.2f s, hovering at (%.2f, %.2f, %.2f), wall clock %.3f s",
                    d.id.c_str(), config_.failsafe_timeout_s, command.p.x(), command.p.y(), command.p.z(), wall);
      d.was_engaged = d.failsafe.engaged();
    }
    sim::step_drone(d.state, command, config_.scenario.dynamics, dt_s);
    // The commanded heading, as an autopilot's yaw controller follows it (the failsafe holds
    // the heading it latched).
    if (command.yaw_rad) sim::turn_toward_yaw(d.state, *command.yaw_rad, dt_s);
    if (px4) {
      const auto m = dds::px4::message(drone::px4::from_state(d.state), wall);
      dds_write(d.odom, &m);
    } else {
      dds_write(d.odom, &d.odom_out.set(drone::encode_odometry(d.state, wall)));
    }
    ++d.counters.odometry;
  }
  // Every odometry first: the ray casting must not delay the next drone's state. Each drone
  // has its own cloud phase, so that the fleet's scans spread over the sensor period.
  const double period = 1.0 / config_.scenario.sensor.rate_hz;
  for (auto& dp : drones_) {
    Drone& d = *dp;
    if (now_s < d.next_cloud_s) continue;
    d.next_cloud_s = std::max(d.next_cloud_s + period, now_s - period);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translate(d.state.p);
    T.rotate(Eigen::AngleAxisd(d.state.yaw_rad, Eigen::Vector3d::UnitZ()));
    auto points = d.sensor.scan(config_.world, T, d.rng);
    drone::transform_points(points, d.body_to_cloud);  // as the camera sees them
    dds_write(d.cloud, &d.cloud_out.set(points, wall));  // stamped like the odometry of this pose
    ++d.counters.clouds;
  }
}

void Fleet::run(const std::atomic<bool>& stop, double run_for_s) {
  const double dt = 1.0 / config_.scenario.loop.control_rate_hz;
  std::vector<dds_attach_t> triggered(static_cast<std::size_t>(kPerDrone) * drones_.size() + 1);
  const double start = steady_s();
  double next_tick = start;
  for (std::size_t k = 0; k < drones_.size(); ++k)
    drones_[k]->next_cloud_s = start + static_cast<double>(k) / static_cast<double>(drones_.size()) / config_.scenario.sensor.rate_hz;
  while (!stop && (run_for_s <= 0.0 || steady_s() - start < run_for_s)) {
    const double wait = next_tick - steady_s();
    if (wait > 0.0) {
      const dds_return_t n =
          dds_waitset_wait(waitset_.get(), triggered.data(), triggered.size(), static_cast<dds_duration_t>(wait * 1e9));
      const double now = steady_s();
      for (dds_return_t k = 0; k < n; ++k) {
        const auto a = static_cast<std::size_t>(triggered[static_cast<std::size_t>(k)]);
        Drone& d = *drones_[a / kPerDrone];
        if (a % kPerDrone == 0) take_commands(d, now);
        else take_px4_inputs(d, now);
      }
      if (now < next_tick) continue;
    }
    step(dt, steady_s());
    // A late tick is not caught up with a burst: the next one is a period after this one.
    next_tick = std::max(next_tick + dt, steady_s() - dt);
  }
}

std::string Fleet::summary() const {
  std::ostringstream s;
  std::vector<double> all;
  for (const auto& d : drones_) {
    s << "dronesim: '" << d->id << "': odometry " << d->counters.odometry << ", clouds " << d->counters.clouds
      << ", commands " << d->counters.commands << ", refused " << d->counters.refused_total();
    if (d->link.profile == sim::LinkProfile::kPx4)
      s << ", PX4 " << (d->px4.armed() ? "armed" : "disarmed") << (d->px4.offboard() ? " in offboard" : "")
        << ", left offboard " << d->px4.offboard_losses() << " times\n";
    else
      s << ", failsafe engaged " << d->failsafe.engagements() << " times\n";
    all.insert(all.end(), d->latency_ms.begin(), d->latency_ms.end());
  }
  char line[160];
  std::snprintf(line, sizeof line, "dronesim: command latency p50 %.3f ms, p99 %.3f ms, max %.3f ms over %zu commands\n",
                percentile(all, 0.5), percentile(all, 0.99), all.empty() ? 0.0 : *std::max_element(all.begin(), all.end()),
                all.size());
  s << line;
  return s.str();
}

}  // namespace flockxr::dronesim
