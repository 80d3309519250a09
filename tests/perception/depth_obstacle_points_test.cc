#include "perception/depth_obstacle_points.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

namespace perception {
namespace {

// The AIMM's torso D435 as the model mounts it: on the column at (0.495, 0, 0.90) above the floor, 30 deg below the
// horizon, image right = -y of the base. The base frame's origin is on the floor here.
CameraIntrinsics D435() { return {320, 240, 307.8, 307.8, 159.5, 119.5}; }

Eigen::Isometry3d TorsoMount() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double p = 30.0 * M_PI / 180.0;
  // Optical axes in the base frame: x_opt = -y_base; z_opt = forward and down; y_opt = z_opt x x_opt.
  const Eigen::Vector3d z(std::cos(p), 0.0, -std::sin(p));
  const Eigen::Vector3d x(0.0, -1.0, 0.0);
  X.linear().col(0) = x;
  X.linear().col(2) = z;
  X.linear().col(1) = z.cross(x);
  X.translation() = Eigen::Vector3d(0.495, 0.0, 0.9);
  return X;
}

struct Box {
  Eigen::Vector3d lo, hi;  // base frame
};

// Ray casts the floor (z = 0) and boxes; depth along the optical axis, 0 where the ray leaves the scene.
cv::Mat Render(const std::vector<Box>& boxes, double noise_sigma_m = 0.0, uint64_t seed = 1) {
  const CameraIntrinsics K = D435();
  const Eigen::Isometry3d X = TorsoMount();
  cv::Mat depth(K.height, K.width, CV_32FC1, cv::Scalar(0.0f));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_sigma_m);
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d d_cam = K.Backproject(u, v, 1.0);  // z = 1: t along the ray is the optical depth
      const Eigen::Vector3d d = X.linear() * d_cam, o = X.translation();
      double best = std::numeric_limits<double>::infinity();
      if (d.z() < 0.0) best = -o.z() / d.z();
      for (const Box& b : boxes) {
        double t0 = 0.0, t1 = best;
        bool hit = true;
        for (int a = 0; a < 3 && hit; ++a) {
          if (std::abs(d[a]) < 1e-12) {
            hit = o[a] >= b.lo[a] && o[a] <= b.hi[a];
            continue;
          }
          double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
          hit = t0 <= t1;
        }
        if (hit && t0 < best) best = t0;
      }
      if (std::isfinite(best)) depth.at<float>(v, u) = static_cast<float>(best + (noise_sigma_m > 0 ? noise(rng) : 0.0));
    }
  }
  return depth;
}

DepthObstacleConfig Config() {
  DepthObstacleConfig c;
  c.stride_px = 1;
  c.footprint_center_m = Eigen::Vector2d(0.0, 0.0);
  c.footprint_half_extents_m = Eigen::Vector2d(0.62, 0.42);
  return c;
}

TEST(DepthObstaclePoints, TheFloorAloneIsNoObstacleEvenWithStereoNoise) {
  const auto r = ObstaclePointsFromDepth(Render({}, 0.01), D435(), TorsoMount(), Config());
  EXPECT_TRUE(r.points_base.empty()) << r.points_base.size() << " points, first at " << r.points_base[0].transpose();
}

TEST(DepthObstaclePoints, ACartonAheadLandsOnItsFootprint) {
  // A 0.4 x 0.4 x 0.8 m carton 2 m ahead, a little to the left.
  const Box carton{{2.0, 0.1, 0.0}, {2.4, 0.5, 0.8}};
  const auto r = ObstaclePointsFromDepth(Render({carton}, 0.005), D435(), TorsoMount(), Config());
  ASSERT_GE(r.points_base.size(), 6u);
  double min_x = 1e9;
  for (const auto& p : r.points_base) {
    // The camera sees the front face (and a sliver of the top): every point within a cell of the footprint.
    EXPECT_GE(p.x(), 2.0 - 0.05);
    EXPECT_LE(p.x(), 2.4 + 0.05);
    EXPECT_GE(p.y(), 0.1 - 0.05);
    EXPECT_LE(p.y(), 0.5 + 0.05);
    min_x = std::min(min_x, p.x());
  }
  EXPECT_NEAR(min_x, 2.0, 0.05);  // the face toward the robot is where the robot must stop
}

TEST(DepthObstaclePoints, ALowPalletBelowTheLaserPlaneIsSeenAndAnOverheadBeamIsNot) {
  const Box pallet{{1.8, -0.6, 0.0}, {2.6, 0.6, 0.144}};   // under the S300s' plane at 0.20 m
  const Box beam{{2.8, -1.0, 2.2}, {3.0, 1.0, 2.4}};       // above the robot: passable
  const auto r = ObstaclePointsFromDepth(Render({pallet, beam}), D435(), TorsoMount(), Config());
  ASSERT_FALSE(r.points_base.empty());
  for (const auto& p : r.points_base) {
    EXPECT_LE(p.x(), 2.65);  // nothing from the beam
    EXPECT_GE(p.x(), 1.75);
  }
}

