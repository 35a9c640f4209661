#include "fleet.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <thread>

namespace flockxr::dronesim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kBatch = 16;

double steady_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))];
}

}  // namespace

std::variant<std::unique_ptr<Fleet>, std::string> Fleet::open(FleetConfig config) {
  auto p = dds::make_participant(config.domain);
  if (auto* why = std::get_if<std::string>(&p)) return *why;
  std::unique_ptr<Fleet> fleet(new Fleet(std::move(config), std::move(std::get<dds::Entity>(p))));
  const dds_entity_t pp = fleet->participant_.get();
  for (const std::size_t i : fleet->config_.drones) {
    const auto& spawn = fleet->config_.scenario.drones.at(i);
    sim::DroneState start;
    start.p = spawn.position;
    start.yaw_rad = spawn.yaw_rad;
    auto d = std::unique_ptr<Drone>(new Drone{spawn.id, start, sim::DepthSensor(fleet->config_.scenario.sensor),
                                              std::mt19937(static_cast<unsigned>(i + 1)),
                                              drone::CommandFailsafe(fleet->config_.failsafe_timeout_s), 0, 0, 0,
                                              dds::OdometryOut("map", spawn.id + "/base_link"),
                                              dds::CloudOut(spawn.id + "/base_link"), {}, {}, true});
    d->odom = dds::make_writer(pp, dds::odometry_type(), dds::topic_name(spawn.id, "odom"), dds::Profile::kSensorData);
    d->cloud = dds::make_writer(pp, dds::cloud_type(), dds::topic_name(spawn.id, "cloud"), dds::Profile::kSensorData);
    d->cmd = dds::make_reader(pp, dds::command_type(), dds::topic_name(spawn.id, "cmd"), dds::Profile::kDefault);
    for (dds_entity_t e : {d->odom, d->cloud, d->cmd})
      if (e < 0) return "drone '" + spawn.id + "': cannot create its DDS reader or writer: " + dds_strretcode(e);
    dds_waitset_attach(fleet->waitset_.get(), dds_create_readcondition(d->cmd, DDS_ANY_STATE),
                       static_cast<dds_attach_t>(fleet->drones_.size()));
    fleet->drones_.push_back(std::move(d));
  }
  return fleet;
}

Fleet::Fleet(FleetConfig config, dds::Entity participant)
    : config_(std::move(config)), participant_(std::move(participant)), waitset_(dds_create_waitset(participant_.get())) {}

Fleet::~Fleet() = default;

void Fleet::take_commands(Drone& d, double now_s) {
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  for (;;) {
    const dds_return_t n = dds_take(d.cmd, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    const double wall = dds::wall_now_s();
    for (dds_return_t k = 0; k < n; ++k) {
      if (!infos[k].valid_data) continue;
      const auto view = dds::view(*static_cast<const dds::CommandMsg*>(samples[k]));
      const auto c = drone::decode_command(view, config_.limits);
      if (!c.command) {
        ++d.counters.refused[static_cast<std::size_t>(c.refusal)];
        continue;
      }
      ++d.counters.commands;
      d.failsafe.on_command(*c.command, now_s);
      d.latency_ms.push_back(1e3 * std::max(0.0, wall - view.stamp_s));
    }
    dds_return_loan(d.cmd, samples, n);
    if (n < static_cast<dds_return_t>(kBatch)) return;
  }
}

void Fleet::step(double dt_s, double now_s) {
  const double wall = dds::wall_now_s();
  for (auto& dp : drones_) {
    Drone& d = *dp;
    const sim::DroneCommand command = d.failsafe.active(now_s, d.state);
    if (config_.verbose && d.failsafe.engaged() && !d.was_engaged)
      std::printf("dronesim: '%s' failsafe: no command for %.2f s, hovering at (%.2f, %.2f, %.2f), wall clock %.3f s\n",
                  d.id.c_str(), config_.failsafe_timeout_s, command.p.x(), command.p.y(), command.p.z(), wall);
    d.was_engaged = d.failsafe.engaged();
    sim::step_drone(d.state, command, config_.scenario.dynamics, dt_s);
    sim::yaw_toward_velocity(d.state, dt_s);
    dds_write(d.odom, &d.odom_out.set(drone::encode_odometry(d.state, wall)));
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
    const auto points = d.sensor.scan(config_.world, T, d.rng);
    dds_write(d.cloud, &d.cloud_out.set(points, wall));  // stamped like the odometry of this pose
    ++d.counters.clouds;
  }
}

void Fleet::run(const std::atomic<bool>& stop, double run_for_s) {
  const double dt = 1.0 / config_.scenario.loop.control_rate_hz;
  std::vector<dds_attach_t> triggered(drones_.size() + 1);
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
      for (dds_return_t k = 0; k < n; ++k) take_commands(*drones_[static_cast<std::size_t>(triggered[static_cast<std::size_t>(k)])], now);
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
      << ", commands " << d->counters.commands << ", refused " << d->counters.refused_total() << ", failsafe engaged "
      << d->failsafe.engagements() << " times\n";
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
