#include "admittance/core/admittance_controller.hpp"
#include "admittance/core/path_reference.hpp"
#include "admittance/core/plan_repulsion.hpp"
#include "admittance/core/repulsion.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace flockxr::admittance;
using Eigen::Vector3d;

namespace {
/// A wall of voxel centres on the plane x = x0 (|y| <= 1.6, z in [-0.6, 2.6]), 0.2 m apart.
std::vector<Vector3d> wall(double x0) {
  std::vector<Vector3d> v;
  for (int i = -8; i <= 8; ++i)
    for (int k = -8; k <= 8; ++k) v.emplace_back(x0, 0.2 * i, 1.0 + 0.2 * k);
  return v;
}
}  // namespace

TEST_CASE("without force the migration point converges to the reference") {
  AdmittanceController vac;
  vac.reset(Vector3d(1.0, -0.5, 1.2), Vector3d(0, 0, 1));
  for (int i = 0; i < 50 * 30; ++i) vac.step(Vector3d(0, 0, 1), Vector3d::UnitX(), Vector3d::Zero(), Vector3d::Zero(), 0.02);
  CHECK((vac.state().p_c - Vector3d(0, 0, 1)).norm() < 1e-3);
  CHECK(vac.state().v_c.norm() < 1e-3);
}

TEST_CASE("a constant pull settles at the offset F / K") {
  AdmittanceConfig c;
  c.stiffness_n_per_m = 5.0;
  c.max_offset_m = 10.0;
  AdmittanceController vac(c);
  vac.reset(Vector3d::Zero(), Vector3d::Zero());
  const Vector3d pull(0.0, 2.0, 0.0);
  for (int i = 0; i < 50 * 60; ++i) vac.step(Vector3d::Zero(), Vector3d::UnitX(), pull, Vector3d::Zero(), 0.02);
  CHECK(vac.state().p_c.y() == doctest::Approx(2.0 / 5.0).epsilon(1e-3));
  CHECK(vac.state().p_c.x() == doctest::Approx(0.0));
}

TEST_CASE("damping grows when the pull leaves the path") {
  AdmittanceController vac;
  vac.reset(Vector3d::Zero(), Vector3d::Zero());
  const auto& c = vac.config();
  vac.step(Vector3d::Zero(), Vector3d::UnitX(), Vector3d(1, 0, 0), Vector3d::Zero(), 0.02);
  CHECK(vac.state().damping == doctest::Approx(c.damping_min_n_s_per_m));
  vac.step(Vector3d::Zero(), Vector3d::UnitX(), Vector3d(0, 1, 0), Vector3d::Zero(), 0.02);
  CHECK(vac.state().damping == doctest::Approx(0.5 * (c.damping_min_n_s_per_m + c.damping_max_n_s_per_m)));
  vac.step(Vector3d::Zero(), Vector3d::UnitX(), Vector3d(-1, 0, 0), Vector3d::Zero(), 0.02);
  CHECK(vac.state().damping == doctest::Approx(c.damping_max_n_s_per_m));
}

TEST_CASE("the controller stays stable and within its limits over long runs at 50 Hz and 200 Hz") {
  for (const double rate : {50.0, 200.0, 5.0}) {
    AdmittanceConfig c;
    c.mass_kg = 0.2;  // stiff and light: an explicit scheme would blow up at 5 Hz
    c.stiffness_n_per_m = 50.0;
    AdmittanceController vac(c);
    vac.reset(Vector3d::Zero(), Vector3d::Zero());
    double worst_speed = 0.0, worst_offset = 0.0, worst_accel = 0.0;
    const int steps = static_cast<int>(600 * rate);  // ten minutes
    for (int i = 0; i < steps; ++i) {
      const double t = i / rate;
      const Vector3d p_r(0.2 * t, std::sin(0.3 * t), 1.0);
      const Vector3d pull(3.0 * std::sin(1.7 * t), 2.0 * std::cos(0.9 * t), 0.0);
      const AdmittanceState before = vac.state();
      // Released for a while now and then: holding stays within the same limits.
      if (i % static_cast<int>(20 * rate) < static_cast<int>(3 * rate)) {
        vac.hold(1.0 / rate);
      } else {
        if (i % static_cast<int>(20 * rate) == static_cast<int>(3 * rate)) vac.rebase(p_r);
        vac.step(p_r, Vector3d::UnitX(), pull, Vector3d::Zero(), 1.0 / rate);
      }
      REQUIRE(vac.state().p_c.allFinite());
      // p_c moves by exactly v_c dt: it never jumps.
      REQUIRE((vac.state().p_c - before.p_c - vac.state().v_c / rate).norm() < 1e-9);
      worst_speed = std::max(worst_speed, vac.state().v_c.norm());
      worst_accel = std::max(worst_accel, (vac.state().v_c - before.v_c).norm() * rate);
      worst_offset = std::max(worst_offset, vac.state().offset.norm());
    }
    CHECK(worst_speed <= c.max_speed_mps + 1e-9);
    CHECK(worst_accel <= c.max_accel_mps2 + 1e-9);
    CHECK(worst_offset <= c.max_offset_m + 0.05);  // the acceleration limit lets p_c trail a moving p_r a little
  }
}

