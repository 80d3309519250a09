#include "control/translate_then_rotate.h"

#include <cmath>

#include "config_checks.h"

namespace control {

void Validate(const TranslateThenRotateConfig& c) {
  RequirePositive("linear_speed_mps", c.linear_speed_mps);
  RequirePositive("angular_speed_radps", c.angular_speed_radps);
  RequirePositive("position_tolerance_m", c.position_tolerance_m);
  RequirePositive("yaw_tolerance_rad", c.yaw_tolerance_rad);
  RequireRetriggerFactor(c.retrigger_factor);
}

TranslateThenRotate::TranslateThenRotate(const TranslateThenRotateConfig& config) : config_(config) {
  Validate(config_);
}

void TranslateThenRotate::Reset() {
  phase_ = Phase::kTranslate;
  has_goal_ = false;
}

ControllerOutput TranslateThenRotate::Compute(const common::PlanarPose& estimate, const common::PlanarPose& goal) {
  if (!has_goal_ || goal.x != last_goal_.x || goal.y != last_goal_.y || goal.yaw != last_goal_.yaw)
    phase_ = Phase::kTranslate;
  has_goal_ = true;
  last_goal_ = goal;

  const double ex = goal.x - estimate.x, ey = goal.y - estimate.y;
  const double distance = std::hypot(ex, ey);
  const double yaw_error = common::AngleDiff(goal.yaw, estimate.yaw);
  const double retrigger = config_.retrigger_factor;

  // Converged phases restart only past the widened band; the active phase ends at the plain tolerance.
  if (phase_ != Phase::kTranslate && distance > retrigger * config_.position_tolerance_m) phase_ = Phase::kTranslate;
  if (phase_ == Phase::kHold && std::abs(yaw_error) > retrigger * config_.yaw_tolerance_rad) phase_ = Phase::kRotate;
  if (phase_ == Phase::kTranslate && distance <= config_.position_tolerance_m) phase_ = Phase::kRotate;
  if (phase_ == Phase::kRotate && std::abs(yaw_error) <= config_.yaw_tolerance_rad) phase_ = Phase::kHold;

  ControllerOutput out;
  switch (phase_) {
    case Phase::kTranslate: {
      const double k = config_.linear_speed_mps / distance;  // distance > tolerance > 0 here
      out.twist = WorldToBodyTwist(k * ex, k * ey, 0.0, estimate.yaw);
      out.phase = "translate";
      break;
    }
    case Phase::kRotate:
      out.twist.wz = yaw_error >= 0.0 ? config_.angular_speed_radps : -config_.angular_speed_radps;
      out.phase = "rotate";
      break;
    case Phase::kHold:
      out.goal_reached = true;
      out.phase = "hold";
      break;
  }
  return out;
}

}  // namespace control
