// The AIMM's swerve base in simulation (paper 002, Sec. 2.1; models/robots/aimm.xml): four modules, each a steering
// position servo ("<robot>/steer_<m>") and a drive velocity servo ("<robot>/drive_<m>"), m = fl, fr, rl, rr. The
// setpoints control/ computes go to the actuators; the base then moves by its wheels' contact with the floor, slipping
// and all. Also reads the module angles and wheel rates, which is what the robot's encoders measure (its wheel
// odometry). Every write to the simulator for the base's motion goes through here.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "control/wheel_commands.h"
#include "sim/world.h"

namespace sim {

class SimulatedSwerveDrive {
 public:
  static constexpr const char* kModuleNames[control::kSwerveModuleCount] = {"fl", "fr", "rl", "rr"};

  // Throws SceneError naming the joint or actuator the robot model lacks.
  SimulatedSwerveDrive(const World& world, const std::string& robot);

  // Sets every module's steering angle and wheel rate targets; they act from the next step on.
  void Command(World& world, const control::SwerveCommand& command) const;
  // What the robot's drawings say about its modules (the model): each steering axis in the frame of `base_site` (x, y),
  // taken from the wheel sites "<robot>/wheel_<m>" at the current state, and the smallest steering joint range
  // (rad, symmetric about 0; infinity for a joint without limits). The swerve kinematics is configured from these.
  std::array<Eigen::Vector2d, control::kSwerveModuleCount> ModulePositions(const World& world, int base_site) const;
  double SteeringLimit(const World& world) const;
  // The modules' true steering angles (joint positions) and wheel rates (joint velocities): the encoders' readings.
  std::array<control::SwerveModuleState, control::kSwerveModuleCount> Measured(const World& world) const;

 private:
  std::array<int, control::kSwerveModuleCount> steer_joint_{}, drive_joint_{}, steer_servo_{}, drive_servo_{};
  std::array<int, control::kSwerveModuleCount> drive_dof_{};
  std::array<int, control::kSwerveModuleCount> wheel_site_{};
};

}  // namespace sim
