// flockxr-client: a headless member of a FlockXR session. Joins with any role, prints what
// arrives, can take control and play the scripted operator of a scenario file (the marker),
// and records the team's state to CSV.
#include "protocol/codec.hpp"
#include "run_recorder.hpp"
#include "sim/core/scripted_operator.hpp"
#include "sim/scenario/scenario.hpp"
#include "ws_client.hpp"

#include "flockxr_generated.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace fb = flockxr::wire;
using namespace flockxr;
using Clock = std::chrono::steady_clock;

namespace {

Eigen::Vector3d vec(const fb::Vec3* v) { return v ? Eigen::Vector3d(v->x(), v->y(), v->z()) : Eigen::Vector3d::Zero(); }
std::string str(const flatbuffers::String* s) { return s ? s->str() : std::string(); }
template <typename V>
std::size_t size(const V* v) { return v ? v->size() : 0; }

/// The point of the plan `lead_m` ahead of the point nearest to `p`.
std::optional<Eigen::Vector3d> plan_point(const std::vector<Eigen::Vector3d>& plan, const Eigen::Vector3d& p, double lead_m) {
  if (plan.empty()) return std::nullopt;
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < plan.size(); ++i)
    if ((plan[i] - p).squaredNorm() < (plan[nearest] - p).squaredNorm()) nearest = i;
  for (std::size_t i = nearest; i < plan.size(); ++i)
    if ((plan[i] - plan[nearest]).norm() >= lead_m) return plan[i];
  return plan.back();
}

