#include "sim/simulated_swerve_drive.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
    const std::string site = robot + "/wheel_" + m;
    wheel_site_[k] = world.FindSite(site);
    if (wheel_site_[k] < 0) throw SceneError(world.label(), "site", "no wheel site '" + site + "' in the robot model");
  }
}

std::array<Eigen::Vector2d, control::kSwerveModuleCount> SimulatedSwerveDrive::ModulePositions(const World& world,
                                                                                               int base_site) const {
  const Eigen::Isometry3d X_base_world = world.SitePose(base_site).inverse();
  std::array<Eigen::Vector2d, control::kSwerveModuleCount> out;
  for (int k = 0; k < control::kSwerveModuleCount; ++k) {
    out[k] = (X_base_world * world.SitePosition(wheel_site_[k])).head<2>();
  }
  return out;
}

double SimulatedSwerveDrive::SteeringLimit(const World& world) const {
  double limit = std::numeric_limits<double>::infinity();
  const mjModel* m = world.model();
  for (int j : steer_joint_) {
    if (!m->jnt_limited[j]) continue;
    limit = std::min({limit, std::abs(m->jnt_range[2 * j]), std::abs(m->jnt_range[2 * j + 1])});
  }
  return limit;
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
