#include "control/translate_then_rotate.h"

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
using testing::kControlPeriodS;
using testing::PositionError;
using testing::Step;

struct ClosedLoopRun {
  PlanarPose final_pose;
  std::vector<std::string> phases;  // consecutive distinct phases
  double yaw_travel = 0.0;          // integral of |wz| dt
  int speed_violations = 0;         // ticks whose command is not exactly the fixed speed of its phase
  bool reached = false;
};

// Runs until the goal has been held for 30 ticks, checking every command against the paper's fixed speeds.
ClosedLoopRun RunClosedLoop(TranslateThenRotate& controller, PlanarPose pose, const PlanarPose& goal) {
  const auto& cfg = controller.config();
  ClosedLoopRun run;
  int held = 0;
  for (int tick = 0; tick < 5000 && held < 30; ++tick) {
    const ControllerOutput out = controller.Compute(pose, goal);
    if (run.phases.empty() || run.phases.back() != out.phase) run.phases.push_back(out.phase);
    const double v = std::hypot(out.twist.vx, out.twist.vy), w = std::abs(out.twist.wz);
    const bool ok = out.phase == "translate" ? std::abs(v - cfg.linear_speed_mps) < 1e-12 && w == 0.0
                    : out.phase == "rotate"  ? v == 0.0 && std::abs(w - cfg.angular_speed_radps) < 1e-12
                                             : v == 0.0 && w == 0.0 && out.goal_reached;
    if (!ok) ++run.speed_violations;
    held = out.goal_reached ? held + 1 : 0;
    run.yaw_travel += w * kControlPeriodS;
    pose = Step(pose, out.twist);
  }
  run.final_pose = pose;
  run.reached = held >= 30;
  return run;
}

TEST(TranslateThenRotate, ConvergesTranslateRotateHoldAtFixedSpeeds) {
  struct Case {
    PlanarPose start, goal;
  };
  const std::vector<Case> cases = {
      {{0.0, 0.0, 0.0}, {1.0, 0.5, kPi / 2}},
      {{2.0, -1.0, 3.0}, {0.0, 0.0, -3.0}},   // shortest turn is +0.28 rad across +pi
      {{-1.0, 1.0, -3.0}, {0.5, 0.2, 3.0}},   // shortest turn is -0.28 rad across -pi
      {{0.3, 0.3, 0.1}, {-0.7, 1.4, kPi - 0.05}},
      {{1.5, 1.5, -2.0}, {1.0, 1.45, 1.0}},
  };
  const TranslateThenRotateConfig cfg;
  for (const auto& c : cases) {
    SCOPED_TRACE("start (" + std::to_string(c.start.x) + ", " + std::to_string(c.start.y) + ", " +
                 std::to_string(c.start.yaw) + ")");
    TranslateThenRotate controller;
    const ClosedLoopRun run = RunClosedLoop(controller, c.start, c.goal);
    ASSERT_TRUE(run.reached);
    EXPECT_LE(PositionError(run.final_pose, c.goal), cfg.position_tolerance_m);
    EXPECT_LE(std::abs(AngleDiff(run.final_pose.yaw, c.goal.yaw)), cfg.yaw_tolerance_rad);
    EXPECT_EQ(run.phases, (std::vector<std::string>{"translate", "rotate", "hold"}));
    EXPECT_EQ(run.speed_violations, 0);
    // Turning the short way: no more than the wrapped error plus one tick of overshoot.
    EXPECT_LE(run.yaw_travel, std::abs(AngleDiff(c.goal.yaw, c.start.yaw)) + cfg.angular_speed_radps * kControlPeriodS);
  }
}

TEST(TranslateThenRotate, PureYawGoalSkipsTranslation) {
  TranslateThenRotate controller;
  const ClosedLoopRun run = RunClosedLoop(controller, {0.2, 0.1, 0.0}, {0.2, 0.1, -2.5});
  ASSERT_TRUE(run.reached);
  EXPECT_EQ(run.phases, (std::vector<std::string>{"rotate", "hold"}));
  EXPECT_LE(std::abs(AngleDiff(run.final_pose.yaw, -2.5)), 0.05);
}

TEST(TranslateThenRotate, DefaultsCannotStepOverTheToleranceBandAt15Hz) {
  const TranslateThenRotateConfig cfg;
  EXPECT_LE(cfg.linear_speed_mps * kControlPeriodS, 2 * cfg.position_tolerance_m);
  EXPECT_LE(cfg.angular_speed_radps * kControlPeriodS, 2 * cfg.yaw_tolerance_rad);
}

