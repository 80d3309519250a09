// Kinematics of the AIMM's four-module swerve base (paper 002, Sec. 2.1: four wheels steered and driven by eight
// motors; 3 m/s mechanically, limited to 2 m/s by software). Body twist -> per-module steering angle and wheel rate
// with angle optimisation, speed limits and a steering-rate limit; and the least-squares twist of measured modules.
#pragma once

#include <array>
#include <limits>

#include <Eigen/Core>

#include "common/planar_pose.h"
#include "control/wheel_commands.h"

namespace control {

struct SwerveGeometry {
  // Steering axis of each module in the base frame (x forward, y left), in the order of SwerveModuleIndex. The
  // defaults place the modules 0.45 m ahead/behind and 0.30 m left/right of the base origin, inside the AIMM's
  // 1.20 x 0.80 m footprint; a robot's configuration states its own.
  std::array<Eigen::Vector2d, kSwerveModuleCount> module_positions_m{
      Eigen::Vector2d(0.45, 0.30), Eigen::Vector2d(0.45, -0.30), Eigen::Vector2d(-0.45, 0.30),
      Eigen::Vector2d(-0.45, -0.30)};
  double wheel_radius_m = 0.10;
  // The software limit of the paper, for the body's linear speed and for the ground speed of every module (a module
  // on the outside of a turn moves faster than the body).
  double max_speed_mps = 2.0;
  double max_yaw_rate_radps = 1.5;
  double max_wheel_rate_radps = 30.0;  // 3 m/s at the rim, the drive's mechanical top speed
  double max_steer_rate_radps = 6.0;   // how fast a steering motor turns a module
  // Steering range of a module about 0 (rad). Infinite for a slip-ring module that turns without end stops; with a
  // finite range the optimisation picks, of the two equivalent angles, one inside it.
  double max_steer_angle_rad = std::numeric_limits<double>::infinity();
  // A module whose ground speed is below this keeps its current angle instead of snapping to the direction of a
  // near-zero velocity (m/s).
  double min_steer_speed_mps = 1e-3;

  // Throws ControllerConfigError (field = the member name) on a non-positive or non-finite value (max_steer_angle_rad
  // may be infinite but must be >= pi/2, so one of each pair of equivalent angles is reachable), non-finite module
  // positions, or modules that cannot produce every twist (all on one point).
  void Validate() const;
};

// What the inverse did to the commanded twist, for the caller's log and for tests.
struct SwerveInverseResult {
  SwerveCommand command;
  common::BodyTwist limited_twist;  // the twist after the speed limits (before the steering-rate slow-down)
  double speed_scale = 1.0;         // limited_twist = speed_scale * requested twist (1 within limits)
  // Factor applied to every drive rate while modules are still turning toward their angles (1 = all aligned).
  double alignment_scale = 1.0;
  std::array<double, kSwerveModuleCount> remaining_angle_rad{};  // target - commanded angle, per module
  std::array<bool, kSwerveModuleCount> flipped{};  // the module drives backward instead of turning > 90 deg
};

class SwerveKinematics {
 public:
  // Throws ControllerConfigError for an invalid geometry (SwerveGeometry::Validate).
  explicit SwerveKinematics(SwerveGeometry geometry = {});

  // Ground velocity (m/s, base frame) of each module's contact point for a twist: v + wz z x r_i. Unlimited.
  std::array<Eigen::Vector2d, kSwerveModuleCount> ModuleVelocities(const common::BodyTwist& twist) const;

  // The twist scaled by one factor so that the body speed, the yaw rate, every module's ground speed and every wheel
  // rate are within the geometry's limits: the base keeps the commanded direction and curvature, only slower.
  common::BodyTwist LimitTwist(const common::BodyTwist& twist, double* scale_out = nullptr) const;

  // Module setpoints for a twist, without the steering-rate limit (every module is taken to reach its angle at
  // once): the speed limits of LimitTwist, then per module the angle nearest current_angles_rad[i] among the
  // direction of its velocity and the opposite one (driving backward), so no module turns more than 90 deg.
  // Throws std::invalid_argument on a non-finite twist or angle.
  SwerveInverseResult Inverse(const common::BodyTwist& twist,
                              const std::array<double, kSwerveModuleCount>& current_angles_rad) const;

  // As Inverse, and each module's angle moves toward its target by at most max_steer_rate_radps * dt_s. While a
  // module has not reached its angle, the base must not drive with wheels pointing wrong: every drive rate is scaled
  // by one factor, the smallest cos of the modules' remaining angle errors (0 from 90 deg on), and each module
  // rolls at the component of its target velocity along the angle it is commanded to. Throws std::invalid_argument
  // as Inverse or on a non-positive or non-finite dt_s.
  SwerveInverseResult InverseRateLimited(const common::BodyTwist& twist,
                                         const std::array<double, kSwerveModuleCount>& current_angles_rad,
                                         double dt_s) const;

  // Least-squares body twist for measured module angles and wheel rates (wheel odometry): minimises the sum over
  // modules of |r w_i (cos a_i, sin a_i) - (v + wz z x r_i)|^2. residual_mps_out gets the RMS module velocity
  // residual, a measure of wheel scrub or slip (0 for consistent measurements). Throws std::invalid_argument on
  // non-finite measurements.
  common::BodyTwist Forward(const std::array<SwerveModuleState, kSwerveModuleCount>& measured,
                            double* residual_mps_out = nullptr) const;

  const SwerveGeometry& geometry() const { return geometry_; }

 private:
  SwerveGeometry geometry_;
  Eigen::Matrix<double, 2 * kSwerveModuleCount, 3> jacobian_;  // stacked module velocities = jacobian_ * twist
  Eigen::Matrix<double, 3, 2 * kSwerveModuleCount> inverse_;   // its pseudo-inverse
};

}  // namespace control
