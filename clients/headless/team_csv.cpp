#include "team_csv.hpp"

#include <utility>

namespace flockxr::client {

namespace {

/// `path` created for writing, or the error.
Result<std::ofstream> create(const std::string& path) {
  std::ofstream out(path);
  if (!out) return io_error("cannot write " + path);
  return out;
}

}  // namespace

Result<TeamCsv> TeamCsv::open(const std::string& path) {
  auto out = create(path);
  if (!out) return out.error();
  *out << "t_s,bar_x,bar_y,bar_z,pc_x,pc_y,pc_z,user_force_n,marker_x,marker_y,marker_z\n";
  return TeamCsv(std::move(*out));
}

void TeamCsv::write(const protocol::TeamState& t, const Eigen::Vector3d& marker) {
  const auto& bar = t.barycenter;
  const auto& pc = t.migration_point;
  out_ << t.time_s << "," << bar.x() << "," << bar.y() << "," << bar.z() << "," << pc.x() << "," << pc.y() << "," << pc.z()
       << "," << t.user_force_n.norm() << "," << marker.x() << "," << marker.y() << "," << marker.z() << "\n";
}

Result<DroneCsv> DroneCsv::open(const std::string& path) {
  auto out = create(path);
  if (!out) return out.error();
  *out << "wall_s,time_s,age_ms,id,x,y,z,lost\n";
  out->precision(15);
  return DroneCsv(std::move(*out));
}

void DroneCsv::write(const protocol::TeamState& t, double wall_s, double age_ms) {
  for (const auto& d : t.drones) {
    const auto& p = d.position;
    out_ << wall_s << "," << t.time_s << "," << age_ms << "," << d.id << "," << p.x() << "," << p.y() << "," << p.z() << ","
         << (d.lost ? 1 : 0) << "\n";
  }
}

}  // namespace flockxr::client
