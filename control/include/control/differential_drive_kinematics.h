// Kinematics and wheel-encoder odometry of a differential-drive base: the Invacare Bora electric wheelchair of
// ref 001 (smart wheelchair, Sec. 3.1; two driven rear wheels, front casters; at most 1 m/s, Sec. 5.1). Body
// (v, omega) <-> wheel speeds, and exact arc integration of measured wheel speeds into an odometry pose.
#pragma once

#include <utility>

#include "common/planar_pose.h"
#include "control/wheel_commands.h"

namespace control {

struct DifferentialDriveGeometry {
  double wheel_radius_m = 0.17;               // Invacare-like 14" rear drive wheels
  double track_width_m = 0.56;                // distance between the two drive wheels' contact points
  double max_wheel_speed_radps = 1.0 / 0.17;  // 1 m/s at the rim, the chair's top speed (ref 001, Sec. 5.1)
  double max_linear_mps = 1.0;
  double max_angular_radps = 1.2;
  double max_linear_accel_mps2 = 0.8;  // seated-user comfort; the controllers rate-limit their commands to these
  double max_angular_accel_radps2 = 1.5;

  // Throws ControllerConfigError (field = the member name) on any non-positive or non-finite value.
  void Validate() const;
};

// Wheel speeds for a body twist (v forward, omega counter-clockwise). When a wheel would exceed
// max_wheel_speed_radps, both are scaled by one factor, so the chair follows the commanded curvature omega / v
// (the same path), only slower. The body limits max_linear_mps / max_angular_radps are the controller's to respect.
// Throws std::invalid_argument on an invalid geometry (Validate) or a non-finite twist.
WheelSpeeds DifferentialDriveInverse(const DifferentialDriveGeometry& geometry, double v_mps, double omega_radps);

// (v_mps, omega_radps) of the chair for the given wheel speeds. Throws as DifferentialDriveInverse.
std::pair<double, double> DifferentialDriveForward(const DifferentialDriveGeometry& geometry,
                                                   const WheelSpeeds& wheels);

// The joystick module's acceleration limiting: (v, omega) moves toward the target by at most the geometry's
// accelerations per step, within its speed limits, so a seated user is never jolted.
class DifferentialDriveRateLimiter {
 public:
  explicit DifferentialDriveRateLimiter(const DifferentialDriveGeometry& geometry = {}) : geometry_(geometry) {}
  void Step(double v_target_mps, double omega_target_radps, double dt);
  void Reset() { v_ = omega_ = 0.0; }
  double v_mps() const { return v_; }
  double omega_radps() const { return omega_; }

 private:
  DifferentialDriveGeometry geometry_;
  double v_ = 0.0, omega_ = 0.0;
};

// Wheel-encoder odometry on the robot side: integrates measured wheel speeds into a pose in the odometry frame
// (the frame the chair started in, unless Reset). Each step is integrated as the exact circular arc that constant
// wheel speeds over dt trace, so the only error left is how far the true speeds varied within the step.
class DifferentialDriveOdometry {
 public:
  // Throws ControllerConfigError for an invalid geometry.
  explicit DifferentialDriveOdometry(const DifferentialDriveGeometry& geometry = {},
                                     const common::PlanarPose& start_odom = {});

  // `measured`: mean wheel speeds over the last dt seconds. Throws std::invalid_argument on a negative or
  // non-finite dt or non-finite speeds.
  void Integrate(const WheelSpeeds& measured, double dt);
  void Reset(const common::PlanarPose& pose_odom = {});
  common::PlanarPose pose() const { return pose_; }
  double distance_travelled_m() const { return distance_m_; }  // path length of the chair's centre

 private:
  DifferentialDriveGeometry geometry_;
  common::PlanarPose pose_;
  double distance_m_ = 0.0;
};

}  // namespace control
