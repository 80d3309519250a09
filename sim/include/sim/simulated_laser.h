// A planar safety laser scanner (Sick S300 on the AIMM, paper 002 Sec. 2.1) as ray casts against the scene: one
// mj_ray per beam in the scan plane of a site, the robot's own geoms (and any others named) passed through, a range
// limit and Gaussian range noise drawn from a seeded generator. The scan is a perception::LaserScan in the scanner's
// frame (the site's x = bearing 0, z up), exactly what the localiser would get from the real scanner's driver.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "perception/laser_scan.h"
#include "sim/world.h"

namespace sim {

struct LaserConfig {
  // Sick S300: 270 deg field of view, 0.5 deg resolution, 30 m measurement range; +-30 mm typical systematic error.
  double fov_rad = 270.0 * 3.14159265358979323846 / 180.0;
  double resolution_rad = 0.5 * 3.14159265358979323846 / 180.0;
  double range_min_m = 0.05;
  double range_max_m = 30.0;
  double range_sigma_m = 0.01;
};

// Distance along a unit direction to the first geom that is not ignored (ignored[geom] true: the ray passes through
// it), or +infinity when none lies within range_max. Like every mj_ray, it sees neither sites nor geoms whose rgba
// alpha is 0.
double FirstHitIgnoring(const World& world, const Eigen::Vector3d& from, const Eigen::Vector3d& dir,
                        const std::vector<bool>& ignored, double range_max);

class SimulatedLaser {
 public:
  // `site` names the scanner's mount (e.g. "aimm/laser_front"); `ignored_geoms` are geoms the beams pass through
  // (the robot's own body, say). Throws SceneError when the site is absent.
  SimulatedLaser(const World& world, const std::string& site, const std::vector<int>& ignored_geoms, LaserConfig config = {});

  // One scan at the world's current state; `rng` draws the range noise (none when range_sigma_m is 0).
  perception::LaserScan Scan(const World& world, std::mt19937_64* rng) const;
  // The scanner's pose in the world (ground truth: its site's pose).
  Eigen::Isometry3d Pose(const World& world) const { return world.SitePose(site_); }
  const LaserConfig& config() const { return config_; }
  int beam_count() const { return beams_; }

 private:
  int site_ = -1;
  int beams_ = 0;
  LaserConfig config_;
  std::vector<bool> ignored_;  // by geom id
};

}  // namespace sim
