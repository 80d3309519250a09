#include "sim/simulated_laser.h"

#include <cmath>
#include <limits>

namespace sim {

SimulatedLaser::SimulatedLaser(const World& world, const std::string& site, const std::vector<int>& ignored_geoms,
                               LaserConfig config)
    : config_(config) {
  site_ = world.FindSite(site);
  if (site_ < 0) throw SceneError(world.label(), "laser", "no site named '" + site + "'");
  if (!(config_.resolution_rad > 0.0) || !(config_.fov_rad > 0.0) || !(config_.range_max_m > config_.range_min_m)) {
    throw SceneError(world.label(), "laser", "field of view, resolution and range must be positive");
  }
  beams_ = static_cast<int>(std::floor(config_.fov_rad / config_.resolution_rad + 1e-9)) + 1;
  ignored_.assign(world.model()->ngeom, false);
  for (int g : ignored_geoms) {
    if (g >= 0 && g < world.model()->ngeom) ignored_[g] = true;
  }
}

double FirstHitIgnoring(const World& world, const Eigen::Vector3d& from, const Eigen::Vector3d& dir,
                        const std::vector<bool>& ignored, double range_max) {
  // mj_ray excludes at most one body; the robot has many, so step past ignored hits and cast again.
  double travelled = 0.0;
  Eigen::Vector3d p = from;
  for (int hops = 0; hops < 16; ++hops) {
    mjtNum pnt[3] = {p.x(), p.y(), p.z()};
    mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
    int geom = -1;
    const mjtNum d = mj_ray(world.model(), world.data(), pnt, vec, nullptr, 1, -1, &geom);
    if (geom < 0 || d < 0) return std::numeric_limits<double>::infinity();
    travelled += d;
    if (travelled > range_max) return std::numeric_limits<double>::infinity();
    if (geom >= static_cast<int>(ignored.size()) || !ignored[geom]) return travelled;
    constexpr double kStep = 1e-4;  // past the ignored surface
    travelled += kStep;
    p = from + travelled * dir;
  }
  return std::numeric_limits<double>::infinity();
}

perception::LaserScan SimulatedLaser::Scan(const World& world, std::mt19937_64* rng) const {
  perception::LaserScan scan;
  scan.angle_min = -0.5 * config_.resolution_rad * (beams_ - 1);
  scan.angle_increment = config_.resolution_rad;
  scan.range_min = config_.range_min_m;
  scan.range_max = config_.range_max_m;
  scan.stamp_s = world.time();
  scan.ranges.resize(beams_);
  const Eigen::Isometry3d X_world_laser = world.SitePose(site_);
  const Eigen::Vector3d origin = X_world_laser.translation();
  std::normal_distribution<double> noise(0.0, config_.range_sigma_m);
  for (int i = 0; i < beams_; ++i) {
    const double bearing = scan.Bearing(i);
    const Eigen::Vector3d dir = X_world_laser.linear() * Eigen::Vector3d(std::cos(bearing), std::sin(bearing), 0.0);
    double r = FirstHitIgnoring(world, origin, dir, ignored_, config_.range_max_m);
    if (std::isfinite(r) && config_.range_sigma_m > 0.0 && rng) r += noise(*rng);
    if (std::isfinite(r) && r < config_.range_min_m) r = std::numeric_limits<double>::infinity();
    scan.ranges[i] = r;
  }
  return scan;
}

}  // namespace sim
