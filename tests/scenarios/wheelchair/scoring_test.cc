// Wheelchair scoring (ref 001 detection, depth, tracking, semantic map and odometry measures) on hand-built frames,
// samples and maps whose answers are worked out by hand in the comments; the tracking measures follow py-motmetrics,
// several cases being ports of its own tests (motmetrics/tests/test_metrics.py), and the MOTChallenge files read
// back to the same scores.
#include "scenarios/wheelchair/scoring.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <unistd.h>

#include "scenarios/wheelchair/linear_sum_assignment.h"
#include "scenarios/wheelchair/mot_challenge.h"

namespace scenarios {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

perception::BoxDetection Box(const std::string& cls, double x, double y, double w, double h) {
  perception::BoxDetection b;
  b.class_name = cls;
  b.score = 0.9;
  b.x = x;
  b.y = y;
  b.width = w;
  b.height = h;
  return b;
}

TruthBox Truth(int id, const std::string& cls, double x, double y = 0.0, double w = 10.0, double h = 10.0) {
  TruthBox t;
  t.object_id = id;
  t.class_name = cls;
  t.box = Box(cls, x, y, w, h);
  t.distance_m = 2.0;
  return t;
}

TrackHypothesis Hyp(int track, const std::string& cls, double x, double y = 0.0) {
  TrackHypothesis h;
  h.track_id = track;
  h.class_name = cls;
  h.box = Box(cls, x, y, 10.0, 10.0);
  return h;
}

// ---------------------------------------------------------------------------------------------------------------
// MatchDetections

TEST(wheelchair_scoring_detection, GreedyTakesTheHighestIouFirstAndReturnsByDetectionIndex) {
  // T0 = [0, 10], T1 = [2, 12] (10 high). D0 = [1.5, 11.5]: IoU 85/115 = 0.739 with T0, 95/105 = 0.905 with T1.
  // D1 = T1: IoU 1 with T1, 80/120 = 0.667 with T0. Detection-order greedy would give D0-T1, D1-T0; IoU-greedy takes
  // D1-T1 (1.0) first, then D0-T0 (0.739).
  DetectionFrame f;
  f.truth = {Truth(0, "door", 0), Truth(1, "door", 2)};
  f.detections = {Box("door", 1.5, 0, 10, 10), Box("door", 2, 0, 10, 10)};
  const auto m = MatchDetections(f);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].detection, 0);
  EXPECT_EQ(m[0].truth, 0);
  EXPECT_NEAR(m[0].iou, 85.0 / 115.0, 1e-12);
  EXPECT_EQ(m[1].detection, 1);
  EXPECT_EQ(m[1].truth, 1);
  EXPECT_NEAR(m[1].iou, 1.0, 1e-12);
}

TEST(wheelchair_scoring_detection, OnlySameClassPairsMatch) {
  // A handle detection exactly on the door box must not take it; the weaker door detection does.
  DetectionFrame f;
  f.truth = {Truth(0, "door", 0)};
  f.detections = {Box("handle", 0, 0, 10, 10), Box("door", 0, 0, 10, 6)};
  const auto m = MatchDetections(f);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].detection, 1);
  EXPECT_EQ(m[0].truth, 0);
  EXPECT_NEAR(m[0].iou, 0.6, 1e-12);
}

TEST(wheelchair_scoring_detection, IouThreshold) {
  // A detection inside a 10 x 10 truth box has IoU = its area / 100: 10 x 5.1 -> 0.51, 10 x 4.9 -> 0.49.
  DetectionFrame above, below;
  above.truth = below.truth = {Truth(0, "door", 0)};
  above.detections = {Box("door", 0, 0, 10, 5.1)};
  below.detections = {Box("door", 0, 0, 10, 4.9)};
  ASSERT_EQ(MatchDetections(above).size(), 1u);
  EXPECT_NEAR(MatchDetections(above)[0].iou, 0.51, 1e-12);
  EXPECT_TRUE(MatchDetections(below).empty());
  EXPECT_EQ(MatchDetections(below, 0.45).size(), 1u);  // the threshold is the caller's
  EXPECT_TRUE(MatchDetections(above, 0.6).empty());
}

TEST(wheelchair_scoring_detection, OneToOneWithIndexTieBreaks) {
  // Two identical detections on one truth: the lower detection index wins the tie, the other stays unmatched.
  DetectionFrame f;
  f.truth = {Truth(0, "door", 0)};
  f.detections = {Box("door", 0, 0, 10, 8), Box("door", 0, 0, 10, 8)};
  auto m = MatchDetections(f);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].detection, 0);
  // One detection on two identical truth boxes: the lower truth index wins.
  DetectionFrame g;
  g.truth = {Truth(3, "door", 0), Truth(4, "door", 0)};
  g.detections = {Box("door", 0, 0, 10, 8)};
  m = MatchDetections(g);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].truth, 0);
}

// ---------------------------------------------------------------------------------------------------------------
// ScoreDetections

TEST(wheelchair_scoring_detection, ScoreCountsRatesIouStatsAndShareWithFalsePositives) {
  std::vector<DetectionFrame> frames(2);
  // Frame 0: doors T0 [0,10], T1 [100,110]; handle H0 at (50,50); a window nobody detects.
  frames[0].truth = {Truth(0, "door", 0), Truth(1, "door", 100), Truth(2, "handle", 50, 50), Truth(3, "window", 300)};
  frames[0].detections = {
      Box("door", 0, 0, 10, 9),       // IoU 0.9 with T0: TP
      Box("door", 100, 0, 10, 6),     // IoU 0.6 with T1: TP
      Box("door", 200, 200, 10, 10),  // on nothing: FP, best IoU 0
      Box("handle", 50, 50, 10, 4),   // IoU 0.4 < 0.5: FP (best 0.4) and H0 is a FN
  };
  // Frame 1: one door, two detections on it: 0.8 wins, 0.7 is a duplicate FP whose best IoU is still above 0.5.
  frames[1].truth = {Truth(0, "door", 0)};
  frames[1].detections = {Box("door", 0, 0, 10, 7), Box("door", 0, 0, 10, 8)};

  const auto s = ScoreDetections(frames);
  ASSERT_EQ(s.size(), 3u);
  const auto& door = s.at("door");
  EXPECT_EQ(door.detections, 5);
  EXPECT_EQ(door.truths, 3);
  EXPECT_EQ(door.tp, 3);
  EXPECT_EQ(door.fp, 2);
  EXPECT_EQ(door.fn, 0);
  EXPECT_NEAR(door.precision, 0.6, 1e-12);
  EXPECT_NEAR(door.recall, 1.0, 1e-12);
  // Matched IoUs 0.9, 0.6, 0.8: mean 0.76667, median 0.8, sample std sqrt((0.1333^2 + 0.1667^2 + 0.0333^2) / 2)
  // = sqrt(0.046667 / 2) = 0.152753.
  EXPECT_NEAR(door.iou_mean, 2.3 / 3.0, 1e-12);
  EXPECT_NEAR(door.iou_median, 0.8, 1e-12);
  EXPECT_NEAR(door.iou_std, std::sqrt(0.14 / 3.0 / 2.0), 1e-12);
  ASSERT_EQ(door.matched_ious.size(), 3u);
  // Best IoUs 0.9, 0.6, 0, 0.7, 0.8: four of five above 0.5 although only three are TPs.
  ASSERT_EQ(door.best_ious.size(), 5u);
  EXPECT_NEAR(door.best_ious[2], 0.0, 1e-12);
  EXPECT_NEAR(door.best_ious[3], 0.7, 1e-12);
  EXPECT_NEAR(door.share_best_iou_above_half, 0.8, 1e-12);

  const auto& handle = s.at("handle");
  EXPECT_EQ(handle.detections, 1);
  EXPECT_EQ(handle.tp, 0);
  EXPECT_EQ(handle.fp, 1);
  EXPECT_EQ(handle.fn, 1);
  EXPECT_EQ(handle.precision, 0.0);
  EXPECT_EQ(handle.recall, 0.0);
  EXPECT_TRUE(std::isnan(handle.iou_mean));
  EXPECT_TRUE(std::isnan(handle.iou_median));
  EXPECT_TRUE(std::isnan(handle.iou_std));
  EXPECT_NEAR(handle.best_ious.at(0), 0.4, 1e-12);
  EXPECT_EQ(handle.share_best_iou_above_half, 0.0);

  const auto& window = s.at("window");  // no detections: precision and share undefined, recall 0
  EXPECT_EQ(window.detections, 0);
  EXPECT_EQ(window.fn, 1);
  EXPECT_TRUE(std::isnan(window.precision));
  EXPECT_EQ(window.recall, 0.0);
  EXPECT_TRUE(std::isnan(window.share_best_iou_above_half));
  EXPECT_TRUE(window.best_ious.empty());
}

