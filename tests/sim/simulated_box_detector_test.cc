// The simulated box detector (sim/simulated_box_detector.h) on synthetic segmentation images: candidates,
// exact boxes, each term of the error model measured over many seeded frames, determinism, validation; the
// silhouette estimate against analytic projections and an amodal render; and the calibration of the defaults
// against the reference paper's Table 1 (001, Sec. 5.1).
#include "sim/simulated_box_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "perception/box_iou.h"
#include "sim/offscreen_renderer.h"
#include "sim/world.h"

namespace sim {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr double kFocal = 615.0;  // D435 colour at 640 x 480

// A synthetic frame: segmentation, depth and the amodal counts a second render would give. The statistical
// tests use a quarter-size frame: the error model does not depend on the image size, the pixel pass does.
struct Frame {
  explicit Frame(int width = kWidth, int height = kHeight)
      : seg(height, width, CV_32SC1, cv::Scalar(-1)), depth(height, width, CV_32FC1, cv::Scalar(0.0f)) {}
  cv::Mat seg, depth;
  std::map<int, int> amodal;

  // Paints the pixels u0..u1 x v0..v1 (inclusive, clipped to the image); returns how many it painted.
  int Paint(int geom, int u0, int v0, int u1, int v1, float z) {
    int n = 0;
    for (int v = std::max(0, v0); v <= std::min(seg.rows - 1, v1); ++v) {
      for (int u = std::max(0, u0); u <= std::min(seg.cols - 1, u1); ++u) {
        seg.at<int>(v, u) = geom;
        depth.at<float>(v, u) = z;
        ++n;
      }
    }
    return n;
  }
};

// Geom 10 -> door instance 0, geom 11 -> handle instance 1, geoms 12, 13 -> door instance 2.
ObjectTable Table() {
  ObjectTable t;
  t.by_geom[10] = {0, "door"};
  t.by_geom[11] = {1, "handle"};
  t.by_geom[12] = {2, "door"};
  t.by_geom[13] = {2, "door"};
  t.instance_names = {{0, "door_a"}, {1, "handle_a"}, {2, "door_b"}};
  return t;
}

// Every error switched off: each candidate is reported with its exact box.
SimulatedBoxDetectorConfig Exact() {
  SimulatedBoxDetectorConfig c;
  for (auto& [name, k] : c.classes) {
    k.base_recall = 1.0;
    k.min_box_px = 0.0;
    k.recall_drop_per_m = 0.0;
    k.jitter_frac = 0.0;
    k.score_std = 0.0;
  }
  c.false_positives_per_frame = 0.0;
  c.class_confusion_rate = 0.0;
  return c;
}

perception::BoxDetection Box(double x, double y, double w, double h) {
  perception::BoxDetection b;
  b.x = x;
  b.y = y;
  b.width = w;
  b.height = h;
  return b;
}

double Mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }
double Std(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}
double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

TEST(SimulatedBoxDetector, TooFewPixelsOrTooOccludedIsNeverACandidate) {
  SimulatedBoxDetectorConfig config = Exact();
  config.min_pixels = 20;
  config.min_visible_fraction = 0.3;
  const SimulatedBoxDetector detector(Table(), config);

  Frame few;  // 19 pixels, fully visible
  few.amodal[0] = few.Paint(10, 100, 100, 118, 100, 2.0f);
  ASSERT_EQ(few.amodal[0], 19);
  Frame hidden;  // 600 pixels, 29 % of its silhouette
  hidden.amodal[0] = static_cast<int>(std::ceil(hidden.Paint(10, 100, 100, 129, 119, 2.0f) / 0.29));
  Frame enough;  // exactly at both thresholds
  const int painted = enough.Paint(10, 100, 100, 119, 100, 2.0f);
  enough.amodal[0] = static_cast<int>(painted / 0.3);
  ASSERT_EQ(painted, 20);

  for (uint64_t f = 0; f < 200; ++f) {
    BoxDetectorGroundTruth truth;
    EXPECT_TRUE(detector.Detect(few.seg, few.depth, few.amodal, f, &truth).empty());
    EXPECT_TRUE(truth.candidates.empty());
    EXPECT_TRUE(detector.Detect(hidden.seg, hidden.depth, hidden.amodal, f, &truth).empty());
    EXPECT_TRUE(truth.candidates.empty());
  }
  BoxDetectorGroundTruth truth;
  EXPECT_EQ(detector.Detect(enough.seg, enough.depth, enough.amodal, 0, &truth).size(), 1u);
  ASSERT_EQ(truth.candidates.size(), 1u);
  EXPECT_NEAR(truth.candidates[0].visible_fraction, 20.0 / 66.0, 1e-12);
}

