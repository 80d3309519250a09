// Plain data that flows into perception/: camera calibration, images, detections.
// Everything here is what a real RGB-D camera driver and a learned detector would hand over;
// no simulator type appears. Frames follow shared/CONVENTIONS.md (OpenCV optical camera frame).
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace perception {

// Pinhole intrinsics in the OpenCV convention: pixel centres at integer coordinates,
// u to the right, v down. (fx, fy, cx, cy) in pixels.
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;

  // Pixel of a point in the optical camera frame (z forward). Undefined for z <= 0.
  Eigen::Vector2d Project(const Eigen::Vector3d& p_camera) const {
    return {fx * p_camera.x() / p_camera.z() + cx, fy * p_camera.y() / p_camera.z() + cy};
  }
  // Point in the optical camera frame at metric depth z along the optical axis.
  Eigen::Vector3d Backproject(double u, double v, double z) const {
    return {(u - cx) / fx * z, (v - cy) / fy * z, z};
  }
};

// Calibration of a fixed camera: intrinsics plus X_world_camera (pose of the optical frame in the world).
struct CameraCalibration {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_world_camera = Eigen::Isometry3d::Identity();
};

// One aligned RGB-D frame. rgb: CV_8UC3 (RGB order); depth: CV_32FC1 metres along the optical axis,
// 0 or NaN where invalid.
struct RgbdFrame {
  double stamp = 0.0;  // s
  cv::Mat rgb;
  cv::Mat depth;
};

// One semantic keypoint of a detected instance. The index into KeypointDetection::keypoints is the
// keypoint's id in its class's benchmark keypoint set.
struct DetectedKeypoint {
  double u = 0.0, v = 0.0;  // pixel
  double score = 0.0;       // [0, 1]; 0 means not detected
};

// What a multi-object semantic keypoint detector outputs per instance (OpenPifPaf-style, with class).
struct KeypointDetection {
  std::string class_name;
  double score = 0.0;  // instance confidence [0, 1]
  std::vector<DetectedKeypoint> keypoints;
};

// A class's benchmark keypoint set: keypoint positions in the object frame (origin on the floor at
// the centre of the footprint, x forward, z up), in keypoint-id order.
struct KeypointModel {
  std::string class_name;
  std::vector<std::string> keypoint_names;
  std::vector<Eigen::Vector3d> points_object;
};

}  // namespace perception
