// Depth sensor error models (sim/depth_sensor_model.h) on synthetic depth images: the noise levels
// the header documents (statistical, over many pixels), working ranges, edge artefacts, determinism.
#include "sim/depth_sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sim {
namespace {

constexpr double kFocalPx = 500.0;

cv::Mat Flat(double z, int rows = 200, int cols = 200) { return cv::Mat(rows, cols, CV_32FC1, cv::Scalar(z)); }

// Mean and standard deviation of the valid (> 0) pixels; `valid` gets their count.
void Stats(const cv::Mat& d, double* mean, double* stddev, int* valid) {
  double s = 0, s2 = 0;
  int n = 0;
  for (int r = 0; r < d.rows; ++r) {
    for (int c = 0; c < d.cols; ++c) {
      const double z = d.at<float>(r, c);
      if (z > 0) {
        s += z;
        s2 += z * z;
        ++n;
      }
    }
  }
  *valid = n;
  *mean = n ? s / n : 0.0;
  *stddev = n > 1 ? std::sqrt((s2 - s * s / n) / (n - 1)) : 0.0;
}

int CountDifferent(const cv::Mat& a, const cv::Mat& b) {
  int n = 0;
  for (int r = 0; r < a.rows; ++r) {
    for (int c = 0; c < a.cols; ++c) n += a.at<float>(r, c) != b.at<float>(r, c);
  }
  return n;
}

DepthNoiseConfig Tof() {
  DepthNoiseConfig c;
  c.kind = DepthNoiseKind::kTimeOfFlight;
  return c;
}

DepthNoiseConfig Stereo() {
  DepthNoiseConfig c;
  c.kind = DepthNoiseKind::kActiveStereo;
  return c;
}

// Left half at `near` m, right half at `far` m: one vertical depth edge between columns 49 and 50.
cv::Mat Step(double near, double far, int rows = 60, int cols = 100) {
  cv::Mat d = Flat(far, rows, cols);
  d(cv::Rect(0, 0, cols / 2, rows)).setTo(near);
  return d;
}

TEST(DepthNoise, ParsesKindsAndRejectsUnknownNames) {
  EXPECT_EQ(ParseDepthNoiseKind("none"), DepthNoiseKind::kNone);
  EXPECT_EQ(ParseDepthNoiseKind("tof"), DepthNoiseKind::kTimeOfFlight);
  EXPECT_EQ(ParseDepthNoiseKind("active_stereo"), DepthNoiseKind::kActiveStereo);
  EXPECT_THROW(ParseDepthNoiseKind("lidar"), std::invalid_argument);
}

TEST(DepthNoise, NoneIsTheIdentity) {
  cv::Mat d = Step(1.0, 3.0);
  d.at<float>(5, 5) = 0.0f;     // invalid stays invalid
  d.at<float>(6, 6) = 20.0f;    // beyond every sensor's range, kept as is
  d.at<float>(7, 7) = 0.1f;
  DepthNoiseConfig c;
  c.kind = DepthNoiseKind::kNone;
  const cv::Mat out = ApplyDepthNoise(d, c, kFocalPx, 7);
  ASSERT_EQ(out.type(), CV_32FC1);
  ASSERT_EQ(out.size(), d.size());
  EXPECT_EQ(CountDifferent(out, d), 0);
  EXPECT_NE(out.data, d.data);  // a copy: the exact image stays untouched by later edits
}

TEST(DepthNoise, TimeOfFlightNoiseAtTwoMetresMatchesTheModel) {
  DepthNoiseConfig c = Tof();
  const cv::Mat d = Flat(2.0, 300, 300);
  double mean, stddev;
  int valid;
  Stats(ApplyDepthNoise(d, c, kFocalPx, 1), &mean, &stddev, &valid);
  const double expected = c.tof.sigma_base_m + c.tof.sigma_per_m * 2.0;  // 4.5 mm with the defaults
  EXPECT_NEAR(stddev, expected, 0.15 * expected);
  EXPECT_NEAR(mean, 2.0, 5 * expected / std::sqrt(valid));  // unbiased
  // Dropouts at about the configured rate, and no more.
  const double dropped = 1.0 - valid / (300.0 * 300.0);
  EXPECT_NEAR(dropped, c.tof.dropout_rate, 0.002);
}

TEST(DepthNoise, TimeOfFlightNoiseGrowsLinearlyWithRange) {
  DepthNoiseConfig c = Tof();
  c.tof.sigma_base_m = 0.002;
  c.tof.sigma_per_m = 0.004;
  c.tof.dropout_rate = 0.0;
  for (double z : {1.0, 4.0}) {
    double mean, stddev;
    int valid;
    Stats(ApplyDepthNoise(Flat(z), c, kFocalPx, 3), &mean, &stddev, &valid);
    const double expected = 0.002 + 0.004 * z;
    EXPECT_NEAR(stddev, expected, 0.15 * expected) << "z = " << z;
    EXPECT_EQ(valid, 200 * 200) << "z = " << z;
  }
}

TEST(DepthNoise, OutOfRangePixelsAreInvalid) {
  // Columns: 0 (no return), below range, in range, beyond range.
  cv::Mat d(50, 40, CV_32FC1);
  d.colRange(0, 10).setTo(0.0);
  d.colRange(10, 20).setTo(0.2);
  d.colRange(20, 30).setTo(2.0);
  d.colRange(30, 40).setTo(11.0);

  DepthNoiseConfig tof = Tof();
  tof.tof.dropout_rate = 0.0;
  tof.tof.flying_pixel_rate = 0.0;
  tof.tof.min_range_m = 0.5;
  tof.tof.max_range_m = 4.5;
  DepthNoiseConfig stereo = Stereo();
  stereo.stereo.dropout_rate = 0.0;
  stereo.stereo.edge_invalid_px = 0;
  stereo.stereo.min_range_m = 0.3;
  stereo.stereo.max_range_m = 10.0;
  for (const DepthNoiseConfig& c : {tof, stereo}) {
    const cv::Mat out = ApplyDepthNoise(d, c, kFocalPx, 11);
    EXPECT_EQ(cv::countNonZero(out.colRange(0, 10)), 0);
    EXPECT_EQ(cv::countNonZero(out.colRange(10, 20)), 0);   // below min_range_m
    EXPECT_EQ(cv::countNonZero(out.colRange(30, 40)), 0);   // beyond max_range_m
    // In range (away from the range steps' artificial edges): every pixel valid and near 2 m.
    const cv::Mat mid = out.colRange(22, 28);
    EXPECT_EQ(cv::countNonZero(mid), mid.rows * mid.cols);
    double lo, hi;
    cv::minMaxLoc(mid, &lo, &hi);
    EXPECT_GT(lo, 1.92);
    EXPECT_LT(hi, 2.08);
  }

  // The limits are the configured ones, just inside is valid and just outside is not.
  DepthNoiseConfig k = Tof();
  k.tof.dropout_rate = 0.0;
  k.tof.min_range_m = 0.7;
  k.tof.max_range_m = 3.5;
  EXPECT_EQ(cv::countNonZero(ApplyDepthNoise(Flat(3.55, 10, 10), k, kFocalPx, 1)), 0);
  EXPECT_EQ(cv::countNonZero(ApplyDepthNoise(Flat(0.65, 10, 10), k, kFocalPx, 1)), 0);
  EXPECT_EQ(cv::countNonZero(ApplyDepthNoise(Flat(3.45, 10, 10), k, kFocalPx, 1)), 100);
  EXPECT_EQ(cv::countNonZero(ApplyDepthNoise(Flat(0.75, 10, 10), k, kFocalPx, 1)), 100);
}

TEST(DepthNoise, ActiveStereoNoiseGrowsWithDistanceSquared) {
  DepthNoiseConfig c = Stereo();
  c.stereo.dropout_rate = 0.0;
  double mean1, sd1, mean3, sd3;
  int n1, n3;
  Stats(ApplyDepthNoise(Flat(1.0, 300, 300), c, kFocalPx, 5), &mean1, &sd1, &n1);
  Stats(ApplyDepthNoise(Flat(3.0, 300, 300), c, kFocalPx, 6), &mean3, &sd3, &n3);
  // sigma_z = z^2 * sigma_disparity / (f * baseline)
  const double k = c.stereo.sigma_disparity_px / (kFocalPx * c.stereo.baseline_m);
  EXPECT_NEAR(sd1, k * 1.0, 0.15 * k);
  EXPECT_NEAR(sd3, k * 9.0, 0.15 * k * 9.0);
  EXPECT_NEAR(sd3 / sd1, 9.0, 0.15 * 9.0);
  EXPECT_NEAR(mean1, 1.0, 5 * k / 300.0);
  EXPECT_NEAR(mean3, 3.0, 5 * 9 * k / 300.0);
  // A longer focal length (finer disparity) means less depth noise.
  double mean_f, sd_f;
  int n_f;
  Stats(ApplyDepthNoise(Flat(3.0, 300, 300), c, 2 * kFocalPx, 6), &mean_f, &sd_f, &n_f);
  EXPECT_NEAR(sd_f / sd3, 0.5, 0.075);
}

// The frame-wide disparity offset moves a whole frame by one amount: the frame mean scatters across seeds with the
// sigma the disparity model gives (z^2 * sigma_offset / (f b) for small offsets), which no per-frame median removes.
TEST(DepthNoise, ActiveStereoDisparityOffsetShiftsWholeFramesBySigmaZSquared) {
  DepthNoiseConfig c = Stereo();
  c.stereo.dropout_rate = 0.0;
  c.stereo.sigma_disparity_px = 0.0;
  c.stereo.sigma_disparity_offset_px = 0.3;
  const double z = 4.0, k = c.stereo.sigma_disparity_offset_px / (kFocalPx * c.stereo.baseline_m);
  double s = 0, s2 = 0;
  const int frames = 400;
  for (int i = 0; i < frames; ++i) {
    const cv::Mat d = ApplyDepthNoise(Flat(z, 20, 20), c, kFocalPx, 100 + i);
    double mean, sd;
    int n;
    Stats(d, &mean, &sd, &n);
    double lo, hi;
    cv::minMaxLoc(d, &lo, &hi);
    EXPECT_LT(hi - lo, 1e-5);  // one offset per frame: the frame stays flat
    s += mean - z;
    s2 += (mean - z) * (mean - z);
  }
  const double sd_frames = std::sqrt((s2 - s * s / frames) / (frames - 1));
  EXPECT_NEAR(sd_frames, k * z * z, 0.15 * k * z * z);
  // Off (the default) leaves the mean on the truth.
  c.stereo.sigma_disparity_offset_px = 0.0;
  double mean, sd;
  int n;
  Stats(ApplyDepthNoise(Flat(z, 20, 20), c, kFocalPx, 7), &mean, &sd, &n);
  EXPECT_NEAR(mean, z, 1e-6);
}

TEST(DepthNoise, ActiveStereoInvalidatesTheFarSideOfADepthEdgeOnly) {
  DepthNoiseConfig c = Stereo();
  c.stereo.dropout_rate = 0.0;
  const int band = c.stereo.edge_invalid_px;
  ASSERT_GE(band, 1);
  const cv::Mat d = Step(1.0, 3.0);  // near: columns 0..49, far: 50..99
  const cv::Mat out = ApplyDepthNoise(d, c, kFocalPx, 21);
  for (int r = 1; r < d.rows - 1; ++r) {
    // Near side, including the edge pixel itself: valid.
    for (int col = 0; col < 50; ++col) EXPECT_GT(out.at<float>(r, col), 0.0f) << r << "," << col;
    // A band on the far side next to the edge: invalid.
    for (int col = 50; col < 50 + band; ++col) EXPECT_EQ(out.at<float>(r, col), 0.0f) << r << "," << col;
    // Flat far area beyond the band (one pixel of slack): valid.
    for (int col = 50 + band + 1; col < d.cols; ++col) EXPECT_GT(out.at<float>(r, col), 0.0f) << r << "," << col;
  }
  // A flat image has no invalid pixels at all.
  EXPECT_EQ(cv::countNonZero(ApplyDepthNoise(Flat(2.0, 60, 100), c, kFocalPx, 21)), 60 * 100);
  // A step below edge_jump_m is not an edge.
  EXPECT_EQ(cv::countNonZero(ApplyDepthNoise(Step(2.0, 2.05), c, kFocalPx, 21)), 60 * 100);
}

TEST(DepthNoise, TimeOfFlightMixesDepthsOnlyAtEdges) {
  DepthNoiseConfig c = Tof();
  c.tof.dropout_rate = 0.0;
  c.tof.flying_pixel_rate = 1.0;
  const cv::Mat out = ApplyDepthNoise(Step(1.0, 3.0), c, kFocalPx, 4);
  const double sigma_far = c.tof.sigma_base_m + c.tof.sigma_per_m * 3.0;
  int mixed_at_edge = 0;
  for (int r = 0; r < out.rows; ++r) {
    for (int col = 0; col < out.cols; ++col) {
      const float z = out.at<float>(r, col);
      ASSERT_GT(z, 0.0f);
      const bool between = z > 1.0 + 0.05 && z < 3.0 - 0.05;
      if (col == 49 || col == 50) {
        mixed_at_edge += between;
      } else {
        EXPECT_FALSE(between) << "flying pixel in a flat area at " << r << "," << col << ": " << z;
        EXPECT_LT(std::abs(z - (col < 50 ? 1.0 : 3.0)), 6 * sigma_far);
      }
    }
  }
  EXPECT_GT(mixed_at_edge, out.rows);  // most of the 2 x 60 edge pixels
}

TEST(DepthNoise, SameSeedSameImageOtherSeedOtherImage) {
  const cv::Mat d = Step(1.0, 3.0);
  for (const DepthNoiseConfig& c : {Tof(), Stereo()}) {
    const cv::Mat a = ApplyDepthNoise(d, c, kFocalPx, 42);
    const cv::Mat b = ApplyDepthNoise(d, c, kFocalPx, 42);
    const cv::Mat other = ApplyDepthNoise(d, c, kFocalPx, 43);
    EXPECT_EQ(CountDifferent(a, b), 0);
    EXPECT_GT(CountDifferent(a, other), d.rows * d.cols / 2);
  }
}

// faults.depth_holes: round blobs cleared over about the asked share, the same for the same seed, nothing else touched.
TEST(DepthHoles, ClearAboutTheFractionDeterministically) {
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(2.0));
  depth(cv::Rect(0, 0, 64, 48)).setTo(0.0f);  // an existing hole: not counted as cleared by the fault
  cv::Mat a = depth.clone(), b = depth.clone(), c = depth.clone();
  const double fa = ApplyDepthHoles(&a, 0.05, 12, 77);
  const double fb = ApplyDepthHoles(&b, 0.05, 12, 77);
  ApplyDepthHoles(&c, 0.05, 12, 78);
  EXPECT_GT(fa, 0.035);  // overlapping blobs cover a little less than asked
  EXPECT_LT(fa, 0.06);
  EXPECT_EQ(fa, fb);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  EXPECT_GT(cv::countNonZero(a != c), 0);
  // Only zeros were written: every pixel is its old value or 0.
  EXPECT_EQ(cv::countNonZero((a != depth) & (a != 0.0f)), 0);
  cv::Mat untouched = depth.clone();
  EXPECT_EQ(ApplyDepthHoles(&untouched, 0.0, 12, 77), 0.0);
  EXPECT_EQ(cv::countNonZero(untouched != depth), 0);
}

}  // namespace
}  // namespace sim
