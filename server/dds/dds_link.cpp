#include "dds/dds_link.hpp"

#include "common/messages.hpp"
#include "dds/wire.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

namespace flockxr::dds {
namespace {

constexpr std::uint32_t kBatch = 16;
constexpr dds_attach_t kStop = -1;

double steady_now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

/// Takes every available sample of `reader` (loaned), calling f(msg) on the valid ones.
template <typename Msg, typename F>
void take_all(dds_entity_t reader, F&& f) {
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    for (dds_return_t k = 0; k < n; ++k)
      if (infos[k].valid_data) f(*static_cast<const Msg*>(samples[k]));
    dds_return_loan(reader, samples, n);
    if (n < static_cast<dds_return_t>(kBatch)) return;
  }
}

}  // namespace

std::variant<std::unique_ptr<DdsLink>, std::string> DdsLink::open(const DdsLinkConfig& config) {
  auto p = make_participant(config.domain);
  if (auto* why = std::get_if<std::string>(&p)) return *why;
  return std::unique_ptr<DdsLink>(new DdsLink(config, std::move(std::get<Entity>(p))));
}

DdsLink::DdsLink(const DdsLinkConfig& config, Entity participant)
    : config_(config), participant_(std::move(participant)), waitset_(dds_create_waitset(participant_.get())) {
  guard_ = dds_create_guardcondition(participant_.get());
  dds_waitset_attach(waitset_.get(), guard_, kStop);
}

DdsLink::~DdsLink() { stop(); }

std::string DdsLink::add_drone(const std::string& id, const std::function<caf::actor(CommandSink)>& spawn) {
  if (thread_.joinable()) return "the DDS link is already running";
  auto d = std::make_unique<Drone>(Drone{id, {}, 0, 0, 0, drone::DroneInbox(config_.limits),
                                         std::make_shared<std::atomic<std::uint64_t>>(0),
                                         std::make_shared<std::atomic<std::uint64_t>>(0), {}});
  const dds_entity_t pp = participant_.get();
  d->odom = make_reader(pp, odometry_type(), topic_name(id, "odom"), Profile::kSensorData);
  d->cloud = make_reader(pp, cloud_type(), topic_name(id, "cloud"), Profile::kSensorData);
  d->cmd = make_writer(pp, command_type(), topic_name(id, "cmd"), Profile::kDefault);
  for (dds_entity_t e : {d->odom, d->cloud, d->cmd})
    if (e < 0) return "drone '" + id + "': cannot create its DDS reader or writer: " + dds_strretcode(e);
  const auto index = static_cast<dds_attach_t>(drones_.size());
  dds_waitset_attach(waitset_.get(), dds_create_readcondition(d->odom, DDS_ANY_STATE), 2 * index);
  dds_waitset_attach(waitset_.get(), dds_create_readcondition(d->cloud, DDS_ANY_STATE), 2 * index + 1);

  CommandSink sink = [writer = d->cmd, out = std::make_shared<CommandOut>(id), mutex = std::make_shared<std::mutex>(),
                      written = d->commands_written, errors = d->command_errors](const sim::DroneCommand& c) {
    std::lock_guard<std::mutex> lock(*mutex);  // one message buffer per drone
    if (dds_write(writer, &out->set(c, wall_now_s())) == DDS_RETCODE_OK) ++*written;
    else ++*errors;
  };
  d->actor = spawn(std::move(sink));
  drones_.push_back(std::move(d));
  return "";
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

void DdsLink::take_odometry(std::size_t i) {
  Drone& d = *drones_[i];
  take_all<OdometryMsg>(d.odom, [&](const OdometryMsg& m) {
    const auto odom = view(m);
    const double wall = wall_now_s();
    const auto got = d.inbox.on_odometry(odom, steady_now_s(), wall);
    if (!got) return;
    const double age_ms = std::max(0.0, 1e3 * (wall - odom.stamp_s));
    ++odometry_age_[std::min(odometry_age_.size() - 1, static_cast<std::size_t>(age_ms / kAgeBinMs))];
    if (config_.verbose && got->presence != drone::Presence::kUnchanged)
      std::printf("dds: drone '%s' %s\n", d.id.c_str(), got->presence == drone::Presence::kJoined ? "joined" : "rejoined");
    caf::anon_send(d.actor, actors::odom_atom::value, got->state, got->stamp_steady_s);
  });
}

void DdsLink::take_clouds(std::size_t i) {
  Drone& d = *drones_[i];
  std::vector<drone::PointFieldView> fields;
  take_all<CloudMsg>(d.cloud, [&](const CloudMsg& m) {
    auto got = d.inbox.on_cloud(view(m, fields), seconds(m.header.stamp));
    if (!got) return;
    caf::anon_send(d.actor, actors::cloud_atom::value,
                   actors::Cloud{std::make_shared<const std::vector<Eigen::Vector3f>>(std::move(got->points))}, got->pose);
  });
}

void DdsLink::run() {
  std::vector<dds_attach_t> triggered(2 * drones_.size() + 1);
  double next_check = steady_now_s();
  while (!stop_) {
    const dds_return_t n = dds_waitset_wait(waitset_.get(), triggered.data(), triggered.size(),
                                            static_cast<dds_duration_t>(config_.watchdog_period_s * 1e9));
    for (dds_return_t k = 0; k < n && !stop_; ++k) {
      if (triggered[static_cast<std::size_t>(k)] == kStop) continue;
      const auto a = static_cast<std::size_t>(triggered[static_cast<std::size_t>(k)]);
      if (a % 2 == 0) take_odometry(a / 2);
      else take_clouds(a / 2);
    }
    const double now = steady_now_s();
    for (auto& d : drones_) {
      if (config_.verbose) {
        if (const auto r = d->inbox.last_refusal(); r && !d->reported[static_cast<std::size_t>(*r)]) {
          d->reported[static_cast<std::size_t>(*r)] = true;
          std::printf("dds: drone '%s': refused a sample (%s); further ones are counted\n", d->id.c_str(), drone::to_string(*r));
        }
      }
    }
    if (now < next_check) continue;
    next_check = now + config_.watchdog_period_s;
    for (auto& d : drones_) {
      if (d->inbox.check(now) != drone::Presence::kLost) continue;
      if (config_.verbose)
        std::printf("dds: drone '%s' lost (silent for %.2f s)\n", d->id.c_str(), config_.limits.lost_after_s);
      caf::anon_send(d->actor, actors::lost_atom::value);
    }
    std::fflush(stdout);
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
