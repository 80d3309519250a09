#include "control/swerve_kinematics.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "control/planar_controller.h"

namespace control {
namespace {

using common::BodyTwist;
using common::kPi;
using Angles = std::array<double, kSwerveModuleCount>;

std::array<SwerveModuleState, kSwerveModuleCount> AsMeasured(const SwerveCommand& c) { return c.modules; }

void ExpectTwistNear(const BodyTwist& a, const BodyTwist& b, double tol) {
  EXPECT_NEAR(a.vx, b.vx, tol);
  EXPECT_NEAR(a.vy, b.vy, tol);
  EXPECT_NEAR(a.wz, b.wz, tol);
}

TEST(SwerveKinematics, ForwardDriveKnownSetpoints) {
  const SwerveKinematics k;
  const SwerveInverseResult r = k.Inverse({0.5, 0.0, 0.0}, Angles{});
  for (const SwerveModuleState& m : r.command.modules) {
    EXPECT_NEAR(m.steer_angle_rad, 0.0, 1e-12);
    EXPECT_NEAR(m.wheel_rate_radps, 0.5 / 0.10, 1e-12);
  }
}

TEST(SwerveKinematics, PureRotationPointsModulesTangentially) {
  const SwerveKinematics k;
  const SwerveInverseResult r = k.Inverse({0.0, 0.0, 1.0}, Angles{});
  const double radius = std::hypot(0.45, 0.30);
  for (size_t i = 0; i < kSwerveModuleCount; ++i) {
    const Eigen::Vector2d p = k.geometry().module_positions_m[i];
    const SwerveModuleState& m = r.command.modules[i];
    // The rolling direction is perpendicular to the lever arm, whichever way the wheel turns.
    const Eigen::Vector2d dir(std::cos(m.steer_angle_rad), std::sin(m.steer_angle_rad));
    EXPECT_NEAR(dir.dot(p), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(m.wheel_rate_radps), radius / 0.10, 1e-12);
    EXPECT_LE(std::abs(m.steer_angle_rad), kPi / 2 + 1e-12);  // nearest the current 0
  }
}

TEST(SwerveKinematics, RoundTripInverseForward) {
  const SwerveKinematics k;
  const std::vector<BodyTwist> twists = {{0.3, 0.0, 0.0}, {0.0, -0.4, 0.0}, {0.2, 0.3, -0.5},
                                         {-0.6, 0.1, 0.8}, {0.0, 0.0, -1.2}};
  const std::vector<Angles> starts = {Angles{}, Angles{3.0, -3.0, 1.0, -2.0}, Angles{7.0, -8.0, 0.2, 12.0}};
  for (const Angles& start : starts) {
    for (const BodyTwist& t : twists) {
      const SwerveInverseResult r = k.Inverse(t, start);
      ASSERT_DOUBLE_EQ(r.speed_scale, 1.0);
      double residual = -1.0;
      ExpectTwistNear(k.Forward(AsMeasured(r.command), &residual), t, 1e-12);
      EXPECT_NEAR(residual, 0.0, 1e-12);
    }
  }
}

TEST(SwerveKinematics, ForwardIsLeastSquaresWithScrubResidual) {
  const SwerveKinematics k;
  SwerveCommand c = k.Inverse({0.4, 0.0, 0.0}, Angles{}).command;
  c.modules[kSwerveFrontLeft].wheel_rate_radps += 0.4;  // one wheel slips forward by 4 cm/s
  double residual = 0.0;
  const BodyTwist t = k.Forward(AsMeasured(c), &residual);
  // Least squares spreads the slip: +1 cm/s forward and a small yaw rate, with a non-zero residual.
  EXPECT_NEAR(t.vx, 0.4 + 0.04 / 4, 1e-12);
  EXPECT_NEAR(t.vy, 0.0, 1e-12);
  EXPECT_GT(std::abs(t.wz), 1e-4);
  EXPECT_GT(residual, 0.005);
}

TEST(SwerveKinematics, FlipsInsteadOfTurningMoreThan90Deg) {
  const SwerveKinematics k;
  // Driving backward from wheels at 0: same angle, negative rate, instead of turning by pi.
  SwerveInverseResult r = k.Inverse({-0.5, 0.0, 0.0}, Angles{});
  for (size_t i = 0; i < kSwerveModuleCount; ++i) {
    EXPECT_NEAR(r.command.modules[i].steer_angle_rad, 0.0, 1e-12);
    EXPECT_NEAR(r.command.modules[i].wheel_rate_radps, -5.0, 1e-12);
    EXPECT_TRUE(r.flipped[i]);
  }
  // Sideways left from wheels at 100 deg: 90 deg is 10 deg away, no flip.
  r = k.Inverse({0.0, 0.5, 0.0}, Angles{1.745, 1.745, 1.745, 1.745});
  for (size_t i = 0; i < kSwerveModuleCount; ++i) {
    EXPECT_NEAR(r.command.modules[i].steer_angle_rad, kPi / 2, 1e-12);
    EXPECT_GT(r.command.modules[i].wheel_rate_radps, 0.0);
    EXPECT_FALSE(r.flipped[i]);
  }
  // Sideways left from wheels at -80 deg: -90 deg backward beats +90 deg forward.
  r = k.Inverse({0.0, 0.5, 0.0}, Angles{-1.396, -1.396, -1.396, -1.396});
  for (size_t i = 0; i < kSwerveModuleCount; ++i) {
    EXPECT_NEAR(r.command.modules[i].steer_angle_rad, -kPi / 2, 1e-12);
    EXPECT_NEAR(r.command.modules[i].wheel_rate_radps, -5.0, 1e-12);
  }
}

TEST(SwerveKinematics, ChoosesTheUnwrappedAngleNearestTheCurrentOne) {
  const SwerveKinematics k;
  // A module at 2 pi + 0.1 (it has turned once round) driving forward stays at 2 pi, not at 0.
  const SwerveInverseResult r = k.Inverse({0.5, 0.0, 0.0}, Angles{2 * kPi + 0.1, 0.0, 0.0, 0.0});
  EXPECT_NEAR(r.command.modules[0].steer_angle_rad, 2 * kPi, 1e-12);
  EXPECT_GT(r.command.modules[0].wheel_rate_radps, 0.0);
  // Every module ends within 90 deg of where it was, for random twists and starts.
  const std::vector<double> starts = {-7.0, -3.1, -1.6, 0.0, 1.6, 3.1, 9.5};
  for (double s : starts) {
    for (double dir = -kPi; dir < kPi; dir += 0.37) {
      const SwerveInverseResult q = k.Inverse({0.5 * std::cos(dir), 0.5 * std::sin(dir), 0.2}, Angles{s, s, s, s});
      for (const SwerveModuleState& m : q.command.modules) EXPECT_LE(std::abs(m.steer_angle_rad - s), kPi / 2 + 1e-9);
    }
  }
}

TEST(SwerveKinematics, FiniteSteerRangePicksTheReachableEquivalent) {
  SwerveGeometry g;
  g.max_steer_angle_rad = kPi;  // +-180 deg end stops
  const SwerveKinematics k(g);
  // From 170 deg, heading -170 deg forward would be +190 deg (past the stop): drive backward at 10 deg instead,
  // although that is a turn of 160 deg.
  const SwerveInverseResult r =
      k.Inverse({0.5 * std::cos(-2.967), 0.5 * std::sin(-2.967), 0.0}, Angles{2.967, 2.967, 2.967, 2.967});
  for (const SwerveModuleState& m : r.command.modules) {
    EXPECT_LE(std::abs(m.steer_angle_rad), kPi);
    EXPECT_NEAR(m.steer_angle_rad, -2.967 + kPi, 1e-9);
    EXPECT_LT(m.wheel_rate_radps, 0.0);
  }
}

TEST(SwerveKinematics, BaseSpeedLimitScalesTheWholeTwist) {
  const SwerveKinematics k;
  double scale = 0.0;
  // 4 m/s forward and sideways: body speed 5.66 -> 2 m/s, direction kept.
  BodyTwist t = k.LimitTwist({4.0, 4.0, 0.0}, &scale);
  EXPECT_NEAR(std::hypot(t.vx, t.vy), 2.0, 1e-12);
  EXPECT_NEAR(t.vx, t.vy, 1e-12);
  EXPECT_NEAR(scale, 2.0 / std::hypot(4.0, 4.0), 1e-12);
  // 1.9 m/s with a turn: the body is within 2 m/s but the outer modules are not; all are scaled to keep curvature.
  const BodyTwist fast_turn{1.9, 0.0, 1.0};
  t = k.LimitTwist(fast_turn, &scale);
  EXPECT_LT(scale, 1.0);
  EXPECT_NEAR(t.wz / t.vx, fast_turn.wz / fast_turn.vx, 1e-12);
  double fastest = 0.0;
  for (const Eigen::Vector2d& v : k.ModuleVelocities(t)) fastest = std::max(fastest, v.norm());
  EXPECT_NEAR(fastest, 2.0, 1e-12);
  // Yaw-rate limit.
  t = k.LimitTwist({0.0, 0.0, 3.0}, &scale);
  EXPECT_NEAR(t.wz, 1.5, 1e-12);
  // Within limits: untouched.
  t = k.LimitTwist({0.3, -0.2, 0.1}, &scale);
  EXPECT_DOUBLE_EQ(scale, 1.0);
  EXPECT_DOUBLE_EQ(t.vx, 0.3);
}

TEST(SwerveKinematics, WheelRateLimitBindsWhenLowerThanSpeedLimit) {
  SwerveGeometry g;
  g.max_wheel_rate_radps = 10.0;  // 1 m/s at the rim, below the 2 m/s body limit
  const SwerveKinematics k(g);
  const SwerveInverseResult r = k.Inverse({1.5, 0.0, 0.0}, Angles{});
  for (const SwerveModuleState& m : r.command.modules) EXPECT_NEAR(std::abs(m.wheel_rate_radps), 10.0, 1e-12);
  EXPECT_NEAR(r.limited_twist.vx, 1.0, 1e-12);
}

TEST(SwerveKinematics, SteeringRateLimitsAngleStepAndStopsDriveWhileMisaligned) {
  const SwerveKinematics k;  // 6 rad/s steering
  const double dt = 0.05;    // 0.3 rad per step
  // Sideways from wheels at 0: each module must turn 90 deg; after one step 1.27 rad remain (cos < 0.3).
  SwerveInverseResult r = k.InverseRateLimited({0.0, 0.5, 0.0}, Angles{}, dt);
  for (size_t i = 0; i < kSwerveModuleCount; ++i) {
    EXPECT_NEAR(std::abs(r.command.modules[i].steer_angle_rad), 0.3, 1e-12);
    EXPECT_NEAR(std::abs(r.remaining_angle_rad[i]), kPi / 2 - 0.3, 1e-12);
  }
  EXPECT_NEAR(r.alignment_scale, std::cos(kPi / 2 - 0.3), 1e-12);
  // Iterate as a servo would: the angles converge, the drive rates grow to the full ones, and the measured twist
  // never points away from the commanded direction.
  Angles angles{};
  for (int step = 0; step < 10; ++step) {
    r = k.InverseRateLimited({0.0, 0.5, 0.0}, angles, dt);
    for (size_t i = 0; i < kSwerveModuleCount; ++i) {
      EXPECT_LE(std::abs(r.command.modules[i].steer_angle_rad - angles[i]), 0.3 + 1e-12);
      angles[i] = r.command.modules[i].steer_angle_rad;
    }
    const BodyTwist moved = k.Forward(AsMeasured(r.command));
    EXPECT_GE(moved.vy, -1e-12);
    EXPECT_LE(moved.vy, 0.5 + 1e-12);
    EXPECT_LE(std::abs(moved.wz), 1e-12);
  }
  EXPECT_NEAR(r.alignment_scale, 1.0, 1e-12);
  ExpectTwistNear(k.Forward(AsMeasured(r.command)), {0.0, 0.5, 0.0}, 1e-12);
}

TEST(SwerveKinematics, ModuleMoreThan90DegOffDoesNotDrive) {
  SwerveGeometry g;
  g.max_steer_angle_rad = kPi / 2;  // end stops force a long turn
  const SwerveKinematics k(g);
  // From -80 deg with +-90 deg stops, heading +80 deg (reverse equivalent -100 is out of range): turn 160 deg.
  const SwerveInverseResult r =
      k.InverseRateLimited({0.5 * std::cos(1.396), 0.5 * std::sin(1.396), 0.0}, Angles{-1.396, -1.396, -1.396, -1.396},
                           0.05);
  EXPECT_DOUBLE_EQ(r.alignment_scale, 0.0);
  for (const SwerveModuleState& m : r.command.modules) EXPECT_DOUBLE_EQ(m.wheel_rate_radps, 0.0);
}

TEST(SwerveKinematics, ZeroTwistHoldsAngles) {
  const SwerveKinematics k;
  const Angles start{0.3, -1.0, 2.0, 0.7};
  const SwerveInverseResult r = k.InverseRateLimited({0.0, 0.0, 0.0}, start, 0.05);
  for (size_t i = 0; i < kSwerveModuleCount; ++i) {
    EXPECT_DOUBLE_EQ(r.command.modules[i].steer_angle_rad, start[i]);
    EXPECT_DOUBLE_EQ(r.command.modules[i].wheel_rate_radps, 0.0);
  }
}

TEST(SwerveKinematics, RejectsBadInput) {
  SwerveGeometry g;
  g.wheel_radius_m = 0.0;
  try {
    SwerveKinematics k(g);
    FAIL() << "expected ControllerConfigError";
  } catch (const ControllerConfigError& e) {
    EXPECT_EQ(e.field, "wheel_radius_m");
  }
  g = SwerveGeometry{};
  for (auto& p : g.module_positions_m) p = Eigen::Vector2d(0.1, 0.2);
  EXPECT_THROW(SwerveKinematics{g}, ControllerConfigError);
  g = SwerveGeometry{};
  g.max_steer_angle_rad = 1.0;
  EXPECT_THROW(SwerveKinematics{g}, ControllerConfigError);
  const SwerveKinematics k;
  EXPECT_THROW(k.Inverse({std::nan(""), 0, 0}, Angles{}), std::invalid_argument);
  EXPECT_THROW(k.InverseRateLimited({0.1, 0, 0}, Angles{}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace control
