#include "sim/scenario/drone_entry.hpp"

#include "sim/scenario/ros_names.hpp"

#include <cmath>
#include <set>

namespace flockxr::sim {
namespace {

using config::Section;

const char* kKnownProfiles = "expected ros2, mavros or px4";

/// The profile's names for a drone in namespace `ns` with id `id`.
void default_names(DdsDroneLink& l, const std::string& id) {
  switch (l.profile) {
    case LinkProfile::kRos2:
      l.odom_topic = l.ns + "/odom";
      l.cmd_topic = l.ns + "/cmd";
      l.body_frame = id + "/base_link";
      break;
    case LinkProfile::kMavros:  // MAVROS' defaults: local_position frame_id map, tf.child_frame_id base_link
      l.odom_topic = l.ns + "/mavros/local_position/odom";
      l.cmd_topic = l.ns + "/mavros/setpoint_trajectory/local";
      l.body_frame = "base_link";
      break;
    case LinkProfile::kPx4:
      l.odom_topic = l.px4_topic("out/vehicle_odometry");
      l.cmd_topic = l.px4_topic("in/trajectory_setpoint");
      l.body_frame = id + "/base_link";  // of the clouds only: PX4's odometry has no frame ids
      break;
  }
  l.cloud_topic = l.ns + "/cloud";
  l.odom_frame = "map";
}

void read_topic(Section& s, const std::string& key, std::string& topic) {
  s.read(key, topic);
  if (const auto valid = validate_ros_topic_name(topic); !valid)
    s.fail(key, "'" + topic + "' is not a ROS 2 topic name: " + valid.error().reason);
}

void read_frame(Section& s, const std::string& key, std::string& frame) {
  s.read(key, frame);
  if (frame.empty()) s.fail(key, "must not be empty");
}

CloudFrame read_cloud_frame(Section& f) {
  CloudFrame out;
  f.require("frame_id");
  read_frame(f, "frame_id", out.frame_id);
  Eigen::Vector3d t = Eigen::Vector3d::Zero(), rpy_deg = Eigen::Vector3d::Zero();
  f.read("translation_m", t);
  f.read("rpy_deg", rpy_deg);
  const Eigen::Vector3d rpy = rpy_deg * (M_PI / 180.0);
  out.to_body = Eigen::Isometry3d::Identity();
  out.to_body.translate(t);
  out.to_body.rotate(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
  return out;
}

/// The link keys of a `link: dds` entry (profile, namespace, topics, frames, px4_system_id).
DdsDroneLink read_dds_link(Section& d, const std::string& id) {
  DdsDroneLink l;
  std::string profile = "ros2";
  d.read("profile", profile);
  if (profile == "ros2") l.profile = LinkProfile::kRos2;
  else if (profile == "mavros") l.profile = LinkProfile::kMavros;
  else if (profile == "px4") l.profile = LinkProfile::kPx4;
  else d.fail("profile", kKnownProfiles);
  l.ns = "/" + id;
  d.read("namespace", l.ns);
  if (const auto valid = validate_ros_namespace(l.ns); !valid)
    d.fail("namespace", "'" + l.ns + "' is not a ROS 2 namespace: " + valid.error().reason);
  default_names(l, id);
  {
    Section t(d.get("topics"), d.child("topics"));
    read_topic(t, "odom", l.odom_topic);
    read_topic(t, "cloud", l.cloud_topic);
    read_topic(t, "cmd", l.cmd_topic);
    t.finish();
  }
  {
    Section f(d.get("frames"), d.child("frames"));
    read_frame(f, "odom", l.odom_frame);
    read_frame(f, "body", l.body_frame);
    std::set<std::string> seen{l.body_frame};
    f.for_each("clouds", [&](Section& c) {
      l.cloud_frames.push_back(read_cloud_frame(c));
      if (!seen.insert(l.cloud_frames.back().frame_id).second)
        c.fail("frame_id", "'" + l.cloud_frames.back().frame_id + "' is the body frame or listed twice");
    });
    f.finish();
  }
  int system_id = l.px4_system_id;
  d.read("px4_system_id", system_id);
  if (system_id < 1 || system_id > 255) d.fail("px4_system_id", "must be in 1..255 (PX4's MAV_SYS_ID)");
  if (l.profile != LinkProfile::kPx4 && d.get("px4_system_id")) d.fail("px4_system_id", "only for profile: px4");
  l.px4_system_id = static_cast<std::uint8_t>(system_id);
  return l;
}

}  // namespace

const char* to_string(LinkProfile p) {
  switch (p) {
    case LinkProfile::kRos2: return "ros2";
    case LinkProfile::kMavros: return "mavros";
    case LinkProfile::kPx4: return "px4";
  }
  return "unknown";
}

void read_drones(const YAML::Node& list, Section& parent, std::vector<DroneSpawn>& drones) {
  if (!list.IsSequence() || list.size() == 0) parent.fail("drones", "expected a non-empty list");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Section d(list[i], parent.child("drones[" + std::to_string(i) + "]"));
    DroneSpawn spawn;
    spawn.id = "drone" + std::to_string(i);
    d.read("id", spawn.id);
    // Every id is a ROS 2 name part: it names the drone's namespace and frames on the link.
    if (const auto valid = validate_ros_name_token(spawn.id); !valid)
      d.fail("id", "'" + spawn.id + "' is not a ROS 2 name: " + valid.error().reason);
    d.require("position");
    d.read("position", spawn.position);
    double yaw_deg = 0.0;
    d.read("yaw_deg", yaw_deg);
    spawn.yaw_rad = yaw_deg * M_PI / 180.0;
    if (!ids.insert(spawn.id).second) d.fail("id", "'" + spawn.id + "' is used twice");
    std::string link = "sim";
    d.read("link", link);
    if (link == "dds") spawn.link = DroneLink::kDds;
    else if (link != "sim") d.fail("link", "expected sim or dds");
    if (spawn.link == DroneLink::kDds) {
      spawn.dds = read_dds_link(d, spawn.id);
    } else {
      for (const char* key : {"profile", "namespace", "topics", "frames", "px4_system_id"})
        if (d.get(key)) d.fail(key, "only for link: dds");
      // The ros2 names, for flockxr-dronesim --all, which flies sim drones over the link too.
      spawn.dds.ns = "/" + spawn.id;
      default_names(spawn.dds, spawn.id);
    }
    d.finish();
    drones.push_back(spawn);
  }
}

}  // namespace flockxr::sim