TEST(wheelchair_scoring_detection, ScoreEvenMedianSingleStdAndDetectionOnlyClass) {
  std::vector<DetectionFrame> frames(2);
  frames[0].truth = {Truth(0, "door", 0)};
  frames[0].detections = {Box("door", 0, 0, 10, 6), Box("sign", 0, 0, 5, 5)};  // a class with no truth at all
  frames[1].truth = {Truth(0, "door", 0)};
  frames[1].detections = {Box("door", 0, 0, 10, 9)};
  auto s = ScoreDetections(frames);
  EXPECT_NEAR(s.at("door").iou_median, 0.75, 1e-12);  // (0.6 + 0.9) / 2
  EXPECT_NEAR(s.at("door").iou_std, std::sqrt(2 * 0.15 * 0.15), 1e-12);
  EXPECT_EQ(s.at("sign").truths, 0);
  EXPECT_TRUE(std::isnan(s.at("sign").recall));
  EXPECT_EQ(s.at("sign").precision, 0.0);

  frames.pop_back();  // one match: std undefined
  s = ScoreDetections(frames);
  EXPECT_NEAR(s.at("door").iou_mean, 0.6, 1e-12);
  EXPECT_TRUE(std::isnan(s.at("door").iou_std));
  EXPECT_TRUE(ScoreDetections({}).empty());
}

// ---------------------------------------------------------------------------------------------------------------
// Depth

TEST(wheelchair_scoring_depth, SummaryByHand) {
  // |errors| 10, 10, 20 cm; relative 10, 5, 5 %; signed +10, -10, +20 cm.
  const auto s = SummariseDepthErrors({{"door", 1.0, 1.1}, {"door", 2.0, 1.9}, {"handle", 4.0, 4.2}});
  EXPECT_EQ(s.n, 3);
  EXPECT_NEAR(s.median_cm, 10.0, 1e-9);
  EXPECT_NEAR(s.mean_cm, 40.0 / 3.0, 1e-9);
  EXPECT_NEAR(s.std_cm, std::sqrt((2 * (10.0 / 3) * (10.0 / 3) + (20.0 / 3) * (20.0 / 3)) / 2), 1e-9);  // 5.7735
  EXPECT_NEAR(s.median_pct, 5.0, 1e-9);
  EXPECT_NEAR(s.mean_pct, 20.0 / 3.0, 1e-9);
  EXPECT_NEAR(s.std_pct, std::sqrt(((10.0 / 3) * (10.0 / 3) + 2 * (5.0 / 3) * (5.0 / 3)) / 2), 1e-9);  // 2.88675
  EXPECT_NEAR(s.mean_true_m, 7.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.signed_mean_cm, 20.0 / 3.0, 1e-9);
}

TEST(wheelchair_scoring_depth, BiasSignSmallAndEmptyInputs) {
  const auto shortfall = SummariseDepthErrors({{"door", 2.0, 1.9}, {"door", 3.0, 2.7}});
  EXPECT_NEAR(shortfall.signed_mean_cm, -20.0, 1e-9);  // measuring short is a negative bias
  EXPECT_NEAR(shortfall.mean_cm, 20.0, 1e-9);
  const auto one = SummariseDepthErrors({{"door", 2.0, 2.5}});
  EXPECT_NEAR(one.median_pct, 25.0, 1e-9);
  EXPECT_TRUE(std::isnan(one.std_cm));
  EXPECT_TRUE(std::isnan(one.std_pct));
  const auto none = SummariseDepthErrors({});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean_cm));
  EXPECT_TRUE(std::isnan(none.mean_true_m));
}

