#include "perception/laser_localization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace perception {
namespace {

using common::AngleDiff;
using common::OccupancyGrid;
using common::PlanarPose;

// A 12 x 8 m workshop at 5 cm: four rooms joined by doors, racks, a pillar, tables: no symmetry.
OccupancyGrid Workshop() {
  OccupancyGrid m;
  m.resolution = 0.05;
  m.width = 240;
  m.height = 160;
  m.cells.assign(m.width * m.height, OccupancyGrid::kFree);
  auto box = [&](double x0, double y0, double x1, double y1) {
    for (int iy = m.CellY(y0); iy <= m.CellY(y1 - 1e-9); ++iy) {
      for (int ix = m.CellX(x0); ix <= m.CellX(x1 - 1e-9); ++ix) {
        if (m.Contains(ix, iy)) m.At(ix, iy) = OccupancyGrid::kOccupied;
      }
    }
  };
  box(0, 0, 12, 0.1), box(0, 7.9, 12, 8), box(0, 0, 0.1, 8), box(11.9, 0, 12, 8);  // outer walls
  box(6.0, 0, 6.1, 3.5), box(6.0, 4.7, 6.1, 8);                                      // wall with a door
  box(0, 4.0, 2.0, 4.1), box(3.0, 4.0, 6.0, 4.1);                                    // wall with a door
  box(8.5, 6.0, 10.5, 6.6), box(1.0, 6.0, 1.8, 7.0), box(9.0, 2.5, 9.4, 2.9);        // rack, table, pillar
  box(3.5, 1.0, 4.5, 1.4), box(10.8, 0.1, 11.9, 1.5), box(7.0, 6.8, 7.4, 7.9);       // box, cabinet, shelf
  // Unknown space behind the cabinet, as a recorded map has.
  for (int iy = m.CellY(0.1); iy < m.CellY(1.5); ++iy) m.At(m.CellX(11.85), iy) = OccupancyGrid::kUnknown;
  return m;
}

// A Sick S300-like scan from the true base pose: 270 deg at 1 deg, 0..30 m, Gaussian range noise.
LaserScan CastScan(const OccupancyGrid& m, const PlanarPose& base, const PlanarPose& mount, std::mt19937& rng,
                   double noise_m = 0.02) {
  LaserScan s;
  s.angle_min = -0.75 * M_PI;
  s.angle_increment = M_PI / 180.0;
  s.range_min = 0.05;
  s.range_max = 30.0;
  const PlanarPose scanner = ComposePlanar(base, mount);
  std::normal_distribution<double> noise(0.0, noise_m);
  for (int i = 0; i <= 270; ++i) {
    const double a = scanner.yaw + s.Bearing(i);
    double r = std::numeric_limits<double>::infinity();
    for (double d = 0.0; d < s.range_max; d += 0.02) {
      const int ix = m.CellX(scanner.x + d * std::cos(a)), iy = m.CellY(scanner.y + d * std::sin(a));
      if (!m.Contains(ix, iy)) break;
      if (m.At(ix, iy) == OccupancyGrid::kOccupied) {
        r = d + noise(rng);
        break;
      }
    }
    s.ranges.push_back(r);
  }
  return s;
}

// The two S300s at diagonal corners of the 1.2 x 0.8 m base, turned outwards.
const PlanarPose kFrontMount{0.55, 0.35, M_PI / 4};
const PlanarPose kRearMount{-0.55, -0.35, -3 * M_PI / 4};

// True poses along a tour of the rooms: turn on the spot toward each waypoint, drive in 5 cm steps; one leg
// strafes sideways, as the swerve base can.
std::vector<PlanarPose> Tour() {
  const std::vector<std::array<double, 3>> legs = {  // x, y, strafe?
      {4.5, 2.5, 0}, {2.5, 2.7, 0}, {2.5, 5.5, 0}, {4.8, 5.8, 0}, {4.8, 4.3, 1}, {7.5, 4.1, 0},
      {9.5, 4.8, 0}, {10.3, 2.2, 0}, {8.0, 1.2, 0}, {7.2, 3.0, 0}};
  std::vector<PlanarPose> poses = {{1.5, 1.5, 0.3}};
  for (const auto& leg : legs) {
    PlanarPose p = poses.back();
    const double heading = std::atan2(leg[1] - p.y, leg[0] - p.x);
    if (leg[2] == 0) {
      while (std::abs(AngleDiff(heading, p.yaw)) > 1e-9) {
        const double d = AngleDiff(heading, p.yaw);
        p.yaw = common::WrapAngle(p.yaw + std::copysign(std::min(std::abs(d), 0.1), d));
        poses.push_back(p);
      }
    }
    const double dist = std::hypot(leg[0] - p.x, leg[1] - p.y);
    const int steps = static_cast<int>(std::ceil(dist / 0.05));
    const PlanarPose start = p;
    for (int k = 1; k <= steps; ++k) {
      p.x = start.x + (leg[0] - start.x) * k / steps;
      p.y = start.y + (leg[1] - start.y) * k / steps;
      poses.push_back(p);
    }
  }
  return poses;
}

// Wheel odometry with a 3 % scale error, a yaw drift of 0.015 rad (0.9 deg) per metre and some noise. (With twice
// that drift amcl's flat cube-sum likelihood lags the bias by up to 3.3 deg with the defaults: measured.)
PlanarPose NoisyIncrement(const PlanarPose& before, const PlanarPose& now, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const PlanarPose d = RelativePlanar(before, now);
  const double len = std::hypot(d.x, d.y);
  return {1.03 * d.x + 0.003 * n(rng), 1.03 * d.y + 0.003 * n(rng), d.yaw + 0.015 * len + 0.003 * n(rng)};
}

struct RunResult {
  double max_err_m = 0.0, max_err_rad = 0.0;  // over the updates after the first `settle`
  double final_err_m = 0.0, final_err_rad = 0.0;
  double odometry_drift_m = 0.0;  // largest distance of the raw odometry from the truth along the tour
  int updates = 0;
  int first_good_update = -1;  // first update from which every later one is within 0.1 m / 3 deg
  LocalizationEstimate last;
};

// A scanner as it sits on the robot, and where the localiser is told it sits.
struct Scanner {
  PlanarPose true_mount, stated_mount;
};
const std::vector<Scanner> kBothScanners = {{kFrontMount, kFrontMount}, {kRearMount, kRearMount}};

RunResult Drive(LaserLocalizer& loc, int settle, uint64_t seed, const std::vector<Scanner>& scanners = kBothScanners) {
  const OccupancyGrid map = Workshop();
  const std::vector<PlanarPose> tour = Tour();
  std::mt19937 rng(seed);
  RunResult r;
  PlanarPose odom = tour[0];
  for (size_t k = 1; k < tour.size(); ++k) {
    const PlanarPose u = NoisyIncrement(tour[k - 1], tour[k], rng);
    odom = ComposePlanar(odom, u);
    r.odometry_drift_m = std::max(r.odometry_drift_m, std::hypot(odom.x - tour[k].x, odom.y - tour[k].y));
    loc.Predict(u);
    std::vector<LaserScan> scans;
    for (const Scanner& s : scanners) scans.push_back(CastScan(map, tour[k], s.true_mount, rng));
    std::vector<MountedScan> mounted;
    for (size_t i = 0; i < scans.size(); ++i) mounted.push_back({&scans[i], scanners[i].stated_mount});
    if (!loc.Correct(mounted)) continue;
    const LocalizationEstimate e = loc.Estimate();
    const double err_m = std::hypot(e.pose.x - tour[k].x, e.pose.y - tour[k].y);
    const double err_rad = std::abs(AngleDiff(e.pose.yaw, tour[k].yaw));
    const bool good = err_m < 0.1 && err_rad < 3.0 * M_PI / 180.0;
    if (!good) r.first_good_update = -1;
    if (good && r.first_good_update < 0) r.first_good_update = r.updates;
    if (r.updates >= settle) {
      r.max_err_m = std::max(r.max_err_m, err_m);
      r.max_err_rad = std::max(r.max_err_rad, err_rad);
    }
    r.final_err_m = err_m, r.final_err_rad = err_rad, r.last = e;
    ++r.updates;
  }
  return r;
}

TEST(LaserLocalization, TracksThePoseWhileOdometryDrifts) {
  LaserLocalizationConfig c;
  c.num_particles = 1000;
  LaserLocalizer loc(Workshop(), c);
  loc.InitializeGaussian({1.5, 1.5, 0.3}, {0.1, 0.1, 0.05});
  const RunResult r = Drive(loc, 0, 1);
  std::printf("tracking: %d updates, max error %.3f m %.2f deg, odometry drift %.2f m, final cluster weight %.2f\n",
              r.updates, r.max_err_m, r.max_err_rad * 180 / M_PI, r.odometry_drift_m, r.last.cluster_weight);
  EXPECT_GT(r.updates, 50);
  EXPECT_LT(r.max_err_m, 0.1);
  EXPECT_LT(r.max_err_rad, 3.0 * M_PI / 180.0);
  EXPECT_GT(r.odometry_drift_m, 0.4);  // the raw odometry is lost on the way
  EXPECT_GT(r.odometry_drift_m, 4.0 * r.max_err_m);
  EXPECT_GT(r.last.cluster_weight, 0.9);
  EXPECT_LT(std::sqrt(r.last.covariance(0, 0)), 0.1);
}

TEST(LaserLocalization, GlobalLocalisationConverges) {
  LaserLocalizationConfig c;
  c.num_particles = 6000;
  c.seed = 3;
  LaserLocalizer loc(Workshop(), c);
  loc.InitializeGlobal();
  EXPECT_GT(std::sqrt(loc.Estimate().covariance(0, 0)), 1.0);  // spread over the whole map
  const RunResult r = Drive(loc, 0, 2);
  std::printf("global: converged (0.1 m, 3 deg from then on) at update %d of %d, final error %.3f m %.2f deg, "
              "cluster weight %.2f\n",
              r.first_good_update, r.updates, r.final_err_m, r.final_err_rad * 180 / M_PI, r.last.cluster_weight);
  ASSERT_GE(r.first_good_update, 0);
  EXPECT_LT(r.first_good_update, r.updates / 2);
  EXPECT_GT(r.last.cluster_weight, 0.8);
}

TEST(LaserLocalization, DeterministicForASeed) {
  LaserLocalizationConfig c;
  c.num_particles = 300;
  auto run = [&] {
    LaserLocalizer loc(Workshop(), c);
    loc.InitializeGaussian({1.5, 1.5, 0.3}, {0.1, 0.1, 0.05});
    return Drive(loc, 0, 5).last.pose;
  };
  const PlanarPose a = run(), b = run();
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.yaw, b.yaw);
}

