#include "perception/depth_obstacle_points.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace perception {

void DepthObstacleConfig::Validate() const {
  auto bad = [](const std::string& field, const std::string& what) {
    throw std::invalid_argument("DepthObstacleConfig." + field + ": " + what);
  };
  if (stride_px < 1) bad("stride_px", "must be >= 1");
  if (!(min_range_m >= 0.0) || !std::isfinite(min_range_m)) bad("min_range_m", "must be >= 0");
  if (!(max_range_m > min_range_m) || !std::isfinite(max_range_m)) bad("max_range_m", "must be > min_range_m");
  if (!std::isfinite(min_height_m)) bad("min_height_m", "must be finite");
  if (!(max_height_m > min_height_m) || !std::isfinite(max_height_m)) bad("max_height_m", "must be > min_height_m");
  if (!std::isfinite(base_height_above_floor_m)) bad("base_height_above_floor_m", "must be finite");
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) bad("cell_m", "must be > 0");
  if (min_points_per_cell < 1) bad("min_points_per_cell", "must be >= 1");
  if (!footprint_center_m.allFinite()) bad("footprint_center_m", "must be finite");
  if (!footprint_half_extents_m.allFinite() || (footprint_half_extents_m.array() < 0.0).any()) {
    bad("footprint_half_extents_m", "must be finite and >= 0");
  }
}

DepthObstacleResult ObstaclePointsFromDepth(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                            const Eigen::Isometry3d& X_base_camera, const DepthObstacleConfig& config) {
  config.Validate();
  if (depth.type() != CV_32FC1) throw std::invalid_argument("ObstaclePointsFromDepth: depth must be CV_32FC1");
  if (depth.cols != intrinsics.width || depth.rows != intrinsics.height) {
    throw std::invalid_argument("ObstaclePointsFromDepth: depth is " + std::to_string(depth.cols) + " x " +
                                std::to_string(depth.rows) + ", the intrinsics " + std::to_string(intrinsics.width) +
                                " x " + std::to_string(intrinsics.height));
  }
  const Eigen::Matrix3d R = X_base_camera.linear();
  const Eigen::Vector3d t = X_base_camera.translation();
  const bool exclude_self = (config.footprint_half_extents_m.array() > 0.0).all();
  struct Cell {
    int count = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  };
  std::map<std::pair<int, int>, Cell> cells;  // ordered: deterministic output
  DepthObstacleResult out;
  for (int v = 0; v < depth.rows; v += config.stride_px) {
    const float* row = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; u += config.stride_px) {
      const double z = row[u];
      if (!std::isfinite(z) || z <= 0.0 || z < config.min_range_m || z > config.max_range_m) continue;
      const Eigen::Vector3d p = R * intrinsics.Backproject(u, v, z) + t;
      const double height = p.z() + config.base_height_above_floor_m;
      if (height < config.min_height_m || height > config.max_height_m) continue;
      if (exclude_self && std::abs(p.x() - config.footprint_center_m.x()) <= config.footprint_half_extents_m.x() &&
          std::abs(p.y() - config.footprint_center_m.y()) <= config.footprint_half_extents_m.y()) {
        continue;
      }
      ++out.pixels_used;
      Cell& c = cells[{static_cast<int>(std::floor(p.x() / config.cell_m)),
                       static_cast<int>(std::floor(p.y() / config.cell_m))}];
      ++c.count;
      c.sum += p.head<2>();
    }
  }
  for (const auto& [key, c] : cells) {
    if (c.count >= config.min_points_per_cell) out.points_base.push_back(c.sum / c.count);
  }
  return out;
}

std::vector<Eigen::Vector2d> ObstaclePointsFromScan(const LaserScan& scan, const common::PlanarPose& X_base_scanner,
                                                    double max_range_m) {
  if (!(max_range_m > 0.0)) throw std::invalid_argument("ObstaclePointsFromScan: max_range_m must be > 0");
  const double limit = std::min(scan.range_max, max_range_m);
  const double c = std::cos(X_base_scanner.yaw), s = std::sin(X_base_scanner.yaw);
  std::vector<Eigen::Vector2d> points;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > limit) continue;
    const double b = scan.Bearing(static_cast<int>(i));
    const double x = r * std::cos(b), y = r * std::sin(b);
    points.emplace_back(X_base_scanner.x + c * x - s * y, X_base_scanner.y + s * x + c * y);
  }
  return points;
}

}  // namespace perception
