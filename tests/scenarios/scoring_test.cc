// Scoring against ground truth on synthetic run records with known answers, and seed aggregation.
#include "scenarios/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace scenarios {
namespace {

constexpr double kFrame = 1.0 / 15.0;

ScenarioConfig Config() {
  ScenarioConfig c;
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
  RunRecord run;
  run.objects.push_back(Still(0.03, -0.05, 0.1));  // 3.1 + 0.1 wraps to -3.083: the error is still 0.1 rad
  run.objects[0].estimate[10] = {1.5, 2.0, 3.1};   // one outlier frame in x
  ScoreRun(Config(), {}, &run);
  EXPECT_NEAR(run.metrics.at("ate_mean_x_m"), (149 * 0.03 + 0.5) / 150, 1e-9);
  EXPECT_NEAR(run.metrics.at("ate_mean_y_m"), 149 * 0.05 / 150, 1e-9);
  EXPECT_NEAR(run.metrics.at("ate_max_x_m"), 0.5, 1e-9);
  EXPECT_NEAR(run.metrics.at("ate_max_y_m"), 0.05, 1e-9);
  EXPECT_NEAR(run.metrics.at("ate_max_yaw_deg"), common::RadToDeg(0.1), 1e-6);
  EXPECT_EQ(run.metrics.count("success_rate"), 0u);  // no goal: no closed-loop metrics
}

TEST(Scoring, LostFramesCountOnlyAfterTheFirstTrackAndOcclusionIsMeasured) {
  RunRecord run;
  run.objects.push_back(Still(0, 0, 0));
  for (int i : {0, 1, 2}) run.objects[0].estimate_valid[i] = false;  // before the first track: not lost
  for (int i = 50; i < 60; ++i) run.objects[0].estimate_valid[i] = false;
  VisibilityTrace vis{"chair", std::vector<int>(150, 10)};
  for (int i = 40; i < 85; ++i) vis.visible_keypoints[i] = 0;  // 45 frames = 3 s hidden
  for (int i = 85; i < 100; ++i) vis.visible_keypoints[i] = 4;
  ScoreRun(Config(), {vis}, &run);
  EXPECT_EQ(run.metrics.at("lost_track_frames"), 10);
  EXPECT_NEAR(run.metrics.at("longest_full_occlusion_s"), 45 * kFrame, 1e-9);
  EXPECT_NEAR(run.metrics.at("partially_occluded_fraction"), 15.0 / 150, 1e-9);
}

TEST(Scoring, SuccessNeedsTheWholeSettleWindowWithinTolerance) {
  RunRecord ok, late, off;
  for (RunRecord* r : {&ok, &late, &off}) {
    r->objects.push_back(Still(0, 0, 0));
    r->objects[0].goal = common::PlanarPose{1.05, 2.0, 3.1 + 0.05};
  }
  // `late` leaves the tolerance in the last second; `off` stays 0.2 m away.
  for (int i = 140; i < 145; ++i) late.objects[0].ground_truth[i].x = 1.3;
  off.objects[0].goal->x = 1.2;
  const ScenarioConfig c = Config();
  ScoreRun(c, {}, &ok);
  ScoreRun(c, {}, &late);
  ScoreRun(c, {}, &off);
  EXPECT_EQ(ok.metrics.at("success_rate"), 1.0);
  EXPECT_NEAR(ok.metrics.at("steady_state_translation_m"), 0.05, 1e-9);
  EXPECT_NEAR(ok.metrics.at("steady_state_rotation_deg"), common::RadToDeg(0.05), 1e-6);
  EXPECT_NEAR(ok.metrics.at("time_to_goal_s"), 0.0, 1e-9);
  EXPECT_EQ(late.metrics.at("success_rate"), 0.0);
  EXPECT_EQ(off.metrics.at("success_rate"), 0.0);
  EXPECT_NEAR(off.metrics.at("steady_state_translation_m"), 0.2, 1e-9);
}

TEST(Scoring, AggregationAndCriteriaIncludingAbortedRuns) {
  ScenarioConfig c = Config();
  c.name = "unit/aggregate";
  c.criteria = {{"ate_max_x_m", "<=", 0.3, ""}, {"success_rate", ">=", 0.9, ""}, {"lost_track_frames", "<=", 5, ""}};
  RunRecord a, b, aborted;
  a.seed = 1;
  b.seed = 2;
  aborted.seed = 3;
  a.completed = b.completed = true;
  a.metrics = {{"ate_max_x_m", 0.1}, {"success_rate", 1.0}, {"lost_track_frames", 2}};
  b.metrics = {{"ate_max_x_m", 0.25}, {"success_rate", 1.0}, {"lost_track_frames", 3}};
  const ScenarioSummary two = Summarise(c, {a, b}, 1.0);
  EXPECT_NEAR(two.metrics.at("ate_max_x_m"), 0.25, 1e-12);  // max over seeds
  EXPECT_NEAR(two.metrics.at("lost_track_frames"), 5, 1e-12);  // sum
  EXPECT_NEAR(two.metrics.at("success_rate"), 1.0, 1e-12);  // mean
  EXPECT_TRUE(two.passed);
  ASSERT_EQ(two.criteria.size(), 4u);  // the three above and runs_completed

  aborted.completed = false;
  aborted.failure_reason = "physics instability at t=3 s: bad qacc (MuJoCo auto-reset)";
  const ScenarioSummary three = Summarise(c, {a, b, aborted}, 1.0);
  EXPECT_NEAR(three.metrics.at("runs_completed"), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(three.metrics.at("success_rate"), 2.0 / 3.0, 1e-12);  // an aborted run did not succeed
  EXPECT_FALSE(three.passed);
  EXPECT_FALSE(three.criteria.back().passed);
  EXPECT_EQ(three.criteria.back().metric, "runs_completed");
}

TEST(Scoring, MissingMetricFailsItsCriterion) {
  ScenarioConfig c = Config();
  c.criteria = {{"success_rate", ">=", 0.5, ""}};
  RunRecord a;
  a.completed = true;
  a.metrics = {{"ate_mean_x_m", 0.01}};
  const ScenarioSummary s = Summarise(c, {a}, 1.0);
  EXPECT_TRUE(std::isnan(s.criteria[0].value));
  EXPECT_FALSE(s.passed);
}

}  // namespace
}  // namespace scenarios
