#include "perception/aruco_marker_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "synthetic_camera_images.h"

namespace perception {
namespace {

using testing::LookAt;
using testing::RenderPlane;
using testing::RotationAngle;

constexpr double kSide = 0.15;
const CameraIntrinsics kCamera{640, 480, 600.0, 600.0, 319.5, 239.5};

// The printed marker (1 bit of black border inside its side) on a white sheet, rendered into the camera.
cv::Mat MarkerImage(const Eigen::Isometry3d& X_camera_marker, int id = 7,
                    cv::aruco::PREDEFINED_DICTIONARY_NAME dict = cv::aruco::DICT_4X4_50,
                    const CameraIntrinsics& K = kCamera) {
  const int n = 240, margin = 60, total = n + 2 * margin;
  cv::Mat marker;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(dict), id, n, marker, 1);
  cv::Mat sheet(total, total, CV_8UC1, cv::Scalar(255));
  marker.copyTo(sheet(cv::Rect(margin, margin, n, n)));
  // Texture pixel edges: the marker spans [margin - 0.5, margin + n - 0.5]; marker frame x right, y up.
  const double k = kSide / n, c = (total - 1) / 2.0;
  const cv::Matx33d texture_to_marker(k, 0, -k * c, 0, -k, k * c, 0, 0, 1);
  return RenderPlane(sheet, texture_to_marker, K, X_camera_marker);
}

// The camera at distance d from the marker centre, seen from direction (azimuth a about marker y, elevation b),
// rolled by r about its optical axis.
Eigen::Isometry3d ViewOfMarker(double d, double a, double b, double r, const Eigen::Vector3d& target = {0, 0, 0}) {
  const Eigen::Vector3d eye(d * std::sin(a) * std::cos(b), d * std::sin(b), d * std::cos(a) * std::cos(b));
  Eigen::Isometry3d X_marker_camera = LookAt(eye, target, Eigen::Vector3d::UnitX());
  X_marker_camera.rotate(Eigen::AngleAxisd(r, Eigen::Vector3d::UnitZ()));
  return X_marker_camera.inverse();
}

Eigen::Vector2d ProjectCorner(const Eigen::Isometry3d& X_camera_marker, int k, const CameraIntrinsics& K = kCamera) {
  const double h = kSide / 2;
  const Eigen::Vector3d corners[4] = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  return K.Project(X_camera_marker * corners[k]);
}

ArucoMarkerConfig Config() {
  ArucoMarkerConfig c;
  c.marker_side_m = kSide;
  return c;
}

TEST(ArucoMarkerPose, RecoversTiltedMarkerPoseAtOneMetre) {
  const ArucoMarkerPoseEstimator estimator(Config());
  const double deg = M_PI / 180.0;
  const Eigen::Isometry3d views[] = {
      ViewOfMarker(1.0, 25 * deg, 10 * deg, 5 * deg),
      ViewOfMarker(1.0, -30 * deg, -15 * deg, -20 * deg, {0.05, -0.03, 0.0}),
      ViewOfMarker(1.0, 10 * deg, 35 * deg, 90 * deg),
      ViewOfMarker(1.0, -40 * deg, 5 * deg, 170 * deg, {-0.08, 0.1, 0.0}),
  };
  for (const Eigen::Isometry3d& X_true : views) {
    const MarkerPoseEstimate e = estimator.Estimate(MarkerImage(X_true), kCamera, 7);
    ASSERT_TRUE(e.found()) << e.message;
    EXPECT_TRUE(e.message.empty());
    EXPECT_EQ(e.id, 7);
    ASSERT_EQ(e.detected_ids.size(), 1u);
    const double pos_err_mm = 1000.0 * (e.X_camera_marker.translation() - X_true.translation()).norm();
    const double rot_err_deg = RotationAngle(X_true.linear().transpose() * e.X_camera_marker.linear()) / deg;
    EXPECT_LT(pos_err_mm, 2.0);
    EXPECT_LT(rot_err_deg, 0.5);
    EXPECT_LT(e.reprojection_rms_px, 0.3);
    // Corners in OpenCV's order: top-left, top-right, bottom-right, bottom-left of the printed marker.
    for (int k = 0; k < 4; ++k) EXPECT_LT((e.corners_px[k] - ProjectCorner(X_true, k)).norm(), 0.3) << "corner " << k;
    std::printf("marker pose error %.3f mm, %.3f deg, reprojection %.3f px\n", pos_err_mm, rot_err_deg,
                e.reprojection_rms_px);
  }
}

TEST(ArucoMarkerPose, EdgeLinesRemoveTheSubpixelCornerBias) {
  // OpenCV's subpixel corners alone sit inside the marker, so it looks smaller and farther away.
  ArucoMarkerConfig c = Config();
  const ArucoMarkerPoseEstimator with_edges(c);
  c.refine_edges = false;
  const ArucoMarkerPoseEstimator subpix_only(c);
  double err_edges = 0.0, err_subpix = 0.0, depth_bias_subpix = 0.0;
  for (const double a : {-0.5, -0.2, 0.1, 0.4}) {
    const Eigen::Isometry3d X_true = ViewOfMarker(1.0, a, 0.15, a);
    const cv::Mat image = MarkerImage(X_true);
    const MarkerPoseEstimate e = with_edges.Estimate(image, kCamera, 7);
    const MarkerPoseEstimate s = subpix_only.Estimate(image, kCamera, 7);
    ASSERT_TRUE(e.found() && s.found());
    err_edges += (e.X_camera_marker.translation() - X_true.translation()).norm() / 4;
    err_subpix += (s.X_camera_marker.translation() - X_true.translation()).norm() / 4;
    depth_bias_subpix += (s.X_camera_marker.translation().norm() - X_true.translation().norm()) / 4;
  }
  std::printf("mean position error: edge lines %.3f mm, subpixel corners only %.3f mm (range bias %+.3f mm)\n",
              1000 * err_edges, 1000 * err_subpix, 1000 * depth_bias_subpix);
  EXPECT_LT(err_edges, 0.001);
  EXPECT_LT(err_edges, 0.5 * err_subpix);
  EXPECT_GT(depth_bias_subpix, 0.0);
}

TEST(ArucoMarkerPose, MarkerFrameIsCentredWithZTowardTheCamera) {
  // Facing the marker squarely: its z axis points back at the camera (-z of the optical frame), its y up (-y).
  const Eigen::Isometry3d X_true = ViewOfMarker(1.0, 0.0, 0.0, 0.0);
  const MarkerPoseEstimate e = ArucoMarkerPoseEstimator(Config()).Estimate(MarkerImage(X_true), kCamera, 7);
  ASSERT_TRUE(e.found()) << e.message;
  EXPECT_NEAR(e.X_camera_marker.translation().z(), 1.0, 0.003);
  EXPECT_NEAR(e.X_camera_marker.translation().head<2>().norm(), 0.0, 0.002);
  EXPECT_GT(e.X_camera_marker.linear().col(2).dot(-Eigen::Vector3d::UnitZ()), 0.999);
  EXPECT_GT(e.X_camera_marker.linear().col(1).dot(-Eigen::Vector3d::UnitY()), 0.999);
  EXPECT_GT(e.X_camera_marker.linear().col(0).dot(Eigen::Vector3d::UnitX()), 0.999);
}

TEST(ArucoMarkerPose, GreyAndColourImagesGiveTheSamePose) {
  const Eigen::Isometry3d X_true = ViewOfMarker(1.2, 0.3, -0.2, 0.4);
  const cv::Mat grey = MarkerImage(X_true);
  cv::Mat rgb;
  cv::cvtColor(grey, rgb, cv::COLOR_GRAY2RGB);
  const ArucoMarkerPoseEstimator estimator(Config());
  const MarkerPoseEstimate a = estimator.Estimate(grey, kCamera, 7);
  const MarkerPoseEstimate b = estimator.Estimate(rgb, kCamera, 7);
  ASSERT_TRUE(a.found() && b.found());
  EXPECT_LT((a.X_camera_marker.translation() - b.X_camera_marker.translation()).norm(), 1e-6);
}

TEST(ArucoMarkerPose, BlankImageIsNotFound) {
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(200));
  const MarkerPoseEstimate e = ArucoMarkerPoseEstimator(Config()).Estimate(blank, kCamera, 7);
  EXPECT_EQ(e.status, MarkerPoseStatus::kNotFound);
  EXPECT_FALSE(e.found());
  EXPECT_TRUE(e.detected_ids.empty());
  EXPECT_NE(e.message.find("DICT_4X4_50"), std::string::npos) << e.message;
  EXPECT_STREQ(ToString(e.status), "not_found");
}