TEST(LaserLocalization, SkipsUpdatesWithoutMotion) {
  const OccupancyGrid map = Workshop();
  LaserLocalizationConfig c;
  c.num_particles = 500;
  LaserLocalizer loc(map, c);
  const PlanarPose truth{4.0, 2.0, 0.5};
  loc.InitializeGaussian(truth, {0.05, 0.05, 0.02});
  std::mt19937 rng(4);
  const LaserScan scan = CastScan(map, truth, kFrontMount, rng);
  EXPECT_TRUE(loc.Correct(scan, kFrontMount));   // the first always updates
  EXPECT_FALSE(loc.Correct(scan, kFrontMount));  // standing still: no new information
  loc.Predict({0.25, 0.0, 0.0});
  EXPECT_TRUE(loc.Correct(CastScan(map, ComposePlanar(truth, {0.25, 0.0, 0.0}), kFrontMount, rng), kFrontMount));
}

TEST(LaserLocalization, UsesTheScannerMount) {
  // The rear scanner alone, once with its mount and once told it sits at the base origin facing forward.
  LaserLocalizationConfig c;
  c.num_particles = 500;
  LaserLocalizer right(Workshop(), c), wrong(Workshop(), c);
  right.InitializeGaussian({1.5, 1.5, 0.3}, {0.1, 0.1, 0.05});
  wrong.InitializeGaussian({1.5, 1.5, 0.3}, {0.1, 0.1, 0.05});
  const RunResult r = Drive(right, 0, 6, {{kRearMount, kRearMount}});
  const RunResult w = Drive(wrong, 0, 6, {{kRearMount, PlanarPose{}}});
  std::printf("rear scanner only: final error %.3f m with its mount, %.3f m without\n", r.final_err_m, w.final_err_m);
  EXPECT_LT(r.final_err_m, 0.1);
  EXPECT_GT(w.final_err_m, 0.5);
}