TEST(wheelchair_scoring_depth, InvalidSamplesThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SummariseDepthErrors({{"door", 0.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(SummariseDepthErrors({{"door", -1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(SummariseDepthErrors({{"door", 1.0, nan}}), std::invalid_argument);
  EXPECT_THROW(SummariseDepthErrors({{"door", kInf, 1.0}}), std::invalid_argument);
  EXPECT_THROW(DepthErrorsByBand({{"door", 1.0, nan}}, {0, 5}), std::invalid_argument);
  EXPECT_THROW(SlidingRelativeError({{"door", 0.0, 1.0}}, 1), std::invalid_argument);
}

TEST(wheelchair_scoring_depth, BandsLabelsEmptyBandsAndInfiniteEdge) {
  const std::vector<DepthSample> samples = {
      {"door", 1.0, 1.1}, {"door", 2.0, 2.1}, {"door", 4.0, 3.6}, {"door", 6.0, 6.6}, {"door", 0.2, 0.3}};
  const auto b = DepthErrorsByBand(samples, {0.5, 1.5, 1.75, 2.5, 3.5, 5, kInf});
  ASSERT_EQ(b.size(), 6u);
  EXPECT_EQ(b[0].first, "0.5-1.5 m");
  EXPECT_EQ(b[1].first, "1.5-1.75 m");
  EXPECT_EQ(b[2].first, "1.75-2.5 m");
  EXPECT_EQ(b[3].first, "2.5-3.5 m");
  EXPECT_EQ(b[4].first, "3.5-5 m");
  EXPECT_EQ(b[5].first, ">= 5 m");
  EXPECT_EQ(b[0].second.n, 1);  // 0.2 m is below every band: left out
  EXPECT_EQ(b[1].second.n, 0);
  EXPECT_TRUE(std::isnan(b[1].second.mean_cm));
  EXPECT_EQ(b[2].second.n, 1);
  EXPECT_EQ(b[3].second.n, 0);
  EXPECT_EQ(b[4].second.n, 1);
  EXPECT_NEAR(b[4].second.mean_pct, 10.0, 1e-9);
  EXPECT_NEAR(b[4].second.signed_mean_cm, -40.0, 1e-9);
  EXPECT_EQ(b[5].second.n, 1);
  EXPECT_NEAR(b[5].second.mean_cm, 60.0, 1e-9);

  // Lower edge inclusive, upper exclusive: 2.0 goes to "2-3 m", not "1-2 m".
  const auto c = DepthErrorsByBand(samples, {1, 2, 3});
  EXPECT_EQ(c[0].first, "1-2 m");
  EXPECT_EQ(c[0].second.n, 1);
  EXPECT_EQ(c[1].second.n, 1);
  EXPECT_NEAR(c[1].second.mean_true_m, 2.0, 1e-12);
}

TEST(wheelchair_scoring_depth, BadBandEdgesThrow) {
  const std::vector<DepthSample> s = {{"door", 1.0, 1.1}};
  EXPECT_THROW(DepthErrorsByBand(s, {}), std::invalid_argument);
  EXPECT_THROW(DepthErrorsByBand(s, {1.0}), std::invalid_argument);
  EXPECT_THROW(DepthErrorsByBand(s, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(DepthErrorsByBand(s, {0.0, 2.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(DepthErrorsByBand(s, {0.0, kInf, 5.0}), std::invalid_argument);
  EXPECT_THROW(DepthErrorsByBand(s, {std::numeric_limits<double>::quiet_NaN(), 1.0}), std::invalid_argument);
  EXPECT_THROW(DepthErrorsByBand(s, {-kInf, 1.0}), std::invalid_argument);  // only the last edge may be infinite
  EXPECT_NO_THROW(DepthErrorsByBand(s, {0.0, kInf}));
}

TEST(wheelchair_scoring_depth, SlidingRelativeErrorSortsThenAveragesWindows) {
  // Relative errors: 4 m -> 0 %, 1 m -> 10 %, 3 m -> 30 %, 2 m -> 20 %; sorted by distance 10, 20, 30, 0 %.
  const std::vector<DepthSample> s = {{"door", 4.0, 4.0}, {"door", 1.0, 1.1}, {"door", 3.0, 3.9}, {"door", 2.0, 2.4}};
  const auto w2 = SlidingRelativeError(s, 2);
  ASSERT_EQ(w2.size(), 3u);
  EXPECT_NEAR(w2[0].first, 1.5, 1e-12);
  EXPECT_NEAR(w2[0].second, 15.0, 1e-9);
  EXPECT_NEAR(w2[1].first, 2.5, 1e-12);
  EXPECT_NEAR(w2[1].second, 25.0, 1e-9);
  EXPECT_NEAR(w2[2].first, 3.5, 1e-12);
  EXPECT_NEAR(w2[2].second, 15.0, 1e-9);
  const auto w3 = SlidingRelativeError(s, 3);
  ASSERT_EQ(w3.size(), 2u);
  EXPECT_NEAR(w3[0].first, 2.0, 1e-12);
  EXPECT_NEAR(w3[0].second, 20.0, 1e-9);
  EXPECT_NEAR(w3[1].first, 3.0, 1e-12);
  EXPECT_NEAR(w3[1].second, 50.0 / 3.0, 1e-9);
  const auto w1 = SlidingRelativeError(s, 1);
  ASSERT_EQ(w1.size(), 4u);
  EXPECT_NEAR(w1[3].first, 4.0, 1e-12);
  EXPECT_NEAR(w1[3].second, 0.0, 1e-12);
  EXPECT_EQ(SlidingRelativeError(s, 4).size(), 1u);
  EXPECT_TRUE(SlidingRelativeError(s, 5).empty());
  EXPECT_TRUE(SlidingRelativeError(s).empty());  // default window 5
  EXPECT_THROW(SlidingRelativeError(s, 0), std::invalid_argument);
}

TEST(wheelchair_scoring_depth, SlidingRelativeErrorSortIsStable) {
  const auto w = SlidingRelativeError({{"door", 2.0, 2.2}, {"door", 1.0, 1.0}, {"door", 2.0, 1.6}}, 1);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(w[1].second, 10.0, 1e-9);  // equal distances keep the input order
  EXPECT_NEAR(w[2].second, 20.0, 1e-9);
}

// ---------------------------------------------------------------------------------------------------------------
// ScoreMot

TEST(wheelchair_scoring_mot, PerfectTrackingOfTwoObjects) {
  std::vector<MotFrame> frames(10);
  for (int f = 0; f < 10; ++f) {
    frames[f].truth = {Truth(1, "door", 0), Truth(2, "door", 100)};
    frames[f].hypotheses = {Hyp(7, "door", 100), Hyp(5, "door", 0)};
  }
  const auto s = ScoreMot(frames);
  EXPECT_EQ(s.frames, 10);
  EXPECT_EQ(s.truths, 20);
  EXPECT_EQ(s.matches, 20);
  EXPECT_EQ(s.false_positives, 0);
  EXPECT_EQ(s.misses, 0);
  EXPECT_EQ(s.id_switches, 0);
  EXPECT_EQ(s.fragmentations, 0);
  EXPECT_NEAR(s.mota, 1.0, 1e-12);
  EXPECT_NEAR(s.motp_iou, 1.0, 1e-12);
  EXPECT_NEAR(s.motp_iou_distance, 0.0, 1e-12);
  EXPECT_EQ(s.truth_objects, 2);
  EXPECT_EQ(s.track_ids, 2);
  EXPECT_EQ(s.mostly_tracked, 2);
  EXPECT_EQ(s.partially_tracked, 0);
  EXPECT_EQ(s.mostly_lost, 0);
  EXPECT_EQ(s.predictions, 20);
  EXPECT_EQ(s.idtp, 20);
  EXPECT_EQ(s.idfp, 0);
  EXPECT_EQ(s.idfn, 0);
  EXPECT_NEAR(s.idf1, 1.0, 1e-12);
  EXPECT_NEAR(s.idp, 1.0, 1e-12);
  EXPECT_NEAR(s.idr, 1.0, 1e-12);
}

TEST(wheelchair_scoring_mot, TracksSwappingAtACrossingAreTwoIdSwitches) {
  // Tracks 1 and 2 follow objects A (x 0) and B (x 100) for 5 frames, then swap: each old track lies on the other
  // object (IoU 0 with its own), so both objects are re-assigned to a new track id.
  std::vector<MotFrame> frames(10);
  for (int f = 0; f < 10; ++f) {
    frames[f].truth = {Truth(1, "door", 0), Truth(2, "door", 100)};
    const bool swapped = f >= 5;
    frames[f].hypotheses = {Hyp(1, "door", swapped ? 100 : 0), Hyp(2, "door", swapped ? 0 : 100)};
  }
  const auto s = ScoreMot(frames);
  EXPECT_EQ(s.id_switches, 2);
  EXPECT_EQ(s.matches, 20);
  EXPECT_EQ(s.fragmentations, 0);
  EXPECT_NEAR(s.mota, 1.0 - 2.0 / 20.0, 1e-12);
  // Identities: the best one-to-one pairing (A-1, B-2 or A-2, B-1) shares 5 of each object's 10 frames.
  EXPECT_EQ(s.idtp, 10);
  EXPECT_EQ(s.idfp, 10);
  EXPECT_EQ(s.idfn, 10);
  EXPECT_NEAR(s.idf1, 0.5, 1e-12);
}

TEST(wheelchair_scoring_mot, GapInHypothesesIsMissesAndOneFragmentation) {
  std::vector<MotFrame> frames(10);
  for (int f = 0; f < 10; ++f) {
    frames[f].truth = {Truth(1, "door", 0)};
    if (f < 3 || f > 5) frames[f].hypotheses = {Hyp(4, "door", 0)};
  }
  auto s = ScoreMot(frames);
  EXPECT_EQ(s.misses, 3);
  EXPECT_EQ(s.matches, 7);
  EXPECT_EQ(s.fragmentations, 1);
  EXPECT_EQ(s.id_switches, 0);
  EXPECT_NEAR(s.mota, 0.7, 1e-12);
  EXPECT_EQ(s.mostly_tracked, 0);  // 7 / 10 < 80 %
  EXPECT_EQ(s.partially_tracked, 1);
  EXPECT_EQ(s.mostly_lost, 0);
  EXPECT_EQ(s.idtp, 7);
  EXPECT_EQ(s.idfn, 3);
  EXPECT_EQ(s.idfp, 0);
  EXPECT_NEAR(s.idf1, 14.0 / 17.0, 1e-12);

  // Resuming under a new track id is a fragmentation and an identity switch (the object's last hypothesis, three
  // frames ago, was track 4). Identity: track 4's 3 frames or track 9's 4 frames, not both: IDTP 4.
  for (int f = 6; f < 10; ++f) frames[f].hypotheses = {Hyp(9, "door", 0)};
  s = ScoreMot(frames);
  EXPECT_EQ(s.fragmentations, 1);
  EXPECT_EQ(s.id_switches, 1);
  EXPECT_EQ(s.idtp, 4);
  EXPECT_EQ(s.idfp, 3);
  EXPECT_EQ(s.idfn, 6);
  EXPECT_NEAR(s.idf1, 8.0 / 17.0, 1e-12);
  EXPECT_NEAR(s.idp, 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(s.idr, 0.4, 1e-12);

  // Unmatched before the first match is not a fragmentation (nothing resumed).
  for (int f = 0; f < 10; ++f) frames[f].hypotheses = {Hyp(4, "door", 0)};
  frames[0].hypotheses.clear();
  frames[1].hypotheses.clear();
  s = ScoreMot(frames);
  EXPECT_EQ(s.misses, 2);
  EXPECT_EQ(s.fragmentations, 0);
  EXPECT_EQ(s.mostly_tracked, 1);  // 8 / 10
}

TEST(wheelchair_scoring_mot, AbsentObjectIsNoFragmentation) {
  // The object leaves the view for frames 3-5 (no truth box, no hypothesis): nothing was missed.
  std::vector<MotFrame> frames(10);
  for (int f = 0; f < 10; ++f) {
    if (f >= 3 && f <= 5) continue;
    frames[f].truth = {Truth(1, "door", 0)};
    frames[f].hypotheses = {Hyp(4, "door", 0)};
  }
  const auto s = ScoreMot(frames);
  EXPECT_EQ(s.frames, 10);
  EXPECT_EQ(s.truths, 7);
  EXPECT_EQ(s.misses, 0);
  EXPECT_EQ(s.fragmentations, 0);
  EXPECT_EQ(s.id_switches, 0);
  EXPECT_NEAR(s.mota, 1.0, 1e-12);
  EXPECT_EQ(s.mostly_tracked, 1);
}

TEST(wheelchair_scoring_mot, FalsePositiveHypothesesAreCounted) {
  std::vector<MotFrame> frames(10);
  for (int f = 0; f < 10; ++f) {
    frames[f].truth = {Truth(1, "door", 0)};
    frames[f].hypotheses = {Hyp(4, "door", 0)};
    if (f < 3) frames[f].hypotheses.push_back(Hyp(9, "door", 500));  // on nothing
    if (f == 9) frames[f].hypotheses.push_back(Hyp(8, "handle", 0));  // right box, wrong class
  }
  const auto s = ScoreMot(frames);
  EXPECT_EQ(s.false_positives, 4);
  EXPECT_EQ(s.matches, 10);
  EXPECT_EQ(s.track_ids, 3);
  EXPECT_EQ(s.predictions, 14);
  EXPECT_NEAR(s.mota, 1.0 - 4.0 / 10.0, 1e-12);
  EXPECT_EQ(s.idtp, 10);
  EXPECT_EQ(s.idfp, 4);
  EXPECT_NEAR(s.idf1, 20.0 / 24.0, 1e-12);
}

TEST(wheelchair_scoring_mot, PreviousCorrespondenceIsKeptWhileValid) {
  // Frames 0-1: track 1 on the object. Frame 2: track 1 drifts 3 px (IoU 7/13 = 0.538, distance 6/13 <= 0.5) and
  // track 2 lies exactly on the object (distance 0): track 1 keeps it, track 2 is a false positive. Frame 3: track 1
  // at 5 px (IoU 5/15 = 0.333) no longer qualifies, so track 2 takes over: one switch.
  std::vector<MotFrame> frames(4);
  for (auto& f : frames) f.truth = {Truth(1, "door", 0)};
  frames[0].hypotheses = frames[1].hypotheses = {Hyp(1, "door", 0)};
  frames[2].hypotheses = {Hyp(2, "door", 0), Hyp(1, "door", 3)};
  frames[3].hypotheses = {Hyp(2, "door", 0), Hyp(1, "door", 5)};
  const auto s = ScoreMot(frames);
  EXPECT_EQ(s.matches, 4);
  EXPECT_EQ(s.id_switches, 1);
  EXPECT_EQ(s.false_positives, 2);
  EXPECT_NEAR(s.motp_iou, (3.0 + 7.0 / 13.0) / 4.0, 1e-12);
  EXPECT_NEAR(s.motp_iou_distance, (6.0 / 13.0) / 4.0, 1e-12);

  // Without frame 3 there is no switch at all, where plain greedy would have switched to track 2 at frame 2.
  frames.pop_back();
  EXPECT_EQ(ScoreMot(frames).id_switches, 0);

  // A frame without any box is no update (it has no row in the MOTChallenge files, so py-motmetrics never sees it):
  // the correspondence of frame 0 carries over frames 1-2 to frame 3. CarryIsOnlyFromThePreviousUpdate has the rest.
  std::vector<MotFrame> gap(4);
  gap[0].truth = {Truth(1, "door", 0)};
  gap[0].hypotheses = {Hyp(1, "door", 0)};
  gap[3].truth = {Truth(1, "door", 0)};
  gap[3].hypotheses = {Hyp(2, "door", 0), Hyp(1, "door", 3)};
  const auto g = ScoreMot(gap);
  EXPECT_EQ(g.id_switches, 0);
  EXPECT_EQ(g.false_positives, 1);
}

TEST(wheelchair_scoring_mot, ClassFilterAndMostlyTrackedLost) {
  // Door 1 matched 8/10 (mostly tracked), door 2 matched 2/10 (neither), handle 3 matched 1/10 (mostly lost).
  std::vector<MotFrame> frames(10);
  for (int f = 0; f < 10; ++f) {
    frames[f].truth = {Truth(1, "door", 0), Truth(2, "door", 100), Truth(3, "handle", 200)};
    if (f < 8) frames[f].hypotheses.push_back(Hyp(1, "door", 0));
    if (f < 2) frames[f].hypotheses.push_back(Hyp(2, "door", 100));
    if (f < 1) frames[f].hypotheses.push_back(Hyp(3, "handle", 200));
  }
  auto s = ScoreMot(frames);
  EXPECT_EQ(s.truths, 30);
  EXPECT_EQ(s.matches, 11);
  EXPECT_EQ(s.truth_objects, 3);
  EXPECT_EQ(s.mostly_tracked, 1);
  EXPECT_EQ(s.partially_tracked, 1);  // door 2: 2 / 10 is in [20 %, 80 %)
  EXPECT_EQ(s.mostly_lost, 1);
  // All classes: the OVERALL of the door and handle sequences. Identities 8 + 2 + 1 over 30 truths and 11 boxes.
  EXPECT_EQ(s.idtp, 11);
  EXPECT_NEAR(s.idf1, 22.0 / 41.0, 1e-12);
  EXPECT_NEAR(s.mota, 11.0 / 30.0, 1e-12);

  s = ScoreMot(frames, 0.5, "door");
  EXPECT_EQ(s.truths, 20);
  EXPECT_EQ(s.matches, 10);
  EXPECT_EQ(s.truth_objects, 2);
  EXPECT_EQ(s.track_ids, 2);
  EXPECT_EQ(s.mostly_tracked, 1);
  EXPECT_EQ(s.mostly_lost, 0);
  EXPECT_NEAR(s.mota, 0.5, 1e-12);
  EXPECT_NEAR(s.idf1, 20.0 / 30.0, 1e-12);

  s = ScoreMot(frames, 0.5, "handle");
  EXPECT_EQ(s.truths, 10);
  EXPECT_EQ(s.misses, 9);
  EXPECT_EQ(s.track_ids, 1);
  EXPECT_EQ(s.mostly_lost, 1);
  EXPECT_NEAR(s.mota, 0.1, 1e-12);
  EXPECT_NEAR(s.idf1, 2.0 / 11.0, 1e-12);

  s = ScoreMot(frames, 0.5, "window");
  EXPECT_EQ(s.truths, 0);
  EXPECT_TRUE(std::isnan(s.mota));
  EXPECT_TRUE(std::isnan(s.motp_iou));
  EXPECT_TRUE(std::isnan(s.motp_iou_distance));
  EXPECT_TRUE(std::isnan(s.idf1));
  EXPECT_EQ(s.frames, 10);
}

TEST(wheelchair_scoring_mot, DuplicateIdsInAFrameThrow) {
  std::vector<MotFrame> frames(1);
  frames[0].truth = {Truth(1, "door", 0), Truth(1, "door", 100)};
  EXPECT_THROW(ScoreMot(frames), std::invalid_argument);
  frames[0].truth = {Truth(1, "door", 0)};
  frames[0].hypotheses = {Hyp(4, "door", 0), Hyp(4, "door", 100)};
  EXPECT_THROW(ScoreMot(frames), std::invalid_argument);
  EXPECT_NO_THROW(ScoreMot(frames, 0.5, "handle"));  // filtered out: not considered
  // One id in two classes: two sequences, no clash.
  frames[0].hypotheses = {Hyp(4, "door", 0), Hyp(4, "handle", 100)};
  EXPECT_NO_THROW(ScoreMot(frames));
}

TEST(wheelchair_scoring_mot, CarryIsOnlyFromThePreviousUpdate) {
  // py-motmetrics keeps a correspondence only from the previous update (MOTAccumulator: last_match == the previous
  // frame id). Frame 1 holds another object's box, so it is an update in which object 1 was not matched; at frame 2
  // object 1 is assigned afresh: track 2 (distance 0) beats track 1 (distance 6/13), one switch. (The greedy scorer
  // this replaced kept the object's last match however long ago, and counted no switch here.)
  std::vector<MotFrame> frames(3);
  frames[0].truth = {Truth(1, "door", 0)};
  frames[0].hypotheses = {Hyp(1, "door", 0)};
  frames[1].truth = {Truth(2, "door", 500)};
  frames[1].hypotheses = {Hyp(7, "door", 500)};
  frames[2].truth = {Truth(1, "door", 0)};
  frames[2].hypotheses = {Hyp(2, "door", 0), Hyp(1, "door", 3)};
  auto s = ScoreMot(frames);
  EXPECT_EQ(s.id_switches, 1);
  EXPECT_EQ(s.false_positives, 1);
  // The same when object 1 is present but missed in frame 1.
  frames[1].truth.push_back(Truth(1, "door", 0));
  s = ScoreMot(frames);
  EXPECT_EQ(s.id_switches, 1);
  EXPECT_EQ(s.misses, 1);
  // A box of another class is another sequence: for the doors frame 1 is then empty and the match carries.
  frames[1].truth = {Truth(2, "handle", 500)};
  frames[1].hypotheses = {Hyp(7, "handle", 500)};
  s = ScoreMot(frames, 0.5, "door");
  EXPECT_EQ(s.id_switches, 0);
  EXPECT_EQ(s.false_positives, 1);
}

TEST(wheelchair_scoring_mot, AssignmentMatchesTheMostPairsWhereGreedyDoesNot) {
  // Objects A (x 0) and B (x 3); track 1 at x 1 (IoU 9/11 with A, 8/12 with B), track 2 at x -2 (IoU 8/12 with A,
  // 5/15 with B: beyond the gate). Greedy by IoU takes A-1 first and leaves B and track 2 unmatched (MOTA 0); the
  // assignment with the most valid pairs is A-2, B-1 (MOTA 1), as py-motmetrics' linear_sum_assignment finds it.
  std::vector<MotFrame> frames(1);
  frames[0].truth = {Truth(1, "door", 0), Truth(2, "door", 3)};
  frames[0].hypotheses = {Hyp(1, "door", 1), Hyp(2, "door", -2)};
  const auto s = ScoreMot(frames);
  EXPECT_EQ(s.matches, 2);
  EXPECT_EQ(s.misses, 0);
  EXPECT_EQ(s.false_positives, 0);
  EXPECT_NEAR(s.mota, 1.0, 1e-12);
  EXPECT_NEAR(s.motp_iou_distance, 1.0 / 3.0, 1e-12);  // both pairs at IoU 2/3
}

TEST(wheelchair_scoring_mot, AssignmentMinimisesTheTotalDistanceWhereGreedyDoesNot) {
  // Frame 0: A (x 0), B (x 2), track 1 at x 1.1, track 2 at x 3.2, every pair within the gate. Greedy takes the best
  // IoU first, B-1 (distance 1.8/10.9), then A-2 (6.4/13.2): total 0.650. The least total distance is A-1 (2.2/11.1)
  // with B-2 (2.4/11.2): 0.412. Frames 1-4: B moves to x 20 and both tracks sit on their objects. With A-1, B-2 from
  // frame 0 nothing switches; greedy's A-2, B-1 would have switched both in frame 1.
  std::vector<MotFrame> frames(5);
  frames[0].truth = {Truth(1, "door", 0), Truth(2, "door", 2)};
  frames[0].hypotheses = {Hyp(1, "door", 1.1), Hyp(2, "door", 3.2)};
  for (int f = 1; f < 5; ++f) {
    frames[f].truth = {Truth(1, "door", 0), Truth(2, "door", 20)};
    frames[f].hypotheses = {Hyp(1, "door", 0), Hyp(2, "door", 20)};
  }
  const auto s = ScoreMot(frames);
  EXPECT_EQ(s.matches, 10);
  EXPECT_EQ(s.id_switches, 0);
  EXPECT_NEAR(s.mota, 1.0, 1e-12);
  EXPECT_NEAR(s.motp_iou_distance, (22.0 / 111.0 + 24.0 / 112.0) / 10.0, 1e-12);
  EXPECT_EQ(s.idtp, 10);
}

TEST(wheelchair_scoring_mot, IdentityMeasuresChargeTheFramesOfTheLesserTrack) {
  // One object, 10 frames: track 1 on it in frames 0-5, track 2 in frames 6-9. CLEAR MOT charges the change once
  // (one switch, MOTA 0.9); IDF1 pairs the object with track 1 only, so track 2's 4 frames are IDFP and IDFN.
  std::vector<MotFrame> frames(10);
  for (int f = 0; f < 10; ++f) {
    frames[f].truth = {Truth(1, "door", 0)};
    frames[f].hypotheses = {Hyp(f < 6 ? 1 : 2, "door", 0)};
  }
  const auto s = ScoreMot(frames);
  EXPECT_EQ(s.id_switches, 1);
  EXPECT_NEAR(s.mota, 0.9, 1e-12);
  EXPECT_EQ(s.idtp, 6);
  EXPECT_EQ(s.idfp, 4);
  EXPECT_EQ(s.idfn, 4);
  EXPECT_NEAR(s.idp, 0.6, 1e-12);
  EXPECT_NEAR(s.idr, 0.6, 1e-12);
  EXPECT_NEAR(s.idf1, 0.6, 1e-12);
  // A shared frame needs a valid pair: track 1 beyond the gate (IoU 1/3) in frames 0-1 shares only frames 2-5.
  frames[0].hypotheses = frames[1].hypotheses = {Hyp(1, "door", 5)};
  const auto g = ScoreMot(frames);
  EXPECT_EQ(g.idtp, 4);  // track 1 (4 shared frames) or track 2 (4): either way 4
  EXPECT_NEAR(g.idf1, 8.0 / 20.0, 1e-12);
}

// py-motmetrics' own expectations (motmetrics/tests/test_metrics.py), on its distance matrices.
MotDistanceFrame Update(std::vector<int> oids, std::vector<int> hids, std::vector<std::vector<double>> d) {
  MotDistanceFrame u;
  u.object_ids = std::move(oids);
  u.hypothesis_ids = std::move(hids);
  u.distances.resize(static_cast<Eigen::Index>(u.object_ids.size()),
                     static_cast<Eigen::Index>(u.hypothesis_ids.size()));
  for (size_t i = 0; i < d.size(); ++i) {
    for (size_t j = 0; j < d[i].size(); ++j) u.distances(i, j) = d[i][j];
  }
  return u;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(wheelchair_scoring_mot, PyMotmetricsTestMotaMotp) {
  // test_mota_motp (num_matches 4 + num_switches 2 = our 6 matches) and test_extract_counts (the same frames: each
  // object in 4 frames, each hypothesis in 4, shared frames (1,1): 3, (1,2): 2, (2,1): 2, (2,2): 3, so the identity
  // pairing 1-1, 2-2 gives IDTP 6 of 8: IDF1 0.75).
  const std::vector<MotDistanceFrame> u = {
      Update({}, {1, 2}, {}),                                // all false positives
      Update({1, 2}, {}, {}),                                // all missed
      Update({1, 2}, {1, 2}, {{1, 0.5}, {0.3, 1}}),          // match 1-2, 2-1 (total 0.8 beats 2)
      Update({1, 2}, {1, 2}, {{0.2, kNaN}, {kNaN, 0.1}}),    // both switch
      Update({1, 2}, {1, 2}, {{5, 1}, {1, 5}}),              // kept: the history wins over better distances
      Update({}, {}, {}),                                    // no data (still a frame)
  };
  const auto s = ScoreMotDistances(u);
  EXPECT_EQ(s.matches, 6);
  EXPECT_EQ(s.id_switches, 2);
  EXPECT_EQ(s.false_positives, 2);
  EXPECT_EQ(s.misses, 2);
  EXPECT_EQ(s.truths, 8);
  EXPECT_EQ(s.predictions, 8);
  EXPECT_NEAR(s.mota, 1.0 - (2 + 2 + 2) / 8.0, 1e-12);
  EXPECT_NEAR(s.motp_iou_distance, 11.1 / 6, 1e-12);
  EXPECT_EQ(s.frames, 6);
  EXPECT_EQ(s.idtp, 6);
  EXPECT_EQ(s.idfp, 2);
  EXPECT_EQ(s.idfn, 2);
  EXPECT_NEAR(s.idf1, 0.75, 1e-12);
}

TEST(wheelchair_scoring_mot, PyMotmetricsTestIds) {
  // test_ids: 7 matches + 3 switches, MOTA 0.7, MOTP 1.6 / 10, 7 frames. Identity by hand: object 1 shares 3 frames
  // with hypothesis 1, 4 with 2, 2 with 3; object 2: 2, 4, 1; object 3: 0, 1, 1. The best one-to-one pairing is
  // 1-1, 2-2, 3-3: IDTP 3 + 4 + 1 = 8 of 10 truths and 10 boxes.
  const std::vector<MotDistanceFrame> u = {
      Update({}, {}, {}),
      Update({1, 2}, {1, 2}, {{1, 0}, {0, 1}}),              // match 1-2, 2-1
      Update({1, 2}, {1, 2}, {{0.4, kNaN}, {kNaN, 0.4}}),    // switch (and transfer) both
      Update({1, 2}, {1, 2}, {{0, 1}, {1, 0}}),              // kept
      Update({1, 2}, {2, 3}, {{1, 0}, {0.4, 0.7}}),          // 2-2 kept; 1-3 a switch (ascend)
      Update({1, 3}, {2, 3}, {{1, 0}, {0.4, 0.7}}),          // 1-3 kept; 3-2 new (migrate)
      Update({}, {}, {}),
  };
  const auto s = ScoreMotDistances(u);
  EXPECT_EQ(s.matches, 10);
  EXPECT_EQ(s.id_switches, 3);
  EXPECT_EQ(s.false_positives, 0);
  EXPECT_EQ(s.misses, 0);
  EXPECT_EQ(s.truths, 10);
  EXPECT_EQ(s.predictions, 10);
  EXPECT_NEAR(s.mota, 0.7, 1e-12);
  EXPECT_NEAR(s.motp_iou_distance, 1.6 / 10, 1e-12);
  EXPECT_EQ(s.frames, 7);
  EXPECT_EQ(s.idtp, 8);
  EXPECT_NEAR(s.idf1, 0.8, 1e-12);
}

TEST(wheelchair_scoring_mot, PyMotmetricsTestCorrectAverageAndEmptySides) {
  // test_correct_average (Bernardin & Stiefelhagen 2008, Fig. 3): MOTA 0.2.
  std::vector<MotDistanceFrame> u;
  for (int f = 0; f < 4; ++f) u.push_back(Update({1, 2, 3, 4}, {}, {}));
  for (int f = 0; f < 4; ++f) u.push_back(Update({4}, {4}, {{0}}));
  EXPECT_NEAR(ScoreMotDistances(u).mota, 0.2, 1e-12);

  // test_assignment_metrics_with_empty_groundtruth / _predictions / _both_empty.
  std::vector<MotDistanceFrame> fp(4, Update({}, {1, 2, 3, 4}, {})), fn(4, Update({1, 2, 3, 4}, {}, {})),
      none(4, Update({}, {}, {}));
  const auto a = ScoreMotDistances(fp);
  EXPECT_EQ(a.matches, 0);
  EXPECT_EQ(a.false_positives, 16);
  EXPECT_EQ(a.misses, 0);
  EXPECT_EQ(a.idtp, 0);
  EXPECT_EQ(a.idfp, 16);
  EXPECT_EQ(a.idfn, 0);
  EXPECT_EQ(a.frames, 4);
  const auto b = ScoreMotDistances(fn);
  EXPECT_EQ(b.misses, 16);
  EXPECT_EQ(b.idfn, 16);
  EXPECT_EQ(b.idfp, 0);
  EXPECT_NEAR(b.idf1, 0.0, 1e-12);
  const auto c = ScoreMotDistances(none);
  EXPECT_EQ(c.matches + c.false_positives + c.misses + c.idtp + c.idfp + c.idfn, 0);
  EXPECT_EQ(c.frames, 4);
  EXPECT_TRUE(std::isnan(c.mota));
  EXPECT_TRUE(std::isnan(c.motp_iou_distance));
  EXPECT_TRUE(std::isnan(c.idf1));

  EXPECT_THROW(ScoreMotDistances({Update({1, 1}, {2}, {{0}, {0}})}), std::invalid_argument);
  MotDistanceFrame bad = Update({1}, {2}, {{0}});
  bad.distances.resize(2, 1);
  EXPECT_THROW(ScoreMotDistances({bad}), std::invalid_argument);
}

TEST(wheelchair_scoring_mot, PoolIsTheOverallRow) {
  // Two sequences: counts add; MOTA and IDF1 from the sums; MOTP weighted by matches; a sequence without matches adds
  // nothing to the MOTP.
  MotStats a, b, c;
  a.frames = 10, a.truths = 10, a.matches = 8, a.misses = 2, a.predictions = 9, a.false_positives = 1;
  a.motp_iou_distance = 0.2, a.motp_iou = 0.8, a.idtp = 7, a.idfp = 2, a.idfn = 3;
  b.frames = 5, b.truths = 4, b.matches = 2, b.misses = 2, b.predictions = 2, b.id_switches = 1;
  b.motp_iou_distance = 0.5, b.motp_iou = 0.5, b.idtp = 2, b.idfp = 0, b.idfn = 2;
  c.frames = 3, c.predictions = 3, c.false_positives = 3, c.idfp = 3;
  const auto s = PoolMotStats({a, b, c});
  EXPECT_EQ(s.frames, 18);
  EXPECT_EQ(s.truths, 14);
  EXPECT_EQ(s.matches, 10);
  EXPECT_NEAR(s.mota, 1.0 - (4 + 4 + 1) / 14.0, 1e-12);
  EXPECT_NEAR(s.motp_iou_distance, (0.2 * 8 + 0.5 * 2) / 10, 1e-12);
  EXPECT_NEAR(s.motp_iou, (0.8 * 8 + 0.5 * 2) / 10, 1e-12);
  EXPECT_EQ(s.idtp, 9);
  EXPECT_NEAR(s.idp, 9.0 / 14.0, 1e-12);
  EXPECT_NEAR(s.idr, 9.0 / 14.0, 1e-12);
  EXPECT_NEAR(s.idf1, 18.0 / 28.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------------------------
// LinearSumAssignment / MotMetricsAssignment (answers as scipy.optimize.linear_sum_assignment 1.10 gives them)

Eigen::MatrixXd Matrix(std::vector<std::vector<double>> rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    for (size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j];
  }
  return m;
}

using Pairs = std::vector<std::pair<int, int>>;

TEST(wheelchair_scoring_assignment, LinearSumAssignmentAsScipyIncludingTies) {
  EXPECT_EQ(LinearSumAssignment(Matrix({{4, 1, 3}, {2, 0, 5}, {3, 2, 2}})), (Pairs{{0, 1}, {1, 0}, {2, 2}}));
  // Ties: SciPy's order of search decides, and these are its answers.
  EXPECT_EQ(LinearSumAssignment(Eigen::MatrixXd::Zero(3, 3)), (Pairs{{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_EQ(LinearSumAssignment(Eigen::MatrixXd::Ones(3, 2)), (Pairs{{0, 0}, {1, 1}}));
  EXPECT_EQ(LinearSumAssignment(Eigen::MatrixXd::Ones(2, 3)), (Pairs{{0, 0}, {1, 1}}));
  EXPECT_EQ(LinearSumAssignment(Matrix({{1, 0, 0}, {0, 1, 1}})), (Pairs{{0, 1}, {1, 0}}));
  EXPECT_EQ(LinearSumAssignment(Matrix({{1, 1}, {1, 1}, {0, 0}})), (Pairs{{1, 1}, {2, 0}}));
  EXPECT_TRUE(LinearSumAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_THROW(LinearSumAssignment(Matrix({{1, kNaN}})), std::invalid_argument);
}

TEST(wheelchair_scoring_assignment, MotMetricsAssignmentDropsDoNotPairEntries) {
  // py-motmetrics' README example: object 1 - hypothesis 1 (0.1), object 2 - hypothesis 2 (0.2), hypothesis 3 left.
  EXPECT_EQ(MotMetricsAssignment(Matrix({{0.1, kNaN, 0.3}, {0.5, 0.2, 0.3}})), (Pairs{{0, 0}, {1, 1}}));
  // The most pairs first: 0-1 with 1-0 (0.25) rather than 1-0 alone (0.05).
  EXPECT_EQ(MotMetricsAssignment(Matrix({{0.1, 0.2}, {0.05, kNaN}})), (Pairs{{0, 1}, {1, 0}}));
  EXPECT_TRUE(MotMetricsAssignment(Matrix({{kNaN, kNaN}})).empty());
  EXPECT_EQ(MotMetricsAssignment(Matrix({{kInf, 1}})), (Pairs{{0, 1}}));
}

// ---------------------------------------------------------------------------------------------------------------
// MOTChallenge files

TEST(wheelchair_scoring_mot_challenge, RowsSeqinfoAndBoxConversion) {
  // Truth of pixels 10..14 x 20..25 (x 9.5, w 5): 1-based top-left pixel (11, 21). Rows sorted by frame, then id;
  // boxes of the other class left out; frame 2 (index 1) has no row.
  std::vector<MotFrame> frames(3);
  TruthBox t3 = Truth(3, "door", 9.5, 19.5, 5, 6), t1 = Truth(1, "door", 0.5, -0.5, 2, 3);
  frames[0].truth = {t3, t1, Truth(8, "handle", 50)};
  frames[0].hypotheses = {Hyp(7, "door", 10.25, 20)};
  frames[0].hypotheses[0].box.score = 0.75;
  frames[2].truth = {t1};
  EXPECT_EQ(FormatMotChallengeGt(frames, "door"), "1,1,2,1,2,3,1,1,1\n1,3,11,21,5,6,1,1,1\n3,1,2,1,2,3,1,1,1\n");
  EXPECT_EQ(FormatMotChallengeResults(frames, "door"), "1,7,11.75,21.5,10,10,0.75,-1,-1,-1\n");
  EXPECT_EQ(FormatMotChallengeGt(frames, "handle"), "1,8,51.5,1.5,10,10,1,1,1\n");
  EXPECT_EQ(FormatMotChallengeResults(frames, "handle"), "");

  MotChallengeSequenceInfo info;
  info.name = "seed0_door";
  info.class_name = "door";
  info.frame_rate = 15;
  info.length = 3;
  info.width = 640;
  info.height = 480;
  EXPECT_EQ(FormatMotChallengeSeqinfo(info),
            "[Sequence]\nname=seed0_door\nimDir=img1\nframeRate=15\nseqLength=3\nimWidth=640\nimHeight=480\n"
            "imExt=.png\nobjectClass=door\n");

  frames[2].truth[0].object_id = -1;
  EXPECT_THROW(FormatMotChallengeGt(frames, "door"), std::invalid_argument);
  EXPECT_THROW(FormatMotChallengeGt(frames, ""), std::invalid_argument);
}

TEST(wheelchair_scoring_mot_challenge, ParseReadsBackAndRejectsBadRows) {
  // Commas and/or whitespace; gt rows with conf 0 are not considered (py-motmetrics' min_confidence=1).
  const auto f = ParseMotChallenge("1, 3, 11, 21, 5, 6, 1, 1, 1\n\n2 4 1 1 2 2 0 1 1\n",
                                   "2,7,11.75,21.5,10,10,0.5,-1,-1,-1\n", "door", 2);
  ASSERT_EQ(f.size(), 2u);
  ASSERT_EQ(f[0].truth.size(), 1u);
  EXPECT_EQ(f[0].truth[0].object_id, 3);
  EXPECT_EQ(f[0].truth[0].class_name, "door");
  EXPECT_DOUBLE_EQ(f[0].truth[0].box.x, 9.5);
  EXPECT_DOUBLE_EQ(f[0].truth[0].box.y, 19.5);
  EXPECT_DOUBLE_EQ(f[0].truth[0].box.width, 5);
  EXPECT_TRUE(f[1].truth.empty());
  ASSERT_EQ(f[1].hypotheses.size(), 1u);
  EXPECT_EQ(f[1].hypotheses[0].track_id, 7);
  EXPECT_DOUBLE_EQ(f[1].hypotheses[0].box.x, 10.25);
  EXPECT_DOUBLE_EQ(f[1].hypotheses[0].box.score, 0.5);

  auto message = [](const std::string& gt, const std::string& res) {
    try {
      ParseMotChallenge(gt, res, "door", 2, "gt.txt", "res.txt");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("1,3,11,21,5,6\n", "").find("gt.txt:1: expected at least 7 fields"), std::string::npos);
  EXPECT_NE(message("", "\n3,7,1,1,1,1,1,-1,-1,-1\n").find("res.txt:2: frame 3 outside 1..2"), std::string::npos);
  EXPECT_NE(message("1,x,1,1,1,1,1,1,1\n", "").find("gt.txt:1: id must be a number"), std::string::npos);
  EXPECT_NE(message("1,2.5,1,1,1,1,1,1,1\n", "").find("gt.txt:1: id must be an integer"), std::string::npos);
}

// A deterministic sequence that exercises switches, misses, false positives, fragmentations, a frame with no box, a
// class-changing track id and boxes with arbitrary decimals: the files must score exactly as the frames do.
std::vector<MotFrame> BusySequence() {
  std::vector<MotFrame> frames(40);
  unsigned state = 12345;
  auto rnd = [&state]() {
    state = state * 1103515245u + 12345u;
    return (state >> 16) % 1000 / 1000.0;
  };
  for (int f = 0; f < 40; ++f) {
    if (f == 20) continue;  // nothing seen: no row in any file
    auto& fr = frames[f];
    const double drift = 0.37 * f;
    fr.truth = {Truth(11, "door", 100 + drift, 50, 40, 80), Truth(12, "door", 130 + drift, 52, 40, 80),
                Truth(21, "handle", 300 - drift, 120, 8, 4)};
    if (f > 30) fr.truth.pop_back();  // the handle leaves
    for (const auto& t : fr.truth) {
      if (rnd() < 0.15) continue;  // missed by the tracker
      TrackHypothesis h;
      h.class_name = t.class_name;
      // Doors 11 and 12 exchange tracks at frame 25; track ids otherwise follow the object; one track id (5) is used
      // by a door and later by the handle.
      const bool swapped = f >= 25 && t.class_name == "door";
      h.track_id = t.class_name == "handle" ? (f < 10 ? 40 : 5) : (t.object_id == 11) != swapped ? 5 : 6;
      h.box = t.box;
      h.box.x += (rnd() - 0.5) * 9.0 + 1e-7 * f;
      h.box.y += (rnd() - 0.5) * 4.0;
      h.box.width *= 0.9 + 0.2 * rnd();
      h.box.score = rnd();
      fr.hypotheses.push_back(h);
    }
    if (rnd() < 0.2) fr.hypotheses.push_back(Hyp(90 + f % 3, "door", 400 + 3 * rnd()));
  }
  // A handle hypothesis and a door one on the same id in one frame would clash; keep track 5 to one class per frame.
  for (auto& fr : frames) {
    bool door5 = false;
    for (const auto& h : fr.hypotheses) door5 |= h.track_id == 5 && h.class_name == "door";
    for (auto& h : fr.hypotheses) {
      if (door5 && h.track_id == 5 && h.class_name == "handle") h.track_id = 41;
    }
  }
  return frames;
}

void ExpectSameMot(const MotStats& a, const MotStats& b) {
  EXPECT_EQ(a.truths, b.truths);
  EXPECT_EQ(a.matches, b.matches);
  EXPECT_EQ(a.false_positives, b.false_positives);
  EXPECT_EQ(a.misses, b.misses);
  EXPECT_EQ(a.id_switches, b.id_switches);
  EXPECT_EQ(a.fragmentations, b.fragmentations);
  EXPECT_EQ(a.predictions, b.predictions);
  EXPECT_EQ(a.truth_objects, b.truth_objects);
  EXPECT_EQ(a.track_ids, b.track_ids);
  EXPECT_EQ(a.mostly_tracked, b.mostly_tracked);
  EXPECT_EQ(a.partially_tracked, b.partially_tracked);
  EXPECT_EQ(a.mostly_lost, b.mostly_lost);
  EXPECT_EQ(a.idtp, b.idtp);
  EXPECT_EQ(a.idfp, b.idfp);
  EXPECT_EQ(a.idfn, b.idfn);
  EXPECT_NEAR(a.mota, b.mota, 1e-12);
  EXPECT_NEAR(a.motp_iou_distance, b.motp_iou_distance, 1e-12);
  EXPECT_NEAR(a.motp_iou, b.motp_iou, 1e-12);
  EXPECT_NEAR(a.idf1, b.idf1, 1e-12);
}

TEST(wheelchair_scoring_mot_challenge, WrittenSequencesScoreAsTheFrames) {
  const auto frames = BusySequence();
  const auto direct = ScoreMot(frames);
  // The sequence must be busy enough to test something.
  EXPECT_GT(direct.id_switches, 0);
  EXPECT_GT(direct.misses, 0);
  EXPECT_GT(direct.false_positives, 0);
  EXPECT_GT(direct.fragmentations, 0);

  const auto root = std::filesystem::temp_directory_path() / ("wheelchair_mot_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  const auto names = WriteMotChallengeSequences(root.string(), "seed0", frames, 15.0, 640, 480);
  WriteMotChallengeSeqmap(root.string(), names);
  ASSERT_EQ(names, (std::vector<std::string>{"seed0_door", "seed0_handle"}));
  EXPECT_TRUE(std::filesystem::exists(root / "gt" / "seed0_door" / "gt" / "gt.txt"));
  EXPECT_TRUE(std::filesystem::exists(root / "trackers" / "sort" / "data" / "seed0_handle.txt"));
  std::ifstream seqmap(root / "seqmap.txt");
  const std::string seqmap_text((std::istreambuf_iterator<char>(seqmap)), std::istreambuf_iterator<char>());
  EXPECT_EQ(seqmap_text, "name\nseed0_door\nseed0_handle\n");

  std::vector<MotStats> read_back;
  for (const auto& name : names) {
    const auto seq = ReadMotChallengeSequence(root.string(), name);
    EXPECT_EQ(seq.info.name, name);
    EXPECT_EQ(seq.info.length, 40);
    EXPECT_EQ(seq.info.width, 640);
    EXPECT_DOUBLE_EQ(seq.info.frame_rate, 15.0);
    const auto per_class = ScoreMot(seq.frames);
    ExpectSameMot(per_class, ScoreMot(frames, 0.5, seq.info.class_name));
    read_back.push_back(per_class);
  }
  ExpectSameMot(PoolMotStats(read_back), direct);  // the all-class figures are the OVERALL of the class sequences

  // Rewriting replaces the sequence; a missing one is an error naming the file.
  WriteMotChallengeSequence(root.string(), "seed0_door", std::vector<MotFrame>(2), 15.0, 640, 480, "door");
  EXPECT_EQ(ReadMotChallengeSequence(root.string(), "seed0_door").frames.size(), 2u);
  EXPECT_THROW(ReadMotChallengeSequence(root.string(), "seed9_door"), std::invalid_argument);
  EXPECT_THROW(WriteMotChallengeSequence(root.string(), "a/b", frames, 15.0, 640, 480, "door"), std::invalid_argument);
  std::filesystem::remove_all(root);
}

// ---------------------------------------------------------------------------------------------------------------
// ScoreSemanticMap

MapTruthObject TrueObject(const std::string& name, const std::string& cls, Eigen::Vector3d p, bool expected = true) {
  MapTruthObject o;
  o.name = name;
  o.class_name = cls;
  o.position = p;
  o.expected = expected;
  return o;
}

MapEntryEstimate Entry(int id, const std::string& cls, Eigen::Vector3d p) {
  MapEntryEstimate e;
  e.id = id;
  e.class_name = cls;
  e.position = p;
  e.observations = 10;
  return e;
}

TEST(wheelchair_scoring_map, MatchedMissedPhantomDuplicateAndUnexpected) {
  const std::vector<MapTruthObject> truth = {
      TrueObject("d1", "door", {0, 0, 0}),     TrueObject("d2", "door", {5, 0, 0}),
      TrueObject("d3", "door", {10, 0, 0}),    TrueObject("h1", "handle", {0, 0.5, 1.0}),
      TrueObject("h2", "handle", {5, 0.5, 1.0}, false)};
  const std::vector<MapEntryEstimate> entries = {
      Entry(7, "door", {0.3, 0.4, 0.5}),    // d1: horizontal 0.5, 3D sqrt(0.5)
      Entry(4, "door", {5.3, 0, 0}),        // d2 at 0.3: a duplicate, since entry 3 is closer
      Entry(3, "door", {5.1, 0, 0}),        // d2 at 0.1
      Entry(2, "door", {20, 0, 0}),         // on nothing
      Entry(5, "handle", {0, 0.5, 1.2}),    // h1: horizontal 0, 3D 0.2
      Entry(6, "handle", {5.0, 0.6, 1.0}),  // the unexpected h2 absorbs it (0.6 from d2, but a handle)
  };
  const auto m = ScoreSemanticMap(truth, entries, {{"door", 1.0}, {"handle", 0.3}});
  ASSERT_EQ(m.objects.size(), 5u);
  EXPECT_EQ(m.objects[0].name, "d1");
  EXPECT_TRUE(m.objects[0].mapped);
  EXPECT_EQ(m.objects[0].entry_id, 7);
  EXPECT_NEAR(m.objects[0].horizontal_error_m, 0.5, 1e-12);
  EXPECT_NEAR(m.objects[0].error_m, std::sqrt(0.5), 1e-12);
  EXPECT_EQ(m.objects[1].entry_id, 3);
  EXPECT_NEAR(m.objects[1].error_m, 0.1, 1e-12);
  EXPECT_FALSE(m.objects[2].mapped);
  EXPECT_EQ(m.objects[2].entry_id, -1);
  EXPECT_TRUE(std::isnan(m.objects[2].error_m));
  EXPECT_EQ(m.objects[3].entry_id, 5);
  EXPECT_NEAR(m.objects[3].horizontal_error_m, 0.0, 1e-12);
  EXPECT_NEAR(m.objects[3].error_m, 0.2, 1e-12);
  EXPECT_FALSE(m.objects[4].expected);
  EXPECT_TRUE(m.objects[4].mapped);
  EXPECT_EQ(m.objects[4].entry_id, 6);

  EXPECT_EQ(m.expected, 4);
  EXPECT_EQ(m.mapped_expected, 3);
  EXPECT_EQ(m.missed, 1);  // d3
  EXPECT_EQ(m.phantoms, 2);
  EXPECT_EQ(m.phantom_entry_ids, (std::vector<int>{2, 4}));
  EXPECT_NEAR(m.error_mean_m.at("door"), (std::sqrt(0.5) + 0.1) / 2, 1e-12);
  EXPECT_NEAR(m.error_max_m.at("door"), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(m.error_mean_m.at("handle"), 0.15, 1e-12);  // h2 counts although not expected
  EXPECT_NEAR(m.error_max_m.at("handle"), 0.2, 1e-12);
}

TEST(wheelchair_scoring_map, GateIsHorizontalAndInclusiveAndEmptyClassesAreNaN) {
  // 0.5 m off horizontally and 3 m off in height: inside a 0.5 m gate.
  auto m = ScoreSemanticMap({TrueObject("d", "door", {0, 0, 0})}, {Entry(1, "door", {0.5, 0.0, 3.0})},
                            {{"door", 0.5}});
  EXPECT_TRUE(m.objects[0].mapped);
  EXPECT_NEAR(m.objects[0].horizontal_error_m, 0.5, 1e-12);
  EXPECT_NEAR(m.objects[0].error_m, std::sqrt(9.25), 1e-12);
  m = ScoreSemanticMap({TrueObject("d", "door", {0, 0, 0})}, {Entry(1, "door", {0.0, 0.51, 0.0})}, {{"door", 0.5}});
  EXPECT_FALSE(m.objects[0].mapped);
  EXPECT_EQ(m.missed, 1);
  EXPECT_EQ(m.phantoms, 1);
  EXPECT_TRUE(std::isnan(m.error_mean_m.at("door")));
  EXPECT_TRUE(std::isnan(m.error_max_m.at("door")));
  // An unexpected object left unmapped is not missed.
  m = ScoreSemanticMap({TrueObject("h", "handle", {0, 0, 0}, false)}, {}, {{"handle", 0.2}});
  EXPECT_EQ(m.expected, 0);
  EXPECT_EQ(m.missed, 0);
}

TEST(wheelchair_scoring_map, MissingOrBadGateThrows) {
  const std::vector<MapTruthObject> truth = {TrueObject("d", "door", {0, 0, 0})};
  const std::vector<MapEntryEstimate> entries = {Entry(1, "handle", {0, 0, 1})};
  EXPECT_THROW(ScoreSemanticMap(truth, entries, {{"door", 1.0}}), std::invalid_argument);
  EXPECT_THROW(ScoreSemanticMap(truth, {}, {{"handle", 1.0}}), std::invalid_argument);
  EXPECT_THROW(ScoreSemanticMap(truth, entries, {{"door", 1.0}, {"handle", 0.0}}), std::invalid_argument);
  EXPECT_THROW(ScoreSemanticMap(truth, {}, {{"door", -1.0}}), std::invalid_argument);
  EXPECT_NO_THROW(ScoreSemanticMap(truth, entries, {{"door", 1.0}, {"handle", 0.1}}));
}

// ---------------------------------------------------------------------------------------------------------------
// Odometry

TEST(wheelchair_scoring_odometry, OdomToWorldWithARotatedStart) {
  const common::PlanarPose start{1.0, 2.0, common::DegToRad(90)};
  auto w = OdomToWorld(start, {1.0, 0.0, 0.0});  // 1 m forward while facing +y
  EXPECT_NEAR(w.x, 1.0, 1e-12);
  EXPECT_NEAR(w.y, 3.0, 1e-12);
  EXPECT_NEAR(w.yaw, common::DegToRad(90), 1e-12);
  w = OdomToWorld(start, {1.0, 1.0, common::DegToRad(90)});  // 1 m left of that is -x; yaw 180
  EXPECT_NEAR(w.x, 0.0, 1e-12);
  EXPECT_NEAR(w.y, 3.0, 1e-12);
  EXPECT_NEAR(common::AngleDiff(w.yaw, common::kPi), 0.0, 1e-12);
  w = OdomToWorld(start, {0.0, 0.0, common::DegToRad(135)});  // yaw wraps: 225 -> -135
  EXPECT_NEAR(w.yaw, common::DegToRad(-135), 1e-12);
}

TEST(wheelchair_scoring_odometry, DriftByHand) {
  // Start (1, 2, 90 deg), true end (1, 5, 180 deg): in the start frame the truth moved 3 m forward and turned 90 deg.
  // Odometry says (3.3, 0.4, 95 deg): 0.5 m off (0.3, 0.4), 12.5 % of a 4 m path, +5 deg.
  const common::PlanarPose start{1.0, 2.0, common::DegToRad(90)};
  const common::PlanarPose end{1.0, 5.0, common::DegToRad(180)};
  auto d = OdometryDrift(start, end, {3.3, 0.4, common::DegToRad(95)}, 4.0);
  EXPECT_EQ(d.distance_m, 4.0);
  EXPECT_NEAR(d.position_error_m, 0.5, 1e-12);
  EXPECT_NEAR(d.position_error_pct, 12.5, 1e-10);
  EXPECT_NEAR(d.yaw_error_deg, 5.0, 1e-10);
  // Under-turning is negative.
  d = OdometryDrift(start, end, {3.0, 0.0, common::DegToRad(80)}, 4.0);
  EXPECT_NEAR(d.position_error_m, 0.0, 1e-12);
  EXPECT_NEAR(d.yaw_error_deg, -10.0, 1e-10);
  // Across the +-180 cut: truth turned 180 deg, odometry says -175 deg: +5 deg, not -355.
  d = OdometryDrift(start, {1.0, 2.0, common::DegToRad(-90)}, {0.0, 0.0, common::DegToRad(-175)}, 0.0);
  EXPECT_NEAR(d.yaw_error_deg, 5.0, 1e-10);
  EXPECT_TRUE(std::isnan(d.position_error_pct));  // no distance driven
}

TEST(wheelchair_scoring_odometry, ExactOdometryMapsBackToTheTrueEnd) {
  const common::PlanarPose start{-2.0, 0.5, common::DegToRad(-30)};
  const common::PlanarPose odom{2.5, -1.2, common::DegToRad(40)};
  const auto end = OdomToWorld(start, odom);
  const auto d = OdometryDrift(start, end, odom, 3.0);
  EXPECT_NEAR(d.position_error_m, 0.0, 1e-12);
  EXPECT_NEAR(d.position_error_pct, 0.0, 1e-10);
  EXPECT_NEAR(d.yaw_error_deg, 0.0, 1e-10);
}

}  // namespace
}  // namespace scenarios
