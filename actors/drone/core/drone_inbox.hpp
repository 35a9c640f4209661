#pragma once

#include "drone/core/frames.hpp"
#include "drone/core/link_codec.hpp"

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace flockxr::drone {

/// What one drone's link accepted and refused.
struct LinkCounters {
  std::uint64_t odometry = 0;  ///< accepted odometry samples
  std::uint64_t clouds = 0;    ///< accepted clouds
  std::uint64_t commands = 0;  ///< accepted commands
  std::uint64_t dropped_points = 0;  ///< non-finite points dropped from accepted clouds
  std::array<std::uint64_t, kRefusalKinds> refused{};  ///< by Refusal
  std::uint64_t refused_total() const;
  LinkCounters& operator+=(const LinkCounters& o);
};

/// What changed in a drone's presence on the link.
enum class Presence { kUnchanged, kJoined, kLost, kRejoined };

/// The server's side of one drone's link: validates what arrives (odometry in the expected
/// frames, clouds in a known frame, moved into the body), pairs each cloud with the odometry
/// pose nearest to its stamp, and watches for silence (the drone is lost after
/// `lost_after_s` without valid odometry, and rejoins with the next one). Single-threaded.
class DroneInbox {
 public:
  explicit DroneInbox(const LinkLimits& limits = {}, FrameRules frames = {});

  struct Odometry {
    sim::DroneState state;
    double stamp_steady_s = 0.0;  ///< the sample's stamp on this machine's steady clock [s]
    Presence presence = Presence::kUnchanged;
  };
  /// An odometry sample received at `now_steady_s` / `now_wall_s` [s]; none when refused.
  std::optional<Odometry> on_odometry(const OdometryView& odom, double now_steady_s, double now_wall_s);

  struct Cloud {
    std::vector<Eigen::Vector3f> points;  ///< body frame [m]
    Eigen::Isometry3d pose;               ///< body to inertial at the cloud's stamp
  };
  /// A cloud stamped `stamp_s` (the drone's clock) in `frame_id`; none when refused.
  std::optional<Cloud> on_cloud(const PointCloudView& cloud, double stamp_s, std::string_view frame_id = {});

  /// Counts a sample refused before it reached the inbox (PX4's frame conversion).
  void count_refusal(Refusal r) { refuse(r); }

  /// Called periodically: kLost once when the drone has fallen silent.
  Presence check(double now_steady_s);

  bool lost() const { return lost_; }
  bool ever_seen() const { return seen_; }
  const LinkCounters& counters() const { return counters_; }
  /// The refusal of the last refused sample (for logs).
  std::optional<Refusal> last_refusal() const { return last_refusal_; }

 private:
  void refuse(Refusal r);

  LinkLimits limits_;
  FrameRules frames_;
  LinkCounters counters_;
  std::optional<Refusal> last_refusal_;
  struct StampedPose {
    double stamp_s;
    Eigen::Isometry3d pose;
  };
  std::deque<StampedPose> poses_;  ///< the last second or so of odometry poses, by stamp
  double last_odom_steady_s_ = 0.0;
  bool seen_ = false;
  bool lost_ = false;
};

}  // namespace flockxr::drone
