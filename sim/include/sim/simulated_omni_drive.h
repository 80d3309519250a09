// The Omnibot's drive train in simulation: three wheel motors with speed limits and a first-order
// response (the robot's PID speed loop, reference Sec. IV-A), whose actual wheel speeds move the
// base through omni-wheel forward kinematics. Wheels are modelled kinematically (no roller contact):
// the base follows the wheels' twist through stiff velocity actuators on its planar joints, so it
// still pushes against, and is stopped by, furniture it runs into. The forward kinematics are the
// simulator's own, derived here from the wheel sites (each wheel's rolling moves its contact point
// along its drive direction; the rollers leave the other direction free), not control/'s
// OmniWheelKinematics: a bug in the controller's kinematics must show in closed loop, not cancel.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/QR>

#include "control/wheel_commands.h"
#include "sim/world.h"

namespace sim {

struct OmniMotorConfig {
  double time_constant_s = 0.08;        // first-order response of the wheel speed loop
  double max_wheel_speed_radps = 8.0;   // motor saturation
};

// Wheel geometry read from the robot model: sites "<robot>/wheel_i" and geoms "<robot>/wheel_i_geom". This is
// what the robot's own configuration states (its URDF), handed to the controller as plain data.
control::OmniBaseGeometry OmniGeometryFromModel(const World& world, const std::string& robot,
                                                double max_wheel_speed_radps);

class SimulatedOmniDrive {
 public:
  SimulatedOmniDrive(const World& world, const std::string& robot, OmniMotorConfig config);

  // Wheel speed set-points from the robot's controller (rad/s); the motors clip them.
  void CommandWheelSpeeds(const std::vector<double>& wheel_speeds_radps);
  // Advances the motors by dt and writes the base's velocity targets into data->ctrl.
  void Apply(World& world, double dt);
  void Reset();
  const std::vector<double>& wheel_speeds() const { return actual_; }
  const control::OmniBaseGeometry& geometry() const { return geometry_; }

 private:
  World::RobotHandles handles_;
  OmniMotorConfig config_;
  control::OmniBaseGeometry geometry_;
  // Rows: what each wheel's rolling speed (m/s at the rim) says about (vx, vy, wz); decomposed once.
  Eigen::ColPivHouseholderQR<Eigen::MatrixX3d> rolling_;
  std::vector<double> command_, actual_;
};

}  // namespace sim
