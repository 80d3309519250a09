// Reference goal controller of ref 000 (assistive furniture), Sec. V "3) Closed-loop Control": drive at a fixed
// translational speed straight to the goal position until within 0.03 m, then turn at a fixed angular speed to the
// goal yaw until within 0.05 rad, then hold. Run at 15 Hz as in the paper.
#pragma once

#include <string>

#include "control/planar_controller.h"

namespace control {

struct TranslateThenRotateConfig {
  double linear_speed_mps = 0.15;
  double angular_speed_radps = 0.3;
  double position_tolerance_m = 0.03;
  double yaw_tolerance_rad = 0.05;
  // Ours, not the paper's: once a phase has converged it only restarts when its error exceeds
  // retrigger_factor * tolerance, so estimate noise does not make the robot chatter at the tolerance boundary.
  // 1.0 is the paper's plain rule.
  double retrigger_factor = 2.0;
};

// Throws ControllerConfigError (field = the key) on a non-positive speed/tolerance or retrigger_factor < 1.
void Validate(const TranslateThenRotateConfig& config);

// The paper's speeds are kept all the way in (no slowdown near the goal). That cannot jump over the tolerance band
// as long as one control period of motion is shorter than the band's width: linear_speed_mps * period <=
// 2 * position_tolerance_m and angular_speed_radps * period <= 2 * yaw_tolerance_rad. The defaults at 15 Hz move
// 0.01 m / 0.02 rad per tick.
class TranslateThenRotate final : public PlanarController {
 public:
  explicit TranslateThenRotate(const TranslateThenRotateConfig& config = {});

  // A goal that differs from the previous call's restarts from "translate", so hysteresis never hides a new goal.
  ControllerOutput Compute(const common::PlanarPose& estimate_world, const common::PlanarPose& goal_world) override;
  void Reset() override;
  std::string name() const override { return "translate_then_rotate"; }
  const TranslateThenRotateConfig& config() const { return config_; }

 private:
  enum class Phase { kTranslate, kRotate, kHold };

  TranslateThenRotateConfig config_;
  Phase phase_ = Phase::kTranslate;
  bool has_goal_ = false;
  common::PlanarPose last_goal_;
};

}  // namespace control
