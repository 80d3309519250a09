// Alternative goal controller for tuning against the reference TranslateThenRotate (ref 000, Sec. V "3) Closed-loop
// Control"): saturated proportional control of position and yaw at the same time, which a holonomic base allows.
// Not from the paper; the tolerances and the hysteresis on goal_reached match the reference controller.
#pragma once

#include <string>

#include "control/planar_controller.h"

namespace control {

struct ProportionalHolonomicConfig {
  double kp_xy = 1.0;               // 1/s
  double kp_yaw = 1.5;              // 1/s
  double max_speed_mps = 0.2;       // clips the translational speed, keeping its direction
  double max_yaw_rate_radps = 0.5;
  double position_tolerance_m = 0.03;
  double yaw_tolerance_rad = 0.05;
  // Once reached, motion restarts only when an error exceeds retrigger_factor * tolerance (as TranslateThenRotate).
  double retrigger_factor = 2.0;
};

// Throws ControllerConfigError (field = the key) on a non-positive gain/speed/tolerance or retrigger_factor < 1.
void Validate(const ProportionalHolonomicConfig& config);

class ProportionalHolonomic final : public PlanarController {
 public:
  explicit ProportionalHolonomic(const ProportionalHolonomicConfig& config = {});

  // Phase is "track" while moving and "hold" (zero twist) once both errors are within tolerance. A new goal clears
  // the reached state.
  ControllerOutput Compute(const common::PlanarPose& estimate_world, const common::PlanarPose& goal_world) override;
  void Reset() override;
  std::string name() const override { return "proportional_holonomic"; }
  const ProportionalHolonomicConfig& config() const { return config_; }

 private:
  ProportionalHolonomicConfig config_;
  bool reached_ = false;
  bool has_goal_ = false;
  common::PlanarPose last_goal_;
};

}  // namespace control
