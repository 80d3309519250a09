#include "control/differential_drive_kinematics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "config_checks.h"

namespace control {
namespace {

void RequireFiniteTwist(const char* where, double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b))
    throw std::invalid_argument(std::string(where) + ": speeds must be finite, got " + std::to_string(a) + ", " +
                                std::to_string(b));
}

// sin(x) / x, without the 0/0 at the origin; the series is exact to double precision below 1e-4.
double Sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

}  // namespace

void DifferentialDriveGeometry::Validate() const {
  RequirePositive("wheel_radius_m", wheel_radius_m);
  RequirePositive("track_width_m", track_width_m);
  RequirePositive("max_wheel_speed_radps", max_wheel_speed_radps);
  RequirePositive("max_linear_mps", max_linear_mps);
  RequirePositive("max_angular_radps", max_angular_radps);
  RequirePositive("max_linear_accel_mps2", max_linear_accel_mps2);
  RequirePositive("max_angular_accel_radps2", max_angular_accel_radps2);
}

WheelSpeeds DifferentialDriveInverse(const DifferentialDriveGeometry& g, double v_mps, double omega_radps) {
  g.Validate();
  RequireFiniteTwist("DifferentialDriveInverse", v_mps, omega_radps);
  const double half_track = 0.5 * g.track_width_m;
  WheelSpeeds w{(v_mps - omega_radps * half_track) / g.wheel_radius_m,
                (v_mps + omega_radps * half_track) / g.wheel_radius_m};
  const double largest = std::max(std::abs(w.left_radps), std::abs(w.right_radps));
  if (largest > g.max_wheel_speed_radps) {
    // One factor for both wheels keeps their ratio, hence the curvature.
    const double scale = g.max_wheel_speed_radps / largest;
    w.left_radps *= scale;
    w.right_radps *= scale;
  }
  return w;
}

std::pair<double, double> DifferentialDriveForward(const DifferentialDriveGeometry& g, const WheelSpeeds& w) {
  g.Validate();
  RequireFiniteTwist("DifferentialDriveForward", w.left_radps, w.right_radps);
  const double v = 0.5 * g.wheel_radius_m * (w.right_radps + w.left_radps);
  const double omega = g.wheel_radius_m * (w.right_radps - w.left_radps) / g.track_width_m;
  return {v, omega};
}

DifferentialDriveOdometry::DifferentialDriveOdometry(const DifferentialDriveGeometry& geometry,
                                                     const common::PlanarPose& start_odom)
    : geometry_(geometry), pose_(start_odom) {
  geometry_.Validate();
  pose_.yaw = common::WrapAngle(pose_.yaw);
}

void DifferentialDriveOdometry::Reset(const common::PlanarPose& pose_odom) {
  pose_ = pose_odom;
  pose_.yaw = common::WrapAngle(pose_.yaw);
  distance_m_ = 0.0;
}

void DifferentialDriveOdometry::Integrate(const WheelSpeeds& measured, double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("DifferentialDriveOdometry::Integrate: dt must be finite and >= 0, got " +
                                std::to_string(dt));
  const auto [v, omega] = DifferentialDriveForward(geometry_, measured);
  const double ds = v * dt;
  const double dyaw = omega * dt;
  // Chord of the arc: length ds * sinc(dyaw / 2), along the mean heading. Exact for any dyaw, straight lines
  // included, unlike the separate v/omega * (sin - sin) form that divides by omega.
  const double chord = ds * Sinc(0.5 * dyaw);
  const double mid_yaw = pose_.yaw + 0.5 * dyaw;
  pose_.x += chord * std::cos(mid_yaw);
  pose_.y += chord * std::sin(mid_yaw);
  pose_.yaw = common::WrapAngle(pose_.yaw + dyaw);
  distance_m_ += std::abs(ds);
}

void DifferentialDriveRateLimiter::Step(double v_target, double w_target, double dt) {
  const auto& g = geometry_;
  v_target = std::clamp(v_target, -g.max_linear_mps, g.max_linear_mps);
  w_target = std::clamp(w_target, -g.max_angular_radps, g.max_angular_radps);
  v_ += std::clamp(v_target - v_, -g.max_linear_accel_mps2 * dt, g.max_linear_accel_mps2 * dt);
  omega_ += std::clamp(w_target - omega_, -g.max_angular_accel_radps2 * dt, g.max_angular_accel_radps2 * dt);
}

}  // namespace control