TEST_CASE("bad input never corrupts the controller") {
  AdmittanceController vac;
  vac.reset(Vector3d(1, 1, 1), Vector3d(1, 1, 1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  vac.step(Vector3d(1, 1, 1), Vector3d::UnitX(), Vector3d(nan, 0, 0), Vector3d(0, nan, 0), 0.02);
  vac.step(Vector3d(1, 1, 1), Vector3d::UnitX(), Vector3d::Zero(), Vector3d::Zero(), -1.0);
  CHECK(vac.state().p_c.isApprox(Vector3d(1, 1, 1)));
  AdmittanceConfig broken;
  broken.mass_kg = 0.0;
  CHECK_THROWS_AS(AdmittanceController{broken}, std::invalid_argument);
  CHECK(user_force(Vector3d(nan, 0, 0), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), {}).isZero());
}

TEST_CASE("the user force pulls toward the marker and is capped") {
  UserForceGains g;
  g.kp_n_per_m = 2.0;
  g.kd_n_s_per_m = 0.5;
  g.max_force_n = 3.0;
  const Vector3d f = user_force(Vector3d(1, 0, 1), Vector3d::Zero(), Vector3d(0, 0, 1), Vector3d(0.2, 0, 0), g);
  CHECK(f.x() == doctest::Approx(2.0 - 0.1));
  const Vector3d far = user_force(Vector3d(10, 0, 1), Vector3d::Zero(), Vector3d(0, 0, 1), Vector3d::Zero(), g);
  CHECK(far.norm() == doctest::Approx(3.0));
}

TEST_CASE("repulsion follows eq. 3 and a wall pushes like its nearest point") {
  RepulsionConfig c;
  CHECK(voxel_repulsion(0.0, c) == doctest::Approx(25.0));
  CHECK(voxel_repulsion(3.0, c) == 0.0);
  const auto voxels = wall(2.0);
  const Vector3d p(1.0, 0.0, 1.0);
  const Vector3d f = repulsion_force(p, voxels, c);
  CHECK(f.x() < 0.0);  // away from the wall
  CHECK(std::abs(f.y()) < 1e-9);
  CHECK(f.norm() == doctest::Approx(voxel_repulsion(0.9, c)).epsilon(1e-6));  // nearest face at 0.9 m
  c.aggregation = RepulsionAggregation::kSumCapped;
  CHECK(repulsion_force(p, voxels, c).norm() == doctest::Approx(25.0));  // the plain sum saturates
  // A symmetric gap cancels.
  std::vector<Vector3d> gap;
  for (double x = -1.0; x <= 1.0; x += 0.2) {
    gap.emplace_back(x, 0.8, 1.0);
    gap.emplace_back(x, -0.8, 1.0);
  }
  CHECK(repulsion_force(Vector3d(0, 0, 1), gap, RepulsionConfig{}).norm() < 1e-9);
  // The ground does not push.
  CHECK(repulsion_force(Vector3d(0, 0, 1), std::vector<Vector3d>{Vector3d(0, 0, 0.1)}, RepulsionConfig{}).isZero());
}

TEST_CASE("repulsion pushes the migration point away from a wall and never through it") {
  AdmittanceConfig ac;
  AdmittanceController vac(ac);
  const RepulsionConfig rc;
  const auto voxels = wall(1.0);  // wall face at x = 0.9
  vac.reset(Vector3d(0.3, 0, 1), Vector3d(0.3, 0, 1));
  UserForceGains g;  // pulled hard into the wall (capped at 10 N < F_s)
  double closest = 1e9;
  for (int i = 0; i < 50 * 60; ++i) {
    const Vector3d p_c = vac.state().p_c;
    const Vector3d pull = user_force(Vector3d(5, 0, 1), Vector3d::Zero(), p_c, Vector3d::Zero(), g);
    vac.step(Vector3d(0.3, 0, 1), Vector3d::UnitX(), pull, repulsion_force(p_c, voxels, rc), 0.02);
    closest = std::min(closest, 0.9 - vac.state().p_c.x());
  }
  CHECK(closest > 0.0);                  // never reached the wall
  CHECK(vac.state().p_c.x() > 0.3);      // the pull moved it toward the wall ...
  CHECK(vac.state().p_c.x() < 0.9);      // ... but not through
  // Without the pull, the wall alone pushes p_c back behind the reference.
  AdmittanceController alone(ac);
  alone.reset(Vector3d(0.3, 0, 1), Vector3d(0.3, 0, 1));
  for (int i = 0; i < 500; ++i)
    alone.step(Vector3d(0.3, 0, 1), Vector3d::UnitX(), Vector3d::Zero(),
               repulsion_force(alone.state().p_c, voxels, rc), 0.02);
  CHECK(alone.state().p_c.x() < 0.3);
}

TEST_CASE("the reference advances along the plan and restarts on a new one") {
  using flockxr::planner::ControlOrder;
  using flockxr::planner::Primitive;
  using flockxr::planner::Trajectory;
  const Primitive straight{{Vector3d(0, 0, 1), Vector3d(0.5, 0, 0), Vector3d::Zero()}, Vector3d::Zero(), 4.0,
                           ControlOrder::kAcceleration};
  PathReference ref;
  ref.set_path(Trajectory({straight}), Vector3d(0, 0.3, 1));
  CHECK(ref.position().x() == doctest::Approx(0.0).epsilon(0.02));
  ref.update(Vector3d(1.0, 0.4, 1));
  CHECK(ref.position().x() == doctest::Approx(1.0).epsilon(0.02));
  ref.update(Vector3d(0.2, 0.0, 1));  // the team fell back: p_r does not
  CHECK(ref.position().x() == doctest::Approx(1.0).epsilon(0.02));
  CHECK(ref.direction().isApprox(Vector3d::UnitX()));
  CHECK(ref.point_ahead(0.5)->x() == doctest::Approx(1.5).epsilon(0.03));
  // A replan from where the team is: the reference restarts at the new plan's start.
  const Primitive turn{{Vector3d(1.0, 0.4, 1), Vector3d(0, 0.5, 0), Vector3d::Zero()}, Vector3d::Zero(), 4.0,
                       ControlOrder::kAcceleration};
  ref.set_path(Trajectory({turn}), Vector3d(1.0, 0.4, 1));
  CHECK(ref.position().isApprox(Vector3d(1.0, 0.4, 1), 1e-6));
  CHECK(ref.direction().isApprox(Vector3d::UnitY()));
}

TEST_CASE("released, the migration point comes to rest within its limits and stays where it is") {
  AdmittanceConfig c;
  c.max_accel_mps2 = 0.8;
  AdmittanceController vac(c);
  vac.reset(Vector3d::Zero(), Vector3d::Zero());
  // GIVEN a pull forward along the plan, with p_r following a little behind
  Vector3d p_r = Vector3d::Zero();
  for (int i = 0; i < 250; ++i) {
    p_r.x() = std::max(p_r.x(), vac.state().p_c.x() - 0.8);
    vac.step(p_r, Vector3d::UnitX(), Vector3d(8, 0, 0), Vector3d::Zero(), 0.02);
  }
  const double speed = vac.state().v_c.norm();
  REQUIRE(speed > 0.5);
  REQUIRE(vac.state().offset.x() > 0.5);
  // WHEN the operator lets go
  const double x_release = vac.state().p_c.x();
  double previous_speed = speed;
  for (int i = 0; i < 500; ++i) {
    const Vector3d v_before = vac.state().v_c;
    vac.hold(0.02);
    // THEN p_c only slows down, never faster than the limit, never turns back
    CHECK((vac.state().v_c - v_before).norm() <= c.max_accel_mps2 * 0.02 + 1e-12);
    CHECK(vac.state().v_c.norm() <= previous_speed + 1e-12);
    CHECK(vac.state().v_c.x() >= 0.0);
    previous_speed = vac.state().v_c.norm();
  }
  // ... and rests within its braking distance, v^2 / 2a, of where it was let go
  CHECK(vac.state().v_c.norm() == 0.0);
  const double stop = vac.state().p_c.x() - x_release;
  CHECK(stop <= speed * speed / (2 * c.max_accel_mps2) + speed * 0.02 + 1e-9);
  CHECK(stop >= 0.0);
  // Resuming from the held point (rebased there) does not move it at the first step
  const Vector3d held = vac.state().p_c;
  vac.rebase(held);
  vac.step(held, Vector3d::UnitX(), Vector3d::Zero(), Vector3d::Zero(), 0.02);
  CHECK((vac.state().p_c - held).norm() < 1e-12);
}

namespace {
/// Voxel centres of two columns 0.6 m deep at x in [2.4, 3.0], z in [0.3, 2.1], with a gap of
/// `width_m` centred on y = `centre_y` (0.2 m voxels, faces on voxel boundaries).
std::vector<Vector3d> gap_columns(double centre_y, double width_m) {
  std::vector<Vector3d> v;
  for (double x = 2.5; x < 3.0; x += 0.2)
    for (double z = 0.5; z < 2.1; z += 0.2)
      for (int k = 0; k < 5; ++k) {
        v.emplace_back(x, centre_y + 0.5 * width_m + 0.1 + 0.2 * k, z);
        v.emplace_back(x, centre_y - 0.5 * width_m - 0.1 - 0.2 * k, z);
      }
  return v;
}
}  // namespace

TEST_CASE("along a plan through a gap, eq. 3 no longer holds the migration point back at the mouth") {
  using flockxr::planner::ControlOrder;
  using flockxr::planner::Primitive;
  using flockxr::planner::Trajectory;
  // GIVEN a 1.4 m gap centred at y = 0.9, and a plan straight through it at y = 0.9
  const auto voxels = gap_columns(0.9, 1.4);
  const Primitive through{{Vector3d(0, 0.9, 1), Vector3d(0.5, 0, 0), Vector3d::Zero()}, Vector3d::Zero(), 12.0,
                          ControlOrder::kAcceleration};
  PathReference ref;
  ref.set_path(Trajectory({through}), Vector3d(1.5, 0.9, 1));
  const RepulsionConfig rc;
  const Vector3d mouth(2.0, 0.9, 1.0);
  const Vector3d raw = repulsion_force(mouth, voxels, rc);
  // eq. 3 at the mouth: the sides cancel across, and push back as hard as the operator's cap
  CHECK(std::abs(raw.y()) < 1e-9);
  CHECK(raw.x() < -0.5 * UserForceGains{}.max_force_n);
  // WHEN p_c is on the plan, THEN nothing holds it back, nothing pushes it sideways
  const Vector3d on_plan = repulsion_across_plan(raw, ref.nearest_ahead(mouth), 0.5);
  CHECK(on_plan.x() == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(on_plan.norm() < 1e-6 + std::abs(raw.z()));
  // WHEN p_c is dragged toward a column inside the gap, THEN eq. 3 pushes it back across the plan
  const Vector3d beside(2.7, 1.3, 1.0);
  const Vector3d f_beside = repulsion_across_plan(repulsion_force(beside, voxels, rc), ref.nearest_ahead(beside), 0.5);
  CHECK(f_beside.y() < -5.0);
  // WHEN p_c is off the plan by the plan's clearance or more, THEN eq. 3 acts unchanged
  const Vector3d off(2.0, 0.3, 1.0);
  const Vector3d f_off = repulsion_force(off, voxels, rc);
  CHECK(repulsion_across_plan(f_off, ref.nearest_ahead(off), 0.5).isApprox(f_off));
  // ... and at the plan's end (nothing ahead to follow), and without a plan
  PathReference ends_here;
  const Primitive short_plan{{Vector3d(0, 0.9, 1), Vector3d(0.5, 0, 0), Vector3d::Zero()}, Vector3d::Zero(), 4.0,
                             ControlOrder::kAcceleration};
  ends_here.set_path(Trajectory({short_plan}), Vector3d(1.9, 0.9, 1));
  CHECK(repulsion_across_plan(raw, ends_here.nearest_ahead(mouth), 0.5).isApprox(raw));
  CHECK(repulsion_across_plan(raw, std::nullopt, 0.5).isApprox(raw));
  CHECK(repulsion_across_plan(raw, ref.nearest_ahead(mouth), 0.0).isApprox(raw));
}

TEST_CASE("the plan's direction is its chord where it starts at rest, and p_r can be re-anchored at a held point") {
  using flockxr::planner::ControlOrder;
  using flockxr::planner::Primitive;
  using flockxr::planner::Trajectory;
  // A plan from rest accelerating along +y: at its start the velocity is zero.
  const Primitive from_rest{{Vector3d(0, 0, 1), Vector3d::Zero(), Vector3d::Zero()}, Vector3d(0, 0.3, 0), 4.0,
                            ControlOrder::kAcceleration};
  PathReference ref;
  ref.set_path(Trajectory({from_rest}), Vector3d(0, 0, 1));
  CHECK(ref.direction().isApprox(Vector3d::UnitY(), 1e-6));
  const auto nearest = ref.nearest_ahead(Vector3d(0.4, 0.45, 1));  // within the 2 s look-ahead (0.6 m)
  REQUIRE(nearest);
  CHECK(nearest->p.y() == doctest::Approx(0.45).epsilon(0.01));
  CHECK(nearest->distance_m == doctest::Approx(0.4).epsilon(0.01));
  CHECK(!nearest->at_end);
  ref.reanchor(Vector3d(0.4, 0.45, 1));
  CHECK(ref.position().y() == doctest::Approx(0.45).epsilon(0.01));
  ref.update(Vector3d(0.0, 0.1, 1));  // following the team, p_r never moves back ...
  CHECK(ref.position().y() == doctest::Approx(0.45).epsilon(0.01));
  ref.reanchor(Vector3d(0.0, 0.1, 1));  // ... re-anchored, it does
  CHECK(ref.position().y() == doctest::Approx(0.1).epsilon(0.01));
}