TEST(DepthObstaclePoints, TheRobotsOwnBodyInViewIsExcluded) {
  // Something inside the footprint box (a fork, a load reaching out in front) is the robot, not an obstacle.
  const Box own{{0.9, -0.3, 0.0}, {1.0, 0.3, 0.6}};
  DepthObstacleConfig c = Config();
  c.footprint_half_extents_m = Eigen::Vector2d(1.05, 0.42);
  EXPECT_TRUE(ObstaclePointsFromDepth(Render({own}), D435(), TorsoMount(), c).points_base.empty());
  c.footprint_half_extents_m.setZero();  // no exclusion: it is seen
  EXPECT_FALSE(ObstaclePointsFromDepth(Render({own}), D435(), TorsoMount(), c).points_base.empty());
}

TEST(DepthObstaclePoints, IsolatedSpecklesBelowTheCellCountAreDropped) {
  cv::Mat depth = Render({});
  // Three single pixels reading 1 m where the floor is farther (stereo mismatches), far apart.
  for (const auto& [u, v] : std::vector<std::pair<int, int>>{{40, 60}, {160, 100}, {280, 150}}) depth.at<float>(v, u) = 1.0f;
  DepthObstacleConfig c = Config();
  EXPECT_TRUE(ObstaclePointsFromDepth(depth, D435(), TorsoMount(), c).points_base.empty());
  c.min_points_per_cell = 1;
  EXPECT_EQ(ObstaclePointsFromDepth(depth, D435(), TorsoMount(), c).points_base.size(), 3u);
}

TEST(DepthObstaclePoints, TheFloorHeightInTheBaseFrameIsHonoured) {
  // The same view of a 0.2 m crate, told with the base frame's origin 0.3 m above the floor (every z 0.3 lower in
  // that frame): only with the floor's height known is the crate's top above the floor margin.
  const Box crate{{2.0, -0.2, 0.0}, {2.4, 0.2, 0.2}};
  Eigen::Isometry3d X = TorsoMount();
  X.translation().z() -= 0.3;
  DepthObstacleConfig c = Config();
  EXPECT_TRUE(ObstaclePointsFromDepth(Render({crate}), D435(), X, c).points_base.empty());
  c.base_height_above_floor_m = 0.3;
  EXPECT_FALSE(ObstaclePointsFromDepth(Render({crate}), D435(), X, c).points_base.empty());
}

TEST(DepthObstaclePoints, RangeLimitAndStrideReduceTheWork) {
  const Box far{{5.0, -0.4, 0.0}, {5.4, 0.4, 1.0}};  // its visible part 4.2-4.4 m along the optical axis
  DepthObstacleConfig c = Config();
  EXPECT_TRUE(ObstaclePointsFromDepth(Render({far}), D435(), TorsoMount(), c).points_base.empty());  // beyond 4 m
  c.max_range_m = 8.0;
  const auto all = ObstaclePointsFromDepth(Render({far}), D435(), TorsoMount(), c);
  EXPECT_FALSE(all.points_base.empty());
  c.stride_px = 2;
  c.min_points_per_cell = 1;
  const auto strided = ObstaclePointsFromDepth(Render({far}), D435(), TorsoMount(), c);
  EXPECT_LT(strided.pixels_used, all.pixels_used / 3);
  EXPECT_FALSE(strided.points_base.empty());
}

TEST(DepthObstaclePoints, ScanReturnsBecomeBaseFramePointsWithinRange) {
  LaserScan scan;
  scan.angle_min = -M_PI / 2;
  scan.angle_increment = M_PI / 2;
  scan.range_min = 0.1;
  scan.range_max = 10.0;
  scan.ranges = {1.0, std::numeric_limits<double>::infinity(), 3.0};  // right, no return ahead, left at 3 m
  // A scanner at the base's front-left corner, turned +45 deg (the AIMM's laser_front).
  const common::PlanarPose mount{0.625, 0.425, M_PI / 4};
  const auto all = ObstaclePointsFromScan(scan, mount, 5.0);
  ASSERT_EQ(all.size(), 2u);
  const double h = std::sqrt(0.5);
  EXPECT_NEAR((all[0] - Eigen::Vector2d(0.625 + h, 0.425 - h)).norm(), 0.0, 1e-12);        // bearing -90 + 45
  EXPECT_NEAR((all[1] - Eigen::Vector2d(0.625 - 3 * h, 0.425 + 3 * h)).norm(), 0.0, 1e-12);  // bearing +90 + 45
  EXPECT_EQ(ObstaclePointsFromScan(scan, mount, 2.0).size(), 1u);  // the 3 m return is beyond the limit
  EXPECT_THROW(ObstaclePointsFromScan(scan, mount, 0.0), std::invalid_argument);
}

TEST(DepthObstaclePoints, BadInputThrows) {
  const cv::Mat depth = Render({});
  DepthObstacleConfig c = Config();
  c.max_height_m = c.min_height_m;
  EXPECT_THROW(ObstaclePointsFromDepth(depth, D435(), TorsoMount(), c), std::invalid_argument);
  c = Config();
  c.stride_px = 0;
  EXPECT_THROW(ObstaclePointsFromDepth(depth, D435(), TorsoMount(), c), std::invalid_argument);
  cv::Mat wrong;
  depth.convertTo(wrong, CV_64FC1);
  EXPECT_THROW(ObstaclePointsFromDepth(wrong, D435(), TorsoMount(), Config()), std::invalid_argument);
  CameraIntrinsics other = D435();
  other.width = 640;
  EXPECT_THROW(ObstaclePointsFromDepth(depth, other, TorsoMount(), Config()), std::invalid_argument);
}

}  // namespace
}  // namespace perception
