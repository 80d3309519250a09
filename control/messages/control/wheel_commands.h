// Plain message types of the mobile bases: wheel speed commands and the wheel layout a robot's configuration
// states. What control/ computes (control/omni_wheel_kinematics.h, control/differential_drive_kinematics.h) and
// what a motor driver, or the simulator's drives (sim/simulated_omni_drive.h,
// sim/simulated_differential_drive.h), takes. Types only.
#pragma once

#include <vector>

namespace control {

// The two drive wheels of a differential-drive base (the wheelchair), rad/s.
struct WheelSpeeds {
  double left_radps = 0.0;  // positive = the wheel rolls the chair forward
  double right_radps = 0.0;
};

// One wheel of an omni-wheel base.
struct OmniWheel {
  double x_m = 0.0;  // contact point in the body frame
  double y_m = 0.0;
  double drive_angle_rad = 0.0;  // direction of the wheel's rolling push, from body x
};

struct OmniBaseGeometry {
  double wheel_radius_m = 0.0;
  std::vector<OmniWheel> wheels;
  double max_wheel_speed_radps = 0.0;
};

}  // namespace control
