// The wheelchair's drive train in simulation: two driven wheels whose velocity servos (actuators
// "<robot>/drive_left|right" on the hinge joints "<robot>/wheel_left|right", models/robots/wheelchair.xml) take
// the wheel speeds control/ computes; the chair then moves by its wheels' contact with the floor, as the real one
// does, slipping and all. Also reads the wheel joint angles, which the simulated encoders turn into ticks
// (sim/simulated_tracking_odometry.h). Every write to the simulator for the chair's motion goes through here.
#pragma once

#include <string>

#include "control/wheel_commands.h"
#include "sim/world.h"

namespace sim {

class SimulatedDifferentialDrive {
 public:
  // Throws SceneError naming the joint or actuator the robot model lacks.
  SimulatedDifferentialDrive(const World& world, const std::string& robot);

  // Sets both servos' target speeds (rad/s, positive rolls the chair forward); they act from the next step on.
  void Command(World& world, const control::WheelSpeeds& speeds) const;
  // The wheel joint angles (rad, positive forward): what the encoders count.
  double LeftAngle(const World& world) const { return world.JointAngle(wheel_[0]); }
  double RightAngle(const World& world) const { return world.JointAngle(wheel_[1]); }

 private:
  int wheel_[2] = {-1, -1};   // joints
  int servo_[2] = {-1, -1};   // actuators
};

}  // namespace sim
