// Plain message types of the mobile bases: wheel speed commands and the wheel layout a robot's configuration
// states. What control/ computes (control/omni_wheel_kinematics.h, control/differential_drive_kinematics.h,
// control/swerve_kinematics.h) and what a motor driver, or the simulator's drives (sim/simulated_omni_drive.h,
// sim/simulated_differential_drive.h, sim's SimulatedSwerveDrive), takes. Types only.
#pragma once

#include <array>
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

// One swerve module (paper 002, Sec. 2.1: four wheels, each steered and driven by its own motor): a setpoint for
// the steering position servo and the drive velocity servo, or the same two quantities as measured by the encoders.
struct SwerveModuleState {
  // rad, about the base's +z, from base +x to the wheel's rolling direction. Not wrapped: a steering servo without
  // end stops is commanded the angle nearest its current one, which may lie outside (-pi, pi].
  double steer_angle_rad = 0.0;
  double wheel_rate_radps = 0.0;  // positive = the wheel rolls along the steering direction
};

// The AIMM's four modules, in this order: front-left, front-right, rear-left, rear-right (the model's fl, fr, rl, rr).
constexpr int kSwerveModuleCount = 4;
enum SwerveModuleIndex : int { kSwerveFrontLeft = 0, kSwerveFrontRight = 1, kSwerveRearLeft = 2, kSwerveRearRight = 3 };

struct SwerveCommand {
  std::array<SwerveModuleState, kSwerveModuleCount> modules{};
};

}  // namespace control
