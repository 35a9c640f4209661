// The headless client's CSV files (--record, --record-drones): header and rows as the tests
// and benchmarks that read them expect.
#include "team_csv.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace flockxr;
using Eigen::Vector3d;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

protocol::TeamState team() {
  protocol::TeamState t;
  t.time_s = 12.5;
  t.stamp_s = 100.25;
  t.barycenter = Vector3d(1.5, -0.25, 1);
  t.migration_point = Vector3d(2, 0, 1);
  t.user_force_n = Vector3d(3, 4, 0);
  t.drones.push_back({"drone0", Vector3d(1, 0.5, 1), Vector3d::Zero(), 0.0, false});
  t.drones.push_back({"drone1", Vector3d(2.125, -1, 1.0000001), Vector3d::Zero(), 0.0, true});
  return t;
}

}  // namespace

TEST_CASE("--record: a header, then the team's clock, barycentre, migration point, |F_usr| and the marker") {
  const auto path = (std::filesystem::temp_directory_path() / "flockxr_team_csv_test.csv").string();
  {
    auto csv = client::TeamCsv::open(path);
    REQUIRE(csv.ok());
    csv->write(team(), Vector3d(2.5, 0.125, 1));
  }
  CHECK(read(path) == "t_s,bar_x,bar_y,bar_z,pc_x,pc_y,pc_z,user_force_n,marker_x,marker_y,marker_z\n"
                      "12.5,1.5,-0.25,1,2,0,1,5,2.5,0.125,1\n");
  std::remove(path.c_str());
}

TEST_CASE("--record-drones: one row per drone, 15 digits, lost as 1") {
  const auto path = (std::filesystem::temp_directory_path() / "flockxr_drone_csv_test.csv").string();
  {
    auto csv = client::DroneCsv::open(path);
    REQUIRE(csv.ok());
    csv->write(team(), 1734567890.125, 3.5);
  }
  CHECK(read(path) == "wall_s,time_s,age_ms,id,x,y,z,lost\n"
                      "1734567890.125,12.5,3.5,drone0,1,0.5,1,0\n"
                      "1734567890.125,12.5,3.5,drone1,2.125,-1,1.0000001,1\n");
  std::remove(path.c_str());
}

TEST_CASE("a file that cannot be written is an I/O error that names it") {
  const auto r = client::TeamCsv::open("/nonexistent-dir/team.csv");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().kind == ErrorKind::kIo);
  CHECK(r.error().reason == "cannot write /nonexistent-dir/team.csv");
  CHECK_FALSE(client::DroneCsv::open("/nonexistent-dir/drones.csv").ok());
}