TEST(LaserLocalization, LikelihoodFieldIsTheDistanceToTheNearestWall) {
  LaserLocalizer loc(Workshop(), {});
  const OccupancyGrid m = Workshop();
  // Cell centre at (3.025, 2.025): nearest obstacle the box (3.5, 1.0)-(4.5, 1.4), its corner cell centre at
  // (3.525, 1.375): 0.5 along x and 0.65 along y.
  EXPECT_NEAR(loc.DistanceToObstacle(m.CellX(3.03), m.CellY(2.03)), std::hypot(0.5, 0.65), 0.01);
  EXPECT_EQ(loc.DistanceToObstacle(m.CellX(0.05), m.CellY(3.0)), 0.0);           // a wall cell
  EXPECT_EQ(loc.DistanceToObstacle(-5, 10), loc.config().max_occ_dist_m);          // off the map
}

TEST(LaserLocalization, RejectsBadConfigMapAndScan) {
  LaserLocalizationConfig c;
  c.sigma_hit_m = 0.0;
  try {
    LaserLocalizer(Workshop(), c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sigma_hit_m"), std::string::npos) << e.what();
  }
  c = {};
  c.recovery_alpha_slow = 0.2;  // must be slower than alpha_fast
  EXPECT_THROW(LaserLocalizer(Workshop(), c), std::invalid_argument);
  OccupancyGrid bad = Workshop();
  bad.cells.pop_back();
  EXPECT_THROW(LaserLocalizer(bad, {}), std::invalid_argument);
  LaserLocalizer loc(Workshop(), {});
  EXPECT_THROW(loc.Correct(LaserScan{}, kFrontMount), std::invalid_argument);
  EXPECT_THROW(loc.Correct({MountedScan{}}), std::invalid_argument);
}

TEST(LaserLocalization, PlanarPoseAlgebra) {
  const PlanarPose a{1.0, 2.0, 0.7}, b{0.3, -0.4, 2.9};
  const PlanarPose ab = ComposePlanar(a, b);
  const PlanarPose back = RelativePlanar(a, ab);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(AngleDiff(back.yaw, b.yaw), 0.0, 1e-12);
  EXPECT_GT(ab.yaw, -M_PI);
  EXPECT_LE(ab.yaw, M_PI);
}

}  // namespace
}  // namespace perception
