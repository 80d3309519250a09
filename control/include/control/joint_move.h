// Time-parameterised joint-linear moves (UR movej-like) between observation poses, limited by the tool speeds of
// ref 003 (robot-assisted dataset preparation), Sec. 6.8: 1 m/s and 180 deg/s, so the acquisition time of a
// viewpoint plan is a computed figure rather than a guess.
#pragma once

#include <Eigen/Core>

#include "common/planar_pose.h"
#include "control/joint_trajectory.h"
#include "control/ur5_kinematics.h"

namespace control {

struct MotionLimits {
  double tool_linear_speed_mps = 1.0;  // of the tool0 origin
  double tool_angular_speed_radps = common::kPi;
  double tool_linear_accel_mps2 = 1.2;
  double tool_angular_accel_radps2 = 2.0 * common::kPi;
  JointVector joint_speed_radps = JointVector::Constant(common::kPi);  // UR5
  JointVector joint_accel_radps2 = JointVector::Constant(1.4);         // UR movej default
  // Throws std::invalid_argument naming the field for a limit that is not positive and finite.
  void Validate() const;
};

// Fastest such move within every limit. ds/dt and d2s/dt2 are capped by each joint (limit / |dq_j|) and by the
// tool: limit / max_s |dp/ds| for the linear and limit / max_s |dangle/ds| for the angular speed and
// acceleration, the maxima taken over 100 samples of the path (central differences of Forward) and refined around
// the largest. The tool acceleration bound neglects the path-curvature term p''(s) (ds/dt)^2, as UR's movej does;
// the tool speed bound is exact. q0 == q1 gives a zero-duration move. Throws std::invalid_argument for bad limits.
JointMove PlanJointMove(const Ur5Kinematics& kin, const JointVector& q0, const JointVector& q1,
                        const MotionLimits& limits);

}  // namespace control
