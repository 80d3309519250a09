#include "control/proportional_holonomic.h"

#include <algorithm>
#include <cmath>

#include "config_checks.h"

namespace control {

void Validate(const ProportionalHolonomicConfig& c) {
  RequirePositive("kp_xy", c.kp_xy);
  RequirePositive("kp_yaw", c.kp_yaw);
  RequirePositive("max_speed_mps", c.max_speed_mps);
  RequirePositive("max_yaw_rate_radps", c.max_yaw_rate_radps);
  RequirePositive("position_tolerance_m", c.position_tolerance_m);
  RequirePositive("yaw_tolerance_rad", c.yaw_tolerance_rad);
  RequireRetriggerFactor(c.retrigger_factor);
}

ProportionalHolonomic::ProportionalHolonomic(const ProportionalHolonomicConfig& config) : config_(config) {
  Validate(config_);
}

void ProportionalHolonomic::Reset() {
  reached_ = false;
  has_goal_ = false;
}

ControllerOutput ProportionalHolonomic::Compute(const common::PlanarPose& estimate, const common::PlanarPose& goal) {
  if (!has_goal_ || goal.x != last_goal_.x || goal.y != last_goal_.y || goal.yaw != last_goal_.yaw) reached_ = false;
  has_goal_ = true;
  last_goal_ = goal;

  const double ex = goal.x - estimate.x, ey = goal.y - estimate.y;
  const double distance = std::hypot(ex, ey);
  const double yaw_error = common::AngleDiff(goal.yaw, estimate.yaw);
  const double band = reached_ ? config_.retrigger_factor : 1.0;
  reached_ = distance <= band * config_.position_tolerance_m &&
             std::abs(yaw_error) <= band * config_.yaw_tolerance_rad;

  ControllerOutput out;
  if (reached_) {
    out.goal_reached = true;
    out.phase = "hold";
    return out;
  }
  double vx = config_.kp_xy * ex, vy = config_.kp_xy * ey;
  const double speed = config_.kp_xy * distance;
  if (speed > config_.max_speed_mps) {
    vx *= config_.max_speed_mps / speed;
    vy *= config_.max_speed_mps / speed;
  }
  const double wz = std::clamp(config_.kp_yaw * yaw_error, -config_.max_yaw_rate_radps, config_.max_yaw_rate_radps);
  out.twist = WorldToBodyTwist(vx, vy, wz, estimate.yaw);
  out.phase = "track";
  return out;
}

}  // namespace control
