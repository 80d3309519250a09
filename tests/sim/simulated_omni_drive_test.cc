// The Omnibot's simulated drive train (sim/simulated_omni_drive.h) on the living room: wheel geometry
// read from the model, first-order motor response with saturation, and the base following the
// wheels' twist in its own heading; the drive's own forward kinematics agree with control/'s.
#include "sim/simulated_omni_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <string>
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

// The twist the drive commands, in the robot's frame: the planar joints' velocity targets (world axes) turned back
// by the robot's yaw.
common::BodyTwist AppliedTwist(const World& world, const std::string& robot) {
  const World::RobotHandles h = world.Robot(robot);
  const mjData* d = world.data();
  const double yaw = d->qpos[h.qpos_adr[2]];
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double vx_world = d->ctrl[h.actuator[0]], vy_world = d->ctrl[h.actuator[1]];
  return {c * vx_world + s * vy_world, -s * vx_world + c * vy_world, d->ctrl[h.actuator[2]]};
}

// The simulator's forward kinematics (its own QR solve from the wheel sites) and control/'s (OmniWheelKinematics'
// pseudo-inverse) are independent implementations: for the same wheel speeds they give the same twist.
TEST_F(SimulatedOmniDriveTest, AppliedTwistEqualsControlsForwardKinematicsForRandomWheelSpeeds) {
  OmniMotorConfig motor;
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> speed(-7.0, 7.0), angle(-common::kPi, common::kPi);
  for (int trial = 0; trial < 25; ++trial) {
    world_.SetRobotPose("bot", {0.2, -0.3, angle(rng)});
    world_.Forward();
    SimulatedOmniDrive drive(world_, "bot", motor);
    const control::OmniWheelKinematics kinematics(drive.geometry());
    drive.CommandWheelSpeeds({speed(rng), speed(rng), speed(rng)});
    for (int k = 0; k < 3; ++k) {  // the motors on their way: compare at the speeds they actually turn at
      drive.Apply(world_, 0.01);
      const common::BodyTwist expected = kinematics.Twist(drive.wheel_speeds());
      const common::BodyTwist applied = AppliedTwist(world_, "bot");
      SCOPED_TRACE("trial " + std::to_string(trial) + " step " + std::to_string(k));
      ASSERT_GT(std::abs(expected.vx) + std::abs(expected.vy) + std::abs(expected.wz), 1e-3);
      EXPECT_NEAR(applied.vx, expected.vx, 1e-12);
      EXPECT_NEAR(applied.vy, expected.vy, 1e-12);
      EXPECT_NEAR(applied.wz, expected.wz, 1e-12);
    }
  }
}

// control/'s inverse kinematics fed to the simulated drive: once the motors settled, the base gets that twist.
TEST_F(SimulatedOmniDriveTest, ControlsWheelSpeedsReproduceTheTwistOnceTheMotorsSettled) {
  OmniMotorConfig motor;  // tau 0.08 s
  world_.SetRobotPose("bot", {0.0, 0.0, 2.2});
  world_.Forward();
  SimulatedOmniDrive drive(world_, "bot", motor);
  const control::OmniWheelKinematics kinematics(drive.geometry());
  for (const common::BodyTwist twist : {common::BodyTwist{0.2, 0.0, 0.0}, common::BodyTwist{-0.1, 0.15, 0.0},
                                        common::BodyTwist{0.0, 0.0, 0.8}, common::BodyTwist{0.12, -0.07, -0.5}}) {
    const std::vector<double> wheels = kinematics.WheelSpeeds(twist);
    for (double w : wheels) ASSERT_LT(std::abs(w), motor.max_wheel_speed_radps);  // not clipped
    drive.CommandWheelSpeeds(wheels);
    for (int k = 0; k < 1000; ++k) drive.Apply(world_, 0.01);  // 125 time constants
    const common::BodyTwist applied = AppliedTwist(world_, "bot");
    EXPECT_NEAR(applied.vx, twist.vx, 1e-9);
    EXPECT_NEAR(applied.vy, twist.vy, 1e-9);
    EXPECT_NEAR(applied.wz, twist.wz, 1e-9);
  }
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
