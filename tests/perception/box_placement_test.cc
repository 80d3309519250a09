// Placing a frame's tracked boxes in the odometry frame (perception/box_placement.h): on a synthetic depth image of a
// fronto-parallel wall 3 m away, a tracked detection lands at its box centre back-projected at the measured depth,
// through the camera's mounting and the odometry pose; unmatched tracks, boxes without depth and boxes cut by the
// image's side border are skipped; doors carry the wall's normal (toward the camera), handles none.
#include "perception/box_placement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "perception/box_depth.h"

namespace perception {
namespace {

constexpr float kWallDepth = 3.0f;

// 160 x 120, f = 100 px, principal point at the image centre.
CameraIntrinsics Intrinsics() {
  CameraIntrinsics k;
  k.width = 160;
  k.height = 120;
  k.fx = k.fy = 100.0;
  k.cx = 79.5;
  k.cy = 59.5;
  return k;
}

cv::Mat Wall() { return cv::Mat(120, 160, CV_32FC1, cv::Scalar(kWallDepth)); }

// The exact box of pixel columns [c0, c0 + w) and rows [r0, r0 + h).
BoxDetection ExactBox(const std::string& cls, int c0, int r0, int w, int h) {
  return {cls, 0.9, c0 - 0.5, r0 - 0.5, static_cast<double>(w), static_cast<double>(h)};
}

SortTrack TrackOf(int id, const std::string& cls, int detection_index) {
  SortTrack t;
  t.id = id;
  t.class_name = cls;
  t.confirmed = true;
  t.detection_index = detection_index;
  return t;
}

// The D435 on a mast at (0.5, 0, 1.2) of the base, looking along the base's +x: optical z = base x, optical x = -base
// y, optical y = -base z.
Eigen::Isometry3d BaseCamera() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 0, 0, 1,  //
      -1, 0, 0,           //
      0, -1, 0;
  X.translation() = Eigen::Vector3d(0.5, 0.0, 1.2);
  return X;
}

// The base at (1, 2) in the odometry frame, turned 90 degrees to the left.
Eigen::Isometry3d OdomBase() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(1.0, 2.0, 0.0);
  return X;
}

std::vector<BoxDepth> Depths(const cv::Mat& depth, const std::vector<BoxDetection>& detections) {
  std::vector<BoxDepth> out;
  for (const auto& d : detections) out.push_back(MeasureBoxDepth(depth, d, BoxDepthConfig{}));
  return out;
}

std::vector<PlacedBox> Place(const cv::Mat& depth, const std::vector<BoxDetection>& detections,
                             const std::vector<SortTrack>& tracks, double stamp = 4.25) {
  return PlaceTrackedBoxes(depth, detections, Depths(depth, detections), tracks, Intrinsics(), OdomBase(), BaseCamera(),
                           stamp, BoxPlacementConfig{});
}

// A 40 x 60 box of columns 90..129, rows 20..79: centre (109.5, 49.5), which at 3 m is (0.9, -0.3, 3) in the camera,
// (3.5, -0.9, 1.5) in the base and (1 + 0.9, 2 + 3.5, 1.5) in the odometry frame.
const Eigen::Vector3d kExpectedOdom(1.9, 5.5, 1.5);

TEST(BoxPlacement, PlacesTheBoxCentreAtTheMeasuredDepthThroughMountingAndOdometry) {
  const cv::Mat depth = Wall();
  const std::vector<BoxDetection> detections = {ExactBox("handle", 90, 20, 40, 60)};
  const std::vector<PlacedBox> placed = Place(depth, detections, {TrackOf(7, "handle", 0)}, 4.25);
  ASSERT_EQ(placed.size(), 1u);
  const SemanticObservation& o = placed[0].observation;
  EXPECT_EQ(placed[0].detection_index, 0);
  EXPECT_EQ(o.class_name, "handle");
  EXPECT_EQ(o.track_id, 7);
  EXPECT_DOUBLE_EQ(o.stamp, 4.25);
  EXPECT_NEAR(o.depth_m, 3.0, 1e-9);
  EXPECT_NEAR((o.p_odom - kExpectedOdom).norm(), 0.0, 1e-9) << o.p_odom.transpose();
}

TEST(BoxPlacement, UsesTheMeasuredMedianDepthNotTheCentrePixel) {
  // The wall at 3 m with a 2.2 m patch covering most of the box but not its centre pixel: the median is 2.2 m.
  cv::Mat depth = Wall();
  depth(cv::Rect(90, 20, 40, 60)).setTo(2.2f);
  depth(cv::Rect(105, 45, 10, 10)).setTo(kWallDepth);
  const std::vector<BoxDetection> detections = {ExactBox("handle", 90, 20, 40, 60)};
  const std::vector<PlacedBox> placed = Place(depth, detections, {TrackOf(1, "handle", 0)});
  ASSERT_EQ(placed.size(), 1u);
  // (0.9, -0.3, 3) scaled to z = 2.2: (0.66, -0.22, 2.2) in the camera, (2.7, -0.66, 1.42) in the base,
  // (1.66, 4.7, 1.42) in the odometry frame.
  EXPECT_NEAR(placed[0].observation.depth_m, 2.2, 1e-6);
  EXPECT_NEAR((placed[0].observation.p_odom - Eigen::Vector3d(1.66, 4.7, 1.42)).norm(), 0.0, 1e-6)
      << placed[0].observation.p_odom.transpose();
}

