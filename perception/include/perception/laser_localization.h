// Particle-filter localisation of the planar base on the recorded map from its 2D laser scans and wheel odometry
// (paper 002, Sec. 2.1.1: Augmented Monte Carlo localisation [Thrun et al., Probabilistic Robotics, ch. 8] as the
// ROS amcl package runs it): omni odometry motion model, likelihood-field sensor model, low-variance resampling,
// random-particle injection from the short/long-term likelihood averages, estimate from the heaviest cluster.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/planar_pose.h"
#include "perception/laser_scan.h"

namespace perception {

// Parameters with amcl's names and, where it has them, its defaults. Validate throws std::invalid_argument
// naming the field.
struct LaserLocalizationConfig {
  int num_particles = 2000;  // >= 10; fixed (amcl adapts it by KLD sampling; not done here)
  // Omni motion model (amcl's odom_model_type "omni", right for the swerve base, which may strafe: the "diff"
  // model's rot1-trans-rot2 split puts a sideways step's noise into a 90 deg turn). Standard deviations of the
  // increment: rotation alpha1 * |rot| + alpha2 * |trans|, translation alpha3 * |trans| + alpha4 * |rot|,
  // strafe (perpendicular to the travel) alpha4 * |rot| + alpha5 * |trans|. All >= 0.
  double alpha1 = 0.2, alpha2 = 0.2, alpha3 = 0.2, alpha4 = 0.2, alpha5 = 0.2;
  // Likelihood field: p(beam) = z_hit * N(d; 0, sigma_hit) + z_rand / range_max, d the distance from the beam's end
  // to the nearest occupied cell (capped at max_occ_dist_m); a particle's likelihood is 1 + sum p^3 over the used
  // beams (amcl's ad-hoc combination: flatter than a product of independent beams, so it tolerates unmodelled
  // obstacles without collapsing the cloud). Beams at or beyond range_max carry no information and are skipped.
  double z_hit = 0.95;           // in [0, 1]
  double z_rand = 0.05;          // in [0, 1]; z_hit + z_rand > 0
  double sigma_hit_m = 0.2;      // > 0
  double max_occ_dist_m = 2.0;   // > 0: amcl's laser_likelihood_max_dist
  int max_beams = 60;            // >= 2: evenly subsampled beams per scan
  // Filter updates only after this much motion since the last (amcl's update_min_d, update_min_a): repeated
  // scans from one place are not independent and would make the cloud overconfident.
  double update_min_d_m = 0.2;     // >= 0
  double update_min_a_rad = 0.5236;  // >= 0 (pi / 6)
  int resample_interval = 2;     // >= 1: resample every n-th sensor update
  // Augmented MCL: averages of the mean particle likelihood; with probability max(0, 1 - w_fast / w_slow) a
  // resampled particle is replaced by a uniformly random free pose (0 < alpha_slow < alpha_fast; both 0: off).
  double recovery_alpha_slow = 0.001;
  double recovery_alpha_fast = 0.1;
  // Clustering for the estimate: particles in neighbouring cells of this size are one cluster (amcl's kd-tree
  // does the same on 0.5 m, 10 deg).
  double cluster_cell_m = 0.5;      // > 0
  double cluster_cell_rad = 0.1745;  // > 0
  uint64_t seed = 0;

  void Validate() const;
};

// A scan with where its scanner sits on the base: X_base_scanner as a planar pose (the scanner's 0 bearing along
// its x, mounted level; e.g. a Sick S300 at the front-left corner turned 45 deg outwards).
struct MountedScan {
  const LaserScan* scan = nullptr;
  common::PlanarPose X_base_scanner;
};

struct Particle {
  common::PlanarPose pose;  // base in the map frame
  double weight = 0.0;      // normalised over the cloud
};

struct LocalizationEstimate {
  common::PlanarPose pose;  // weighted mean of the heaviest cluster (circular mean for yaw)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // (x, y, yaw) of that cluster, m^2, m rad, rad^2
  double cluster_weight = 0.0;  // share of the total weight in it: near 1 when localised
  int num_clusters = 0;
};

// The composition a * b of planar poses (b expressed in a's frame), and the increment of `now` relative to
// `before`: before^-1 * now, what Predict takes from two odometry readings.
common::PlanarPose ComposePlanar(const common::PlanarPose& a, const common::PlanarPose& b);
common::PlanarPose RelativePlanar(const common::PlanarPose& before, const common::PlanarPose& now);

class LaserLocalizer {
 public:
  // Precomputes the likelihood field (the map's distance transform) and the list of free cells. Throws
  // std::invalid_argument from Validate, or for a map that is empty, inconsistent (cells != width * height),
  // has a non-positive resolution, or no free cell.
  LaserLocalizer(common::OccupancyGrid map, LaserLocalizationConfig config = {});

  // A Gaussian cloud around a known pose (as amcl's initial pose); stddev (x m, y m, yaw rad) >= 0.
  void InitializeGaussian(const common::PlanarPose& mean, const Eigen::Vector3d& stddev);
  // Global localisation: poses uniform over the free cells, yaw uniform.
  void InitializeGlobal();

  // Motion update with the odometry increment since the last call, in the base frame of the previous reading
  // (RelativePlanar(odom_before, odom_now)). Every particle moves by a sample of the motion model.
  void Predict(const common::PlanarPose& odometry_increment);

  // Sensor update with one or more scans taken at the current pose. Skipped (returns false) until the motion
  // since the last update exceeds update_min_d_m or update_min_a_rad (the first call always updates). Throws
  // std::invalid_argument on a null scan, no beams, or non-positive range_max or angle_increment.
  bool Correct(const std::vector<MountedScan>& scans);
  bool Correct(const LaserScan& scan, const common::PlanarPose& X_base_scanner) {
    return Correct({MountedScan{&scan, X_base_scanner}});
  }

  LocalizationEstimate Estimate() const;
  const std::vector<Particle>& particles() const { return particles_; }
  const LaserLocalizationConfig& config() const { return config_; }
  // Distance (m) from the centre of map cell (ix, iy) to the nearest occupied cell, capped at max_occ_dist_m.
  double DistanceToObstacle(int ix, int iy) const;

 private:
  common::PlanarPose RandomFreePose();
  void Resample();

  common::OccupancyGrid map_;
  LaserLocalizationConfig config_;
  std::mt19937 rng_;
  std::vector<float> distance_m_;  // per cell, capped
  std::vector<int> free_cells_;
  std::vector<Particle> particles_;
  double w_slow_ = 0.0, w_fast_ = 0.0;
  double moved_d_ = 0.0, moved_a_ = 0.0;
  bool updated_once_ = false;
  int updates_since_resample_ = 0;
};

}  // namespace perception