TEST(ArucoMarkerPose, AnotherIdIsWrongId) {
  const MarkerPoseEstimate e =
      ArucoMarkerPoseEstimator(Config()).Estimate(MarkerImage(ViewOfMarker(1.0, 0.2, 0.1, 0.0)), kCamera, 3);
  EXPECT_EQ(e.status, MarkerPoseStatus::kWrongId);
  ASSERT_EQ(e.detected_ids.size(), 1u);
  EXPECT_EQ(e.detected_ids[0], 7);
  EXPECT_NE(e.message.find("seen: 7"), std::string::npos) << e.message;
}

TEST(ArucoMarkerPose, UsesTheConfiguredDictionary) {
  ArucoMarkerConfig c = Config();
  c.dictionary = "DICT_6X6_250";
  const Eigen::Isometry3d X_true = ViewOfMarker(1.0, 0.2, 0.1, 0.0);
  const cv::Mat image = MarkerImage(X_true, 123, cv::aruco::DICT_6X6_250);
  const MarkerPoseEstimate e = ArucoMarkerPoseEstimator(c).Estimate(image, kCamera, 123);
  ASSERT_TRUE(e.found()) << e.message;
  EXPECT_LT((e.X_camera_marker.translation() - X_true.translation()).norm(), 0.002);
  // The default 4x4 dictionary has no 6x6 marker.
  EXPECT_FALSE(ArucoMarkerPoseEstimator(Config()).Estimate(image, kCamera, 123).found());
}

