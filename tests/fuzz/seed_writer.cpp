// flockxr_fuzz_seeds <corpus folder>: writes the binary seeds of tests/fuzz/corpus/ with the
// project's own encoders, so that they stay valid when the schemas change: protocol/ (one
// frame per client message, a server frame that clients may not send, and the regression
// inputs of issue 11) and dds_sample/
// (odometry, clouds and commands as a writer serializes them, each prefixed by the topic
// byte of dds_sample_fuzzer.cpp). The YAML and HTTP seeds are plain text files.
#include "cdr_sample.hpp"
#include "dds/wire.hpp"
#include "protocol/codec.hpp"

#include "flockxr_generated.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace flockxr;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& file, const std::vector<std::uint8_t>& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void protocol_seeds(const fs::path& dir) {
  using namespace protocol;
  const Eigen::Vector3d p(1.5, -2.0, 1.0), v(0.1, 0.0, 0.0);
  const auto put = [&](const char* name, const Frame& f) { write(dir / name, *f); };
  put("hello-operator", encode_client(Hello{kProtocolVersion, "paper", session::Role::kOperator, "secret", "ada"}));
  put("hello-spectator", encode_client(Hello{kProtocolVersion, "paper", session::Role::kSpectator, "", ""}));
  put("take-control-acquire", encode_client(TakeControl{ControlAction::kAcquire, 0, 0}));
  put("take-control-grant", encode_client(TakeControl{ControlAction::kGrantTakeover, 7, 42}));
  put("user-target", encode_client(UserTarget{3, p, v}));
  put("final-goal", encode_client(FinalGoal{3, p}));
  put("ping", encode_client(Ping{99, 12.5}));
  put("member-pose", encode_client(MemberPose{HeadPose{p, {0.0, 0.0, 0.0, 1.0}}, p}));
  put("member-pose-empty", encode_client(MemberPose{}));
  put("server-welcome", encode_welcome(Welcome{"paper", session::Role::kOperator, 1, 0.5}));
  // Regression inputs (issue 11): an envelope whose union type is set but whose table is
  // absent passes the Verifier; the decoder must refuse it. Byte 23 is the union type.
  std::vector<std::uint8_t> no_table = {0x10, 0x00, 0x00, 0x00, 0x46, 0x58, 0x52, 0x31, 0x08, 0x00, 0x08, 0x00,
                                        0x00, 0x00, 0x07, 0x00, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01};
  const std::pair<const char*, wire::Message> kinds[] = {
      {"hello", wire::Message::Hello},           {"take-control", wire::Message::TakeControl},
      {"user-target", wire::Message::UserTarget}, {"final-goal", wire::Message::FinalGoal},
      {"ping", wire::Message::Ping},             {"member-pose", wire::Message::MemberPose}};
  for (const auto& [name, type] : kinds) {
    no_table[23] = static_cast<std::uint8_t>(type);
    write(dir / (std::string("regression-no-table-") + name), no_table);
  }
}

template <typename Msg>
void put_sample(const fs::path& file, std::uint8_t topic, const Msg& msg, const dds_topic_descriptor_t& type) {
  std::vector<std::uint8_t> bytes{topic};
  const auto cdr = fuzz::write_cdr(&msg, type);
  bytes.insert(bytes.end(), cdr.begin(), cdr.end());
  write(file, bytes);
}

void dds_seeds(const fs::path& dir) {
  sim::DroneState state;
  state.p = {1.0, 2.0, 1.5};
  state.v = {0.5, 0.0, 0.1};
  state.yaw_rad = 0.3;
  dds::OdometryOut odom("map", "drone0/base_link");
  put_sample(dir / "odometry", 0, odom.set(drone::encode_odometry(state, 1000.25)), dds::odometry_type());

  dds::CloudOut cloud("drone0/base_link");
  const std::vector<Eigen::Vector3f> points = {{1.0f, 0.0f, 0.5f}, {2.0f, -1.0f, 0.0f}, {0.5f, 0.5f, 3.0f}};
  put_sample(dir / "cloud-3-points", 1, cloud.set(points, 1000.25), dds::cloud_type());
  put_sample(dir / "cloud-empty", 1, cloud.set({}, 1000.25), dds::cloud_type());

  dds::CommandOut command("drone0");
  put_sample(dir / "command", 2, command.set(sim::DroneCommand{state.p, state.v, {0.0, 0.0, 0.2}}, 1000.25),
             dds::command_type());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus folder>\n", argv[0]);
    return 2;
  }
  const fs::path root = argv[1];
  protocol_seeds(root / "protocol");
  dds_seeds(root / "dds_sample");
  std::printf("seeds written under %s\n", root.c_str());
  return 0;
}