TEST(SimulatedBoxDetector, WithoutNoiseBoxesAreTheExactExtremePixels) {
  const SimulatedBoxDetector detector(Table(), Exact());
  Frame f;
  // Door 0: a rectangle with the handle in front of it, which takes some of its pixels but not its extremes.
  f.amodal[0] = f.Paint(10, 50, 40, 149, 259, 3.0f);
  f.amodal[1] = f.Paint(11, 130, 150, 145, 155, 2.95f);
  // Door 2: two geoms, an L shape and a separate blob: one box around both.
  f.amodal[2] = f.Paint(12, 300, 100, 309, 199, 4.0f) + f.Paint(12, 300, 190, 359, 199, 4.0f) +
                f.Paint(13, 400, 50, 404, 54, 4.0f);
  f.amodal[2] -= 10 * 10;  // the L's two strokes share 10 x 10 pixels
  BoxDetectorGroundTruth truth;
  const auto dets = detector.Detect(f.seg, f.depth, f.amodal, 7, &truth);
  ASSERT_EQ(dets.size(), 3u);
  ASSERT_EQ(truth.candidates.size(), 3u);
  EXPECT_TRUE(truth.false_positive_indices.empty());
  const std::map<int, perception::BoxDetection> expected = {
      {0, Box(49.5, 39.5, 100, 220)}, {1, Box(129.5, 149.5, 16, 6)}, {2, Box(299.5, 49.5, 105, 150)}};
  for (const auto& t : truth.candidates) {
    SCOPED_TRACE(t.instance_name);
    ASSERT_TRUE(t.detected);
    ASSERT_GE(t.detection_index, 0);
    const auto& d = dets[t.detection_index];
    const auto& e = expected.at(t.instance_id);
    EXPECT_EQ(d.class_name, t.class_name);
    EXPECT_DOUBLE_EQ(d.x, e.x);
    EXPECT_DOUBLE_EQ(d.y, e.y);
    EXPECT_DOUBLE_EQ(d.width, e.width);
    EXPECT_DOUBLE_EQ(d.height, e.height);
    EXPECT_DOUBLE_EQ(t.visible_box.x, e.x);
    EXPECT_DOUBLE_EQ(t.visible_box.width, e.width);
    EXPECT_DOUBLE_EQ(perception::BoxIoU(d, t.visible_box), 1.0);
    EXPECT_NEAR(d.score, detector.config().classes.at(t.class_name).score_mean, 1e-12);
  }
  EXPECT_EQ(truth.candidates[0].instance_name, "door_a");
  EXPECT_EQ(truth.candidates[0].visible_pixels, 100 * 220 - 16 * 6);
  EXPECT_NEAR(truth.candidates[0].visible_fraction, 1.0 - 96.0 / 22000.0, 1e-12);
  EXPECT_NEAR(truth.candidates[0].distance_m, 3.0, 1e-6);
  EXPECT_NEAR(truth.candidates[1].distance_m, 2.95, 1e-6);
  EXPECT_EQ(truth.candidates[2].visible_pixels, f.amodal[2]);
}

// Measured detection rate of one painted door over many frames.
double MeasuredRecall(const SimulatedBoxDetector& detector, const Frame& f, int frames, double* expected) {
  int detected = 0;
  for (int i = 0; i < frames; ++i) {
    BoxDetectorGroundTruth truth;
    detector.Detect(f.seg, f.depth, f.amodal, i, &truth);
    EXPECT_EQ(truth.candidates.size(), 1u);
    detected += truth.candidates[0].detected;
    *expected = truth.candidates[0].detection_probability;
  }
  return double(detected) / frames;
}

TEST(SimulatedBoxDetector, RecallFallsLinearlyBelowTheMinimumBoxSize) {
  SimulatedBoxDetectorConfig config = Exact();
  config.classes["door"].base_recall = 0.8;
  config.classes["door"].min_box_px = 40.0;
  const SimulatedBoxDetector detector(Table(), config);
  // Square boxes of side s: s >= 40 -> 0.8; s = 30 -> 0.8 * 0.5; s = 25 -> 0.8 * 0.25; s <= 20 -> 0.
  for (const auto& [side, want] : std::vector<std::pair<int, double>>{
           {60, 0.8}, {40, 0.8}, {30, 0.4}, {25, 0.2}, {20, 0.0}, {12, 0.0}}) {
    SCOPED_TRACE("side " + std::to_string(side));
    Frame f(kWidth / 2, kHeight / 2);
    f.amodal[0] = f.Paint(10, 100, 100, 100 + side - 1, 100 + side - 1, 2.0f);
    double expected = -1.0;
    const double measured = MeasuredRecall(detector, f, 3000, &expected);
    EXPECT_NEAR(expected, want, 1e-12);
    EXPECT_NEAR(measured, want, 0.03);  // > 3 sigma of a binomial over 3000 frames
  }
}

TEST(SimulatedBoxDetector, RecallFallsWithDistanceBeyondFarStart) {
  SimulatedBoxDetectorConfig config = Exact();
  config.classes["door"].base_recall = 0.9;
  config.classes["door"].far_start_m = 3.0;
  config.classes["door"].recall_drop_per_m = 0.15;
  const SimulatedBoxDetector detector(Table(), config);
  for (const auto& [z, want] :
       std::vector<std::pair<float, double>>{{2.0f, 0.9}, {3.0f, 0.9}, {4.0f, 0.75}, {6.0f, 0.45}, {9.5f, 0.0}}) {
    SCOPED_TRACE("depth " + std::to_string(z));
    Frame f(kWidth / 2, kHeight / 2);
    f.amodal[0] = f.Paint(10, 200, 100, 239, 159, z);
    double expected = -1.0;
    const double measured = MeasuredRecall(detector, f, 3000, &expected);
    EXPECT_NEAR(expected, want, 1e-6);
    EXPECT_NEAR(measured, want, 0.03);
  }
  // The distance is the mean over the visible pixels with a valid depth: invalid ones do not pull it to 0.
  Frame f;
  f.amodal[0] = f.Paint(10, 200, 100, 299, 299, 5.0f);
  f.depth(cv::Rect(200, 100, 50, 200)).setTo(0.0f);
  BoxDetectorGroundTruth truth;
  detector.Detect(f.seg, f.depth, f.amodal, 0, &truth);
  ASSERT_EQ(truth.candidates.size(), 1u);
  EXPECT_NEAR(truth.candidates[0].distance_m, 5.0, 1e-6);
}

