#include "control/swerve_kinematics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/SVD>

#include "config_checks.h"

namespace control {
namespace {

using common::kPi;

void RequireFiniteTwist(const char* where, const common::BodyTwist& t) {
  if (!std::isfinite(t.vx) || !std::isfinite(t.vy) || !std::isfinite(t.wz))
    throw std::invalid_argument(std::string(where) + ": twist must be finite");
}

void RequireFiniteAngles(const char* where, const std::array<double, kSwerveModuleCount>& a) {
  for (double x : a)
    if (!std::isfinite(x)) throw std::invalid_argument(std::string(where) + ": current angles must be finite");
}

bool WithinRange(double angle, double limit) { return std::abs(angle) <= limit; }

}  // namespace

void SwerveGeometry::Validate() const {
  RequirePositive("wheel_radius_m", wheel_radius_m);
  RequirePositive("max_speed_mps", max_speed_mps);
  RequirePositive("max_yaw_rate_radps", max_yaw_rate_radps);
  RequirePositive("max_wheel_rate_radps", max_wheel_rate_radps);
  RequirePositive("max_steer_rate_radps", max_steer_rate_radps);
  RequirePositive("min_steer_speed_mps", min_steer_speed_mps);
  // NaN fails the comparison; +inf passes (no end stops).
  if (!(max_steer_angle_rad >= kPi / 2.0))
    throw ControllerConfigError("max_steer_angle_rad",
                                "max_steer_angle_rad must be >= pi/2 (one of the two equivalent angles must be "
                                "reachable) or infinite, got " +
                                    std::to_string(max_steer_angle_rad));
  for (const Eigen::Vector2d& p : module_positions_m)
    if (!p.allFinite())
      throw ControllerConfigError("module_positions_m", "module_positions_m must be finite");
}

SwerveKinematics::SwerveKinematics(SwerveGeometry geometry) : geometry_(std::move(geometry)) {
  geometry_.Validate();
  // Rows 2i, 2i+1: (vx - wz y_i, vy + wz x_i).
  for (int i = 0; i < kSwerveModuleCount; ++i) {
    const Eigen::Vector2d& r = geometry_.module_positions_m[static_cast<size_t>(i)];
    jacobian_.row(2 * i) << 1.0, 0.0, -r.y();
    jacobian_.row(2 * i + 1) << 0.0, 1.0, r.x();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::Vector3d sv = svd.singularValues();
  // Rank 3 unless all modules sit on one point (then a yaw rate is indistinguishable from a translation).
  if (!(sv(2) > 1e-9 * sv(0)))
    throw ControllerConfigError("module_positions_m",
                                "module_positions_m are degenerate: all modules on one point cannot measure a yaw "
                                "rate");
  inverse_ = svd.matrixV() * sv.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
}

std::array<Eigen::Vector2d, kSwerveModuleCount> SwerveKinematics::ModuleVelocities(
    const common::BodyTwist& t) const {
  std::array<Eigen::Vector2d, kSwerveModuleCount> v;
  for (int i = 0; i < kSwerveModuleCount; ++i) {
    const Eigen::Vector2d& r = geometry_.module_positions_m[static_cast<size_t>(i)];
    v[static_cast<size_t>(i)] = Eigen::Vector2d(t.vx - t.wz * r.y(), t.vy + t.wz * r.x());
  }
  return v;
}

common::BodyTwist SwerveKinematics::LimitTwist(const common::BodyTwist& t, double* scale_out) const {
  RequireFiniteTwist("SwerveKinematics::LimitTwist", t);
  // Every limit is on a quantity linear in the twist, so the largest ratio quantity / limit fixes one common scale.
  double ratio = std::max(std::hypot(t.vx, t.vy) / geometry_.max_speed_mps,
                          std::abs(t.wz) / geometry_.max_yaw_rate_radps);
  const double module_speed_limit =
      std::min(geometry_.max_speed_mps, geometry_.max_wheel_rate_radps * geometry_.wheel_radius_m);
  for (const Eigen::Vector2d& v : ModuleVelocities(t)) ratio = std::max(ratio, v.norm() / module_speed_limit);
  const double scale = ratio > 1.0 ? 1.0 / ratio : 1.0;
  if (scale_out != nullptr) *scale_out = scale;
  return {t.vx * scale, t.vy * scale, t.wz * scale};
}

SwerveInverseResult SwerveKinematics::Inverse(const common::BodyTwist& twist,
                                              const std::array<double, kSwerveModuleCount>& current) const {
  RequireFiniteTwist("SwerveKinematics::Inverse", twist);
  RequireFiniteAngles("SwerveKinematics::Inverse", current);
  SwerveInverseResult out;
  out.limited_twist = LimitTwist(twist, &out.speed_scale);
  const auto velocities = ModuleVelocities(out.limited_twist);
  for (size_t i = 0; i < kSwerveModuleCount; ++i) {
    SwerveModuleState& m = out.command.modules[i];
    const double speed = velocities[i].norm();
    if (speed < geometry_.min_steer_speed_mps) {
      // No meaningful direction: hold the angle, roll the (tiny) component along it so the twist stays exact-ish.
      m.steer_angle_rad = current[i];
      m.wheel_rate_radps = (velocities[i].x() * std::cos(current[i]) + velocities[i].y() * std::sin(current[i])) /
                           geometry_.wheel_radius_m;
      continue;
    }
    const double heading = std::atan2(velocities[i].y(), velocities[i].x());
    // The nearest equivalent of the heading, and the nearest of the reversed heading (driving backward).
    const double forward = current[i] + common::AngleDiff(heading, current[i]);
    const double backward = current[i] + common::AngleDiff(heading + kPi, current[i]);
    bool flip = std::abs(backward - current[i]) < std::abs(forward - current[i]);
    const double limit = geometry_.max_steer_angle_rad;
    if (flip && !WithinRange(backward, limit) && WithinRange(forward, limit)) flip = false;
    if (!flip && !WithinRange(forward, limit) && WithinRange(backward, limit)) flip = true;
    double angle = flip ? backward : forward;
    // Outside the range both ways (the current angle itself is out of range): bring it back by a full turn.
    if (!WithinRange(angle, limit)) angle -= 2.0 * kPi * std::round(angle / (2.0 * kPi));
    m.steer_angle_rad = angle;
    m.wheel_rate_radps = (flip ? -speed : speed) / geometry_.wheel_radius_m;
    out.flipped[i] = flip;
  }
  return out;
}

SwerveInverseResult SwerveKinematics::InverseRateLimited(const common::BodyTwist& twist,
                                                         const std::array<double, kSwerveModuleCount>& current,
                                                         double dt_s) const {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("SwerveKinematics::InverseRateLimited: dt_s must be positive and finite, got " +
                                std::to_string(dt_s));
  SwerveInverseResult out = Inverse(twist, current);
  const double max_step = geometry_.max_steer_rate_radps * dt_s;
  const auto velocities = ModuleVelocities(out.limited_twist);
  double alignment = 1.0;
  for (size_t i = 0; i < kSwerveModuleCount; ++i) {
    SwerveModuleState& m = out.command.modules[i];
    const double wanted = m.steer_angle_rad - current[i];
    const double step = std::clamp(wanted, -max_step, max_step);
    m.steer_angle_rad = current[i] + step;
    out.remaining_angle_rad[i] = wanted - step;
    alignment = std::min(alignment, std::max(0.0, std::cos(out.remaining_angle_rad[i])));
  }
  out.alignment_scale = alignment;
  for (size_t i = 0; i < kSwerveModuleCount; ++i) {
    SwerveModuleState& m = out.command.modules[i];
    // Roll at the part of the target velocity that the wheel's commanded direction can carry (its projection), so a
    // module still turning does not push the base sideways; then slow every module by the common factor.
    const double along =
        velocities[i].x() * std::cos(m.steer_angle_rad) + velocities[i].y() * std::sin(m.steer_angle_rad);
    m.wheel_rate_radps = alignment * along / geometry_.wheel_radius_m;
  }
  return out;
}

common::BodyTwist SwerveKinematics::Forward(const std::array<SwerveModuleState, kSwerveModuleCount>& measured,
                                            double* residual_mps_out) const {
  Eigen::Matrix<double, 2 * kSwerveModuleCount, 1> u;
  for (int i = 0; i < kSwerveModuleCount; ++i) {
    const SwerveModuleState& m = measured[static_cast<size_t>(i)];
    if (!std::isfinite(m.steer_angle_rad) || !std::isfinite(m.wheel_rate_radps))
      throw std::invalid_argument("SwerveKinematics::Forward: measurements must be finite");
    const double speed = m.wheel_rate_radps * geometry_.wheel_radius_m;
    u(2 * i) = speed * std::cos(m.steer_angle_rad);
    u(2 * i + 1) = speed * std::sin(m.steer_angle_rad);
  }
  const Eigen::Vector3d t = inverse_ * u;
  if (residual_mps_out != nullptr)
    *residual_mps_out = std::sqrt((jacobian_ * t - u).squaredNorm() / kSwerveModuleCount);
  return {t(0), t(1), t(2)};
}

}  // namespace control
