#include "perception/depth_lifting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace perception {
namespace {

CameraIntrinsics Kinect() { return {640, 480, 525.0, 525.0, 319.5, 239.5}; }

cv::Mat Depth(float value) { return cv::Mat(480, 640, CV_32FC1, cv::Scalar(value)); }

TEST(DepthLifting, TakesWindowMedianNotCentreOrMean) {
  cv::Mat depth = Depth(4.0f);
  // 13 of the 25 window pixels at 2 m, 12 at 4 m: median 2 m, mean ~2.96 m; the centre pixel is 4 m.
  int set = 0;
  for (int row = 98; row <= 102; ++row) {
    for (int col = 198; col <= 202; ++col) {
      if (set < 13 && !(row == 100 && col == 200)) {
        depth.at<float>(row, col) = 2.0f;
        ++set;
      }
    }
  }
  ASSERT_FLOAT_EQ(depth.at<float>(100, 200), 4.0f);
  const auto p = LiftKeypoint(depth, Kinect(), 200.0, 100.0, DepthLiftingConfig{});
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->z(), 2.0, 1e-9);
  EXPECT_TRUE(p->isApprox(Kinect().Backproject(200.0, 100.0, 2.0), 1e-12));
}

TEST(DepthLifting, EvenCountMedianAveragesTheMiddlePair) {
  cv::Mat depth = Depth(0.0f);
  depth.at<float>(50, 50) = 1.0f;
  depth.at<float>(50, 51) = 2.0f;
  depth.at<float>(51, 50) = 3.0f;
  depth.at<float>(51, 51) = 10.0f;  // beyond max_depth alone, but only a window member here
  DepthLiftingConfig config;
  config.max_depth_m = 12.0;
  config.front_surface_m = 0.0;  // plain window median
  const auto p = LiftKeypoint(depth, Kinect(), 50.0, 50.0, config);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->z(), 2.5, 1e-9);
}

TEST(DepthLifting, SilhouetteKeypointTakesTheObjectsDepthNotTheFloorBehind) {
  // A seat corner seen from above: the lower two window rows and one more pixel are seat (2.62 m),
  // the rest is the floor behind it (3.3 m). The plain median picks the floor.
  cv::Mat depth = Depth(3.3f);
  for (int row = 101; row <= 102; ++row) {
    for (int col = 198; col <= 202; ++col) depth.at<float>(row, col) = 2.62f;
  }
  depth.at<float>(100, 200) = 2.63f;
  DepthLiftingConfig plain;
  plain.front_surface_m = 0.0;
  EXPECT_NEAR(LiftKeypoint(depth, Kinect(), 200.0, 100.0, plain)->z(), 3.3, 1e-6);
  EXPECT_NEAR(LiftKeypoint(depth, Kinect(), 200.0, 100.0, DepthLiftingConfig{})->z(), 2.62, 1e-6);
  DepthLiftingConfig bad;
  bad.front_surface_m = -0.1;
  EXPECT_THROW(LiftKeypoint(depth, Kinect(), 200.0, 100.0, bad), std::invalid_argument);
}

TEST(DepthLifting, IgnoresZeroAndNanDepths) {
  cv::Mat depth = Depth(std::numeric_limits<float>::quiet_NaN());
  depth.at<float>(100, 100) = 0.0f;
  depth.at<float>(101, 101) = 3.0f;  // the only valid pixel in the window
  const auto p = LiftKeypoint(depth, Kinect(), 100.0, 100.0, DepthLiftingConfig{});
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->z(), 3.0, 1e-9);

  depth.at<float>(101, 101) = 0.0f;
  EXPECT_FALSE(LiftKeypoint(depth, Kinect(), 100.0, 100.0, DepthLiftingConfig{}).has_value());
  EXPECT_FALSE(LiftKeypoint(Depth(0.0f), Kinect(), 100.0, 100.0, DepthLiftingConfig{}).has_value());
}

TEST(DepthLifting, RejectsMedianOutsideRange) {
  const DepthLiftingConfig config;  // [0.3, 8] m
  EXPECT_FALSE(LiftKeypoint(Depth(0.2f), Kinect(), 320, 240, config).has_value());
  EXPECT_FALSE(LiftKeypoint(Depth(8.5f), Kinect(), 320, 240, config).has_value());
  EXPECT_TRUE(LiftKeypoint(Depth(0.35f), Kinect(), 320, 240, config).has_value());
  EXPECT_TRUE(LiftKeypoint(Depth(7.9f), Kinect(), 320, 240, config).has_value());
}

TEST(DepthLifting, ClipsWindowAtBorderAndRejectsOffImage) {
  cv::Mat depth = Depth(0.0f);
  depth.at<float>(0, 0) = 1.5f;
  const auto corner = LiftKeypoint(depth, Kinect(), 0.2, -0.3, DepthLiftingConfig{});
  ASSERT_TRUE(corner.has_value());
  EXPECT_NEAR(corner->z(), 1.5, 1e-9);
  EXPECT_FALSE(LiftKeypoint(Depth(2.0f), Kinect(), -10.0, 100.0, DepthLiftingConfig{}).has_value());
  EXPECT_FALSE(LiftKeypoint(Depth(2.0f), Kinect(), 100.0, 1e30, DepthLiftingConfig{}).has_value());
  EXPECT_FALSE(LiftKeypoint(Depth(2.0f), Kinect(), std::nan(""), 100.0, DepthLiftingConfig{}).has_value());
}

TEST(DepthLifting, ProjectLiftRoundTripAtSubPixel) {
  const CameraIntrinsics K = Kinect();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, K.width - 1.0), v(0.0, K.height - 1.0), z(0.8, 6.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2d uv_true(u(rng), v(rng));
    const Eigen::Vector3d p_camera = K.Backproject(uv_true.x(), uv_true.y(), z(rng));
    const Eigen::Vector2d uv = K.Project(p_camera);
    ASSERT_LT((uv - uv_true).norm(), 1e-9);
    const auto lifted = LiftKeypoint(Depth(static_cast<float>(p_camera.z())), K, uv.x(), uv.y(), DepthLiftingConfig{});
    ASSERT_TRUE(lifted.has_value());
    // Only the float32 depth storage limits the round trip.
    EXPECT_LT((*lifted - p_camera).norm(), 1e-6) << "trial " << trial;
  }
}

TEST(DepthLifting, ConfigErrorsNameTheField) {
  DepthLiftingConfig config;
  config.window_radius_px = -1;
  try {
    Validate(config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("window_radius_px"), std::string::npos) << e.what();
  }
  config = DepthLiftingConfig{};
  config.max_depth_m = 0.1;  // below min_depth_m
  EXPECT_THROW(LiftKeypoint(Depth(2.0f), Kinect(), 10, 10, config), std::invalid_argument);
  config.min_depth_m = 0.0;  // 0 is a valid near limit: invalid pixels are already 0
  EXPECT_NO_THROW(Validate(config));
}

TEST(DepthLifting, RejectsNonFloatDepth) {
  const cv::Mat depth_mm(480, 640, CV_16UC1, cv::Scalar(2000));
  EXPECT_THROW(LiftKeypoint(depth_mm, Kinect(), 10, 10, DepthLiftingConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace perception