// IoU of a w x h box with each edge moved by N(0, j * size), the model's jitter, by its own Monte Carlo.
void ReferenceJitterIoU(double j, double* mean, double* std) {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> n(0.0, j);
  const perception::BoxDetection exact = Box(0.0, 0.0, 1.0, 1.0);
  std::vector<double> iou;
  for (int i = 0; i < 100000; ++i) {
    const double x0 = n(rng), x1 = 1.0 + n(rng), y0 = n(rng), y1 = 1.0 + n(rng);
    iou.push_back(perception::BoxIoU(Box(x0, y0, x1 - x0, y1 - y0), exact));
  }
  *mean = Mean(iou);
  *std = Std(iou);
}

// IoUs of the reported box of one 120 x 180 door, well inside the image, over `frames` frames.
std::vector<double> JitteredIoUs(double jitter_frac, int frames) {
  SimulatedBoxDetectorConfig config = Exact();
  config.classes["door"].jitter_frac = jitter_frac;
  const SimulatedBoxDetector detector(Table(), config);
  Frame f(kWidth / 2, kHeight / 2);
  f.amodal[0] = f.Paint(10, 100, 30, 219, 209, 3.0f);
  std::vector<double> iou;
  for (int i = 0; i < frames; ++i) {
    BoxDetectorGroundTruth truth;
    const auto dets = detector.Detect(f.seg, f.depth, f.amodal, i, &truth);
    EXPECT_EQ(dets.size(), 1u);
    iou.push_back(perception::BoxIoU(dets.at(0), truth.candidates.at(0).visible_box));
  }
  return iou;
}

TEST(SimulatedBoxDetector, JitterGivesTheIoUOfItsModel) {
  for (double j : {0.02, 0.04, 0.06}) {
    SCOPED_TRACE("jitter " + std::to_string(j));
    double mean = 0.0, std = 0.0;
    ReferenceJitterIoU(j, &mean, &std);
    const std::vector<double> iou = JitteredIoUs(j, 3000);
    EXPECT_NEAR(Mean(iou), mean, 0.004);  // sigma of the mean: std / sqrt(3000) < 0.0013
    EXPECT_NEAR(Std(iou), std, 0.004);
    // For small jitter 1 - IoU is about the sum of four |N(0, j)|: a mean of 4 j sqrt(2 / pi) = 3.19 j, the
    // rule the header's calibration uses; the exact loss is a little smaller (an edge moved out costs
    // x / (1 + x), not x).
    EXPECT_NEAR(1.0 - mean, 4.0 * j * std::sqrt(2.0 / M_PI), 0.15 * 4.0 * j * std::sqrt(2.0 / M_PI));
  }
}

TEST(SimulatedBoxDetector, FalsePositivesFollowTheirPoissonMeanSharesAndSizes) {
  SimulatedBoxDetectorConfig config = Exact();
  config.false_positives_per_frame = 0.5;
  config.classes["door"].false_positive_share = 3.0;
  config.classes["handle"].false_positive_share = 1.0;
  const SimulatedBoxDetector detector(Table(), config);
  Frame empty(kWidth / 2, kHeight / 2);
  const int W = empty.seg.cols, H = empty.seg.rows;
  const int frames = 10000;
  std::vector<int> count_hist(10, 0);
  double total = 0.0, sq = 0.0;
  int doors = 0;
  for (int i = 0; i < frames; ++i) {
    BoxDetectorGroundTruth truth;
    const auto dets = detector.Detect(empty.seg, empty.depth, empty.amodal, i, &truth);
    EXPECT_TRUE(truth.candidates.empty());
    ASSERT_EQ(truth.false_positive_indices.size(), dets.size());
    const int n = static_cast<int>(dets.size());
    total += n;
    sq += n * n;
    ++count_hist[std::min(n, 9)];
    for (const auto& d : dets) {
      const auto& c = config.classes.at(d.class_name);
      doors += d.class_name == "door";
      EXPECT_GE(d.x, -0.5);
      EXPECT_GE(d.y, -0.5);
      EXPECT_LE(d.x + d.width, W - 0.5 + 1e-9);
      EXPECT_LE(d.y + d.height, H - 0.5 + 1e-9);
      // Typical size times a factor in [1/2, 2], clipped to the image (the door's 351 px height).
      EXPECT_GE(d.width, 0.5 * c.false_positive_width_px - 1e-9);
      EXPECT_LE(d.width, std::min(2.0 * c.false_positive_width_px, double(W)) + 1e-9);
      EXPECT_GE(d.height, std::min(0.5 * c.false_positive_height_px, double(H)) - 1e-9);
      EXPECT_LE(d.height, std::min(2.0 * c.false_positive_height_px, double(H)) + 1e-9);
    }
  }
  const double mean = total / frames, var = sq / frames - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.025);  // sigma of the mean: sqrt(0.5 / 10000) = 0.007
  EXPECT_NEAR(var, 0.5, 0.05);    // Poisson: variance = mean
  EXPECT_NEAR(double(count_hist[0]) / frames, std::exp(-0.5), 0.02);
  EXPECT_NEAR(doors / total, 0.75, 0.02);
}

