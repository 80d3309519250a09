// World::Step reports MuJoCo's instabilities (bad qpos / qvel / qacc / ctrl) instead of letting
// MuJoCo reset the state silently; a well-behaved model steps without a report.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/world.h"
#include "mujoco_warnings.h"
#include "sim_test_support.h"

namespace sim {
namespace {

// A ball on a slide joint pushed by a motor with an enormous gear: a moderate ctrl gives a force
// whose acceleration MuJoCo flags as bad (> mjMAXVAL), while ctrl itself stays a sane number.
constexpr char kScene[] = R"(
<mujoco model="slider">
  <option timestep="0.002"/>
  <worldbody>
    <body name="ball" pos="0 0 1">
      <joint name="slide" type="slide" axis="1 0 0"/>
      <geom name="ball_geom" type="sphere" size="0.1" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="push" joint="slide" gear="1"/>
    <motor name="rocket" joint="slide" gear="1e12"/>
  </actuator>
</mujoco>)";

class WorldInstability : public ::testing::Test {
 protected:
  void SetUp() override {
    // These tests provoke MuJoCo's warnings: collect them here rather than fail (tests/support/mujoco_warnings.h).
    warnings_.emplace();
    SceneSpec spec;
    spec.scene_file = dir_.Write("slider.xml", kScene);
    world_.emplace(spec);
    push_ = mj_name2id(world_->model(), mjOBJ_ACTUATOR, "push");
    rocket_ = mj_name2id(world_->model(), mjOBJ_ACTUATOR, "rocket");
    ASSERT_GE(push_, 0);
    ASSERT_GE(rocket_, 0);
  }
  void TearDown() override { warnings_.reset(); }
  const std::vector<std::string>& Warnings() const { return warnings_->warnings(); }

  // Steps until a report or `n` steps; returns the first report.
  std::optional<std::string> StepUntilReport(int n) {
    for (int i = 0; i < n; ++i) {
      if (auto r = world_->Step()) return r;
    }
    return std::nullopt;
  }

  std::optional<test_support::ScopedMujocoWarnings> warnings_;
  sim_test::ScratchDir dir_;
  std::optional<World> world_;
  int push_ = -1, rocket_ = -1;
};

TEST_F(WorldInstability, NormalModelStepsWithoutReport) {
  world_->data()->ctrl[push_] = 2.0;
  EXPECT_EQ(StepUntilReport(500), std::nullopt);
  // It really moved: x = a t^2 / 2 with a = 2 m/s^2 after 1 s.
  EXPECT_NEAR(world_->data()->qpos[0], 1.0, 0.01);
  EXPECT_NEAR(world_->time(), 1.0, 1e-9);
  EXPECT_TRUE(Warnings().empty());
}

TEST_F(WorldInstability, HugeForceReportsBadAcceleration) {
  world_->data()->ctrl[rocket_] = 1000.0;  // 1e15 N on 1 kg
  const auto report = StepUntilReport(10);
  ASSERT_TRUE(report.has_value());
  EXPECT_NE(report->find("qacc"), std::string::npos) << *report;
  EXPECT_NE(report->find("instability"), std::string::npos) << *report;
  EXPECT_FALSE(Warnings().empty());
}

TEST_F(WorldInstability, NanVelocityIsReported) {
  world_->data()->qvel[0] = std::numeric_limits<double>::quiet_NaN();
  const auto report = world_->Step();
  ASSERT_TRUE(report.has_value());
  EXPECT_NE(report->find("qvel"), std::string::npos) << *report;
}

TEST_F(WorldInstability, NanPositionIsReported) {
  world_->data()->qpos[0] = std::numeric_limits<double>::quiet_NaN();
  const auto report = world_->Step();
  ASSERT_TRUE(report.has_value());
  EXPECT_NE(report->find("qpos"), std::string::npos) << *report;
}

TEST_F(WorldInstability, NanControlIsReported) {
  world_->data()->ctrl[push_] = std::numeric_limits<double>::quiet_NaN();
  const auto report = world_->Step();
  ASSERT_TRUE(report.has_value());
  EXPECT_NE(report->find("ctrl"), std::string::npos) << *report;
}

TEST_F(WorldInstability, ResetClearsTheReport) {
  world_->data()->qvel[0] = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(world_->Step().has_value());
  world_->Reset();
  world_->data()->ctrl[push_] = 1.0;
  EXPECT_EQ(StepUntilReport(100), std::nullopt);
  EXPECT_TRUE(std::isfinite(world_->data()->qpos[0]));
}

// The shared main (tests/support) fails a test on any MuJoCo warning, and a ScopedMujocoWarnings takes them
// instead while it lives.
TEST(MujocoWarnings, FailTheTestUnlessCollected) {
  EXPECT_NONFATAL_FAILURE(mju_warning("contact buffer full"), "MuJoCo warning: contact buffer full");
  {
    test_support::ScopedMujocoWarnings scoped;
    mju_warning("expected here");
    ASSERT_EQ(scoped.warnings().size(), 1u);
    EXPECT_EQ(scoped.warnings()[0], "expected here");
  }
  EXPECT_NONFATAL_FAILURE(mju_warning("after the scope"), "after the scope");
}

}  // namespace
}  // namespace sim