TEST(ArucoMarkerPose, HonoursLensDistortion) {
  const std::vector<double> distortion = {-0.25, 0.08, 0.0, 0.0, 0.0};
  // Off-centre, where barrel distortion moves the corners by several pixels.
  const Eigen::Isometry3d X_true = ViewOfMarker(1.0, 0.3, 0.1, 0.1).pretranslate(Eigen::Vector3d(0.35, 0.25, 0.0));
  const cv::Mat image = testing::Distort(MarkerImage(X_true), kCamera, distortion);
  ArucoMarkerConfig c = Config();
  const MarkerPoseEstimate pinhole = ArucoMarkerPoseEstimator(c).Estimate(image, kCamera, 7);
  c.distortion = distortion;
  const MarkerPoseEstimate distorted = ArucoMarkerPoseEstimator(c).Estimate(image, kCamera, 7);
  ASSERT_TRUE(pinhole.found() && distorted.found());
  const double err_pinhole = (pinhole.X_camera_marker.translation() - X_true.translation()).norm();
  const double err_distorted = (distorted.X_camera_marker.translation() - X_true.translation()).norm();
  EXPECT_LT(err_distorted, 0.003);
  EXPECT_GT(err_pinhole, 3.0 * err_distorted);
  EXPECT_LT(distorted.reprojection_rms_px, 0.5);
}

TEST(ArucoMarkerPose, RejectsInvalidConfigAndInput) {
  ArucoMarkerConfig c = Config();
  c.dictionary = "DICT_4X4_51";
  try {
    ArucoMarkerPoseEstimator{c};
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("dictionary"), std::string::npos) << ex.what();
  }
  c = Config();
  c.marker_side_m = 0.0;
  EXPECT_THROW(ArucoMarkerPoseEstimator{c}, std::invalid_argument);
  c = Config();
  c.distortion = {0.1, 0.2, 0.3};
  EXPECT_THROW(ArucoMarkerPoseEstimator{c}, std::invalid_argument);
  const ArucoMarkerPoseEstimator estimator(Config());
  EXPECT_THROW(estimator.Estimate(cv::Mat(), kCamera, 7), std::invalid_argument);
  EXPECT_THROW(estimator.Estimate(cv::Mat(480, 640, CV_32FC1, cv::Scalar(0)), kCamera, 7), std::invalid_argument);
  EXPECT_THROW(estimator.Estimate(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), CameraIntrinsics{}, 7),
               std::invalid_argument);
}

}  // namespace
}  // namespace perception