TEST(BoxPlacement, SkipsTracksWithoutADetectionOrWithoutAValidDepth) {
  cv::Mat depth = Wall();
  depth(cv::Rect(20, 20, 30, 30)).setTo(0.0f);  // a hole: no valid depth in detection 1
  const std::vector<BoxDetection> detections = {ExactBox("handle", 90, 20, 40, 60), ExactBox("handle", 20, 20, 30, 30)};
  const std::vector<BoxDepth> depths = Depths(depth, detections);
  ASSERT_TRUE(depths[0].ok);
  ASSERT_FALSE(depths[1].ok);
  // Track 3 coasts (no detection this frame), track 4 took the hole, track 5 took detection 0.
  const std::vector<PlacedBox> placed =
      PlaceTrackedBoxes(depth, detections, depths, {TrackOf(3, "handle", -1), TrackOf(4, "handle", 1), TrackOf(5, "handle", 0)},
                        Intrinsics(), OdomBase(), BaseCamera(), 0.0, BoxPlacementConfig{});
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_EQ(placed[0].observation.track_id, 5);
  EXPECT_EQ(placed[0].detection_index, 0);
}

TEST(BoxPlacement, SkipsBoxesCutByTheImagesSideBorder) {
  const cv::Mat depth = Wall();
  // Touching the left edge (x = -0.5), touching the right edge (x + w = 159.5), and one well inside.
  const std::vector<BoxDetection> detections = {ExactBox("handle", 0, 40, 20, 20), ExactBox("handle", 140, 40, 20, 20),
                                                ExactBox("handle", 90, 20, 40, 60)};
  const std::vector<BoxDepth> depths = Depths(depth, detections);
  for (const auto& d : depths) ASSERT_TRUE(d.ok);  // the cut boxes do have a depth
  const std::vector<PlacedBox> placed = Place(depth, detections,
                                              {TrackOf(1, "handle", 0), TrackOf(2, "handle", 1), TrackOf(3, "handle", 2)});
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_EQ(placed[0].observation.track_id, 3);
}

TEST(BoxPlacement, DoorCarriesTheWallNormalTowardTheCameraAndHandleNone) {
  const cv::Mat depth = Wall();
  const std::vector<BoxDetection> detections = {ExactBox("door", 90, 20, 40, 60), ExactBox("handle", 30, 30, 40, 60)};
  const std::vector<PlacedBox> placed = Place(depth, detections, {TrackOf(1, "door", 0), TrackOf(2, "handle", 1)});
  ASSERT_EQ(placed.size(), 2u);
  const SemanticObservation& door = placed[0].observation;
  const SemanticObservation& handle = placed[1].observation;
  ASSERT_EQ(door.class_name, "door");
  ASSERT_EQ(handle.class_name, "handle");
  // The wall's normal toward the camera is optical -z = base -x, which the 90 degree turn maps to odometry -y.
  EXPECT_NEAR((door.normal_odom - Eigen::Vector3d(0.0, -1.0, 0.0)).norm(), 0.0, 1e-6) << door.normal_odom.transpose();
  // It points from the door toward the camera, at (1, 2.5, 1.2) in the odometry frame.
  const Eigen::Vector3d camera_odom = OdomBase() * BaseCamera().translation();
  EXPECT_GT(door.normal_odom.dot(camera_odom - door.p_odom), 0.0);
  EXPECT_EQ(handle.normal_odom, Eigen::Vector3d::Zero());
}

TEST(BoxPlacement, DepthsAndDetectionsOfDifferentSizesThrow) {
  const cv::Mat depth = Wall();
  const std::vector<BoxDetection> one = {ExactBox("handle", 90, 20, 40, 60)};
  const std::vector<BoxDetection> two = {ExactBox("handle", 90, 20, 40, 60), ExactBox("handle", 20, 20, 30, 30)};
  const std::vector<SortTrack> tracks = {TrackOf(1, "handle", 0)};
  EXPECT_THROW(PlaceTrackedBoxes(depth, one, Depths(depth, two), tracks, Intrinsics(), OdomBase(), BaseCamera(), 0.0,
                                 BoxPlacementConfig{}),
               std::invalid_argument);
  EXPECT_THROW(PlaceTrackedBoxes(depth, two, Depths(depth, one), tracks, Intrinsics(), OdomBase(), BaseCamera(), 0.0,
                                 BoxPlacementConfig{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace perception
