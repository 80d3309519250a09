// Furniture scoring against ground truth on synthetic run records with known answers, and how its catalogue pools
// seeds.
#include "scenarios/furniture/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace scenarios {
namespace {

constexpr double kFrame = 1.0 / 15.0;

FurnitureScenarioConfig Config() {
  FurnitureScenarioConfig c;
  c.camera.rate_hz = 15.0;
  c.scoring.success_position_tolerance_m = 0.10;
  c.scoring.success_yaw_tolerance_rad = common::DegToRad(9.4);
  c.scoring.settle_s = 1.0;
  return c;
}

// A chair at rest at (1, 2, yaw 3.1) for 150 frames; the estimate is off by (dx, dy, dyaw).
ObjectTrajectory Still(double dx, double dy, double dyaw) {
  ObjectTrajectory o;
  o.object_name = "chair";
  for (int i = 0; i < 150; ++i) {
    o.t.push_back(i * kFrame);
    o.ground_truth.push_back({1.0, 2.0, 3.1});
    o.estimate.push_back({1.0 + dx, 2.0 + dy, common::WrapAngle(3.1 + dyaw)});
    o.estimate_valid.push_back(true);
  }
  return o;
}

TEST(Scoring, PerAxisTrajectoryErrorsAcrossTheYawCut) {
  FurnitureRun run;
  run.objects.push_back(Still(0.03, -0.05, 0.1));  // 3.1 + 0.1 wraps to -3.083: the error is still 0.1 rad
  run.objects[0].estimate[10] = {1.5, 2.0, 3.1};   // one outlier frame in x
  ScoreFurnitureRun(Config(), {}, &run);
  EXPECT_NEAR(run.metrics.at("ate_mean_x_m"), (149 * 0.03 + 0.5) / 150, 1e-9);
  EXPECT_NEAR(run.metrics.at("ate_mean_y_m"), 149 * 0.05 / 150, 1e-9);
  EXPECT_NEAR(run.metrics.at("ate_max_x_m"), 0.5, 1e-9);
  EXPECT_NEAR(run.metrics.at("ate_max_y_m"), 0.05, 1e-9);
  EXPECT_NEAR(run.metrics.at("ate_max_yaw_deg"), common::RadToDeg(0.1), 1e-6);
  EXPECT_EQ(run.metrics.count("success_rate"), 0u);  // no goal: no closed-loop metrics
}

TEST(Scoring, LostFramesCountOnlyAfterTheFirstTrackAndOcclusionIsMeasured) {
  FurnitureRun run;
  run.objects.push_back(Still(0, 0, 0));
  for (int i : {0, 1, 2}) run.objects[0].estimate_valid[i] = false;  // before the first track: not lost
  for (int i = 50; i < 60; ++i) run.objects[0].estimate_valid[i] = false;
  VisibilityTrace vis{"chair", std::vector<int>(150, 10)};
  for (int i = 40; i < 85; ++i) vis.visible_keypoints[i] = 0;  // 45 frames = 3 s hidden
  for (int i = 85; i < 100; ++i) vis.visible_keypoints[i] = 4;
  ScoreFurnitureRun(Config(), {vis}, &run);
  EXPECT_EQ(run.metrics.at("lost_track_frames"), 10);
  EXPECT_NEAR(run.metrics.at("longest_full_occlusion_s"), 45 * kFrame, 1e-9);
  EXPECT_NEAR(run.metrics.at("partially_occluded_fraction"), 15.0 / 150, 1e-9);
}

TEST(Scoring, SuccessNeedsTheWholeSettleWindowWithinTolerance) {
  FurnitureRun ok, late, off;
  for (FurnitureRun* r : {&ok, &late, &off}) {
    r->objects.push_back(Still(0, 0, 0));
    r->objects[0].goal = common::PlanarPose{1.05, 2.0, 3.1 + 0.05};
  }
  // `late` leaves the tolerance in the last second; `off` stays 0.2 m away.
  for (int i = 140; i < 145; ++i) late.objects[0].ground_truth[i].x = 1.3;
  off.objects[0].goal->x = 1.2;
  const FurnitureScenarioConfig c = Config();
  ScoreFurnitureRun(c, {}, &ok);
  ScoreFurnitureRun(c, {}, &late);
  ScoreFurnitureRun(c, {}, &off);
  EXPECT_EQ(ok.metrics.at("success_rate"), 1.0);
  EXPECT_NEAR(ok.metrics.at("steady_state_translation_m"), 0.05, 1e-9);
  EXPECT_NEAR(ok.metrics.at("steady_state_rotation_deg"), common::RadToDeg(0.05), 1e-6);
  EXPECT_NEAR(ok.metrics.at("time_to_goal_s"), 0.0, 1e-9);
  EXPECT_EQ(late.metrics.at("success_rate"), 0.0);
  EXPECT_EQ(off.metrics.at("success_rate"), 0.0);
  EXPECT_NEAR(off.metrics.at("steady_state_translation_m"), 0.2, 1e-9);
}

TEST(FurnitureMetrics, PoolMaxSumMeanAndRateCountingAbortedRunsAsFailures) {
  RunRecord a, b, aborted;
  a.seed = 1;
  b.seed = 2;
  aborted.seed = 3;
  a.completed = b.completed = true;
  a.metrics = {{"ate_max_x_m", 0.1}, {"success_rate", 1.0}, {"lost_track_frames", 2}, {"ate_mean_x_m", 0.01},
               {"timing_render_rgbd_ms", 30.0}};
  b.metrics = {{"ate_max_x_m", 0.25}, {"success_rate", 1.0}, {"lost_track_frames", 3}, {"ate_mean_x_m", 0.03},
               {"timing_render_rgbd_ms", 40.0}};
  const auto two = FurnitureMetrics().PoolSeedMetrics({&a, &b});
  EXPECT_NEAR(two.at("ate_max_x_m"), 0.25, 1e-12);     // max over seeds
  EXPECT_NEAR(two.at("lost_track_frames"), 5, 1e-12);  // sum
  EXPECT_NEAR(two.at("ate_mean_x_m"), 0.02, 1e-12);    // mean
  EXPECT_NEAR(two.at("success_rate"), 1.0, 1e-12);     // rate
  EXPECT_NEAR(two.at("timing_render_rgbd_ms"), 35.0, 1e-12);  // a pattern entry

  aborted.completed = false;
  aborted.metrics = {{"ate_max_x_m", 9.0}, {"success_rate", 1.0}, {"lost_track_frames", 100}};
  const auto three = FurnitureMetrics().PoolSeedMetrics({&a, &b, &aborted});
  EXPECT_NEAR(three.at("success_rate"), 2.0 / 3.0, 1e-12);  // an aborted run did not succeed
  EXPECT_NEAR(three.at("ate_max_x_m"), 0.25, 1e-12);        // and its other numbers do not count
  EXPECT_NEAR(three.at("lost_track_frames"), 5, 1e-12);

  RunRecord typo = a;
  typo.metrics["ate_mean_z_m"] = 1.0;  // a metric the catalogue does not declare is a bug of the runner
  EXPECT_THROW(FurnitureMetrics().PoolSeedMetrics({&typo}), std::logic_error);
}

TEST(FurnitureMetrics, EveryShippedCriterionNamesACatalogueMetric) {
  EXPECT_NE(FurnitureMetrics().Find("timing_physics_ms"), nullptr);
  EXPECT_NE(FurnitureMetrics().Find("runs_completed"), nullptr);
  EXPECT_EQ(FurnitureMetrics().Find("timing__ms"), nullptr);  // '*' stands for a non-empty name
  EXPECT_EQ(FurnitureMetrics().Find("sucess_rate"), nullptr);
}

}  // namespace
}  // namespace scenarios
