// Conversions between Eigen poses and OpenCV's (rvec, tvec) and camera matrices, shared by the marker pose and the
// hand-eye calibration. Private to perception/src.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "perception/types.h"

namespace perception::internal {

inline cv::Matx33d CameraMatrix(const CameraIntrinsics& K) {
  return {K.fx, 0.0, K.cx, 0.0, K.fy, K.cy, 0.0, 0.0, 1.0};
}

inline Eigen::Isometry3d IsometryFromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = R(r, c);
    X.translation()(r) = tvec[r];
  }
  return X;
}

inline void RvecTvecFromIsometry(const Eigen::Isometry3d& X, cv::Vec3d* rvec, cv::Vec3d* tvec) {
  cv::Matx33d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = X.linear()(r, c);
    (*tvec)[r] = X.translation()(r);
  }
  cv::Rodrigues(R, *rvec);
}

// Pixels through the lens distortion to where an ideal pinhole camera with the same K would see them.
inline std::vector<cv::Point2d> UndistortPixels(const std::vector<cv::Point2d>& px, const CameraIntrinsics& K,
                                                const std::vector<double>& distortion) {
  if (distortion.empty()) return px;
  std::vector<cv::Point2d> out;
  const cv::Matx33d M = CameraMatrix(K);
  cv::undistortPoints(px, out, M, distortion, cv::noArray(), M);
  return out;
}

}  // namespace perception::internal