TEST(SimulatedBoxDetector, ClassConfusionHappensAtItsRate) {
  SimulatedBoxDetectorConfig config = Exact();
  config.class_confusion_rate = 0.1;
  const SimulatedBoxDetector detector(Table(), config);
  Frame f(kWidth / 2, kHeight / 2);
  f.amodal[0] = f.Paint(10, 50, 40, 149, 199, 3.0f);
  f.amodal[1] = f.Paint(11, 200, 150, 239, 169, 3.0f);
  const int frames = 5000;
  int confused = 0, reported = 0;
  for (int i = 0; i < frames; ++i) {
    BoxDetectorGroundTruth truth;
    const auto dets = detector.Detect(f.seg, f.depth, f.amodal, i, &truth);
    for (const auto& t : truth.candidates) {
      ASSERT_TRUE(t.detected);
      ++reported;
      confused += dets[t.detection_index].class_name != t.class_name;
    }
  }
  EXPECT_NEAR(double(confused) / reported, 0.1, 0.01);  // sigma: sqrt(0.09 / 10000) = 0.003
}

TEST(SimulatedBoxDetector, SameSeedAndFrameGiveTheSameOutput) {
  SimulatedBoxDetectorConfig config;  // the paper defaults: every error on
  config.false_positives_per_frame = 2.0;
  config.seed = 42;
  const SimulatedBoxDetector a(Table(), config), b(Table(), config);
  Frame f;
  f.amodal[0] = f.Paint(10, 50, 40, 149, 259, 3.0f);
  f.amodal[1] = f.Paint(11, 300, 150, 339, 169, 2.0f);
  const auto same = [](const std::vector<perception::BoxDetection>& x, const std::vector<perception::BoxDetection>& y) {
    if (x.size() != y.size()) return false;
    for (size_t i = 0; i < x.size(); ++i) {
      if (x[i].class_name != y[i].class_name || x[i].score != y[i].score || x[i].x != y[i].x ||
          x[i].y != y[i].y || x[i].width != y[i].width || x[i].height != y[i].height) {
        return false;
      }
    }
    return true;
  };
  int differ_by_frame = 0, differ_by_seed = 0;
  config.seed = 43;
  const SimulatedBoxDetector c(Table(), config);
  for (uint64_t i = 0; i < 50; ++i) {
    const auto x = a.Detect(f.seg, f.depth, f.amodal, i);
    EXPECT_TRUE(same(x, b.Detect(f.seg, f.depth, f.amodal, i)));
    EXPECT_TRUE(same(x, a.Detect(f.seg, f.depth, f.amodal, i)));
    differ_by_frame += !same(x, a.Detect(f.seg, f.depth, f.amodal, i + 1000));
    differ_by_seed += !same(x, c.Detect(f.seg, f.depth, f.amodal, i));
  }
  EXPECT_GT(differ_by_frame, 40);
  EXPECT_GT(differ_by_seed, 40);

  // An instance's fate does not depend on which others are in view.
  SimulatedBoxDetectorConfig quiet = config;
  quiet.false_positives_per_frame = 0.0;
  const SimulatedBoxDetector d(Table(), quiet);
  Frame alone;
  alone.amodal[0] = alone.Paint(10, 50, 40, 149, 259, 3.0f);
  for (uint64_t i = 0; i < 50; ++i) {
    BoxDetectorGroundTruth with, without;
    const auto x = d.Detect(f.seg, f.depth, f.amodal, i, &with);
    const auto y = d.Detect(alone.seg, alone.depth, alone.amodal, i, &without);
    ASSERT_EQ(without.candidates.size(), 1u);
    ASSERT_EQ(with.candidates[0].detected, without.candidates[0].detected);
    if (!with.candidates[0].detected) continue;
    const auto& bx = x[with.candidates[0].detection_index];
    const auto& by = y[without.candidates[0].detection_index];
    EXPECT_EQ(bx.x, by.x);
    EXPECT_EQ(bx.width, by.width);
    EXPECT_EQ(bx.score, by.score);
  }
}

