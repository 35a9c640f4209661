// flockxr-soak-clients: the client side of the soak (tests/soak/soak.sh runs the server, the
// fleet and this). For --duration seconds, against one session on 127.0.0.1:
// - `--visitors` members join and leave at random (spectators and operators; operators send
//   markers without holding control and must be refused), some vanishing without a close;
// - two operators hand control to each other over and over (request, grant, keep-alive,
//   markers), checking on every ControlStatus that the lease is consistent: the holder is one
//   of them once the first has acquired it, and the epoch never goes back;
// - one member that never reads, replaced every 20 s.
// Prints one summary line and exits 1 when a check failed: a connection refused, a visitor
// never welcomed, a lease inconsistency, or fewer handovers than one per 10 s.
#include "protocol/codec.hpp"
#include "ws_client.hpp"

#include "flockxr_generated.h"

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace fb = flockxr::wire;
using namespace flockxr;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

/// What every thread counts; read once at the end.
struct Tally {
  std::atomic<std::size_t> joins{0}, connect_failures{0}, unwelcomed{0}, refusals{0}, unexpected_errors{0};
  std::atomic<std::size_t> handovers{0}, lease_violations{0}, frames{0}, non_readers{0};
  std::mutex mutex;
  std::vector<std::string> problems;  ///< the first few, for the summary
  void problem(const std::string& what) {
    std::lock_guard lock(mutex);
    if (problems.size() < 10) problems.push_back(what);
  }
};

struct Target {
  std::string host = "127.0.0.1";
  unsigned short port = 8080;
  std::string session = "paper";
};

protocol::Hello hello_as(const Target& target, session::Role role, const std::string& name) {
  protocol::Hello h;
  h.session = target.session;
  h.role = role;
  h.name = name;
  return h;
}

const fb::Envelope* envelope_of(const std::vector<std::uint8_t>& bytes) {
  flatbuffers::Verifier verifier(bytes.data(), bytes.size());
  return fb::VerifyEnvelopeBuffer(verifier) ? fb::GetEnvelope(bytes.data()) : nullptr;
}

/// Connects and says hello; false (counted) when the server could not be reached.
bool join(client::WsClient& ws, const Target& target, const protocol::Hello& hello, Tally& tally) {
  if (const auto connected = ws.connect(target.host, target.port); !connected) {
    ++tally.connect_failures;
    tally.problem("connect: " + connected.error().reason);
    return false;
  }
  ws.send(hello);
  ++tally.joins;
  return true;
}

/// One visitor: joins, reads for a while, maybe marks without control, leaves (abruptly: the
/// client closes its socket without a close frame).
void visitor(int index, const Target& target, Clock::time_point end, Tally& tally) {
  std::mt19937 rng(static_cast<std::uint32_t>(1000 + index));
  std::uniform_real_distribution<double> stay_s(0.5, 6.0), pause_s(0.0, 1.0), unit(0.0, 1.0);
  while (Clock::now() < end) {
    const bool is_operator = unit(rng) < 0.3;
    client::WsClient ws;
    const auto role = is_operator ? session::Role::kOperator : session::Role::kSpectator;
    if (!join(ws, target, hello_as(target, role, "visitor" + std::to_string(index)), tally)) {
      std::this_thread::sleep_for(200ms);
      continue;
    }
    const auto leave = std::min(end, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(stay_s(rng))));
    bool welcomed = false, marked = false;
    while (Clock::now() < leave && !ws.closed()) {
      auto bytes = ws.receive(50ms);
      if (!bytes) continue;
      ++tally.frames;
      const auto* e = envelope_of(*bytes);
      if (!e) {
        tally.problem("a frame from the server failed verification");
        ++tally.unexpected_errors;
        continue;
      }
      if (e->message_type() == fb::Message::Welcome) welcomed = true;
      if (e->message_type() == fb::Message::Error) {
        const auto code = e->message_as_Error()->code();
        if (code == fb::ErrorCode::NotHolder || code == fb::ErrorCode::StaleEpoch) {
          ++tally.refusals;
        } else {
          ++tally.unexpected_errors;
          const auto* reason = e->message_as_Error()->reason();
          tally.problem(std::string("visitor error ") + fb::EnumNameErrorCode(code) + ": " + (reason ? reason->str() : ""));
        }
      }
      if (welcomed && is_operator && !marked) {
        ws.send(protocol::UserTarget{0, Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d::Zero()});
        marked = true;
      }
    }
    if (!welcomed) {
      ++tally.unwelcomed;
      tally.problem("visitor" + std::to_string(index) + " was never welcomed");
    }
    ws.close();
    std::this_thread::sleep_for(std::chrono::duration<double>(pause_s(rng)));
  }
}

/// One of the two operators who hand control back and forth.
struct Operator {
  client::WsClient ws;
  std::uint64_t member = 0, epoch = 0;
  bool holding = false, request_pending = false;
  std::uint64_t requester = 0;
  Clock::time_point next_keep_alive{};
};

