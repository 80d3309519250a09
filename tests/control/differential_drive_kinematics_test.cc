#include "control/differential_drive_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "control/planar_controller.h"

namespace control {
namespace {

using common::kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

double MaxAbsWheel(const WheelSpeeds& w) { return std::max(std::abs(w.left_radps), std::abs(w.right_radps)); }

TEST(DifferentialDriveKinematics, KnownWheelSpeeds) {
  const DifferentialDriveGeometry g;
  const WheelSpeeds straight = DifferentialDriveInverse(g, 0.5, 0.0);
  EXPECT_NEAR(straight.left_radps, 0.5 / 0.17, 1e-12);
  EXPECT_NEAR(straight.right_radps, 0.5 / 0.17, 1e-12);
  // Turning left on the spot: the right wheel rolls forward, the left one backward, each at omega * track / 2.
  const WheelSpeeds spin = DifferentialDriveInverse(g, 0.0, 1.0);
  EXPECT_NEAR(spin.left_radps, -0.28 / 0.17, 1e-12);
  EXPECT_NEAR(spin.right_radps, 0.28 / 0.17, 1e-12);
}

TEST(DifferentialDriveKinematics, RoundTripTwistWheelsTwist) {
  const DifferentialDriveGeometry g;
  const std::vector<std::pair<double, double>> twists = {{0.0, 0.0}, {0.3, 0.0},  {-0.4, 0.0}, {0.0, -1.1},
                                                         {0.5, 0.7}, {-0.2, 0.9}, {0.6, -1.0}};
  for (const auto& [v, w] : twists) {
    ASSERT_LE(MaxAbsWheel(DifferentialDriveInverse(g, v, w)), g.max_wheel_speed_radps);  // unsaturated cases
    const auto [v_back, w_back] = DifferentialDriveForward(g, DifferentialDriveInverse(g, v, w));
    EXPECT_NEAR(v_back, v, 1e-12);
    EXPECT_NEAR(w_back, w, 1e-12);
  }
  // And wheels -> twist -> wheels for arbitrary (unsaturated) wheel speeds.
  const WheelSpeeds wheels{1.7, -3.2};
  const auto [v, w] = DifferentialDriveForward(g, wheels);
  const WheelSpeeds back = DifferentialDriveInverse(g, v, w);
  EXPECT_NEAR(back.left_radps, wheels.left_radps, 1e-12);
  EXPECT_NEAR(back.right_radps, wheels.right_radps, 1e-12);
}

TEST(DifferentialDriveKinematics, WheelSaturationPreservesCurvature) {
  const DifferentialDriveGeometry g;
  const std::vector<std::pair<double, double>> fast = {{1.0, 1.2}, {1.0, -0.5}, {0.8, 3.0}, {-1.5, 0.4}};
  for (const auto& [v, w] : fast) {
    SCOPED_TRACE("v " + std::to_string(v) + " omega " + std::to_string(w));
    const WheelSpeeds sat = DifferentialDriveInverse(g, v, w);
    EXPECT_NEAR(MaxAbsWheel(sat), g.max_wheel_speed_radps, 1e-12);  // the faster wheel at its limit, not beyond
    const auto [v_out, w_out] = DifferentialDriveForward(g, sat);
    EXPECT_NEAR(w_out / v_out, w / v, 1e-12);  // same curvature, so the same path
    EXPECT_GT(v_out * v, 0.0);                 // same direction
    EXPECT_LT(std::abs(v_out), std::abs(v));
  }
  // Pure rotation beyond the limit stays pure rotation.
  const auto [v_spin, w_spin] = DifferentialDriveForward(g, DifferentialDriveInverse(g, 0.0, 30.0));
  EXPECT_NEAR(v_spin, 0.0, 1e-12);
  EXPECT_NEAR(w_spin, g.max_wheel_speed_radps * g.wheel_radius_m / (0.5 * g.track_width_m), 1e-9);
}

TEST(DifferentialDriveKinematics, RejectsNonFiniteTwistAndBadGeometry) {
  const DifferentialDriveGeometry g;
  EXPECT_THROW(DifferentialDriveInverse(g, std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(DifferentialDriveForward(g, {0.0, kInf}), std::invalid_argument);
  DifferentialDriveGeometry bad;
  bad.wheel_radius_m = 0.0;
  EXPECT_THROW(DifferentialDriveInverse(bad, 0.1, 0.0), std::invalid_argument);
}

TEST(DifferentialDriveGeometry, ValidateNamesTheField) {
  const std::vector<std::pair<std::string, double DifferentialDriveGeometry::*>> fields = {
      {"wheel_radius_m", &DifferentialDriveGeometry::wheel_radius_m},
      {"track_width_m", &DifferentialDriveGeometry::track_width_m},
      {"max_wheel_speed_radps", &DifferentialDriveGeometry::max_wheel_speed_radps},
      {"max_linear_mps", &DifferentialDriveGeometry::max_linear_mps},
      {"max_angular_radps", &DifferentialDriveGeometry::max_angular_radps},
      {"max_linear_accel_mps2", &DifferentialDriveGeometry::max_linear_accel_mps2},
      {"max_angular_accel_radps2", &DifferentialDriveGeometry::max_angular_accel_radps2}};
  EXPECT_NO_THROW(DifferentialDriveGeometry{}.Validate());
  for (const auto& [name, member] : fields) {
    for (double bad : {0.0, -1.0, std::nan(""), kInf}) {
      DifferentialDriveGeometry g;
      g.*member = bad;
      try {
        g.Validate();
        ADD_FAILURE() << name << " = " << bad << " accepted";
      } catch (const ControllerConfigError& e) {
        EXPECT_EQ(e.field, name);
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      }
    }
  }
}

// Ground truth of a constant-twist drive, from the start pose (0, 0, 0): a circle of radius v / omega.
common::PlanarPose OnCircle(double v, double omega, double t) {
  const double radius = v / omega;
  return {radius * std::sin(omega * t), radius * (1.0 - std::cos(omega * t)), common::WrapAngle(omega * t)};
}

TEST(DifferentialDriveOdometry, IntegratesAKnownCircleExactly) {
  const DifferentialDriveGeometry g;
  const double v = 0.5, omega = 0.5;  // radius 1 m
  const WheelSpeeds wheels = DifferentialDriveInverse(g, v, omega);
  DifferentialDriveOdometry odom(g);
  const double dt = 0.05;
  for (int i = 1; i <= 400; ++i) {  // 20 s: more than 1.5 turns, crossing the +-pi yaw wrap
    odom.Integrate(wheels, dt);
    if (i % 50 == 0) {
      const common::PlanarPose truth = OnCircle(v, omega, i * dt);
      EXPECT_NEAR(odom.pose().x, truth.x, 1e-10) << "t " << i * dt;
      EXPECT_NEAR(odom.pose().y, truth.y, 1e-10) << "t " << i * dt;
      EXPECT_NEAR(common::AngleDiff(odom.pose().yaw, truth.yaw), 0.0, 1e-10) << "t " << i * dt;
    }
  }
  EXPECT_NEAR(odom.distance_travelled_m(), v * 400 * dt, 1e-10);

  // Exact, not merely convergent: one step of a full turn ends where it started, a half turn on the far side.
  DifferentialDriveOdometry one_step(g);
  one_step.Integrate(wheels, 2.0 * kPi / omega);
  EXPECT_NEAR(one_step.pose().x, 0.0, 1e-12);
  EXPECT_NEAR(one_step.pose().y, 0.0, 1e-12);
  EXPECT_NEAR(common::AngleDiff(one_step.pose().yaw, 0.0), 0.0, 1e-12);
  one_step.Reset();
  one_step.Integrate(wheels, kPi / omega);
  EXPECT_NEAR(one_step.pose().x, 0.0, 1e-12);
  EXPECT_NEAR(one_step.pose().y, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(one_step.pose().yaw), kPi, 1e-12);
}

TEST(DifferentialDriveOdometry, StraightLineSpinAndStartPose) {
  const DifferentialDriveGeometry g;
  DifferentialDriveOdometry odom(g, {1.0, 2.0, kPi / 2});
  odom.Integrate(DifferentialDriveInverse(g, 0.4, 0.0), 2.5);  // 1 m along +y
  EXPECT_NEAR(odom.pose().x, 1.0, 1e-12);
  EXPECT_NEAR(odom.pose().y, 3.0, 1e-12);
  odom.Integrate(DifferentialDriveInverse(g, 0.0, -0.5), 1.0);  // on the spot
  EXPECT_NEAR(odom.pose().x, 1.0, 1e-12);
  EXPECT_NEAR(odom.pose().y, 3.0, 1e-12);
  EXPECT_NEAR(odom.pose().yaw, kPi / 2 - 0.5, 1e-12);
  // Tiny turn rates take the series branch of the chord; it must join the exact formula seamlessly.
  DifferentialDriveOdometry slow(g);
  const double v = 0.5, w = 1e-5;
  slow.Integrate(DifferentialDriveInverse(g, v, w), 1.0);
  // Series of v sin(w t) / w and v (1 - cos(w t)) / w: OnCircle would lose digits to 1 - cos at a 50 km radius.
  EXPECT_NEAR(slow.pose().x, v * (1.0 - w * w / 6.0), 1e-14);
  EXPECT_NEAR(slow.pose().y, v * (w / 2.0 - w * w * w / 24.0), 1e-14);
}

TEST(DifferentialDriveOdometry, RejectsBadInput) {
  DifferentialDriveOdometry odom;
  EXPECT_THROW(odom.Integrate({1.0, 1.0}, -0.01), std::invalid_argument);
  EXPECT_THROW(odom.Integrate({1.0, 1.0}, std::nan("")), std::invalid_argument);
  EXPECT_THROW(odom.Integrate({std::nan(""), 1.0}, 0.1), std::invalid_argument);
  DifferentialDriveGeometry bad;
  bad.track_width_m = -0.5;
  EXPECT_THROW(DifferentialDriveOdometry{bad}, ControllerConfigError);
}

// The default geometry's limits: 1 m/s, 1.2 rad/s, 0.8 m/s^2, 1.5 rad/s^2.
TEST(DifferentialDriveRateLimiter, StepsTowardTheTargetByAtMostAccelTimesDt) {
  DifferentialDriveRateLimiter limiter;
  EXPECT_EQ(limiter.v_mps(), 0.0);
  EXPECT_EQ(limiter.omega_radps(), 0.0);
  limiter.Step(1.0, -1.0, 0.1);  // 0.8 * 0.1 and 1.5 * 0.1 per step
  EXPECT_NEAR(limiter.v_mps(), 0.08, 1e-12);
  EXPECT_NEAR(limiter.omega_radps(), -0.15, 1e-12);
  limiter.Step(1.0, -1.0, 0.1);
  EXPECT_NEAR(limiter.v_mps(), 0.16, 1e-12);
  EXPECT_NEAR(limiter.omega_radps(), -0.30, 1e-12);
  // A target closer than one step's change is reached exactly.
  limiter.Step(0.2, -0.35, 0.1);
  EXPECT_NEAR(limiter.v_mps(), 0.2, 1e-12);
  EXPECT_NEAR(limiter.omega_radps(), -0.35, 1e-12);
  // Slowing down is limited too, and the step scales with dt: 0.8 * 0.05 and 1.5 * 0.05.
  limiter.Step(-0.5, 0.0, 0.05);
  EXPECT_NEAR(limiter.v_mps(), 0.16, 1e-12);
  EXPECT_NEAR(limiter.omega_radps(), -0.275, 1e-12);
}

TEST(DifferentialDriveRateLimiter, SaturatesAtTheMaxSpeeds) {
  DifferentialDriveRateLimiter limiter;
  limiter.Step(5.0, -5.0, 10.0);  // a step long enough to reach any speed: the limits hold
  EXPECT_DOUBLE_EQ(limiter.v_mps(), 1.0);
  EXPECT_DOUBLE_EQ(limiter.omega_radps(), -1.2);
  limiter.Step(5.0, -5.0, 0.1);
  EXPECT_DOUBLE_EQ(limiter.v_mps(), 1.0);
  EXPECT_DOUBLE_EQ(limiter.omega_radps(), -1.2);
  limiter.Step(-5.0, 5.0, 10.0);
  EXPECT_DOUBLE_EQ(limiter.v_mps(), -1.0);
  EXPECT_DOUBLE_EQ(limiter.omega_radps(), 1.2);
  // A geometry with other limits saturates at those.
  DifferentialDriveGeometry g;
  g.max_linear_mps = 0.4;
  g.max_angular_radps = 0.7;
  DifferentialDriveRateLimiter slow(g);
  slow.Step(2.0, 2.0, 10.0);
  EXPECT_DOUBLE_EQ(slow.v_mps(), 0.4);
  EXPECT_DOUBLE_EQ(slow.omega_radps(), 0.7);
}

TEST(DifferentialDriveRateLimiter, ResetZeroesTheState) {
  DifferentialDriveRateLimiter limiter;
  limiter.Step(0.6, 0.9, 1.0);
  ASSERT_NE(limiter.v_mps(), 0.0);
  ASSERT_NE(limiter.omega_radps(), 0.0);
  limiter.Reset();
  EXPECT_EQ(limiter.v_mps(), 0.0);
  EXPECT_EQ(limiter.omega_radps(), 0.0);
  limiter.Step(1.0, 1.0, 0.1);  // ramps up from rest again
  EXPECT_NEAR(limiter.v_mps(), 0.08, 1e-12);
  EXPECT_NEAR(limiter.omega_radps(), 0.15, 1e-12);
}

}  // namespace
}  // namespace control