TEST(SimulatedBoxDetector, OutputIsSortedByScoreAndTruthPointsAtIt) {
  SimulatedBoxDetectorConfig config;
  config.false_positives_per_frame = 3.0;
  const SimulatedBoxDetector detector(Table(), config);
  Frame f;
  f.amodal[0] = f.Paint(10, 50, 40, 149, 259, 3.0f);
  f.amodal[1] = f.Paint(11, 300, 150, 339, 169, 2.0f);
  for (uint64_t i = 0; i < 100; ++i) {
    BoxDetectorGroundTruth truth;
    const auto dets = detector.Detect(f.seg, f.depth, f.amodal, i, &truth);
    for (size_t k = 1; k < dets.size(); ++k) EXPECT_GE(dets[k - 1].score, dets[k].score);
    std::vector<int> owner(dets.size(), 0);
    for (const auto& t : truth.candidates) {
      if (t.detected) ++owner.at(t.detection_index);
      else EXPECT_EQ(t.detection_index, -1);
    }
    for (int k : truth.false_positive_indices) ++owner.at(k);
    for (int o : owner) EXPECT_EQ(o, 1);  // every box is an instance's or a false positive, exactly once
  }
}

TEST(SimulatedBoxDetector, RejectsBadConfigAndInputsNamingTheField) {
  const auto message = [](const SimulatedBoxDetectorConfig& c) {
    try {
      c.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SimulatedBoxDetectorConfig c;
  c.classes["handle"].min_box_px = -1.0;
  EXPECT_NE(message(c).find("classes.handle.min_box_px"), std::string::npos) << message(c);
  c = {};
  c.classes["door"].base_recall = 1.2;
  EXPECT_NE(message(c).find("classes.door.base_recall"), std::string::npos) << message(c);
  c = {};
  c.min_visible_fraction = std::nan("");
  EXPECT_NE(message(c).find("min_visible_fraction"), std::string::npos) << message(c);
  c = {};
  c.min_pixels = 0;
  EXPECT_NE(message(c).find("min_pixels"), std::string::npos) << message(c);
  c = {};
  for (auto& [name, k] : c.classes) k.false_positive_share = 0.0;
  EXPECT_NE(message(c).find("false_positive_share"), std::string::npos) << message(c);
  c.false_positives_per_frame = 0.0;
  EXPECT_EQ(message(c), "no error");

  // A class the table uses but the config does not describe.
  ObjectTable t = Table();
  t.by_geom[20] = {5, "window"};
  EXPECT_THROW(SimulatedBoxDetector(t, {}), std::invalid_argument);
  // One instance, two classes.
  t = Table();
  t.by_geom[13] = {2, "handle"};
  EXPECT_THROW(SimulatedBoxDetector(t, {}), std::invalid_argument);

  // A visible instance without an amodal count, and mismatched images.
  const SimulatedBoxDetector detector(Table(), Exact());
  Frame f;
  f.Paint(10, 50, 40, 149, 259, 3.0f);
  EXPECT_THROW(detector.Detect(f.seg, f.depth, f.amodal, 0), std::invalid_argument);
  f.amodal[0] = 22000;
  EXPECT_THROW(detector.Detect(f.seg, cv::Mat(10, 10, CV_32FC1), f.amodal, 0), std::invalid_argument);
  cv::Mat seg16;
  f.seg.convertTo(seg16, CV_16SC1);
  EXPECT_THROW(detector.Detect(seg16, f.depth, f.amodal, 0), std::invalid_argument);
}

// ---- The object table and the silhouette estimate, on a small inline model ----------------------------------

// A camera at the origin looking down -z (MuJoCo's camera convention), fovy chosen for fy = 615 px at 480 rows;
// a door (0.9 x 2.0 x 0.024 m box) whose front face is 3 m away and its handle (capsule along x), both on the world
// body as in the living room; a second door built as the wheelchair lab's: a frame body, a leaf body under it, the
// handle's body under the leaf.
constexpr char kDoorsXml[] = R"(
<mujoco>
  <visual><global offwidth="640" offheight="480"/></visual>
  <worldbody>
    <camera name="cam" pos="0 0 0" fovy="42.635825"/>
    <geom name="door" type="box" size="0.45 1.0 0.012" pos="0 0 -3.012" rgba="0.6 0.4 0.3 1"/>
    <geom name="door_handle" type="capsule" size="0.02 0.04" pos="0.3 0 -2.97" zaxis="1 0 0" rgba="0.8 0.8 0.8 1"/>
    <body name="door_2" pos="1.8 0 -5">
      <geom name="door_2_frame" type="box" size="0.5 1.05 0.03"/>
      <body name="door_2_leaf" pos="0 0 0.04">
        <geom name="door_2_leaf" type="box" size="0.45 1.0 0.02"/>
        <body name="handle_2" pos="0.3 0 0.06">
          <geom name="handle_2_bar" type="cylinder" size="0.015 0.06" zaxis="1 0 0"/>
        </body>
      </body>
    </body>
    <geom name="floor_lamp" type="sphere" size="0.2" pos="-1 0.5 -4"/>
    <geom name="knob" type="ellipsoid" size="0.08 0.05 0.06" pos="-0.8 -0.6 -3.5" euler="20 30 0"/>
  </worldbody>
</mujoco>)";

class BoxDetectorModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = CompileMjcf(kDoorsXml, "inline doors");
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    camera_ = mj_name2id(model_.get(), mjOBJ_CAMERA, "cam");
    calibration_ = CameraCalibrationOf(model_.get(), data_.get(), camera_, kWidth, kHeight);
  }
  int Geom(const char* name) const { return mj_name2id(model_.get(), mjOBJ_GEOM, name); }
  ModelPtr model_;
  DataPtr data_;
  int camera_ = -1;
  perception::CameraCalibration calibration_;
};