session::Role role_of(const std::string& s) {
  if (s == "operator") return session::Role::kOperator;
  if (s == "admin") return session::Role::kAdmin;
  return session::Role::kSpectator;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Headless FlockXR client: join a session, watch, take control, play a scripted marker."};
  std::string host = "127.0.0.1", session_name = "paper", role = "spectator", token, name = "flockxr-client";
  std::string script_path, record_path, drones_path, metrics_path;
  int port = 8080;
  double duration_s = 30.0;
  bool take_control = false, quiet = false, tls = false, reconnect = false;
  app.add_option("--host", host)->capture_default_str();
  app.add_option("--port", port)->capture_default_str()->check(CLI::Range(1, 65535));
  app.add_option("--session", session_name)->capture_default_str();
  app.add_option("--role", role, "spectator, operator or admin")->check(CLI::IsMember({"spectator", "operator", "admin"}))
      ->capture_default_str();
  app.add_option("--token", token, "The role's token");
  app.add_option("--name", name)->capture_default_str();
  app.add_flag("--take-control", take_control, "Acquire control and keep it alive");
  app.add_option("--script", script_path, "Scenario file whose operator script drives the marker (implies --take-control)");
  app.add_option("--record", record_path, "CSV file for the team's state");
  app.add_option("--metrics", metrics_path,
                 "With --script: the run's Table II metrics (metric,value rows as flockxr-experiment's table.csv)");
  app.add_option("--record-drones", drones_path,
                 "CSV file with every drone of every TeamState: arrival wall clock, age of its newest drone sample, lost");
  app.add_option("--duration", duration_s, "Seconds to stay (the script also ends at the scenario's goal)")->capture_default_str();
  std::vector<std::string> drone_actions;
  app.add_option("--drone-action", drone_actions,
                 "After joining, ask a drone's autopilot for DRONE:ACTION (arm, disarm, offboard, hold; admins only), in order");
  app.add_flag("--quiet", quiet, "Print only the summary");
  app.add_flag("--tls", tls, "wss:// (the server's certificate is not verified)");
  app.add_flag("--reconnect", reconnect,
               "When the connection drops, join again every 0.5 s until --duration ends (and take control again)");
  CLI11_PARSE(app, argc, argv);

  std::optional<sim::Scenario> scenario;
  if (!metrics_path.empty() && script_path.empty()) {
    std::cerr << "flockxr-client: --metrics needs --script (the scenario's world and goal)\n";
    return 2;
  }
  if (!script_path.empty()) {
    auto loaded = sim::load_scenario(script_path);
    if (!loaded.scenario) {
      std::cerr << "flockxr-client: " << loaded.error << "\n";
      return 2;
    }
    scenario = std::move(loaded.scenario);
    take_control = true;
  }
  std::ofstream record;
  if (!record_path.empty()) {
    record.open(record_path);
    if (!record) {
      std::cerr << "flockxr-client: cannot write " << record_path << "\n";
      return 2;
    }
    record << "t_s,bar_x,bar_y,bar_z,pc_x,pc_y,pc_z,user_force_n,marker_x,marker_y,marker_z\n";
  }

  std::ofstream drones_csv;
  if (!drones_path.empty()) {
    drones_csv.open(drones_path);
    if (!drones_csv) {
      std::cerr << "flockxr-client: cannot write " << drones_path << "\n";
      return 2;
    }
    // wall_s: arrival [s, system clock]; age_ms: arrival minus the team state's newest drone
    // sample stamp (both on this machine's monotonic clock) [ms].
    drones_csv << "wall_s,time_s,age_ms,id,x,y,z,lost\n";
    drones_csv.precision(15);
  }

  protocol::Hello hello;
  hello.session = session_name;
  hello.role = role_of(role);
  hello.token = token;
  hello.name = name;
  auto ws = std::make_unique<client::WsClient>();
  if (const auto e = ws->connect(host, static_cast<unsigned short>(port), "/ws", tls); !e.empty()) {
    std::cerr << "flockxr-client: " << e << "\n";
    return 1;
  }
  ws->send(hello);
  std::size_t rejoins = 0;
  // A new connection and hello after the server went away; false while it is not back.
  auto rejoin = [&] {
    auto fresh = std::make_unique<client::WsClient>();
    if (!fresh->connect(host, static_cast<unsigned short>(port), "/ws", tls).empty()) return false;
    fresh->send(hello);
    ws = std::move(fresh);
    ++rejoins;
    std::cout << "reconnected to " << host << ":" << port << std::endl;
    return true;
  };

  std::optional<sim::ScriptedOperator> person;
  if (scenario) person.emplace(scenario->operator_script);
  std::optional<client::RunRecorder> run;
  if (!metrics_path.empty()) run.emplace(*scenario);
  std::uint64_t member = 0, epoch = 0;
  bool holding = false, reached = false;
  std::vector<Eigen::Vector3d> plan;
  Eigen::Vector3d bar = Eigen::Vector3d::Zero(), marker = Eigen::Vector3d::Zero();
  double last_team_t = -1.0;
  std::string last_control;
  std::size_t frames = 0, bad_frames = 0, errors = 0, team_states = 0, voxels = 0;
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration_s));
  auto next_keep_alive = start, next_print = start;

  while (Clock::now() < end && !reached) {
    if (ws->closed()) {
      if (!reconnect) break;
      holding = false;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      rejoin();
      continue;
    }
    if (auto bytes = ws->receive(std::chrono::milliseconds(20))) {
      ++frames;
      // The server is trusted less than the Verifier: a frame that fails it, or a union
      // member without its table, is counted and skipped.
      flatbuffers::Verifier verifier(bytes->data(), bytes->size());
      if (!fb::VerifyEnvelopeBuffer(verifier) || !fb::GetEnvelope(bytes->data())->message()) {
        ++bad_frames;
        continue;
      }
      const auto* e = fb::GetEnvelope(bytes->data());
      switch (e->message_type()) {
        case fb::Message::Welcome:
          member = e->message_as_Welcome()->member_id();
          std::cout << "joined session '" << session_name << "' as " << role << " (member " << member << ")\n";
          if (take_control) ws->send(protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0});
          for (const auto& a : drone_actions) {
            const auto colon = a.find(':');
            const std::string what = colon == std::string::npos ? "" : a.substr(colon + 1);
            const protocol::DroneActionKind kind = what == "arm"        ? protocol::DroneActionKind::kArm
                                                   : what == "disarm"   ? protocol::DroneActionKind::kDisarm
                                                   : what == "offboard" ? protocol::DroneActionKind::kOffboard
                                                                        : protocol::DroneActionKind::kHold;
            if (what != "arm" && what != "disarm" && what != "offboard" && what != "hold") {
              std::cerr << "flockxr-client: --drone-action " << a << ": expected DRONE:arm|disarm|offboard|hold\n";
              return 2;
            }
            ws->send(protocol::DroneAction{a.substr(0, colon), kind});
          }
          break;
        case fb::Message::DroneReport: {
          const auto* r = e->message_as_DroneReport();
          std::cout << "drone report: " << (r->drone_id() ? r->drone_id()->str() : std::string()) << ": "
                    << (r->text() ? r->text()->str() : std::string()) << "\n";
          break;
        }
        case fb::Message::ControlStatus: {
          const auto* s = e->message_as_ControlStatus();
          holding = s->has_holder() && s->holder() == member;
          if (holding) epoch = s->epoch();
          const std::string line = "control: " + (s->has_holder() ? "held by " + str(s->holder_name()) : std::string("free")) +
                                   " (epoch " + std::to_string(s->epoch()) + ")" + (s->has_request() ? ", takeover requested" : "");
          if (!quiet && line != last_control) std::cout << line << "\n";  // the 1 Hz repeats are not news
          last_control = line;
          break;
        }
        case fb::Message::Error:
          ++errors;
          std::cout << "error " << fb::EnumNameErrorCode(e->message_as_Error()->code()) << ": "
                    << str(e->message_as_Error()->reason()) << "\n";
          break;
        case fb::Message::OccupancySnapshot: voxels = size(e->message_as_OccupancySnapshot()->voxels()); break;
        case fb::Message::OccupancyDelta:
          voxels += size(e->message_as_OccupancyDelta()->added());
          voxels -= std::min<std::size_t>(voxels, size(e->message_as_OccupancyDelta()->removed()));
          break;
        case fb::Message::PlanPath: {
          plan.clear();
          if (const auto* points = e->message_as_PlanPath()->points())
            for (const auto* p : *points) plan.push_back(vec(p));
          break;
        }
        case fb::Message::TeamState: {
          const auto* t = e->message_as_TeamState();
          ++team_states;
          bar = vec(t->barycenter());
          const double dt = last_team_t < 0 ? 0.05 : std::max(1e-3, t->time_s() - last_team_t);
          last_team_t = t->time_s();
          if (person && holding) {
            marker = person->update(dt, bar, plan_point(plan, bar, person->current_lead_m()));
            ws->send(protocol::UserTarget{epoch, marker, person->velocity()});
            reached = (bar - scenario->goal).norm() <= scenario->loop.goal_tolerance_m;
            if (run && t->drones()) {
              std::vector<Eigen::Vector3d> drones;
              for (const auto* d : *t->drones()) drones.push_back(vec(d->position()));
              run->add(t->time_s(), drones, bar, vec(t->migration_point()), marker, vec(t->user_force()).norm());
            }
          }
          if (drones_csv && t->drones()) {
            const double wall = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
            const double age_ms =
                1e3 * (std::chrono::duration<double>(Clock::now().time_since_epoch()).count() - t->stamp_s());
            for (const auto* d : *t->drones()) {
              const auto p = vec(d->position());
              drones_csv << wall << "," << t->time_s() << "," << age_ms << "," << (d->drone_id() ? d->drone_id()->str() : "")
                         << "," << p.x() << "," << p.y() << "," << p.z() << "," << (d->lost() ? 1 : 0) << "\n";
            }
          }
          if (record) {
            const auto pc = vec(t->migration_point());
            record << t->time_s() << "," << bar.x() << "," << bar.y() << "," << bar.z() << "," << pc.x() << "," << pc.y()
                   << "," << pc.z() << "," << vec(t->user_force()).norm() << "," << marker.x() << "," << marker.y() << ","
                   << marker.z() << "\n";
          }
          break;
        }
        default: break;
      }
    }
    const auto now = Clock::now();
    if (holding && now >= next_keep_alive) {
      ws->send(protocol::TakeControl{protocol::ControlAction::kKeepAlive, epoch, 0});
      next_keep_alive = now + std::chrono::milliseconds(500);
    }
    if (!quiet && now >= next_print) {
      std::printf("t=%5.1f s  barycentre (%.2f, %.2f, %.2f)  map %zu voxels  plan %zu points%s\n",
                  std::chrono::duration<double>(now - start).count(), bar.x(), bar.y(), bar.z(), voxels, plan.size(),
                  holding ? "  [in control]" : "");
      next_print = now + std::chrono::seconds(1);
    }
  }
  if (holding) ws->send(protocol::TakeControl{protocol::ControlAction::kRelease, epoch, 0});
  std::printf("summary: %zu frames (%zu failed verification), %zu team states, %zu errors, %zu reconnections, map %zu voxels, %s\n",
              frames, bad_frames, team_states, errors, rejoins, voxels,
              reached ? "reached the goal" : (ws->closed() ? "the server closed the connection" : "time is up"));
  if (run) {
    if (const auto e = run->write_csv(metrics_path); !e.empty()) {
      std::cerr << "flockxr-client: " << e << "\n";
      return 2;
    }
    const auto m = run->metrics();
    std::printf("metrics: %zu samples, distance %.2f m, time %.1f s, min obstacle %.2f m, min inter-agent %.2f m, "
                "mean |F_usr| %.2f N -> %s\n",
                run->samples(), m.distance_traveled_m, m.time_to_goal_s, m.min_obstacle_distance_m,
                m.min_inter_agent_distance_m, m.mean_user_force_n, metrics_path.c_str());
  }
  return ws->closed() && !reached ? 1 : 0;
}
