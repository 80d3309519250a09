// Obstacle points for the AIMM's local planner from the torso D435's depth (paper 002, Sec. 2.1.1: the navigation
// avoids obstacles seen by the lasers and the 3D camera that are absent from the recorded map). Like costmap_2d's
// obstacle layer fed by a depth camera: each valid depth pixel (on a stride) is lifted into the base frame, kept when
// it stands between a floor margin and the robot's height, and dropped onto the floor plane; a 2D grid then keeps the
// cells that enough pixels fell into, so that isolated stereo speckles and the floor's noise do not become obstacles.
// What comes out is base-frame points for control::FilterMappedObstacles and control::PathFollower. The safety lasers'
// scans give the same kind of points (ObstaclePointsFromScan): the 2D costmap's own obstacle source, which sees what
// crosses the scan plane all round, close to the base, where the camera's view of the floor does not reach.
#pragma once

#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "common/planar_pose.h"
#include "perception/laser_scan.h"
#include "perception/types.h"

namespace perception {

struct DepthObstacleConfig {
  int stride_px = 2;               // every stride-th pixel in u and v
  double min_range_m = 0.3;        // along the optical axis: the sensor's near limit
  double max_range_m = 4.0;        // beyond this a D435's error (z^2) is larger than an obstacle's margin
  // Height above the floor (the base frame's z plus base_height_above_floor_m): below min_height the floor and its
  // noise; above max_height what the robot passes under (it must exceed the robot's height for safety).
  double min_height_m = 0.06;
  double max_height_m = 2.0;
  double base_height_above_floor_m = 0.0;  // the floor is at z = -this in the base frame
  double cell_m = 0.05;            // the grid the points are dropped onto (the costmap's resolution)
  int min_points_per_cell = 3;     // fewer pixels in a cell: noise, not an obstacle
  // The robot's own footprint in the base frame (an axis-aligned box, centre and half extents): points inside it
  // are the robot seen by its own camera (a bumper, an arm), never an obstacle. Zero extents: no exclusion.
  Eigen::Vector2d footprint_center_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d footprint_half_extents_m = Eigen::Vector2d::Zero();

  // Throws std::invalid_argument naming the first bad field.
  void Validate() const;
};

struct DepthObstacleResult {
  std::vector<Eigen::Vector2d> points_base;  // one per kept cell: the mean of its pixels' floor projections
  int pixels_used = 0;                       // valid pixels inside the range and height band
};

// depth: CV_32FC1 metres along the optical axis, 0 or NaN = invalid; intrinsics of that image; X_base_camera: the
// optical frame (OpenCV: z forward, y down) in the base frame (z up). Deterministic (points ordered by cell).
// Throws std::invalid_argument on a depth image that is not CV_32FC1 or does not match the intrinsics' size, or an
// invalid config.
DepthObstacleResult ObstaclePointsFromDepth(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                            const Eigen::Isometry3d& X_base_camera, const DepthObstacleConfig& config);

// The returns of `scan` (finite, within [range_min, min(range_max, max_range_m)]) as points in the base frame of a
// scanner mounted at X_base_scanner. Throws std::invalid_argument on a non-positive max_range_m.
std::vector<Eigen::Vector2d> ObstaclePointsFromScan(const LaserScan& scan, const common::PlanarPose& X_base_scanner,
                                                    double max_range_m);

}  // namespace perception
