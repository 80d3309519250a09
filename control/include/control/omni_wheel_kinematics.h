// Kinematics of an omni-wheel base such as the three-wheel Omnibot of ref 000 (assistive furniture, Sec. III), as its
// firmware maps a body twist to wheel speeds for the PID speed loops: omega_i = d_i . (v + w x r_i) / wheel_radius,
// with d_i the direction in which wheel i's rolling pushes the base. The inverse is the least-squares pseudo-inverse.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "common/planar_pose.h"
#include "control/wheel_commands.h"

namespace control {

// Wheel i at angle a_i = first + 2*pi*i/n on a circle of radius base_radius_m, driving tangentially (a_i + pi/2),
// so a positive yaw rate turns every wheel forward at the same speed.
OmniBaseGeometry MakeSymmetricOmniBase(int n_wheels, double base_radius_m, double wheel_radius_m,
                                       double max_wheel_speed_radps, double first_wheel_angle_rad = 0);

class OmniWheelKinematics {
 public:
  // Throws std::invalid_argument for < 3 wheels, a non-positive wheel radius or speed limit, or wheels that cannot
  // produce every twist (rank-deficient Jacobian, e.g. all drives radial or parallel).
  explicit OmniWheelKinematics(OmniBaseGeometry geometry);

  std::vector<double> WheelSpeeds(const common::BodyTwist& twist) const;  // rad/s, unsaturated
  // Least-squares twist for measured wheel speeds; exact for 3 non-degenerate wheels.
  common::BodyTwist Twist(const std::vector<double>& wheel_speeds) const;
  // Scales all wheel speeds by one factor so the largest is within max_wheel_speed_radps, so the base still moves
  // along the commanded twist's direction, only slower. scale_out gets the factor (1 when within limits).
  std::vector<double> SaturatedWheelSpeeds(const common::BodyTwist& twist, double* scale_out = nullptr) const;
  const OmniBaseGeometry& geometry() const { return geometry_; }

 private:
  OmniBaseGeometry geometry_;
  Eigen::MatrixX3d jacobian_;                         // wheel speeds = jacobian_ * (vx, vy, wz)
  Eigen::Matrix<double, 3, Eigen::Dynamic> inverse_;  // pseudo-inverse of jacobian_
};

}  // namespace control
