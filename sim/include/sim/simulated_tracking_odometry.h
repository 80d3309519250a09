// SIMULATED odometry sensors of the wheelchair (paper 001, Sec. 3.2 and 4.3: a RealSense T265 tracking camera
// gives the displacement that places tracked doors and handles in the semantic map; Sec. 3.1: the chair's two
// driven wheels): a T265-like visual-inertial odometry with drift, and wheel encoders for the robot-side
// control::DifferentialDriveOdometry. Both take ground truth from the simulator and hand over only what the real
// sensor would: a pose in its own odometry frame, tick counts.
#pragma once

#include <cstdint>
#include <random>

#include "common/planar_pose.h"
#include "control/wheel_commands.h"

namespace sim {

// Drift grows with the distance travelled, as a visual-inertial tracker's does; the defaults (an assumption: the
// paper gives no T265 figures) leave about 1 % of the distance after 10 m, Intel's figure for the T265 in good
// conditions. Validate throws std::invalid_argument naming the field.
struct TrackingOdometryConfig {
  double scale_error = 0.005;                         // > -1: reported distance = (1 + scale_error) * true
  double heading_bias_rad_per_m = 0.001;              // finite: constant yaw drift per metre (+ = to the left)
  double heading_random_walk_rad_per_sqrt_m = 0.002;  // >= 0: yaw random walk, sigma after 1 m
  double position_random_walk_m_per_sqrt_m = 0.003;   // >= 0: per axis, sigma after 1 m
  double position_noise_m = 0.002;                    // >= 0: white noise of each reading, per axis
  double heading_noise_rad = 0.001;                   // >= 0: white noise of each reading's yaw
  uint64_t seed = 0;

  void Validate() const;
};

// Each Update takes the robot base's true planar pose and returns the sensor's reading, in an odometry frame
// that starts at identity where the robot stood at the first Update (or Reset). Between two updates the true
// motion (the relative pose in the base frame) is composed onto the drifting estimate exactly, after scaling its
// translation and adding the heading drift of its length ds: bias * ds + N(0, random_walk^2 * ds), applied at the
// middle of the step, and a position random walk N(0, random_walk^2 * ds) per axis. So the drift's statistics do
// not depend on how often it is updated. The white noise is added to each reading, not accumulated. Not modelled:
// drift while turning on the spot, relocalisation jumps, tracking loss. Deterministic for a seed and the same
// sequence of true poses.
class SimulatedTrackingOdometry {
 public:
  // Throws std::invalid_argument from TrackingOdometryConfig::Validate.
  explicit SimulatedTrackingOdometry(TrackingOdometryConfig config = {});

  // Starts a new odometry frame at `true_start_world` and restarts the noise from the seed, so that a run after
  // Reset repeats the first one.
  void Reset(const common::PlanarPose& true_start_world);
  // The reading for the robot's true pose now. Throws std::invalid_argument on a non-finite pose.
  common::PlanarPose Update(const common::PlanarPose& true_pose_world);

  bool started() const { return started_; }
  common::PlanarPose drifted_pose_odom() const { return odom_; }  // the estimate without white noise
  double true_distance_m() const { return distance_m_; }          // path length of the truth since the start
  const TrackingOdometryConfig& config() const { return config_; }

 private:
  TrackingOdometryConfig config_;
  std::mt19937_64 rng_;
  bool started_ = false;
  common::PlanarPose last_true_;
  common::PlanarPose odom_;
  double distance_m_ = 0.0;
};

// Quantisation and radius error of the two drive wheels' encoders. Validate throws std::invalid_argument naming
// the field.
struct WheelEncoderConfig {
  int ticks_per_revolution = 4096;  // >= 1; an assumption (the paper does not say)
  // > -1: the robot's nominal wheel radius over the real one, minus 1. The encoder reports (1 + scale_error) times
  // the true rotation, so the robot, integrating with its nominal radius, overestimates that wheel's travel by
  // this fraction, as when a tyre is worn or under-inflated.
  double left_scale_error = 0.0;
  double right_scale_error = 0.0;

  void Validate() const;
};

struct WheelEncoderReading {
  int64_t left_ticks = 0;  // counted since the start
  int64_t right_ticks = 0;
  // Mean speeds over the last dt from the change in ticks: what control::DifferentialDriveOdometry::Integrate
  // takes. Zero on the first reading or for dt = 0.
  control::WheelSpeeds speeds;
};

// Turns the simulated wheel joint angles into the readings of incremental encoders: the count is
// floor((1 + scale_error) * (angle - start angle) / rad_per_tick), so a reading lags the scaled rotation by less
// than one tick. Angles are in radians, positive when the wheel rolls the chair forward (negate a joint whose axis
// says otherwise).
class WheelEncoderOdometry {
 public:
  // Throws std::invalid_argument from WheelEncoderConfig::Validate.
  explicit WheelEncoderOdometry(WheelEncoderConfig config = {});

  // Zeroes the counts at these angles; the next Read measures speeds from there.
  void Reset(double left_angle_rad, double right_angle_rad);
  // The counts at these angles, dt seconds after the last reading. The first Read after construction starts
  // the counts (as Reset). Throws std::invalid_argument on non-finite angles or a negative or non-finite dt.
  WheelEncoderReading Read(double left_angle_rad, double right_angle_rad, double dt);

  double rad_per_tick() const;
  const WheelEncoderConfig& config() const { return config_; }

 private:
  WheelEncoderConfig config_;
  bool started_ = false;
  double left_start_ = 0.0, right_start_ = 0.0;
  int64_t left_ticks_ = 0, right_ticks_ = 0;
};

}  // namespace sim
