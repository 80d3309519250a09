// Closed-loop harness for the controller tests: an ideal holonomic robot that applies the body-frame twist exactly,
// x += R(yaw) * twist * dt, at the paper's 15 Hz (ref 000, Sec. V "3) Closed-loop Control").
#pragma once

#include <cmath>

#include "common/planar_pose.h"

namespace control::testing {

constexpr double kControlPeriodS = 1.0 / 15.0;

inline common::PlanarPose Step(const common::PlanarPose& p, const common::BodyTwist& t,
                               double dt = kControlPeriodS) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return {p.x + (c * t.vx - s * t.vy) * dt, p.y + (s * t.vx + c * t.vy) * dt, common::WrapAngle(p.yaw + t.wz * dt)};
}

inline double PositionError(const common::PlanarPose& a, const common::PlanarPose& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace control::testing