/// Reads what is there for `o`; checks the lease against the two operators' ids.
void pump(Operator& o, const std::uint64_t ids[2], std::uint64_t& last_epoch, bool& ever_held, Tally& tally) {
  while (auto bytes = o.ws.receive(5ms)) {
    ++tally.frames;
    const auto* e = envelope_of(*bytes);
    if (!e) continue;
    if (e->message_type() == fb::Message::Welcome) o.member = e->message_as_Welcome()->member_id();
    if (e->message_type() != fb::Message::ControlStatus) continue;
    const auto* s = e->message_as_ControlStatus();
    if (s->epoch() < last_epoch) {
      ++tally.lease_violations;
      tally.problem("the lease epoch went back from " + std::to_string(last_epoch) + " to " + std::to_string(s->epoch()));
    }
    last_epoch = std::max(last_epoch, s->epoch());
    if (s->has_holder()) {
      ever_held = true;
      if (ids[0] && ids[1] && s->holder() != ids[0] && s->holder() != ids[1]) {
        ++tally.lease_violations;
        tally.problem("control held by member " + std::to_string(s->holder()) + ", not one of the two operators");
      }
    }
    o.holding = s->has_holder() && s->holder() == o.member;
    if (o.holding) o.epoch = s->epoch();
    o.request_pending = o.holding && s->has_request();
    o.requester = s->takeover_requester();
  }
}

/// The two operators: A acquires; then, in turn, the one without control asks for it and the
/// holder grants it. Every grant that lands counts as a handover.
void handover_pair(const Target& target, Clock::time_point end, Tally& tally) {
  Operator ops[2];
  for (int k = 0; k < 2; ++k)
    if (!join(ops[k].ws, target, hello_as(target, session::Role::kOperator, k ? "operator-b" : "operator-a"), tally)) return;
  std::uint64_t ids[2] = {0, 0}, last_epoch[2] = {0, 0};
  bool ever_held[2] = {false, false};
  int expected_holder = -1;
  auto next_request = Clock::now();
  while (Clock::now() < end && !ops[0].ws.closed() && !ops[1].ws.closed()) {
    for (int k = 0; k < 2; ++k) {
      pump(ops[k], ids, last_epoch[k], ever_held[k], tally);
      ids[k] = ops[k].member;
    }
    if (!ids[0] || !ids[1]) continue;
    const auto now = Clock::now();
    if (expected_holder < 0) {
      ops[0].ws.send(protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0});
      expected_holder = 0;
      next_request = now + 1s;
    }
    for (int k = 0; k < 2; ++k) {
      Operator& o = ops[k];
      if (!o.holding) continue;
      if (now >= o.next_keep_alive) {
        o.ws.send(protocol::TakeControl{protocol::ControlAction::kKeepAlive, o.epoch, 0});
        o.ws.send(protocol::UserTarget{o.epoch, Eigen::Vector3d(1.0 + k, 0.0, 1.0), Eigen::Vector3d::Zero()});
        o.next_keep_alive = now + 300ms;
      }
      if (k != expected_holder) {
        expected_holder = k;
        ++tally.handovers;
      }
      if (o.request_pending && o.requester == ids[1 - k]) {
        o.ws.send(protocol::TakeControl{protocol::ControlAction::kGrantTakeover, o.epoch, o.requester});
        o.request_pending = false;
      }
    }
    if (now >= next_request) {
      const int asker = 1 - expected_holder;
      if (!ops[asker].holding) ops[asker].ws.send(protocol::TakeControl{protocol::ControlAction::kRequestTakeover, 0, 0});
      next_request = now + 2s;
    }
  }
  if (ops[0].ws.closed() || ops[1].ws.closed()) {
    ++tally.lease_violations;
    tally.problem("the server closed an operator's connection");
  }
}

/// A member that never reads; replaced every 20 s (the server must not buffer for it without
/// bound, nor let it slow the others).
void non_reader(const Target& target, Clock::time_point end, Tally& tally) {
  while (Clock::now() < end) {
    client::WsClient ws;
    if (join(ws, target, hello_as(target, session::Role::kSpectator, "never-reads"), tally)) ++tally.non_readers;
    const auto replace = std::min(end, Clock::now() + 20s);
    while (Clock::now() < replace) std::this_thread::sleep_for(100ms);
    ws.close();
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The soak's clients: visitors joining and leaving, two operators handing over, one that never reads."};
  Target target;
  int visitors = 50;
  double duration_s = 60.0;
  app.add_option("--host", target.host)->capture_default_str();
  app.add_option("--port", target.port)->required();
  app.add_option("--session", target.session)->capture_default_str();
  app.add_option("--visitors", visitors, "Members joining and leaving at random")->capture_default_str()->check(CLI::Range(0, 500));
  app.add_option("--duration", duration_s, "Seconds")->capture_default_str()->check(CLI::Range(1.0, 86400.0));
  CLI11_PARSE(app, argc, argv);

  Tally tally;
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration_s));
  std::vector<std::thread> threads;
  for (int i = 0; i < visitors; ++i) threads.emplace_back(visitor, i, std::cref(target), end, std::ref(tally));
  threads.emplace_back(handover_pair, std::cref(target), end, std::ref(tally));
  threads.emplace_back(non_reader, std::cref(target), end, std::ref(tally));
  for (auto& t : threads) t.join();

  const auto min_handovers = static_cast<std::size_t>(duration_s / 10.0);
  const bool ok = tally.connect_failures == 0 && tally.unwelcomed == 0 && tally.lease_violations == 0 &&
                  tally.unexpected_errors == 0 && tally.handovers >= min_handovers;
  std::printf("soak clients: %zu joins, %zu frames, %zu handovers (need %zu), %zu refused markers, %zu non-readers; "
              "%zu connect failures, %zu never welcomed, %zu lease violations, %zu unexpected errors\n",
              tally.joins.load(), tally.frames.load(), tally.handovers.load(), min_handovers, tally.refusals.load(),
              tally.non_readers.load(), tally.connect_failures.load(), tally.unwelcomed.load(), tally.lease_violations.load(),
              tally.unexpected_errors.load());
  for (const auto& p : tally.problems) std::printf("  %s\n", p.c_str());
  return ok ? 0 : 1;
}
