#include "perception/box_iou.h"
#include "perception/box_depth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace perception {
namespace {

constexpr float kWall = 4.0f, kHandle = 1.2f;

cv::Mat Depth(float value, int rows = 120, int cols = 160) { return cv::Mat(rows, cols, CV_32FC1, cv::Scalar(value)); }

// The exact box of the pixel rectangle cols [c0, c0 + w), rows [r0, r0 + h) (pixel centres at integers).
BoxDetection ExactBox(int c0, int r0, int w, int h, const std::string& cls = "handle") {
  return {cls, 0.9, c0 - 0.5, r0 - 0.5, static_cast<double>(w), static_cast<double>(h)};
}

BoxDepthConfig Centre() {
  BoxDepthConfig c;
  c.method = BoxDepthMethod::kCentrePixel;
  return c;
}

TEST(BoxDepth, MedianOfKnownImage) {
  // Columns 40..49 of rows 30..39 hold depth 1.0 + 0.1 * (column - 40): each value ten times, so the median
  // of the 100 values is the mean of the 50th and 51st, (1.4 + 1.5) / 2.
  cv::Mat depth = Depth(kWall);
  for (int r = 30; r < 40; ++r)
    for (int c = 40; c < 50; ++c) depth.at<float>(r, c) = 1.0f + 0.1f * (c - 40);
  const BoxDepth d = MeasureBoxDepth(depth, ExactBox(40, 30, 10, 10), BoxDepthConfig{});
  ASSERT_TRUE(d.ok);
  EXPECT_NEAR(d.depth_m, 1.45, 1e-6);
  EXPECT_EQ(d.valid_px, 100);
  EXPECT_DOUBLE_EQ(d.valid_fraction, 1.0);
  // Odd count: a 9 x 9 box holds 1.0 .. 1.8 nine times each; the median is the 41st value, 1.4.
  const BoxDepth odd = MeasureBoxDepth(depth, ExactBox(40, 30, 9, 9), BoxDepthConfig{});
  ASSERT_TRUE(odd.ok);
  EXPECT_NEAR(odd.depth_m, 1.4, 1e-6);
  EXPECT_EQ(odd.valid_px, 81);
}

TEST(BoxDepth, IntegerBoxCoversPixelsWhoseCentresItContains) {
  // A box with integer corners (as a detector with pixel edges at integers gives it, not yet shifted) still
  // selects exactly the pixels 10..14 x 20..22: their centres lie in [10, 15) x [20, 23).
  cv::Mat depth = Depth(kWall);
  depth(cv::Rect(10, 20, 5, 3)).setTo(kHandle);
  const BoxDepth d = MeasureBoxDepth(depth, {"handle", 1.0, 10.0, 20.0, 5.0, 3.0}, BoxDepthConfig{});
  ASSERT_TRUE(d.ok);
  EXPECT_EQ(d.valid_px, 15);
  EXPECT_FLOAT_EQ(d.depth_m, kHandle);
}

TEST(BoxDepth, MedianStaysOnHandleWhileItCoversMostOfTheBox) {
  // A loose 20 x 10 handle box whose border catches the wall behind: the handle covers the inner 16 x 8
  // pixels, 64 % of the box.
  cv::Mat depth = Depth(kWall);
  depth(cv::Rect(62, 51, 16, 8)).setTo(kHandle);
  const BoxDetection box = ExactBox(60, 50, 20, 10);
  const BoxDepth median = MeasureBoxDepth(depth, box, BoxDepthConfig{});
  ASSERT_TRUE(median.ok);
  EXPECT_FLOAT_EQ(median.depth_m, kHandle);
  EXPECT_EQ(median.valid_px, 200);
}

TEST(BoxDepth, CentrePixelFailsWhenTheCentreMissesAThinHandle) {
  // A pull handle seen from the front: a ring of handle pixels (bar, posts) around a gap through which the
  // wall is seen. The handle covers 75 % of the 24 x 12 box, but not its centre.
  cv::Mat depth = Depth(kHandle);
  depth(cv::Rect(63, 54, 18, 4)).setTo(kWall);  // the gap, around the box centre (71.5, 55.5)
  const BoxDetection box = ExactBox(60, 50, 24, 12);
  const BoxDepth median = MeasureBoxDepth(depth, box, BoxDepthConfig{});
  ASSERT_TRUE(median.ok);
  EXPECT_FLOAT_EQ(median.depth_m, kHandle);
  const BoxDepth centre = MeasureBoxDepth(depth, box, Centre());
  ASSERT_TRUE(centre.ok);
  EXPECT_EQ(centre.valid_px, 1);
  EXPECT_FLOAT_EQ(centre.depth_m, kWall) << "the centre pixel sees the wall through the gap";
  // A 3 x 3 window does not help: it stays inside the 4-row gap.
  BoxDepthConfig window = Centre();
  window.centre_window_px = 1;
  const BoxDepth w = MeasureBoxDepth(depth, box, window);
  ASSERT_TRUE(w.ok);
  EXPECT_EQ(w.valid_px, 9);
  EXPECT_FLOAT_EQ(w.depth_m, kWall);
}

TEST(BoxDepth, BothMethodsMeasureTheWallWhenItDominatesTheBox) {
  // Documented limitation (paper Sec. 5, Fig. 11): a thin handle bar (3 of 12 rows, 25 %) off the centre of
  // a poorly fitted box. Both methods return the wall; shrinking the box does not save a bar off-centre.
  cv::Mat depth = Depth(kWall);
  depth(cv::Rect(60, 51, 24, 3)).setTo(kHandle);
  const BoxDetection box = ExactBox(60, 50, 24, 12);
  const BoxDepth median = MeasureBoxDepth(depth, box, BoxDepthConfig{});
  ASSERT_TRUE(median.ok);
  EXPECT_FLOAT_EQ(median.depth_m, kWall);
  const BoxDepth centre = MeasureBoxDepth(depth, box, Centre());
  ASSERT_TRUE(centre.ok);
  EXPECT_FLOAT_EQ(centre.depth_m, kWall);
  BoxDepthConfig shrunk;
  shrunk.shrink = 0.25;
  EXPECT_FLOAT_EQ(MeasureBoxDepth(depth, box, shrunk).depth_m, kWall);
}

TEST(BoxDepth, ShrinkRecoversACentredHandleInALooseBox) {
  // The handle covers the central 12 x 6 of a 24 x 12 box (25 %): the whole-box median is the wall, the
  // median of the central half (shrink 0.25 per side) is the handle.
  cv::Mat depth = Depth(kWall);
  depth(cv::Rect(66, 53, 12, 6)).setTo(kHandle);
  const BoxDetection box = ExactBox(60, 50, 24, 12);
  EXPECT_FLOAT_EQ(MeasureBoxDepth(depth, box, BoxDepthConfig{}).depth_m, kWall);
  BoxDepthConfig shrunk;
  shrunk.shrink = 0.25;
  const BoxDepth d = MeasureBoxDepth(depth, box, shrunk);
  ASSERT_TRUE(d.ok);
  EXPECT_FLOAT_EQ(d.depth_m, kHandle);
  EXPECT_EQ(d.valid_px, 72);
}

TEST(BoxDepth, InvalidPixelsAreIgnored) {
  // 100 pixels: 40 valid at 2.0 m, the rest 0, NaN, too near (5 cm), too far (25 m) or infinite. Without the
  // invalid ones ignored the median would not be 2.0.
  cv::Mat depth = Depth(kWall);
  cv::Mat roi = depth(cv::Rect(20, 20, 10, 10));
  const float bad[] = {0.0f,  std::numeric_limits<float>::quiet_NaN(), 0.05f,
                       25.0f, std::numeric_limits<float>::infinity(),  0.0f};
  for (int i = 0; i < 100; ++i) roi.at<float>(i / 10, i % 10) = i < 40 ? 2.0f : bad[i % 6];
  const BoxDepth d = MeasureBoxDepth(depth, ExactBox(20, 20, 10, 10), BoxDepthConfig{});
  ASSERT_TRUE(d.ok);
  EXPECT_FLOAT_EQ(d.depth_m, 2.0f);
  EXPECT_EQ(d.valid_px, 40);
  EXPECT_DOUBLE_EQ(d.valid_fraction, 0.4);
  // The centre pixel (row 25) is invalid: the centre method has nothing.
  const BoxDepth centre = MeasureBoxDepth(depth, ExactBox(20, 20, 10, 10), Centre());
  EXPECT_FALSE(centre.ok);
  EXPECT_EQ(centre.valid_px, 0);
}

TEST(BoxDepth, TooFewValidPixelsGiveNoDistance) {
  cv::Mat depth = Depth(0.0f);
  depth(cv::Rect(20, 20, 2, 2)).setTo(1.5f);  // 4 valid pixels, min_valid_px = 5
  const BoxDetection box = ExactBox(18, 18, 8, 8);
  const BoxDepth d = MeasureBoxDepth(depth, box, BoxDepthConfig{});
  EXPECT_FALSE(d.ok);
  EXPECT_EQ(d.valid_px, 4);
  BoxDepthConfig lenient;
  lenient.min_valid_px = 4;
  const BoxDepth ok = MeasureBoxDepth(depth, box, lenient);
  ASSERT_TRUE(ok.ok);
  EXPECT_FLOAT_EQ(ok.depth_m, 1.5f);
}

TEST(BoxDepth, BoxIsClippedToTheImage) {
  cv::Mat depth = Depth(3.0f, 40, 60);
  // Half outside on the left and top: only pixels 0..4 x 0..4 are examined.
  const BoxDepth d = MeasureBoxDepth(depth, ExactBox(-5, -5, 10, 10), BoxDepthConfig{});
  ASSERT_TRUE(d.ok);
  EXPECT_EQ(d.valid_px, 25);
  EXPECT_FLOAT_EQ(d.depth_m, 3.0f);
  // The centre method keeps to a pixel of the clipped box.
  EXPECT_TRUE(MeasureBoxDepth(depth, ExactBox(55, 35, 20, 20), Centre()).ok);
  // Entirely outside, and empty.
  EXPECT_FALSE(MeasureBoxDepth(depth, ExactBox(100, 10, 10, 10), BoxDepthConfig{}).ok);
  EXPECT_FALSE(MeasureBoxDepth(depth, ExactBox(10, 10, 0, 10), BoxDepthConfig{}).ok);
  EXPECT_FALSE(MeasureBoxDepth(depth, ExactBox(10, 10, 0, 10), Centre()).ok);
}

TEST(BoxDepth, RejectsBadInput) {
  const BoxDetection box = ExactBox(5, 5, 5, 5);
  EXPECT_THROW(MeasureBoxDepth(cv::Mat(20, 20, CV_16UC1, cv::Scalar(1000)), box, BoxDepthConfig{}),
               std::invalid_argument);
  BoxDetection nan_box = box;
  nan_box.x = std::nan("");
  EXPECT_THROW(MeasureBoxDepth(Depth(1.0f), nan_box, BoxDepthConfig{}), std::invalid_argument);
  BoxDetection negative = box;
  negative.height = -1.0;
  EXPECT_THROW(MeasureBoxDepth(Depth(1.0f), negative, BoxDepthConfig{}), std::invalid_argument);
}

TEST(BoxDepth, ValidateNamesTheField) {
  const auto message = [](BoxDepthConfig c) {
    try {
      c.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(message(BoxDepthConfig{}).empty());
  BoxDepthConfig c;
  c.shrink = 0.5;
  EXPECT_NE(message(c).find("shrink"), std::string::npos);
  c = {};
  c.max_depth_m = c.min_depth_m;
  EXPECT_NE(message(c).find("max_depth_m"), std::string::npos);
  c = {};
  c.min_depth_m = -0.1;
  EXPECT_NE(message(c).find("min_depth_m"), std::string::npos);
  c = {};
  c.min_valid_px = 0;
  EXPECT_NE(message(c).find("min_valid_px"), std::string::npos);
  c = {};
  c.centre_window_px = -1;
  EXPECT_NE(message(c).find("centre_window_px"), std::string::npos);
  c = {};
  c.shrink = 0.6;
  EXPECT_THROW(MeasureBoxDepth(Depth(1.0f), ExactBox(5, 5, 5, 5), c), std::invalid_argument);
}

TEST(BoxDepth, BoxCentreInCameraRoundTripsWithProject) {
  CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 615.0;
  k.fy = 612.0;
  k.cx = 319.5;
  k.cy = 241.0;
  const Eigen::Vector3d points[] = {{0.4, -0.2, 2.5}, {-1.1, 0.3, 4.0}, {0.0, 0.0, 0.8}};
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d uv = k.Project(p);
    const double w = 37.0, h = 18.0;
    const BoxDetection box{"handle", 0.8, uv.x() - w / 2, uv.y() - h / 2, w, h};
    EXPECT_TRUE(BoxCentreInCamera(box, p.z(), k).isApprox(p, 1e-12)) << p.transpose();
  }
  // The exact box of pixels 10..14 is centred on pixel 12.
  const Eigen::Vector3d c = BoxCentreInCamera(ExactBox(10, 10, 5, 5), 1.0, k);
  EXPECT_NEAR(k.Project(c).x(), 12.0, 1e-12);
}

TEST(BoxDetection, IoU) {
  const BoxDetection a{"door", 1.0, 0.0, 0.0, 10.0, 10.0};
  BoxDetection b = a;
  EXPECT_DOUBLE_EQ(BoxIoU(a, b), 1.0);
  b.x = 5.0;  // half overlap: 50 / 150
  EXPECT_DOUBLE_EQ(BoxIoU(a, b), 1.0 / 3.0);
  b.x = 10.0;  // touching
  EXPECT_DOUBLE_EQ(BoxIoU(a, b), 0.0);
  const BoxDetection inner{"door", 1.0, 2.5, 2.5, 5.0, 5.0};
  EXPECT_DOUBLE_EQ(BoxIoU(a, inner), 0.25);
  const BoxDetection empty{"door", 1.0, 2.0, 2.0, 0.0, 5.0};
  EXPECT_DOUBLE_EQ(BoxIoU(a, empty), 0.0);
  EXPECT_DOUBLE_EQ(BoxIoU(empty, empty), 0.0);
}

// A door plane 3 m away turned 30 deg about the vertical, in front of a wall at 6 m: the fit recovers the door's
// normal from the door pixels only (the wall is outside the band around the median), toward the camera.
TEST(BoxDepth, FitBoxPlaneRecoversATurnedDoorInFrontOfAWall) {
  CameraIntrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = K.fy = 615.0;
  K.cx = 319.5;
  K.cy = 239.5;
  const double yaw = 30.0 * M_PI / 180.0;
  // Plane through (0, 0, 3) with normal n = (sin yaw, 0, -cos yaw) (toward the camera): n . (p - p0) = 0.
  const Eigen::Vector3d n(std::sin(yaw), 0.0, -std::cos(yaw)), p0(0, 0, 3);
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(6.0f));
  for (int r = 100; r < 400; ++r) {
    for (int c = 250; c < 390; ++c) {
      const Eigen::Vector3d ray((c - K.cx) / K.fx, (r - K.cy) / K.fy, 1.0);
      depth.at<float>(r, c) = static_cast<float>(n.dot(p0) / n.dot(ray));  // z of the ray's hit
    }
  }
  BoxDetection box;
  box.x = 230;  // a loose box: wall pixels on both sides
  box.y = 90;
  box.width = 180;
  box.height = 320;
  const BoxPlane plane = FitBoxPlane(depth, box, K);
  ASSERT_TRUE(plane.ok);
  EXPECT_GT(plane.normal_camera.dot(n), std::cos(0.5 * M_PI / 180.0));  // within half a degree
  EXPECT_LT(plane.rms_m, 1e-3);
  EXPECT_GE(plane.points, 30);
  // A box on the wall alone: the wall plane (facing the camera), not the door.
  box.x = 20;
  box.width = 150;
  const BoxPlane wall = FitBoxPlane(depth, box, K);
  ASSERT_TRUE(wall.ok);
  EXPECT_GT(-wall.normal_camera.z(), 0.999);
  // Too small a box for min_points, and a thin strip that spans no plane.
  box.width = 4;
  box.height = 4;
  EXPECT_FALSE(FitBoxPlane(depth, box, K).ok);
  box.x = 300;
  box.y = 100;
  box.width = 8;
  box.height = 300;
  BoxPlaneConfig strip;
  strip.stride = 1;
  EXPECT_FALSE(FitBoxPlane(depth, box, K, strip).ok);
  strip.band_m = 0.0;
  EXPECT_THROW(FitBoxPlane(depth, box, K, strip), std::invalid_argument);
}

TEST(BoxDepth, BoxCutBySideBorderSeesLeftAndRightCutsOnly) {
  auto box = [](double x, double y, double w, double h) {
    BoxDetection b;
    b.x = x;
    b.y = y;
    b.width = w;
    b.height = h;
    return b;
  };
  EXPECT_FALSE(BoxCutBySideBorder(box(100, 0, 50, 480), 640));      // full height (cut top and bottom): kept
  EXPECT_TRUE(BoxCutBySideBorder(box(-0.5, 100, 50, 50), 640));     // starts at the left edge
  EXPECT_TRUE(BoxCutBySideBorder(box(590, 100, 49.5, 50), 640));    // ends at the right edge (639.5)
  EXPECT_FALSE(BoxCutBySideBorder(box(2.0, 100, 50, 50), 640));     // 2.5 px in: beyond the 2 px margin
  EXPECT_TRUE(BoxCutBySideBorder(box(2.0, 100, 50, 50), 640, 3.0));  // within a 3 px margin
  EXPECT_THROW(BoxCutBySideBorder(box(0, 0, 1, 1), 0), std::invalid_argument);
  EXPECT_THROW(BoxCutBySideBorder(box(0, 0, 1, 1), 640, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace perception
