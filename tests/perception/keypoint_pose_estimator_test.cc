#include "perception/keypoint_pose_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace perception {
namespace {

// A Kinect-like camera 1.6 m up at the edge of the room, looking across it and down at the floor.
CameraCalibration LivingRoomCamera() {
  CameraCalibration cal;
  cal.intrinsics = {640, 480, 525.0, 525.0, 319.5, 239.5};
  const Eigen::Vector3d eye(0.0, -3.0, 1.6), look_at(0.2, 0.5, 0.3);
  const Eigen::Vector3d forward = (look_at - eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  cal.X_world_camera.linear() << right, down, forward;
  cal.X_world_camera.translation() = eye;
  return cal;
}

// A table: four top corners, two top mid-edges, four feet.
KeypointModel TableModel() {
  KeypointModel m;
  m.class_name = "table";
  m.points_object = {{0.6, 0.4, 0.75},  {0.6, -0.4, 0.75}, {-0.6, -0.4, 0.75}, {-0.6, 0.4, 0.75},   {0.0, 0.4, 0.75},
                     {0.0, -0.4, 0.75}, {0.55, 0.35, 0.0}, {0.55, -0.35, 0.0}, {-0.55, -0.35, 0.0}, {-0.55, 0.35, 0.0}};
  for (size_t i = 0; i < m.points_object.size(); ++i) m.keypoint_names.push_back("kp" + std::to_string(i));
  return m;
}

Eigen::Isometry3d TablePose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(common::DegToRad(35.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.4, 0.3, 0.0);
  return X;
}

// Floor depth everywhere the ray hits z = 0, invalid above the horizon.
cv::Mat FloorDepth(const CameraCalibration& cal) {
  const CameraIntrinsics& K = cal.intrinsics;
  cv::Mat depth(K.height, K.width, CV_32FC1, cv::Scalar(0.0f));
  const Eigen::Vector3d eye = cal.X_world_camera.translation();
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray_world = cal.X_world_camera.linear() * K.Backproject(u, v, 1.0);
      if (ray_world.z() < -1e-6) depth.at<float>(v, u) = static_cast<float>(-eye.z() / ray_world.z());
    }
  }
  return depth;
}

void FillPatch(cv::Mat& depth, const Eigen::Vector2d& uv, int radius, float value) {
  const int uc = static_cast<int>(std::round(uv.x())), vc = static_cast<int>(std::round(uv.y()));
  for (int v = vc - radius; v <= vc + radius; ++v) {
    for (int u = uc - radius; u <= uc + radius; ++u) {
      if (u >= 0 && v >= 0 && u < depth.cols && v < depth.rows) depth.at<float>(v, u) = value;
    }
  }
}

struct Scene {
  CameraCalibration cal = LivingRoomCamera();
  KeypointModel model = TableModel();
  Eigen::Isometry3d X_world_table = TablePose();
  RgbdFrame frame;
  KeypointDetection detection;
};

// Renders the table's keypoints into a floor depth image and detects them with sub-pixel noise.
Scene MakeScene(unsigned seed, const Eigen::Isometry3d& X_world_table = TablePose()) {
  Scene s;
  s.X_world_table = X_world_table;
  s.frame.stamp = 12.5;
  s.frame.rgb = cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  s.frame.depth = FloorDepth(s.cal);
  s.detection.class_name = "table";
  s.detection.score = 0.9;
  std::mt19937 rng(seed);
  std::normal_distribution<double> pixel_noise(0.0, 0.3);
  const Eigen::Isometry3d X_camera_table = s.cal.X_world_camera.inverse() * s.X_world_table;
  for (const Eigen::Vector3d& p_object : s.model.points_object) {
    const Eigen::Vector3d p_camera = X_camera_table * p_object;
    const Eigen::Vector2d uv = s.cal.intrinsics.Project(p_camera);
    EXPECT_TRUE(uv.x() > 5 && uv.y() > 5 && uv.x() < 635 && uv.y() < 475) << "keypoint off image";
    FillPatch(s.frame.depth, uv, 3, static_cast<float>(p_camera.z()));
    s.detection.keypoints.push_back({uv.x() + pixel_noise(rng), uv.y() + pixel_noise(rng), 0.8});
  }
  return s;
}

void ExpectPoseNear(const ObjectPoseEstimate& e, const Eigen::Isometry3d& X_true) {
  EXPECT_LT((e.X_world_object.translation() - X_true.translation()).norm(), 0.02);
  const double rot_err = Eigen::AngleAxisd(e.X_world_object.linear().transpose() * X_true.linear()).angle();
  EXPECT_LT(common::RadToDeg(rot_err), 1.0);
  EXPECT_NEAR(e.pose.x, X_true.translation().x(), 0.02);
  EXPECT_NEAR(e.pose.y, X_true.translation().y(), 0.02);
  EXPECT_LT(std::abs(common::AngleDiff(e.pose.yaw, common::DegToRad(35.0))), common::DegToRad(1.0));
}

TEST(KeypointPoseEstimator, RecoversTablePoseFromCleanDepth) {
  const Scene s = MakeScene(1);
  const KeypointPoseEstimator estimator({s.model}, KeypointPoseEstimatorConfig{});
  const auto estimates = estimator.Estimate(s.frame, s.cal, {s.detection});
  ASSERT_EQ(estimates.size(), 1u);
  const ObjectPoseEstimate& e = estimates[0];
  EXPECT_EQ(e.class_name, "table");
  EXPECT_DOUBLE_EQ(e.score, 0.9);
  EXPECT_EQ(e.status, RegistrationStatus::kOk);
  EXPECT_EQ(e.num_keypoints_detected, 10);
  EXPECT_EQ(e.num_keypoints_lifted, 10);
  EXPECT_EQ(e.inlier_keypoint_ids.size(), 10u);
  ExpectPoseNear(e, s.X_world_table);
}