TEST(TranslateThenRotate, CommandIsInTheRobotBodyFrame) {
  TranslateThenRotate controller;
  // Robot faces +y world; the goal lies along +x world, i.e. to the robot's right (-y body).
  const ControllerOutput out = controller.Compute({0.0, 0.0, kPi / 2}, {1.0, 0.0, kPi / 2});
  EXPECT_EQ(out.phase, "translate");
  EXPECT_NEAR(out.twist.vx, 0.0, 1e-12);
  EXPECT_NEAR(out.twist.vy, -0.15, 1e-12);
}

// Holds at the goal, then feeds estimates with noise that leaves the plain tolerance but stays within the
// retrigger band; counts the ticks that command motion.
int MovingTicksUnderNoise(double retrigger_factor, bool* noise_exceeded_tolerance) {
  TranslateThenRotateConfig cfg;
  cfg.retrigger_factor = retrigger_factor;
  TranslateThenRotate controller(cfg);
  const PlanarPose goal{0.5, -0.4, 2.0};
  const ClosedLoopRun run = RunClosedLoop(controller, {0.0, 0.0, 0.0}, goal);
  EXPECT_TRUE(run.reached);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos_noise(-0.014, 0.014), yaw_noise(-0.045, 0.045);
  int moving = 0;
  *noise_exceeded_tolerance = false;
  PlanarPose truth = run.final_pose;
  for (int tick = 0; tick < 300; ++tick) {
    const PlanarPose estimate{truth.x + pos_noise(rng), truth.y + pos_noise(rng), truth.yaw + yaw_noise(rng)};
    if (PositionError(estimate, goal) > cfg.position_tolerance_m ||
        std::abs(AngleDiff(estimate.yaw, goal.yaw)) > cfg.yaw_tolerance_rad)
      *noise_exceeded_tolerance = true;
    const ControllerOutput out = controller.Compute(estimate, goal);
    if (!out.goal_reached) ++moving;
    truth = Step(truth, out.twist);
  }
  return moving;
}

TEST(TranslateThenRotate, HysteresisIgnoresEstimateNoiseNearTheGoal) {
  bool exceeded = false;
  EXPECT_EQ(MovingTicksUnderNoise(2.0, &exceeded), 0);
  EXPECT_TRUE(exceeded) << "noise too small to test the hysteresis";
  // The paper's plain rule (factor 1) does chatter on the same noise, so the band is what holds the robot still.
  EXPECT_GT(MovingTicksUnderNoise(1.0, &exceeded), 0);
}

TEST(TranslateThenRotate, LargeDisplacementRestartsMotion) {
  TranslateThenRotate controller;
  const PlanarPose goal{0.0, 0.0, 0.0};
  ASSERT_TRUE(controller.Compute({0.01, 0.0, 0.0}, goal).goal_reached);

  ControllerOutput out = controller.Compute({0.2, 0.0, 0.0}, goal);  // pushed 0.2 m away
  EXPECT_EQ(out.phase, "translate");
  EXPECT_FALSE(out.goal_reached);
  EXPECT_NEAR(out.twist.vx, -0.15, 1e-12);

  ASSERT_TRUE(RunClosedLoop(controller, {0.2, 0.0, 0.0}, goal).reached);
  out = controller.Compute({0.0, 0.0, 0.3}, goal);  // turned 0.3 rad in place
  EXPECT_EQ(out.phase, "rotate");
  EXPECT_DOUBLE_EQ(out.twist.wz, -0.3);
}

TEST(TranslateThenRotate, NewGoalWithinTheBandStillRestarts) {
  TranslateThenRotate controller;
  ASSERT_TRUE(controller.Compute({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}).goal_reached);
  EXPECT_EQ(controller.Compute({0.0, 0.0, 0.0}, {0.04, 0.0, 0.0}).phase, "translate");
}

TEST(TranslateThenRotate, ResetReturnsToTranslate) {
  TranslateThenRotate controller;
  const PlanarPose goal{0.0, 0.0, 0.0};
  ASSERT_TRUE(controller.Compute({0.0, 0.0, 0.0}, goal).goal_reached);
  controller.Reset();
  EXPECT_EQ(controller.Compute({0.045, 0.0, 0.0}, goal).phase, "translate");
}

}  // namespace
}  // namespace control
