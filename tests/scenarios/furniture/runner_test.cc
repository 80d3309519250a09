// The runner end to end on a short scenario: determinism for a seed, different seeds differ, latency is
// honoured, and a seed's record is complete.
#include "scenarios/furniture/runner.h"

#include <gtest/gtest.h>

#include "scenarios/furniture/config.h"

namespace scenarios {
namespace {

sim::GlContext& Gl() {
  static sim::GlContext gl(sim::GlBackend::kOsmesa, 640, 480);  // one context for the test binary
  return gl;
}

FurnitureScenarioConfig ShortSwap() {
  FurnitureScenarioConfig c = LoadFurnitureScenario(std::string(TESTBED_SOURCE_DIR) + "/scenarios/furniture/two_chairs_swap.yaml");
  c.duration_s = 4.0;
  c.camera.width = 320;
  c.camera.height = 240;
  return c;
}

TEST(FurnitureRunner, SameSeedSameNumbersOtherSeedOtherNumbers) {
  const FurnitureScenarioConfig c = ShortSwap();
  FurnitureRunner runner(c, Gl());
  const FurnitureRun a = runner.RunSeed(3), b = runner.RunSeed(3), other = runner.RunSeed(4);
  ASSERT_TRUE(a.completed) << a.failure_reason;
  ASSERT_EQ(a.objects.size(), 2u);
  ASSERT_EQ(a.objects[0].t.size(), b.objects[0].t.size());
  for (size_t o = 0; o < a.objects.size(); ++o) {
    for (size_t i = 0; i < a.objects[o].t.size(); ++i) {
      EXPECT_EQ(a.objects[o].ground_truth[i].x, b.objects[o].ground_truth[i].x);
      EXPECT_EQ(a.objects[o].estimate[i].y, b.objects[o].estimate[i].y);
      EXPECT_EQ(a.objects[o].estimate_valid[i], b.objects[o].estimate_valid[i]);
    }
  }
  EXPECT_EQ(a.metrics.at("ate_mean_x_m"), b.metrics.at("ate_mean_x_m"));
  EXPECT_NE(a.objects[0].ground_truth[0].x, other.objects[0].ground_truth[0].x);  // another start draw
  // 4 s at 15 Hz, frames at multiples of the physics step: 61 frames, and the chair was tracked.
  EXPECT_EQ(a.objects[0].t.size(), 61u);
  EXPECT_GT(a.objects[0].ground_truth.back().x - a.objects[0].ground_truth.front().x, 0.1);  // it drove
  EXPECT_LT(a.metrics.at("ate_mean_x_m"), 0.05);
  // No frame hook: nothing reads colour, so depth and segmentation come from one pass.
  for (const char* stage : {"render_depth_segmentation", "lifting", "registration", "tracking", "physics"}) {
    EXPECT_GT(a.metrics.count(std::string("timing_") + stage + "_ms"), 0u) << stage;
  }
}

TEST(FurnitureRunner, AFrameHookGetsColourAndChangesNoNumber) {
  // With a hook the colour pass and a separate segmentation pass run; without one, a single depth + segmentation
  // pass. What the loop reads is the same either way, so every estimate is too.
  const FurnitureScenarioConfig c = ShortSwap();
  FurnitureRunner runner(c, Gl());
  int frames = 0, coloured = 0;
  const FurnitureRun plain = runner.RunSeed(2);
  const FurnitureRun hooked = runner.RunSeed(2, [&](const FurnitureFrameView& f) {
    ++frames;
    coloured += !f.images->rgb.empty() && cv::countNonZero(f.images->rgb.reshape(1)) > 0;
  });
  ASSERT_TRUE(plain.completed) << plain.failure_reason;
  EXPECT_EQ(frames, static_cast<int>(plain.objects[0].t.size()));
  EXPECT_EQ(coloured, frames);
  ASSERT_EQ(plain.objects.size(), hooked.objects.size());
  for (size_t o = 0; o < plain.objects.size(); ++o) {
    ASSERT_EQ(plain.objects[o].estimate.size(), hooked.objects[o].estimate.size());
    for (size_t i = 0; i < plain.objects[o].estimate.size(); ++i) {
      EXPECT_EQ(plain.objects[o].estimate[i].x, hooked.objects[o].estimate[i].x);
      EXPECT_EQ(plain.objects[o].estimate[i].yaw, hooked.objects[o].estimate[i].yaw);
      EXPECT_EQ(plain.objects[o].ground_truth[i].x, hooked.objects[o].ground_truth[i].x);
    }
  }
  EXPECT_EQ(plain.metrics.at("ate_mean_x_m"), hooked.metrics.at("ate_mean_x_m"));
  EXPECT_GT(hooked.metrics.count("timing_render_rgbd_ms"), 0u);
  EXPECT_EQ(plain.metrics.count("timing_render_rgbd_ms"), 0u);
}

TEST(FurnitureRunner, PerceptionLatencyDelaysTheStartOfMotion) {
  FurnitureScenarioConfig c = ShortSwap();
  FurnitureRunner prompt(c, Gl());
  c.camera.latency_s = 1.0;
  FurnitureRunner late(c, Gl());
  const FurnitureRun a = prompt.RunSeed(1), b = late.RunSeed(1);
  // The robot waits for its first estimate, which arrives a second later with latency.
  const auto moved_by = [](const ObjectTrajectory& o, double t) {
    for (size_t i = 0; i < o.t.size(); ++i) {
      if (o.t[i] >= t) return std::hypot(o.ground_truth[i].x - o.ground_truth[0].x, o.ground_truth[i].y - o.ground_truth[0].y);
    }
    return 0.0;
  };
  EXPECT_GT(moved_by(a.objects[0], 1.0), 0.05);
  EXPECT_LT(moved_by(b.objects[0], 1.0), 0.005);
  EXPECT_GT(moved_by(b.objects[0], 3.0), 0.05);
}

}  // namespace
}  // namespace scenarios