TEST(KeypointPoseEstimator, DropsRegistrationsThatAreNotUpright) {
  // The same table tipped 30 deg about its x axis: consistent keypoints, but furniture does not stand so.
  Eigen::Isometry3d X_tipped = TablePose();
  X_tipped.linear() = X_tipped.linear() * Eigen::AngleAxisd(common::DegToRad(30.0), Eigen::Vector3d::UnitX());
  X_tipped.translation().z() = 0.3;
  const Scene s = MakeScene(3, X_tipped);
  KeypointPoseEstimatorConfig config;
  EXPECT_TRUE(KeypointPoseEstimator({s.model}, config).Estimate(s.frame, s.cal, {s.detection}).empty());
  config.max_tilt_rad = common::DegToRad(35.0);
  EXPECT_EQ(KeypointPoseEstimator({s.model}, config).Estimate(s.frame, s.cal, {s.detection}).size(), 1u);
}

TEST(KeypointPoseEstimator, ToleratesOccludedMissingAndUndetectedKeypoints) {
  Scene s = MakeScene(2);
  const Eigen::Isometry3d X_camera_table = s.cal.X_world_camera.inverse() * s.X_world_table;
  // Something in front of three keypoints (a chair back, a person): depth 1.2-1.5 m short.
  for (int k : {0, 4, 7}) {
    const double true_z = (X_camera_table * s.model.points_object[k]).z();
    FillPatch(s.frame.depth, s.cal.intrinsics.Project(X_camera_table * s.model.points_object[k]), 6,
              static_cast<float>(true_z - 1.2 - 0.1 * k / 4.0));
  }
  // No depth return at keypoint 2 (dark or specular surface), keypoint 9 not detected.
  FillPatch(s.frame.depth, s.cal.intrinsics.Project(X_camera_table * s.model.points_object[2]), 6,
            std::numeric_limits<float>::quiet_NaN());
  s.detection.keypoints[9].score = 0.1;

  StageTimer timer;
  const KeypointPoseEstimator estimator({s.model}, KeypointPoseEstimatorConfig{});
  const auto estimates = estimator.Estimate(s.frame, s.cal, {s.detection}, &timer);
  ASSERT_EQ(estimates.size(), 1u);
  const ObjectPoseEstimate& e = estimates[0];
  EXPECT_EQ(e.num_keypoints_detected, 9);
  EXPECT_EQ(e.num_keypoints_lifted, 8);
  EXPECT_EQ(e.inlier_keypoint_ids, std::vector<int>({1, 3, 5, 6, 8}));
  ExpectPoseNear(e, s.X_world_table);

  const auto stats = timer.Stats();
  ASSERT_EQ(stats.count("lifting"), 1u);
  ASSERT_EQ(stats.count("registration"), 1u);
  EXPECT_EQ(stats.at("lifting").count, 1);
  EXPECT_GE(stats.at("registration").max_ms, 0.0);
}

TEST(KeypointPoseEstimator, DropsUnknownClassesAndFailedRegistrations) {
  Scene s = MakeScene(3);
  KeypointDetection sofa = s.detection;
  sofa.class_name = "sofa";
  KeypointDetection hidden = s.detection;
  for (size_t k = 2; k < hidden.keypoints.size(); ++k) hidden.keypoints[k].score = 0.0;  // 2 keypoints left
  const KeypointPoseEstimator estimator({s.model}, KeypointPoseEstimatorConfig{});
  const auto estimates = estimator.Estimate(s.frame, s.cal, {sofa, hidden, s.detection});
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_EQ(estimates[0].num_keypoints_detected, 10);
}

TEST(KeypointPoseEstimator, RejectsMismatchedInput) {
  Scene s = MakeScene(4);
  const KeypointPoseEstimator estimator({s.model}, KeypointPoseEstimatorConfig{});
  KeypointDetection short_detection = s.detection;
  short_detection.keypoints.pop_back();
  EXPECT_THROW(estimator.Estimate(s.frame, s.cal, {short_detection}), std::invalid_argument);

  RgbdFrame depth_in_mm = s.frame;
  s.frame.depth.convertTo(depth_in_mm.depth, CV_16UC1, 1000.0);
  EXPECT_THROW(estimator.Estimate(depth_in_mm, s.cal, {s.detection}), std::invalid_argument);

  EXPECT_THROW(KeypointPoseEstimator({s.model, s.model}, KeypointPoseEstimatorConfig{}), std::invalid_argument);
}

TEST(StageTimer, ReportsCountMeanP95AndMax) {
  StageTimer timer;
  for (int i = 1; i <= 20; ++i) timer.Add("registration", i);
  timer.Add("lifting", 2.0);
  const auto stats = timer.Stats();
  const StageTimer::StageStats& r = stats.at("registration");
  EXPECT_EQ(r.count, 20);
  EXPECT_DOUBLE_EQ(r.mean_ms, 10.5);
  EXPECT_DOUBLE_EQ(r.p95_ms, 19.0);
  EXPECT_DOUBLE_EQ(r.max_ms, 20.0);
  EXPECT_EQ(stats.at("lifting").count, 1);
  { StageTimer::ScopedStage scoped(&timer, "tracking"); }
  EXPECT_EQ(timer.Stats().at("tracking").count, 1);
  timer.Clear();
  EXPECT_TRUE(timer.Stats().empty());
}

}  // namespace
}  // namespace perception