TEST_F(BoxDetectorModelTest, TableGroupsGeomsByInstanceAndClassWithTheLongestPrefix) {
  ASSERT_NEAR(calibration_.intrinsics.fy, kFocal, 1e-3);
  const ObjectTable t =
      ObjectTable::FromGeomNamePrefixes(model_.get(), {{"door", "door"}, {"door_handle", "handle"}, {"handle_", "handle"}});
  ASSERT_EQ(t.by_geom.size(), 5u);  // not the lamp
  const ObjectLabel door = t.by_geom.at(Geom("door")), handle = t.by_geom.at(Geom("door_handle"));
  const ObjectLabel frame = t.by_geom.at(Geom("door_2_frame")), leaf = t.by_geom.at(Geom("door_2_leaf"));
  const ObjectLabel handle2 = t.by_geom.at(Geom("handle_2_bar"));
  EXPECT_EQ(door.class_name, "door");
  EXPECT_EQ(handle.class_name, "handle");  // the longer prefix wins
  EXPECT_NE(door.instance_id, handle.instance_id);  // world-body geoms are each their own instance
  EXPECT_EQ(frame.instance_id, leaf.instance_id);   // frame and hinged leaf: one door
  EXPECT_EQ(frame.class_name, "door");
  EXPECT_EQ(handle2.class_name, "handle");
  EXPECT_NE(handle2.instance_id, frame.instance_id);  // under the same root body, but another class
  EXPECT_EQ(t.instance_names.at(door.instance_id), "door");
  EXPECT_EQ(t.instance_names.at(frame.instance_id), "door_2");
  EXPECT_EQ(t.instance_names.at(handle2.instance_id), "handle_2");
  EXPECT_EQ(t.instance_names.size(), 4u);

  EXPECT_THROW(ObjectTable::FromGeomNamePrefixes(model_.get(), {{"dor", "door"}}), std::invalid_argument);
  EXPECT_THROW(ObjectTable::FromGeomNamePrefixes(model_.get(), {{"", "door"}}), std::invalid_argument);
}

TEST_F(BoxDetectorModelTest, SilhouetteEstimateMatchesTheProjection) {
  const ObjectTable t = ObjectTable::FromGeomNamePrefixes(model_.get(), {{"door", "door"}, {"door_handle", "handle"}});
  const int door = t.by_geom.at(Geom("door")).instance_id, handle = t.by_geom.at(Geom("door_handle")).instance_id;
  const auto px = ProjectedSilhouettePixels(t, model_.get(), data_.get(), calibration_);
  // Face-on box: its front face, 0.9 x 2.0 m at 3 m, is the silhouette.
  const double w = 0.9 * kFocal / 3.0, h = 2.0 * kFocal / 3.0;
  EXPECT_NEAR(px.at(door), w * h, w + h);
  // Capsule along x seen side-on at 2.97 m: a 0.08 m long, 0.04 m high rectangle with two half discs.
  const double s = kFocal / 2.97;
  const double capsule = (0.08 * 0.04 + M_PI * 0.02 * 0.02) * s * s;
  EXPECT_NEAR(px.at(handle), capsule, 0.08 * capsule);
  // Only the instances asked for.
  EXPECT_EQ(ProjectedSilhouettePixels(t, model_.get(), data_.get(), calibration_, {handle}).size(), 1u);

  // A segmentation that shows the left half of the door: visible fraction 1/2, whatever the handle does.
  const SimulatedBoxDetector detector(t, Exact());
  Frame f;
  const int u0 = static_cast<int>(std::ceil(calibration_.intrinsics.cx - 0.5 * w));
  const int v0 = static_cast<int>(std::ceil(calibration_.intrinsics.cy - 0.5 * h));
  const int v1 = static_cast<int>(std::floor(calibration_.intrinsics.cy + 0.5 * h));
  f.Paint(Geom("door"), u0, v0, static_cast<int>(std::floor(calibration_.intrinsics.cx)), v1, 3.0f);
  BoxDetectorGroundTruth truth;
  detector.Detect(f.seg, f.depth, model_.get(), data_.get(), calibration_, 0, &truth);
  ASSERT_EQ(truth.candidates.size(), 1u);
  EXPECT_NEAR(truth.candidates[0].visible_fraction, 0.5, 0.01);
}

