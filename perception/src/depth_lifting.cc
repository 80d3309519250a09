#include "perception/depth_lifting.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace perception {

void Validate(const DepthLiftingConfig& config) {
  if (config.window_radius_px < 0) {
    throw std::invalid_argument("DepthLiftingConfig.window_radius_px: expected >= 0, got " +
                                std::to_string(config.window_radius_px));
  }
  if (!(config.front_surface_m >= 0.0)) {
    throw std::invalid_argument("DepthLiftingConfig.front_surface_m: expected >= 0, got " +
                                std::to_string(config.front_surface_m));
  }
  if (!(config.min_depth_m >= 0.0) || !(config.max_depth_m > config.min_depth_m)) {
    throw std::invalid_argument("DepthLiftingConfig.min_depth_m/max_depth_m: expected 0 <= min < max, got " +
                                std::to_string(config.min_depth_m) + " and " + std::to_string(config.max_depth_m));
  }
}

std::optional<Eigen::Vector3d> LiftKeypoint(const cv::Mat& depth, const CameraIntrinsics& intrinsics, double u,
                                            double v, const DepthLiftingConfig& config) {
  if (depth.type() != CV_32FC1) {
    throw std::invalid_argument("LiftKeypoint: depth must be CV_32FC1 metres, got OpenCV type " +
                                std::to_string(depth.type()));
  }
  Validate(config);
  if (!std::isfinite(u) || !std::isfinite(v)) return std::nullopt;

  // Window bounds stay in double until clipped, so a keypoint far off the image cannot overflow an int.
  const double r = config.window_radius_px;
  const double uc = std::round(u), vc = std::round(v);
  const double col0 = std::max(0.0, uc - r), col1 = std::min(depth.cols - 1.0, uc + r);
  const double row0 = std::max(0.0, vc - r), row1 = std::min(depth.rows - 1.0, vc + r);
  if (col0 > col1 || row0 > row1) return std::nullopt;

  std::vector<float> valid;
  valid.reserve(static_cast<size_t>((col1 - col0 + 1) * (row1 - row0 + 1)));
  for (int row = static_cast<int>(row0); row <= static_cast<int>(row1); ++row) {
    const float* line = depth.ptr<float>(row);
    for (int col = static_cast<int>(col0); col <= static_cast<int>(col1); ++col) {
      if (std::isfinite(line[col]) && line[col] > 0.0f) valid.push_back(line[col]);
    }
  }
  if (valid.empty()) return std::nullopt;
  if (config.front_surface_m > 0.0) {
    const float front = *std::min_element(valid.begin(), valid.end()) + static_cast<float>(config.front_surface_m);
    valid.erase(std::remove_if(valid.begin(), valid.end(), [front](float z) { return z > front; }), valid.end());
  }

  const size_t mid = valid.size() / 2;
  std::nth_element(valid.begin(), valid.begin() + mid, valid.end());
  double z = valid[mid];
  if (valid.size() % 2 == 0) z = 0.5 * (z + *std::max_element(valid.begin(), valid.begin() + mid));
  if (z < config.min_depth_m || z > config.max_depth_m) return std::nullopt;
  return intrinsics.Backproject(u, v, z);
}

}  // namespace perception
