// A position-controlled arm in the simulator, standing in for the robot's own joint controller (a UR5
// executing movej): it tracks a time-parameterised joint move with the model's position servos plus
// gravity compensation and velocity feed-forward, then waits until the arm has settled, so the
// acquisition time per sample is measured in simulated seconds (paper 003, Table 9 "Robot").
// Fault knob: an encoder offset per joint (the arm really stands at commanded + offset).
#pragma once

#include <optional>
#include <string>

#include "control/joint_trajectory.h"
#include "sim/world.h"

namespace sim {

struct ArmServoConfig {
  double settle_position_tol_rad = 2e-5;  // UR5 repeatability 0.1 mm at ~0.5 m reach: ~2e-4 rad; settle 10x finer
  double settle_velocity_tol_radps = 1e-3;
  double max_settle_s = 3.0;
};

struct ArmMoveResult {
  double motion_s = 0.0;      // the move's planned duration
  double settle_s = 0.0;      // after it, until within tolerance
  double residual_rad = 0.0;  // max joint error when the arm was declared settled
  std::optional<std::string> failure;  // physics instability or not settled in max_settle_s
};

class SimulatedArm {
 public:
  SimulatedArm(World* world, const std::string& arm_name, ArmServoConfig config = {});
  // An arm given by its handles, e.g. World::ArmChain("aimm/right_ur10", "aimm/right_tool0") of a robot with two
  // arms. Gravity compensation acts on the chain's own joints (MuJoCo's bias force there includes the load of the
  // bodies below and the motion of the bodies above); the rest of the robot is left to its own servos.
  SimulatedArm(World* world, World::ArmHandles handles, ArmServoConfig config = {});

  // Hidden encoder calibration error: the controller commands q, the joints stand at q + offset.
  void SetJointOffsets(const control::JointVector& offset) { offset_ = offset; }
  // Places the arm at a commanded configuration at rest (no physics), e.g. the start of a dataset run.
  void TeleportTo(const control::JointVector& q_commanded);
  // Tracks the move and settles at its end, stepping the world's physics.
  ArmMoveResult Execute(const control::JointMove& move);

  control::JointVector TrueJointPositions() const;
  const World::ArmHandles& handles() const { return handles_; }

 private:
  void ApplyCommand(const control::JointVector& q, const control::JointVector& qd);
  World* world_;
  World::ArmHandles handles_;
  ArmServoConfig config_;
  control::JointVector offset_ = control::JointVector::Zero();
};

}  // namespace sim
