#include "control/omni_wheel_kinematics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace control {
namespace {

using common::BodyTwist;
using common::kPi;

// Omnibot-like base: three wheels 120 deg apart.
OmniBaseGeometry Omnibot() { return MakeSymmetricOmniBase(3, 0.15, 0.03, 20.0); }

double MaxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(OmniWheelKinematics, SymmetricBaseLayout) {
  const OmniBaseGeometry g = MakeSymmetricOmniBase(3, 0.15, 0.03, 20.0, 0.1);
  ASSERT_EQ(g.wheels.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const double a = 0.1 + 2 * kPi * i / 3;
    EXPECT_NEAR(g.wheels[i].x_m, 0.15 * std::cos(a), 1e-12);
    EXPECT_NEAR(g.wheels[i].y_m, 0.15 * std::sin(a), 1e-12);
    EXPECT_NEAR(g.wheels[i].drive_angle_rad, a + kPi / 2, 1e-12);
  }
}

TEST(OmniWheelKinematics, KnownWheelSpeeds) {
  const OmniWheelKinematics k(Omnibot());
  // Wheel 0 sits on +x and pushes along +y: a pure vy drives it at v / r; wheels 1, 2 see -v/2 each.
  const std::vector<double> w = k.WheelSpeeds({0.0, 0.3, 0.0});
  EXPECT_NEAR(w[0], 0.3 / 0.03, 1e-9);
  EXPECT_NEAR(w[1], -0.15 / 0.03, 1e-9);
  EXPECT_NEAR(w[2], -0.15 / 0.03, 1e-9);
}

TEST(OmniWheelKinematics, PureRotationTurnsAllWheelsEqually) {
  const OmniWheelKinematics k(Omnibot());
  const std::vector<double> w = k.WheelSpeeds({0.0, 0.0, 0.8});
  for (double wi : w) EXPECT_NEAR(wi, 0.15 * 0.8 / 0.03, 1e-9);
}

TEST(OmniWheelKinematics, RoundTripTwistWheelsTwist) {
  const std::vector<BodyTwist> twists = {{0.1, 0.0, 0.0}, {0.0, -0.2, 0.0}, {0.05, 0.12, -0.7}, {-0.3, 0.2, 1.1}};
  for (const OmniBaseGeometry& g : {Omnibot(), MakeSymmetricOmniBase(4, 0.2, 0.05, 30.0, 0.3)}) {
    const OmniWheelKinematics k(g);
    for (const BodyTwist& t : twists) {
      const BodyTwist back = k.Twist(k.WheelSpeeds(t));
      EXPECT_NEAR(back.vx, t.vx, 1e-12);
      EXPECT_NEAR(back.vy, t.vy, 1e-12);
      EXPECT_NEAR(back.wz, t.wz, 1e-12);
    }
  }
}

TEST(OmniWheelKinematics, SaturationCapsLargestAndPreservesDirection) {
  const OmniWheelKinematics k(Omnibot());
  const BodyTwist fast{0.6, -0.4, 2.0};
  ASSERT_GT(MaxAbs(k.WheelSpeeds(fast)), 20.0);
  double scale = 0.0;
  const std::vector<double> sat = k.SaturatedWheelSpeeds(fast, &scale);
  EXPECT_NEAR(MaxAbs(sat), 20.0, 1e-9);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(scale, 1.0);
  const BodyTwist achieved = k.Twist(sat);
  EXPECT_NEAR(achieved.vx, scale * fast.vx, 1e-12);
  EXPECT_NEAR(achieved.vy, scale * fast.vy, 1e-12);
  EXPECT_NEAR(achieved.wz, scale * fast.wz, 1e-12);

  const BodyTwist slow{0.1, 0.0, 0.2};
  EXPECT_EQ(k.SaturatedWheelSpeeds(slow, &scale), k.WheelSpeeds(slow));
  EXPECT_EQ(scale, 1.0);
}

TEST(OmniWheelKinematics, RejectsDegenerateGeometry) {
  EXPECT_THROW(OmniWheelKinematics(MakeSymmetricOmniBase(2, 0.15, 0.03, 20.0)), std::invalid_argument);
  EXPECT_THROW(OmniWheelKinematics(MakeSymmetricOmniBase(3, 0.15, 0.0, 20.0)), std::invalid_argument);
  EXPECT_THROW(OmniWheelKinematics(MakeSymmetricOmniBase(3, 0.15, 0.03, 0.0)), std::invalid_argument);
  // Radial drives cannot turn the base.
  OmniBaseGeometry radial = Omnibot();
  for (OmniWheel& w : radial.wheels) w.drive_angle_rad -= kPi / 2;
  EXPECT_THROW(OmniWheelKinematics{radial}, std::invalid_argument);
  // Parallel drives cannot move sideways.
  OmniBaseGeometry parallel = Omnibot();
  for (OmniWheel& w : parallel.wheels) w.drive_angle_rad = 0.0;
  EXPECT_THROW(OmniWheelKinematics{parallel}, std::invalid_argument);
}

TEST(OmniWheelKinematics, TwistRejectsWrongWheelCount) {
  const OmniWheelKinematics k(Omnibot());
  EXPECT_THROW(k.Twist({1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace control
