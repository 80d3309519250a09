// Swerve wheel odometry (control/swerve_odometry.h): module states made from a known twist integrate to the pose that
// twist reaches (a straight line, a sideways line, an arc), and the integration starts from the pose it is reset to.
#include <gtest/gtest.h>

#include <cmath>

#include "control/swerve_odometry.h"

namespace control {
namespace {

std::array<SwerveModuleState, kSwerveModuleCount> StatesOf(const SwerveKinematics& k, const common::BodyTwist& t) {
  return k.Inverse(t, {0.0, 0.0, 0.0, 0.0}).command.modules;
}

TEST(SwerveOdometry, IntegratesStraightSidewaysAndArcs) {
  const SwerveKinematics k;
  SwerveOdometry odo(k);
  odo.Reset({1.0, 2.0, M_PI / 2});
  for (int i = 0; i < 100; ++i) odo.Update(StatesOf(k, {0.5, 0.0, 0.0}), 0.02);  // 1 m forward = +y in the world
  EXPECT_NEAR(odo.pose().x, 1.0, 1e-9);
  EXPECT_NEAR(odo.pose().y, 3.0, 1e-9);
  for (int i = 0; i < 100; ++i) odo.Update(StatesOf(k, {0.0, 0.5, 0.0}), 0.02);  // 1 m to the left = -x
  EXPECT_NEAR(odo.pose().x, 0.0, 1e-9);
  EXPECT_NEAR(odo.pose().y, 3.0, 1e-9);
  // A quarter circle of radius 1 m: v = 0.5 m/s, w = 0.5 rad/s for pi s.
  odo.Reset({0.0, 0.0, 0.0});
  const int n = 1000;
  for (int i = 0; i < n; ++i) odo.Update(StatesOf(k, {0.5, 0.0, 0.5}), M_PI / n);
  EXPECT_NEAR(odo.pose().x, 1.0, 1e-6);
  EXPECT_NEAR(odo.pose().y, 1.0, 1e-6);
  EXPECT_NEAR(odo.pose().yaw, M_PI / 2, 1e-9);
  EXPECT_NEAR(odo.last_twist().wz, 0.5, 1e-9);
  EXPECT_THROW(odo.Update(StatesOf(k, {0.1, 0.0, 0.0}), -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace control