// A door half out of the image is still a fully visible instance to the pixel test (its in-image silhouette is all
// there), but only half of its extent is in the image: min_in_image_fraction drops it, and only it.
TEST_F(BoxDetectorModelTest, InImageFractionDropsDoorsCutByTheImageBorder) {
  const ObjectTable t = ObjectTable::FromGeomNamePrefixes(model_.get(), {{"door", "door"}, {"door_handle", "handle"}});
  const int door = t.by_geom.at(Geom("door")).instance_id;
  const auto whole = ProjectedInImageFraction(t, model_.get(), data_.get(), calibration_);
  EXPECT_NEAR(whole.at(door), 1.0, 1e-9);
  // Shift the camera right so that the door's centre column lands on the left image border.
  perception::CameraCalibration shifted = calibration_;
  const double half_width_m = 0.45, u_centre_m = calibration_.intrinsics.cx / kFocal * 3.0;
  shifted.X_world_camera.translation().x() += u_centre_m;
  const auto cut = ProjectedInImageFraction(t, model_.get(), data_.get(), shifted, {door});
  EXPECT_NEAR(cut.at(door), 0.5, 0.02) << "half of the 2 x " << half_width_m << " m wide door is left of the image";

  // The detector with the threshold: a visible door whose extent is only half in the image is no candidate.
  SimulatedBoxDetectorConfig cfg = Exact();
  cfg.min_in_image_fraction = 0.6;
  const SimulatedBoxDetector detector(t, cfg);
  Frame f;
  f.Paint(Geom("door"), 0, 100, 60, 300, 3.0f);
  const std::map<int, int> amodal = {{door, 61 * 201}};
  BoxDetectorGroundTruth truth;
  const std::map<int, double> half = {{door, 0.5}}, most = {{door, 0.7}};
  EXPECT_TRUE(detector.Detect(f.seg, f.depth, amodal, 0, &truth, &half).empty());
  EXPECT_TRUE(truth.candidates.empty());
  EXPECT_EQ(detector.Detect(f.seg, f.depth, amodal, 0, &truth, &most).size(), 1u);
  ASSERT_EQ(truth.candidates.size(), 1u);
  EXPECT_DOUBLE_EQ(truth.candidates[0].in_image_fraction, 0.7);
  // With the threshold on, the fractions must be given.
  EXPECT_THROW(detector.Detect(f.seg, f.depth, amodal, 0, &truth), std::invalid_argument);
}

TEST_F(BoxDetectorModelTest, SilhouetteEstimateAgreesWithAnAmodalRender) {
  GlContext gl(GlBackend::kOsmesa, kWidth, kHeight);
  OffscreenRenderer renderer(gl, model_.get(), kWidth, kHeight);
  const ObjectTable t = ObjectTable::FromGeomNamePrefixes(
      model_.get(), {{"door", "door"}, {"door_handle", "handle"}, {"handle_", "handle"}, {"floor_", "lamp"}, {"knob", "handle"}});
  const auto estimate = ProjectedSilhouettePixels(t, model_.get(), data_.get(), calibration_);
  for (const auto& [id, name] : t.instance_names) {
    SCOPED_TRACE(name);
    std::vector<bool> only(model_->ngeom, false);
    for (const auto& [g, label] : t.by_geom) only[g] = label.instance_id == id;
    RenderedImages images;
    renderer.RenderSegmentation(data_.get(), camera_, &images, &only);
    int rendered = 0;
    for (const auto& [g, label] : t.by_geom) {
      if (label.instance_id == id) rendered += cv::countNonZero(images.segmentation == g);
    }
    ASSERT_GT(rendered, 50);
    // Boxes, the capsule and the cylinder match pixel for pixel, the ellipsoid within one; the tessellated
    // sphere renders 1.3 % smaller.
    std::printf("%-10s estimated %6d rendered %6d\n", name.c_str(), estimate.at(id), rendered);
    EXPECT_NEAR(estimate.at(id), rendered, 0.02 * rendered + 2) << "rendered " << rendered;
  }
}

// ---- Calibration against the paper -------------------------------------------------------------------------

// One frame of what a camera at the height of a door's centre sees at 1-6 m: a 0.9 x 2.0 m door at distance
// d ~ U(1, 6), its centre at a random column in the middle half of the image and on the middle row, and its
// 0.12 x 0.04 m handle 0.35 m right of and 0.05 m below the door's centre, 5 cm in front of it. Pixels whose
// centre lies in a box's projection are painted; what falls outside the image is cut.
struct CalibrationFrame {
  Frame frame;
  double distance = 0.0;
};

// Pixel columns (rows) whose centre lies in [a, b).
std::pair<int, int> Span(double a, double b) {
  return {static_cast<int>(std::ceil(a)), static_cast<int>(std::ceil(b)) - 1};
}

CalibrationFrame MakeCalibrationFrame(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  CalibrationFrame out;
  const double d = 1.0 + 5.0 * uni(rng);
  out.distance = d;
  const double cx = 0.25 * kWidth + 0.5 * kWidth * uni(rng), cy = 0.5 * kHeight - 0.5;
  const double s = kFocal / d;
  const auto [du0, du1] = Span(cx - 0.45 * s, cx + 0.45 * s);
  const auto [dv0, dv1] = Span(cy - 1.0 * s, cy + 1.0 * s);
  const double hs = kFocal / (d - 0.05);
  const double hx = cx + 0.35 * s, hy = cy + 0.05 * s;
  const auto [hu0, hu1] = Span(hx - 0.06 * hs, hx + 0.06 * hs);
  const auto [hv0, hv1] = Span(hy - 0.02 * hs, hy + 0.02 * hs);
  out.frame.amodal[0] = out.frame.Paint(10, du0, dv0, du1, dv1, static_cast<float>(d));
  const int handle = out.frame.Paint(11, hu0, hv0, hu1, hv1, static_cast<float>(d - 0.05));
  if (handle > 0) out.frame.amodal[1] = handle;
  return out;
}

