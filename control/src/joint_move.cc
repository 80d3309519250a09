#include "control/joint_move.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "rotation_angle.h"

namespace control {
namespace {

constexpr int kPathSamples = 100;       // intervals along s for the tool-derivative maxima
constexpr double kDiffStep = 1e-6;      // central-difference step in s
constexpr double kStillMove = 1e-12;    // rad: below this on every joint, q0 == q1

void RequirePositive(const std::string& field, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument("MotionLimits." + field + " must be a positive finite number, got " +
                                std::to_string(value));
}

struct ToolRates {
  double linear = 0.0;   // |dp/ds|, m
  double angular = 0.0;  // |dangle/ds|, rad
};

ToolRates ToolRatesAt(const Ur5Kinematics& kin, const JointVector& q0, const JointVector& dq, double s) {
  // q(s) is linear in s, so evaluating just outside [0, 1] at the ends is harmless.
  const Eigen::Isometry3d Xa = kin.Forward(q0 + (s - kDiffStep) * dq);
  const Eigen::Isometry3d Xb = kin.Forward(q0 + (s + kDiffStep) * dq);
  return {(Xb.translation() - Xa.translation()).norm() / (2.0 * kDiffStep),
          RotationAngle(Xa.linear().transpose() * Xb.linear()) / (2.0 * kDiffStep)};
}

// Max over s of f(s), from kPathSamples + 1 samples plus a golden-section search in the two intervals around the
// best one (the rates are smooth in s, so the sampled maximum is within a hair of the true one after that).
template <typename F>
double MaxAlongPath(F f) {
  int best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kPathSamples; ++i) {
    const double v = f(static_cast<double>(i) / kPathSamples);
    if (v > best_value) best_value = v, best = i;
  }
  double lo = std::max(0, best - 1) / static_cast<double>(kPathSamples);
  double hi = std::min(kPathSamples, best + 1) / static_cast<double>(kPathSamples);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 40; ++it) {
    if (f1 < f2) {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
    } else {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
    }
  }
  return std::max({best_value, f1, f2});
}

}  // namespace

void MotionLimits::Validate() const {
  RequirePositive("tool_linear_speed_mps", tool_linear_speed_mps);
  RequirePositive("tool_angular_speed_radps", tool_angular_speed_radps);
  RequirePositive("tool_linear_accel_mps2", tool_linear_accel_mps2);
  RequirePositive("tool_angular_accel_radps2", tool_angular_accel_radps2);
  for (int j = 0; j < 6; ++j) {
    RequirePositive("joint_speed_radps[" + std::to_string(j) + "]", joint_speed_radps(j));
    RequirePositive("joint_accel_radps2[" + std::to_string(j) + "]", joint_accel_radps2(j));
  }
}

JointMove PlanJointMove(const Ur5Kinematics& kin, const JointVector& q0, const JointVector& q1,
                        const MotionLimits& limits) {
  limits.Validate();
  JointMove move;
  move.q0 = q0;
  move.q1 = q1;
  const JointVector dq = q1 - q0;
  if (dq.cwiseAbs().maxCoeff() < kStillMove) return move;

  double rate = std::numeric_limits<double>::infinity();  // ds/dt cap
  double accel = std::numeric_limits<double>::infinity();  // d2s/dt2 cap
  for (int j = 0; j < 6; ++j) {
    const double span = std::abs(dq(j));
    if (span == 0.0) continue;
    rate = std::min(rate, limits.joint_speed_radps(j) / span);
    accel = std::min(accel, limits.joint_accel_radps2(j) / span);
  }
  const double dp_ds = MaxAlongPath([&](double s) { return ToolRatesAt(kin, q0, dq, s).linear; });
  const double dang_ds = MaxAlongPath([&](double s) { return ToolRatesAt(kin, q0, dq, s).angular; });
  if (dp_ds > 0.0) {
    rate = std::min(rate, limits.tool_linear_speed_mps / dp_ds);
    accel = std::min(accel, limits.tool_linear_accel_mps2 / dp_ds);
  }
  if (dang_ds > 0.0) {
    rate = std::min(rate, limits.tool_angular_speed_radps / dang_ds);
    accel = std::min(accel, limits.tool_angular_accel_radps2 / dang_ds);
  }

  // Unit path length: a trapezoid reaches `rate` after rate / accel and covers rate^2 / accel in the two ramps.
  if (rate * rate / accel >= 1.0) {
    move.cruise_rate = std::sqrt(accel);
    move.duration_s = 2.0 / move.cruise_rate;
  } else {
    move.cruise_rate = rate;
    move.duration_s = 1.0 / rate + rate / accel;
  }
  move.accel = accel;
  return move;
}

}  // namespace control
