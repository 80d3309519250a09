// Scoring a keypoint detector against labels (scenarios/keypoint_dataset/scoring.h): PCK@0.1 and COCO's OKS AP on
// hand-made images whose answers are known: exact detections, none, displaced ones, false ones ahead of true ones,
// and detections on instances too hidden to count.
#include "scenarios/keypoint_dataset/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace scenarios {
namespace {

const std::vector<perception::KeypointModel> kClasses = {
    {"chair", {"a", "b", "c", "d"}, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}}};

// A chair whose four keypoints sit on a 100 x 100 px square at (x0, y0), all visible; area 10000 px.
KeypointAnnotation Chair(double x0, double y0, bool detectable = true) {
  KeypointAnnotation a;
  a.class_name = "chair";
  a.keypoints = {x0, y0, 2, x0 + 100, y0, 2, x0 + 100, y0 + 100, 2, x0, y0 + 100, 2};
  a.num_keypoints = 4;
  a.visible_keypoints = 4;
  a.bbox = {x0, y0, 100, 100};
  a.area = 10000;
  a.detectable = detectable;
  return a;
}

// A detection of it, every keypoint moved by (dx, dy) px (COCO x = u + 0.5).
perception::KeypointDetection Found(const KeypointAnnotation& a, double score, double dx = 0, double dy = 0) {
  perception::KeypointDetection d;
  d.class_name = "chair";
  d.score = score;
  for (int k = 0; k < 4; ++k) d.keypoints.push_back({a.keypoints[3 * k] - 0.5 + dx, a.keypoints[3 * k + 1] - 0.5 + dy, 0.9});
  return d;
}

ClassEvaluation Evaluate(const std::vector<EvaluatedImage>& images) {
  std::vector<const EvaluatedImage*> p;
  for (const auto& i : images) p.push_back(&i);
  return EvaluateKeypoints(p, kClasses, 0.05).at("chair");
}

TEST(KeypointScoringTest, ExactDetectionsScorePerfectly) {
  EvaluatedImage img;
  img.truth = {Chair(10, 10), Chair(300, 200)};
  img.detections = {Found(img.truth[0], 0.9), Found(img.truth[1], 0.8)};
  const ClassEvaluation e = Evaluate({img});
  EXPECT_EQ(e.instances, 2);
  EXPECT_EQ(e.visible_keypoints, 8);
  EXPECT_DOUBLE_EQ(e.pck, 1.0);
  EXPECT_DOUBLE_EQ(e.oks_ap, 1.0);
  EXPECT_DOUBLE_EQ(e.oks_ar, 1.0);
  EXPECT_EQ(e.false_instances, 0);
}

TEST(KeypointScoringTest, NothingDetectedScoresZero) {
  EvaluatedImage img;
  img.truth = {Chair(10, 10)};
  const ClassEvaluation e = Evaluate({img});
  EXPECT_DOUBLE_EQ(e.pck, 0.0);
  EXPECT_DOUBLE_EQ(e.oks_ap, 0.0);
  EXPECT_EQ(e.matched_instances, 0);
}

TEST(KeypointScoringTest, PckThresholdIsATenthOfTheBox) {
  // 9 px off on a 100 px box: within 10 px; 11 px off: not.
  EvaluatedImage near, far;
  near.truth = far.truth = {Chair(10, 10)};
  near.detections = {Found(near.truth[0], 0.9, 9.0, 0.0)};
  far.detections = {Found(far.truth[0], 0.9, 0.0, 11.0)};
  EXPECT_DOUBLE_EQ(Evaluate({near}).pck, 1.0);
  EXPECT_DOUBLE_EQ(Evaluate({far}).pck, 0.0);
}

TEST(KeypointScoringTest, OksFollowsCocoFormula) {
  const KeypointAnnotation a = Chair(10, 10);
  const double d = 12.0;
  // exp(-d^2 / (2 s^2 kappa^2)), s^2 = area, kappa = 2 sigma
  const double expected = std::exp(-d * d / (2.0 * 10000.0 * std::pow(2 * 0.05, 2)));
  EXPECT_NEAR(ObjectKeypointSimilarity(a, Found(a, 1.0, d, 0.0), 0.05), expected, 1e-12);
  // Displaced so that OKS is between 0.5 and 0.55: a true positive only at the lowest of the ten thresholds.
  const double d52 = std::sqrt(-std::log(0.52) * 2.0 * 10000.0 * std::pow(2 * 0.05, 2));
  EvaluatedImage img;
  img.truth = {a};
  img.detections = {Found(a, 0.9, d52, 0.0)};
  const ClassEvaluation e = Evaluate({img});
  EXPECT_DOUBLE_EQ(e.oks_ap50, 1.0);
  EXPECT_NEAR(e.oks_ap, 0.1, 1e-12);
}

TEST(KeypointScoringTest, FalseDetectionAheadOfTheTrueOneHalvesPrecision) {
  EvaluatedImage img;
  img.truth = {Chair(10, 10)};
  perception::KeypointDetection ghost = Found(Chair(400, 300), 0.95);  // nowhere near the chair
  img.detections = {ghost, Found(img.truth[0], 0.5)};
  const ClassEvaluation e = Evaluate({img});
  EXPECT_NEAR(e.oks_ap, 0.5, 1e-12);  // precision 1/2 at every recall point
  EXPECT_EQ(e.false_instances, 1);
  // Behind the true one, the same ghost costs nothing: precision is 1 up to recall 1.
  ghost.score = 0.3;
  img.detections = {Found(img.truth[0], 0.9), ghost};
  EXPECT_DOUBLE_EQ(Evaluate({img}).oks_ap, 1.0);
}

TEST(KeypointScoringTest, HiddenInstancesAreIgnoreRegions) {
  EvaluatedImage img;
  img.truth = {Chair(10, 10), Chair(300, 200, /*detectable=*/false)};
  img.detections = {Found(img.truth[1], 0.99), Found(img.truth[0], 0.5)};
  const ClassEvaluation e = Evaluate({img});
  EXPECT_EQ(e.instances, 1);             // only the detectable one counts
  EXPECT_DOUBLE_EQ(e.oks_ap, 1.0);       // the detection on the hidden one is neither true nor false
  EXPECT_EQ(e.false_instances, 0);
}

}  // namespace
}  // namespace scenarios
