#include "sim/simulated_swerve_drive.h"

namespace sim {

SimulatedSwerveDrive::SimulatedSwerveDrive(const World& world, const std::string& robot) {
  for (int k = 0; k < control::kSwerveModuleCount; ++k) {
    const std::string m = kModuleNames[k];
    const std::string steer = robot + "/steer_" + m, drive = robot + "/drive_" + m;
    steer_joint_[k] = world.FindJoint(steer);
    drive_joint_[k] = world.FindJoint(drive);
    steer_servo_[k] = world.FindActuator(steer);
    drive_servo_[k] = world.FindActuator(drive);
    if (steer_joint_[k] < 0) throw SceneError(world.label(), "joint", "no steering joint '" + steer + "' in the robot model");
    if (drive_joint_[k] < 0) throw SceneError(world.label(), "joint", "no drive joint '" + drive + "' in the robot model");
    if (steer_servo_[k] < 0) throw SceneError(world.label(), "actuator", "no steering servo '" + steer + "' in the robot model");
    if (drive_servo_[k] < 0) throw SceneError(world.label(), "actuator", "no drive servo '" + drive + "' in the robot model");
    drive_dof_[k] = world.model()->jnt_dofadr[drive_joint_[k]];
  }
}

void SimulatedSwerveDrive::Command(World& world, const control::SwerveCommand& command) const {
  for (int k = 0; k < control::kSwerveModuleCount; ++k) {
    world.SetControl(steer_servo_[k], command.modules[k].steer_angle_rad);
    world.SetControl(drive_servo_[k], command.modules[k].wheel_rate_radps);
  }
}

std::array<control::SwerveModuleState, control::kSwerveModuleCount> SimulatedSwerveDrive::Measured(
    const World& world) const {
  std::array<control::SwerveModuleState, control::kSwerveModuleCount> out{};
  for (int k = 0; k < control::kSwerveModuleCount; ++k) {
    out[k].steer_angle_rad = world.JointAngle(steer_joint_[k]);
    out[k].wheel_rate_radps = world.data()->qvel[drive_dof_[k]];
  }
  return out;
}

}  // namespace sim
