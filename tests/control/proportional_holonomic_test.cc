#include "control/proportional_holonomic.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ideal_holonomic_robot.h"

namespace control {
namespace {

using common::AngleDiff;
using common::kPi;
using common::PlanarPose;
using testing::PositionError;
using testing::Step;

TEST(ProportionalHolonomic, ConvergesFromSeveralStarts) {
  struct Case {
    PlanarPose start, goal;
  };
  const std::vector<Case> cases = {
      {{0.0, 0.0, 0.0}, {1.0, 0.5, kPi / 2}},
      {{2.0, -1.0, 3.0}, {0.0, 0.0, -3.0}},
      {{-1.0, 1.0, -3.0}, {0.5, 0.2, 3.0}},
      {{0.3, 0.3, 0.1}, {-0.7, 1.4, kPi - 0.05}},
  };
  const ProportionalHolonomicConfig cfg;
  for (const auto& c : cases) {
    SCOPED_TRACE("goal (" + std::to_string(c.goal.x) + ", " + std::to_string(c.goal.y) + ")");
    ProportionalHolonomic controller;
    PlanarPose pose = c.start;
    int held = 0;
    double max_speed = 0.0, max_rate = 0.0, yaw_travel = 0.0;
    for (int tick = 0; tick < 5000 && held < 30; ++tick) {
      const ControllerOutput out = controller.Compute(pose, c.goal);
      max_speed = std::max(max_speed, std::hypot(out.twist.vx, out.twist.vy));
      max_rate = std::max(max_rate, std::abs(out.twist.wz));
      yaw_travel += std::abs(out.twist.wz) * testing::kControlPeriodS;
      held = out.goal_reached ? held + 1 : 0;
      pose = Step(pose, out.twist);
    }
    ASSERT_EQ(held, 30);
    EXPECT_LE(PositionError(pose, c.goal), cfg.position_tolerance_m);
    EXPECT_LE(std::abs(AngleDiff(pose.yaw, c.goal.yaw)), cfg.yaw_tolerance_rad);
    EXPECT_LE(max_speed, cfg.max_speed_mps + 1e-12);
    EXPECT_LE(max_rate, cfg.max_yaw_rate_radps + 1e-12);
    EXPECT_LE(yaw_travel, std::abs(AngleDiff(c.goal.yaw, c.start.yaw)) + 1e-9);  // short way, no overshoot
  }
}

TEST(ProportionalHolonomic, ClipsSpeedKeepingDirection) {
  ProportionalHolonomic controller;
  const ControllerOutput far = controller.Compute({0.0, 0.0, 0.0}, {3.0, 4.0, 0.0});
  EXPECT_EQ(far.phase, "track");
  EXPECT_NEAR(far.twist.vx, 0.2 * 0.6, 1e-12);
  EXPECT_NEAR(far.twist.vy, 0.2 * 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(far.twist.wz, 0.0);

  const ControllerOutput near = controller.Compute({0.0, 0.0, 0.0}, {0.1, -0.05, 0.0});  // below the cap
  EXPECT_NEAR(near.twist.vx, 0.1, 1e-12);
  EXPECT_NEAR(near.twist.vy, -0.05, 1e-12);
}

TEST(ProportionalHolonomic, ClipsYawRateAndWrapsTheError) {
  ProportionalHolonomic controller;
  EXPECT_DOUBLE_EQ(controller.Compute({0.0, 0.0, 0.0}, {0.0, 0.0, 2.0}).twist.wz, 0.5);
  EXPECT_NEAR(controller.Compute({0.0, 0.0, 0.0}, {0.0, 0.0, -0.2}).twist.wz, -0.3, 1e-12);
  // 3.0 -> -3.0 is +0.28 rad across pi, not -6 rad.
  EXPECT_NEAR(controller.Compute({0.0, 0.0, 3.0}, {0.0, 0.0, -3.0}).twist.wz, 1.5 * (2 * kPi - 6.0), 1e-12);
}

TEST(ProportionalHolonomic, CommandIsInTheRobotBodyFrame) {
  ProportionalHolonomic controller;
  const ControllerOutput out = controller.Compute({0.0, 0.0, kPi / 2}, {1.0, 0.0, kPi / 2});
  EXPECT_NEAR(out.twist.vx, 0.0, 1e-12);
  EXPECT_NEAR(out.twist.vy, -0.2, 1e-12);
}

TEST(ProportionalHolonomic, HysteresisOnGoalReached) {
  ProportionalHolonomic controller;
  const PlanarPose goal{0.0, 0.0, 0.0};
  ASSERT_TRUE(controller.Compute({0.02, 0.0, 0.04}, goal).goal_reached);
  // Beyond the tolerance but within twice it: stays held with zero twist.
  const ControllerOutput noisy = controller.Compute({0.05, 0.0, 0.09}, goal);
  EXPECT_TRUE(noisy.goal_reached);
  EXPECT_EQ(noisy.phase, "hold");
  EXPECT_DOUBLE_EQ(noisy.twist.vx, 0.0);
  // A real displacement restarts it.
  const ControllerOutput pushed = controller.Compute({0.1, 0.0, 0.0}, goal);
  EXPECT_FALSE(pushed.goal_reached);
  EXPECT_NEAR(pushed.twist.vx, -0.1, 1e-12);
  // Without the prior hold the same noisy estimate is not "reached".
  controller.Reset();
  EXPECT_FALSE(controller.Compute({0.05, 0.0, 0.09}, goal).goal_reached);
}

}  // namespace
}  // namespace control
