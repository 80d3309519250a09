// Lifts a 2D keypoint to a 3D point in the optical camera frame using the aligned depth image.
// Follows the reference paper, section III-C ("the depth channel is used to add a 3rd dimension to
// each keypoint"); a window median keeps a keypoint on a depth edge from picking up the background.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "perception/types.h"

namespace perception {

struct DepthLiftingConfig {
  int window_radius_px = 2;  // median over a (2r+1)^2 window around the rounded pixel
  double min_depth_m = 0.3;  // sensor's near limit
  double max_depth_m = 8.0;  // sensor's far limit
  // > 0: the median is taken over the window's front surface only (depths within this of the nearest),
  // so a keypoint on an object's silhouette (a seat corner, the top of a back post) takes the object's
  // depth rather than the floor's behind it. 0: plain window median.
  double front_surface_m = 0.05;
};

// Throws std::invalid_argument naming the first bad field (window_radius_px >= 0,
// 0 <= min_depth_m < max_depth_m).
void Validate(const DepthLiftingConfig& config);

// Point in the optical camera frame of the keypoint at sub-pixel (u, v), with the median of the valid
// depths in the window (clipped to the image). Empty when no depth in the window is valid (0 or NaN)
// or the median lies outside [min_depth_m, max_depth_m].
// Throws std::invalid_argument if depth is not CV_32FC1 or the config is invalid.
std::optional<Eigen::Vector3d> LiftKeypoint(const cv::Mat& depth, const CameraIntrinsics& intrinsics, double u,
                                            double v, const DepthLiftingConfig& config);

}  // namespace perception
