// The simulated odometry sensors (sim/simulated_tracking_odometry.h): T265-like tracking odometry reproduces the
// truth without drift, and each drift term does what its name says on straight paths; wheel encoders quantise
// to within one tick and feed control::DifferentialDriveOdometry.
#include "sim/simulated_tracking_odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "control/differential_drive_kinematics.h"

namespace sim {
namespace {

TrackingOdometryConfig NoDrift() {
  TrackingOdometryConfig c;
  c.scale_error = 0.0;
  c.heading_bias_rad_per_m = 0.0;
  c.heading_random_walk_rad_per_sqrt_m = 0.0;
  c.position_random_walk_m_per_sqrt_m = 0.0;
  c.position_noise_m = 0.0;
  c.heading_noise_rad = 0.0;
  return c;
}

// Pose b expressed in the frame of pose a (a^-1 * b).
common::PlanarPose Relative(const common::PlanarPose& a, const common::PlanarPose& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {c * (b.x - a.x) + s * (b.y - a.y), -s * (b.x - a.x) + c * (b.y - a.y), common::AngleDiff(b.yaw, a.yaw)};
}

// A straight path of `length` m from `start` along its heading, in steps of `step` m; returns the last reading.
common::PlanarPose DriveStraight(SimulatedTrackingOdometry& odo, const common::PlanarPose& start, double length,
                                 double step) {
  common::PlanarPose reading = odo.Update(start);
  const int n = static_cast<int>(std::lround(length / step));
  for (int i = 1; i <= n; ++i) {
    const double s = length * i / n;
    reading = odo.Update({start.x + s * std::cos(start.yaw), start.y + s * std::sin(start.yaw), start.yaw});
  }
  return reading;
}

TEST(SimulatedTrackingOdometry, WithoutDriftReadsTheTruthInTheStartFrame) {
  SimulatedTrackingOdometry odo(NoDrift());
  const common::PlanarPose start{1.5, -2.0, 2.8};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  common::PlanarPose truth = start;
  const common::PlanarPose first = odo.Update(truth);
  EXPECT_EQ(first.x, 0.0);
  EXPECT_EQ(first.y, 0.0);
  EXPECT_EQ(first.yaw, 0.0);
  for (int i = 0; i < 3000; ++i) {  // a wandering path, forwards, backwards and sideways, across the +-pi seam
    const double v = 0.02 * uni(rng), w = 0.05 * uni(rng), lateral = 0.005 * uni(rng);
    truth = {truth.x + v * std::cos(truth.yaw) - lateral * std::sin(truth.yaw),
             truth.y + v * std::sin(truth.yaw) + lateral * std::cos(truth.yaw), common::WrapAngle(truth.yaw + w)};
    const common::PlanarPose reading = odo.Update(truth);
    const common::PlanarPose expected = Relative(start, truth);
    ASSERT_NEAR(reading.x, expected.x, 1e-9) << "step " << i;
    ASSERT_NEAR(reading.y, expected.y, 1e-9) << "step " << i;
    ASSERT_NEAR(common::AngleDiff(reading.yaw, expected.yaw), 0.0, 1e-9) << "step " << i;
  }
  EXPECT_GT(odo.true_distance_m(), 10.0);
}

TEST(SimulatedTrackingOdometry, ScaleErrorLengthensAStraightPathByItsFraction) {
  TrackingOdometryConfig c = NoDrift();
  c.scale_error = 0.02;
  SimulatedTrackingOdometry odo(c);
  const common::PlanarPose end = DriveStraight(odo, {1.0, 2.0, 0.7}, 10.0, 0.01);
  EXPECT_NEAR(std::hypot(end.x, end.y), 10.2, 1e-9);
  EXPECT_NEAR(end.x, 10.2, 1e-9);  // still straight ahead in the odometry frame
  EXPECT_NEAR(end.y, 0.0, 1e-9);
  EXPECT_NEAR(odo.true_distance_m(), 10.0, 1e-9);
}

TEST(SimulatedTrackingOdometry, HeadingBiasBendsAStraightPathIntoAnArc) {
  // A heading error growing by b per metre turns a straight path into an arc of curvature b:
  // after L metres, yaw b L, position (sin(b L) / b, (1 - cos(b L)) / b).
  for (double b : {0.01, -0.02}) {
    SCOPED_TRACE("bias " + std::to_string(b));
    for (double step : {0.01, 0.1}) {  // the same arc whatever the update rate
      TrackingOdometryConfig c = NoDrift();
      c.heading_bias_rad_per_m = b;
      SimulatedTrackingOdometry odo(c);
      const common::PlanarPose end = DriveStraight(odo, {-3.0, 0.5, -1.2}, 10.0, step);
      EXPECT_NEAR(end.yaw, 10.0 * b, 1e-9);
      EXPECT_NEAR(end.x, std::sin(10.0 * b) / b, 1e-4);
      EXPECT_NEAR(end.y, (1.0 - std::cos(10.0 * b)) / b, 1e-4);  // bends left for b > 0
    }
  }
}

TEST(SimulatedTrackingOdometry, RandomWalksGrowWithTheRootOfTheDistance) {
  // After L metres the yaw random walk has sigma rw sqrt(L), the position one pw sqrt(L) per axis, however often
  // the sensor was updated; measured over 400 seeds (sigma of a std estimate: 3.5 %).
  for (double step : {0.01, 0.25}) {
    SCOPED_TRACE("step " + std::to_string(step));
    std::vector<double> yaw, lateral_pos, along;
    for (uint64_t seed = 0; seed < 400; ++seed) {
      TrackingOdometryConfig c = NoDrift();
      c.heading_random_walk_rad_per_sqrt_m = 0.01;
      c.seed = seed;
      SimulatedTrackingOdometry heading(c);
      yaw.push_back(DriveStraight(heading, {}, 10.0, step).yaw);
      c = NoDrift();
      c.position_random_walk_m_per_sqrt_m = 0.01;
      c.seed = seed;
      SimulatedTrackingOdometry position(c);
      const common::PlanarPose end = DriveStraight(position, {}, 10.0, step);
      along.push_back(end.x - 10.0);
      lateral_pos.push_back(end.y);
    }
    const auto rms = [](const std::vector<double>& v) {
      double s = 0.0;
      for (double x : v) s += x * x;
      return std::sqrt(s / v.size());
    };
    const double want = 0.01 * std::sqrt(10.0);
    EXPECT_NEAR(rms(yaw), want, 0.12 * want);
    EXPECT_NEAR(rms(along), want, 0.12 * want);
    EXPECT_NEAR(rms(lateral_pos), want, 0.12 * want);
  }
}

TEST(SimulatedTrackingOdometry, WhiteNoiseIsPerReadingAndNotAccumulated) {
  TrackingOdometryConfig c = NoDrift();
  c.position_noise_m = 0.01;
  c.heading_noise_rad = 0.005;
  SimulatedTrackingOdometry odo(c);
  std::vector<double> dx, dyaw;
  odo.Update({});
  for (int i = 1; i <= 5000; ++i) {
    const common::PlanarPose r = odo.Update({0.002 * i, 0.0, 0.0});
    dx.push_back(r.x - 0.002 * i);
    dyaw.push_back(r.yaw);
    EXPECT_NEAR(odo.drifted_pose_odom().x, 0.002 * i, 1e-9);  // nothing accumulates underneath
  }
  double sx = 0.0, sy = 0.0;
  for (size_t i = 0; i < dx.size(); ++i) {
    sx += dx[i] * dx[i];
    sy += dyaw[i] * dyaw[i];
  }
  EXPECT_NEAR(std::sqrt(sx / dx.size()), 0.01, 0.0005);
  EXPECT_NEAR(std::sqrt(sy / dyaw.size()), 0.005, 0.00025);
}

TEST(SimulatedTrackingOdometry, SameSeedSameReadingsAndResetRepeats) {
  TrackingOdometryConfig c;  // the defaults: every term on
  c.seed = 11;
  SimulatedTrackingOdometry a(c), b(c);
  c.seed = 12;
  SimulatedTrackingOdometry other(c);
  std::vector<common::PlanarPose> first;
  bool differs = false;
  for (int i = 0; i < 500; ++i) {
    const common::PlanarPose truth{0.01 * i, 0.002 * i, 0.001 * i};
    const common::PlanarPose ra = a.Update(truth), rb = b.Update(truth), ro = other.Update(truth);
    EXPECT_EQ(ra.x, rb.x);
    EXPECT_EQ(ra.y, rb.y);
    EXPECT_EQ(ra.yaw, rb.yaw);
    differs |= ra.x != ro.x;
    first.push_back(ra);
  }
  EXPECT_TRUE(differs);
  // Reset at the first pose: the same readings again.
  a.Reset({0.0, 0.0, 0.0});
  for (int i = 0; i < 500; ++i) {
    const common::PlanarPose r = a.Update({0.01 * i, 0.002 * i, 0.001 * i});
    ASSERT_EQ(r.x, first[i].x) << i;
    ASSERT_EQ(r.y, first[i].y) << i;
    ASSERT_EQ(r.yaw, first[i].yaw) << i;
  }
}

TEST(SimulatedTrackingOdometry, RejectsBadConfigNamingTheField) {
  const auto message = [](const TrackingOdometryConfig& c) {
    try {
      c.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  TrackingOdometryConfig c;
  c.scale_error = -1.0;
  EXPECT_NE(message(c).find("scale_error"), std::string::npos) << message(c);
  c = {};
  c.heading_random_walk_rad_per_sqrt_m = -0.1;
  EXPECT_NE(message(c).find("heading_random_walk_rad_per_sqrt_m"), std::string::npos) << message(c);
  c = {};
  c.heading_bias_rad_per_m = std::nan("");
  EXPECT_NE(message(c).find("heading_bias_rad_per_m"), std::string::npos) << message(c);
  c = {};
  EXPECT_EQ(message(c), "no error");
  c.position_noise_m = -1.0;
  EXPECT_THROW(SimulatedTrackingOdometry{c}, std::invalid_argument);
  SimulatedTrackingOdometry odo;
  EXPECT_THROW(odo.Update({std::nan(""), 0.0, 0.0}), std::invalid_argument);

  WheelEncoderConfig e;
  e.ticks_per_revolution = 0;
  try {
    e.Validate();
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("ticks_per_revolution"), std::string::npos) << err.what();
  }
  WheelEncoderOdometry enc;
  EXPECT_THROW(enc.Read(0.0, 0.0, -0.1), std::invalid_argument);
}

TEST(WheelEncoderOdometry, QuantisationErrorIsBelowOneTick) {
  WheelEncoderConfig c;
  c.ticks_per_revolution = 1024;
  WheelEncoderOdometry enc(c);
  const double tick = enc.rad_per_tick();
  EXPECT_NEAR(tick, 2.0 * M_PI / 1024, 1e-15);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-0.3, 0.3);
  const double l0 = 12.3, r0 = -4.56;  // the joints' angles when counting starts
  WheelEncoderReading first = enc.Read(l0, r0, 0.0);
  EXPECT_EQ(first.left_ticks, 0);
  EXPECT_EQ(first.right_ticks, 0);
  double l = l0, r = r0;
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {  // both directions
    l += uni(rng);
    r += uni(rng) + 0.05;
    const WheelEncoderReading reading = enc.Read(l, r, 0.01);
    const double el = (l - l0) - reading.left_ticks * tick, er = (r - r0) - reading.right_ticks * tick;
    ASSERT_GE(el, -1e-9);
    ASSERT_LT(el, tick);
    ASSERT_GE(er, -1e-9);
    ASSERT_LT(er, tick);
    worst = std::max({worst, el, er});
  }
  EXPECT_GT(worst, 0.9 * tick);  // the bound is also reached: the count really is quantised
}

TEST(WheelEncoderOdometry, FeedsDifferentialDriveOdometryOnTheRobotSide) {
  // The chair drives 10 m straight, then a quarter circle of radius 1 m to the left; wheel angles from the truth.
  const control::DifferentialDriveGeometry g;  // r 0.17 m, track 0.56 m
  const double v = 0.8;
  const auto run = [&](const WheelEncoderConfig& config) {
    WheelEncoderOdometry enc(config);
    control::DifferentialDriveOdometry odo(g);
    double l = 0.7, r = -0.3;  // arbitrary joint angles at the start
    enc.Read(l, r, 0.0);
    // `length` m of path at curvature k in `steps` readings.
    const auto drive = [&](double length, double k, int steps) {
      const double dt = length / v / steps, omega = k * v;
      for (int i = 0; i < steps; ++i) {
        l += (v - omega * 0.5 * g.track_width_m) / g.wheel_radius_m * dt;
        r += (v + omega * 0.5 * g.track_width_m) / g.wheel_radius_m * dt;
        odo.Integrate(enc.Read(l, r, dt).speeds, dt);
      }
    };
    drive(10.0, 0.0, 625);
    drive(M_PI / 2.0, 1.0, 100);
    return odo.pose();
  };
  const common::PlanarPose exact = run({});
  // Ends 1 m left of and 1 m beyond the straight's end, facing +y; quantisation (0.26 mm of rim a tick) is all
  // that is left.
  EXPECT_NEAR(exact.x, 11.0, 2e-3);
  EXPECT_NEAR(exact.y, 1.0, 2e-3);
  EXPECT_NEAR(exact.yaw, M_PI / 2.0, 2e-3);

  // A left wheel read 1 % long: on the straight the robot believes it turns right by
  // r (theta_r - 1.01 theta_l) / track = -0.01 * 10 m / 0.56 m.
  WheelEncoderConfig worn;
  worn.left_scale_error = 0.01;
  WheelEncoderOdometry enc(worn);
  control::DifferentialDriveOdometry odo(g);
  enc.Read(0.0, 0.0, 0.0);
  const double theta_end = 10.0 / g.wheel_radius_m, dt = 0.025;
  const int n = 500;
  for (int i = 1; i <= n; ++i) {
    const double theta = theta_end * i / n;
    odo.Integrate(enc.Read(theta, theta, dt).speeds, dt);
  }
  EXPECT_NEAR(odo.pose().yaw, -0.01 * 10.0 / g.track_width_m, 1e-3);
  EXPECT_NEAR(odo.distance_travelled_m(), 10.05, 2e-3);
}

}  // namespace
}  // namespace sim