struct ClassScore {
  int tp = 0, fp = 0, fn = 0;
  std::vector<double> iou;
  double precision() const { return double(tp) / (tp + fp); }
  double recall() const { return double(tp) / (tp + fn); }
};

// Per class, detections in decreasing score take the unmatched candidate of their class with the highest
// IoU >= 0.5 (Sec. 5.1's threshold); the rest are false positives, unmatched candidates false negatives.
void Score(const std::vector<perception::BoxDetection>& dets, const BoxDetectorGroundTruth& truth,
           std::map<std::string, ClassScore>* scores) {
  std::vector<bool> taken(truth.candidates.size(), false);
  for (const auto& d : dets) {  // already sorted by score
    int best = -1;
    double best_iou = 0.5;
    for (size_t k = 0; k < truth.candidates.size(); ++k) {
      const auto& t = truth.candidates[k];
      if (taken[k] || t.class_name != d.class_name) continue;
      const double iou = perception::BoxIoU(d, t.visible_box);
      if (iou >= best_iou) {
        best_iou = iou;
        best = static_cast<int>(k);
      }
    }
    auto& s = (*scores)[d.class_name];
    if (best >= 0) {
      taken[best] = true;
      ++s.tp;
      s.iou.push_back(best_iou);
    } else {
      ++s.fp;
    }
  }
  for (size_t k = 0; k < truth.candidates.size(); ++k) {
    if (!taken[k]) ++(*scores)[truth.candidates[k].class_name].fn;
  }
}

// Paper (Table 1) vs the defaults, printed when run (5000 frames, as asserted; 40000 frames with
// BOXDET_CAL_FRAMES=40000, the figures the defaults were tuned on):
//   class   precision             recall                IoU mean / median / std
//   door    0.90 | 0.893 | 0.900   0.80 | 0.800 | 0.802   0.89 0.89 0.05 | 0.890 0.894 0.051 | 0.891 0.895 0.049
//   handle  0.85 | 0.841 | 0.849   0.29 | 0.282 | 0.290   NA             | 0.832 0.834 0.058 | 0.832 0.834 0.058
TEST(SimulatedBoxDetectorCalibration, DefaultsReproduceThePapersDoorAndHandleFigures) {
  SimulatedBoxDetectorConfig config;
  config.seed = 1;
  ObjectTable table;
  table.by_geom[10] = {0, "door"};
  table.by_geom[11] = {1, "handle"};
  const SimulatedBoxDetector detector(table, config);
  std::mt19937_64 scene_rng(2024);
  std::map<std::string, ClassScore> scores;
  std::vector<double> door_px, handle_px;
  const int frames = std::getenv("BOXDET_CAL_FRAMES") ? std::atoi(std::getenv("BOXDET_CAL_FRAMES")) : 5000;
  for (int i = 0; i < frames; ++i) {
    const CalibrationFrame c = MakeCalibrationFrame(scene_rng);
    BoxDetectorGroundTruth truth;
    const auto dets = detector.Detect(c.frame.seg, c.frame.depth, c.frame.amodal, i, &truth);
    for (const auto& t : truth.candidates) {
      (t.class_name == "door" ? door_px : handle_px).push_back(std::sqrt(t.visible_box.width * t.visible_box.height));
    }
    Score(dets, truth, &scores);
  }
  const ClassScore& door = scores["door"];
  const ClassScore& handle = scores["handle"];
  std::printf("calibration over %d frames: door boxes %.0f-%.0f px, handle boxes %.0f-%.0f px (sqrt area)\n", frames,
              *std::min_element(door_px.begin(), door_px.end()), *std::max_element(door_px.begin(), door_px.end()),
              *std::min_element(handle_px.begin(), handle_px.end()),
              *std::max_element(handle_px.begin(), handle_px.end()));
  std::printf("class   precision paper/measured  recall paper/measured  IoU mean  median  std  >0.5\n");
  std::printf("door    0.90 / %.3f              0.80 / %.3f            %.3f    %.3f   %.3f  (paper 0.89 0.89 0.05)\n",
              door.precision(), door.recall(), Mean(door.iou), Median(door.iou), Std(door.iou));
  std::printf("handle  0.85 / %.3f              0.29 / %.3f            %.3f    %.3f   %.3f  (paper NA)\n",
              handle.precision(), handle.recall(), Mean(handle.iou), Median(handle.iou), Std(handle.iou));
  std::printf("counts: door tp %d fp %d fn %d, handle tp %d fp %d fn %d\n", door.tp, door.fp, door.fn, handle.tp,
              handle.fp, handle.fn);

  EXPECT_NEAR(door.precision(), 0.90, 0.05);
  EXPECT_NEAR(door.recall(), 0.80, 0.05);
  EXPECT_NEAR(Mean(door.iou), 0.89, 0.05);
  EXPECT_NEAR(Median(door.iou), 0.89, 0.05);
  EXPECT_NEAR(Std(door.iou), 0.05, 0.05);
  EXPECT_NEAR(handle.precision(), 0.85, 0.05);
  EXPECT_NEAR(handle.recall(), 0.29, 0.05);
}

}  // namespace
}  // namespace sim
