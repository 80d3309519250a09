// Wheel odometry of the AIMM's swerve base (paper 002, Sec. 2.1; the prediction step of its AMCL localisation): the
// least-squares body twist of the measured module angles and wheel rates (control/swerve_kinematics.h), integrated
// on the ground plane at the midpoint heading. The pose drifts with wheel slip and scrub, as a real base's does.
#pragma once

#include <array>

#include "common/planar_pose.h"
#include "control/swerve_kinematics.h"

namespace control {

class SwerveOdometry {
 public:
  explicit SwerveOdometry(SwerveKinematics kinematics) : kinematics_(std::move(kinematics)) {}

  void Reset(const common::PlanarPose& start = {}) { pose_ = start; }
  // Integrates the twist of `measured` over dt (s) and returns the new pose in the odometry frame. Throws
  // std::invalid_argument on non-finite measurements or a negative dt.
  const common::PlanarPose& Update(const std::array<SwerveModuleState, kSwerveModuleCount>& measured, double dt);
  const common::PlanarPose& pose() const { return pose_; }
  const common::BodyTwist& last_twist() const { return twist_; }

 private:
  SwerveKinematics kinematics_;
  common::PlanarPose pose_;
  common::BodyTwist twist_;
};

}  // namespace control
