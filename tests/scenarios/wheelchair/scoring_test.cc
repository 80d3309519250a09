// Wheelchair scoring (ref 001 detection, depth, tracking, semantic map and odometry measures) on hand-built frames,
// samples and maps whose answers are worked out by hand in the comments.
#include "scenarios/wheelchair/scoring.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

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
  EXPECT_EQ(s.truth_objects, 2);
  EXPECT_EQ(s.track_ids, 2);
  EXPECT_EQ(s.mostly_tracked, 2);
  EXPECT_EQ(s.mostly_lost, 0);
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
  EXPECT_EQ(s.mostly_lost, 0);

  // Resuming under a new track id is a fragmentation and an identity switch.
  for (int f = 6; f < 10; ++f) frames[f].hypotheses = {Hyp(9, "door", 0)};
  s = ScoreMot(frames);
  EXPECT_EQ(s.fragmentations, 1);
  EXPECT_EQ(s.id_switches, 1);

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
  EXPECT_NEAR(s.mota, 1.0 - 4.0 / 10.0, 1e-12);
}

TEST(wheelchair_scoring_mot, PreviousCorrespondenceIsKeptWhileValid) {
  // Frames 0-1: track 1 on the object. Frame 2: track 1 drifts 3 px (IoU 7/13 = 0.538) and track 2 lies exactly on
  // the object (IoU 1): track 1 keeps it, track 2 is a false positive. Frame 3: track 1 at 5 px (IoU 5/15 = 0.333) no
  // longer qualifies, so track 2 takes over: one switch.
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

  // Without frame 3 there is no switch at all, where plain greedy would have switched to track 2 at frame 2.
  frames.pop_back();
  EXPECT_EQ(ScoreMot(frames).id_switches, 0);

  // The kept correspondence is the object's last match, even across frames where the object was absent.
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
  EXPECT_EQ(s.mostly_lost, 1);

  s = ScoreMot(frames, 0.5, "door");
  EXPECT_EQ(s.truths, 20);
  EXPECT_EQ(s.matches, 10);
  EXPECT_EQ(s.truth_objects, 2);
  EXPECT_EQ(s.track_ids, 2);
  EXPECT_EQ(s.mostly_tracked, 1);
  EXPECT_EQ(s.mostly_lost, 0);
  EXPECT_NEAR(s.mota, 0.5, 1e-12);

  s = ScoreMot(frames, 0.5, "handle");
  EXPECT_EQ(s.truths, 10);
  EXPECT_EQ(s.misses, 9);
  EXPECT_EQ(s.track_ids, 1);
  EXPECT_EQ(s.mostly_lost, 1);
  EXPECT_NEAR(s.mota, 0.1, 1e-12);

  s = ScoreMot(frames, 0.5, "window");
  EXPECT_EQ(s.truths, 0);
  EXPECT_TRUE(std::isnan(s.mota));
  EXPECT_TRUE(std::isnan(s.motp_iou));
}

TEST(wheelchair_scoring_mot, DuplicateIdsInAFrameThrow) {
  std::vector<MotFrame> frames(1);
  frames[0].truth = {Truth(1, "door", 0), Truth(1, "door", 100)};
  EXPECT_THROW(ScoreMot(frames), std::invalid_argument);
  frames[0].truth = {Truth(1, "door", 0)};
  frames[0].hypotheses = {Hyp(4, "door", 0), Hyp(4, "door", 100)};
  EXPECT_THROW(ScoreMot(frames), std::invalid_argument);
  EXPECT_NO_THROW(ScoreMot(frames, 0.5, "handle"));  // filtered out: not considered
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
