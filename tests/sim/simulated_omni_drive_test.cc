// The Omnibot's simulated drive train (sim/simulated_omni_drive.h) on the living room: wheel geometry
// read from the model, first-order motor response with saturation, and the base following the
// wheels' twist in its own heading.
#include "sim/simulated_omni_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "control/omni_wheel_kinematics.h"
#include "sim_test_support.h"

namespace sim {
namespace {

SceneSpec OmnibotWithChair() {
  SceneSpec spec;
  spec.scene_file = sim_test::LivingRoom();
  RobotSpec robot;
  robot.name = "bot";
  robot.model_file = sim_test::Omnibot();
  robot.carried_name = "chair";
  robot.carried_model_file = sim_test::Chair();
  spec.robots.push_back(robot);
  return spec;
}

class SimulatedOmniDriveTest : public ::testing::Test {
 protected:
  SimulatedOmniDriveTest() : world_(OmnibotWithChair()) {}

  // Drives with constant wheel commands for `seconds`, motors and physics in lockstep.
  void Drive(SimulatedOmniDrive& drive, const std::vector<double>& wheels, double seconds) {
    drive.CommandWheelSpeeds(wheels);
    const int steps = static_cast<int>(std::lround(seconds / world_.timestep()));
    for (int i = 0; i < steps; ++i) {
      drive.Apply(world_, world_.timestep());
      const auto report = world_.Step();
      ASSERT_FALSE(report.has_value()) << *report;
    }
  }

  World world_;
};

TEST_F(SimulatedOmniDriveTest, GeometryFromModelHasThreeTangentialWheels) {
  const control::OmniBaseGeometry g = OmniGeometryFromModel(world_, "bot", 7.5);
  ASSERT_EQ(g.wheels.size(), 3u);
  EXPECT_NEAR(g.wheel_radius_m, 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(g.max_wheel_speed_radps, 7.5);
  for (size_t i = 0; i < 3; ++i) {
    const auto& w = g.wheels[i];
    EXPECT_NEAR(std::hypot(w.x_m, w.y_m), 0.15, 1e-4) << "wheel " << i;
    const double angle = std::atan2(w.y_m, w.x_m);
    EXPECT_NEAR(common::AngleDiff(angle, 2.0 * common::kPi / 3.0 * i), 0.0, 1e-4) << "wheel " << i;
    EXPECT_NEAR(common::AngleDiff(w.drive_angle_rad, angle + common::kPi / 2), 0.0, 1e-9) << "wheel " << i;
  }
  EXPECT_THROW(OmniGeometryFromModel(world_, "chair", 7.5), SceneError);  // furniture has no wheels
}

TEST_F(SimulatedOmniDriveTest, WheelSpeedsFollowTheCommandWithTheMotorTimeConstant) {
  OmniMotorConfig motor;
  motor.time_constant_s = 0.1;
  motor.max_wheel_speed_radps = 8.0;
  world_.SetRobotPose("bot", {0.0, 0.0, 0.0});
  world_.Forward();
  SimulatedOmniDrive drive(world_, "bot", motor);
  const std::vector<double> command = {4.0, -2.0, 3.0};
  Drive(drive, command, motor.time_constant_s);
  for (size_t i = 0; i < command.size(); ++i) {
    EXPECT_NEAR(drive.wheel_speeds()[i] / command[i], 1.0 - std::exp(-1.0), 0.01) << "wheel " << i;
  }
  Drive(drive, command, 4 * motor.time_constant_s);  // 5 tau in all
  for (size_t i = 0; i < command.size(); ++i) {
    EXPECT_NEAR(drive.wheel_speeds()[i] / command[i], 1.0 - std::exp(-5.0), 0.01) << "wheel " << i;
  }
  drive.Reset();
  for (double w : drive.wheel_speeds()) EXPECT_EQ(w, 0.0);
}

TEST_F(SimulatedOmniDriveTest, CommandsBeyondTheMotorLimitAreClipped) {
  OmniMotorConfig motor;
  motor.max_wheel_speed_radps = 6.0;
  world_.SetRobotPose("bot", {0.0, 0.0, 0.0});
  world_.Forward();
  SimulatedOmniDrive drive(world_, "bot", motor);
  Drive(drive, {20.0, -15.0, 3.0}, 1.0);  // 12 time constants: settled
  EXPECT_NEAR(drive.wheel_speeds()[0], 6.0, 1e-3);
  EXPECT_NEAR(drive.wheel_speeds()[1], -6.0, 1e-3);
  EXPECT_NEAR(drive.wheel_speeds()[2], 3.0, 1e-3);
  EXPECT_THROW(drive.CommandWheelSpeeds({1.0, 1.0}), std::invalid_argument);
}

class ForwardTwist : public SimulatedOmniDriveTest, public ::testing::WithParamInterface<double> {};

TEST_P(ForwardTwist, BaseMovesForwardInItsHeading) {
  const double yaw = GetParam();
  const double v = 0.2, duration = 2.0;
  OmniMotorConfig motor;  // defaults: tau 0.08 s, 8 rad/s
  const common::PlanarPose start{0.3, -0.4, yaw};
  world_.SetRobotPose("bot", start);
  world_.Forward();
  SimulatedOmniDrive drive(world_, "bot", motor);
  const control::OmniWheelKinematics kinematics(drive.geometry());
  const std::vector<double> wheels = kinematics.WheelSpeeds({v, 0.0, 0.0});
  for (double w : wheels) ASSERT_LT(std::abs(w), motor.max_wheel_speed_radps);  // not saturated

  Drive(drive, wheels, duration);

  const int body = world_.BodyId("bot");
  const common::PlanarPose end = world_.BodyPlanarPose(body);
  const double dx = end.x - start.x, dy = end.y - start.y;
  // Along the heading, a first-order lag loses v * tau of the distance.
  const double along = dx * std::cos(yaw) + dy * std::sin(yaw);
  const double across = -dx * std::sin(yaw) + dy * std::cos(yaw);
  const double expected = v * (duration - motor.time_constant_s);
  EXPECT_NEAR(along, expected, 0.1 * expected) << "yaw " << yaw;
  EXPECT_LT(std::abs(across), 0.01) << "yaw " << yaw;
  EXPECT_LT(std::abs(common::AngleDiff(end.yaw, yaw)), 0.01) << "yaw " << yaw;
  // The carried chair went along.
  const common::PlanarPose chair = world_.BodyPlanarPose(world_.BodyId("chair"));
  EXPECT_NEAR(chair.x, end.x, 1e-9);
  EXPECT_NEAR(chair.y, end.y, 1e-9);
  // And the wheels reached the command.
  for (size_t i = 0; i < wheels.size(); ++i) EXPECT_NEAR(drive.wheel_speeds()[i], wheels[i], 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Headings, ForwardTwist, ::testing::Values(0.0, common::kPi / 2, -2.5));

}  // namespace
}  // namespace sim
