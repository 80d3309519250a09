// Exact synthetic camera images of printed planar targets (ArUco marker, chessboard) for the perception tests:
// the target's texture is warped into the view by the plane-to-image homography of a known pose, rendered at
// 4x resolution and area-averaged down, so edges carry the partial-pixel grey a real sensor integrates.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "perception/types.h"

namespace perception::testing {

// texture_to_plane maps a texture's continuous pixel coordinates (pixel centres at integers) to (x, y) in the
// target's plane frame (z = 0); X_camera_plane poses that frame in the optical camera frame. CV_8UC1 result.
inline cv::Mat RenderPlane(const cv::Mat& texture, const cv::Matx33d& texture_to_plane, const CameraIntrinsics& K,
                           const Eigen::Isometry3d& X_camera_plane, int background = 200, int supersample = 4) {
  const double S = supersample;
  // Pixel centres of the fine image: the coarse pixel u covers fine pixels S*u .. S*u + S-1.
  const cv::Matx33d K_fine(K.fx * S, 0.0, K.cx * S + (S - 1) / 2, 0.0, K.fy * S, K.cy * S + (S - 1) / 2, 0, 0, 1);
  const Eigen::Matrix3d R = X_camera_plane.linear();
  const Eigen::Vector3d t = X_camera_plane.translation();
  const cv::Matx33d plane_to_camera(R(0, 0), R(0, 1), t(0), R(1, 0), R(1, 1), t(1), R(2, 0), R(2, 1), t(2));
  const cv::Matx33d H = K_fine * plane_to_camera * texture_to_plane;
  cv::Mat fine;
  cv::warpPerspective(texture, fine, cv::Mat(H), cv::Size(K.width * supersample, K.height * supersample),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(background));
  cv::Mat image;
  cv::resize(fine, image, cv::Size(K.width, K.height), 0, 0, cv::INTER_AREA);
  return image;
}

// The ideal (pinhole) image as a camera with these OpenCV distortion coefficients would record it.
inline cv::Mat Distort(const cv::Mat& ideal, const CameraIntrinsics& K, const std::vector<double>& distortion) {
  std::vector<cv::Point2f> distorted_px;
  for (int v = 0; v < ideal.rows; ++v) {
    for (int u = 0; u < ideal.cols; ++u) distorted_px.emplace_back(u, v);
  }
  const cv::Matx33d M(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  std::vector<cv::Point2f> ideal_px;
  cv::undistortPoints(distorted_px, ideal_px, M, distortion, cv::noArray(), M);
  cv::Mat map(ideal.rows, ideal.cols, CV_32FC2, ideal_px.data());
  cv::Mat out;
  cv::remap(ideal, out, map.clone(), cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(200));
  return out;
}

// A chessboard texture with (nx + 1) x (ny + 1) squares of q pixels and a white margin of `margin` pixels; the
// square diagonally outside inner corner (0, 0) is black. texture_to_pattern maps it to the pattern frame
// (origin at inner corner (0, 0), x along the first row of inner corners, y along the first column), side
// square_m.
inline cv::Mat ChessboardTexture(int nx, int ny, int q, int margin, double square_m, cv::Matx33d* texture_to_pattern) {
  cv::Mat tex(2 * margin + (ny + 1) * q, 2 * margin + (nx + 1) * q, CV_8UC1, cv::Scalar(255));
  for (int b = 0; b <= ny; ++b) {
    for (int a = 0; a <= nx; ++a) {
      if ((a + b) % 2 == 0) tex(cv::Rect(margin + a * q, margin + b * q, q, q)).setTo(0);
    }
  }
  // Inner corner (0, 0) lies on the pixel edge at margin + q - 0.5.
  const double o = margin + q - 0.5, k = square_m / q;
  *texture_to_pattern = cv::Matx33d(k, 0, -k * o, 0, k, -k * o, 0, 0, 1);
  return tex;
}

// Looks from `eye` at `target` (both in frame A): X_A_camera with z toward the target and the camera's x axis as
// close to `right` as possible.
inline Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& right) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = (right - right.dot(z) * z).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = eye;
  return X;
}

inline double RotationAngle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

}  // namespace perception::testing
