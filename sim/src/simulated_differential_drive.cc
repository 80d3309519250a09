#include "sim/simulated_differential_drive.h"

namespace sim {

SimulatedDifferentialDrive::SimulatedDifferentialDrive(const World& world, const std::string& robot) {
  const char* side[2] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    const std::string joint = robot + "/wheel_" + side[k], actuator = robot + "/drive_" + side[k];
    wheel_[k] = world.FindJoint(joint);
    if (wheel_[k] < 0) throw SceneError(world.label(), "joint", "no wheel joint '" + joint + "' in the robot model");
    servo_[k] = world.FindActuator(actuator);
    if (servo_[k] < 0) throw SceneError(world.label(), "actuator", "no wheel servo '" + actuator + "' in the robot model");
  }
}

void SimulatedDifferentialDrive::Command(World& world, const control::WheelSpeeds& speeds) const {
  world.SetControl(servo_[0], speeds.left_radps);
  world.SetControl(servo_[1], speeds.right_radps);
}

}  // namespace sim
