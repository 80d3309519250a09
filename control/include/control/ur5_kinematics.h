// Forward and closed-form inverse kinematics of the UR5 (UR's standard DH, docs/dataset_cell_design.md), used to
// turn the observation poses of ref 003 (robot-assisted dataset preparation), Sec. 5.1 Eq. 5, into joint
// configurations. The inverse follows Hawkins 2013, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10".
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/planar_pose.h"
#include "control/joint_trajectory.h"

namespace control {

// Standard DH: A_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i); X_base_tool0 = A_1 ... A_6.
struct DhParameters {
  std::array<double, 6> d{};
  std::array<double, 6> a{};
  std::array<double, 6> alpha{};
  static DhParameters Ur5();
  static DhParameters Ur10();  // UR10 CB3 (the AIMM's arms, paper 002 Sec. 2.1)
};

// Defaults are the UR5 CB3 limits, so a default-constructed JointLimits is never uninitialised.
struct JointLimits {
  JointVector lower = JointVector::Constant(-2.0 * common::kPi);
  JointVector upper = JointVector::Constant(2.0 * common::kPi);
  JointVector max_speed_radps = JointVector::Constant(common::kPi);
  static JointLimits Ur5();
  bool Contains(const JointVector& q) const;  // lower <= q <= upper, inclusive
};

class Ur5Kinematics {
 public:
  // Throws std::invalid_argument when `dh` does not have the UR structure the closed form needs (alpha =
  // (pi/2, 0, 0, pi/2, -pi/2, 0), a1 = a4 = a5 = a6 = 0, d2 = d3 = 0, non-zero a2, a3, d6); lengths may differ
  // (UR10, UR3).
  explicit Ur5Kinematics(DhParameters dh = DhParameters::Ur5());

  Eigen::Isometry3d Forward(const JointVector& q) const;  // X_base_tool0
  // X_base_frame_k for k = 0..6 (DH frame k moves with joints 1..k; frame 0 = base, frame 6 = tool0).
  std::array<Eigen::Isometry3d, 7> LinkFrames(const JointVector& q) const;

  // All closed-form solutions (up to 8: shoulder left/right x wrist up/down x elbow up/down), angles wrapped to
  // (-pi, pi], each kept only if Forward reproduces the target to < 1e-9 m and < 1e-9 rad; duplicates (at the
  // elbow or wrist boundary) removed. Empty when the pose is out of reach. At the wrist singularity (sin q5 ~ 0)
  // only q4 + q6 is determined: q6 is set to q6_when_singular (pass the current q6 to keep the wrist still).
  std::vector<JointVector> InverseAll(const Eigen::Isometry3d& X_base_tool0, double q6_when_singular = 0.0) const;

  const DhParameters& dh() const { return dh_; }

 private:
  DhParameters dh_;
};

// Weights of WeightedJointDistance: the base, shoulder and elbow move the most mass and sweep the largest volume,
// so a solution that keeps them still is preferred over one that keeps the wrist still.
JointVector DefaultIkJointWeights();  // (3, 3, 2, 1, 1, 1)
double WeightedJointDistance(const JointVector& a, const JointVector& b,
                             const JointVector& weights = DefaultIkJointWeights());  // sum_j w_j |a_j - b_j|

// Each joint of `q` shifted by a multiple of 2 pi to the equivalent angle nearest q_reference that lies within
// `limits`; nullopt when some joint has no equivalent within limits.
std::optional<JointVector> NearestEquivalentWithinLimits(const JointVector& q, const JointLimits& limits,
                                                         const JointVector& q_reference);

// The solutions that have an equivalent within limits (shifted as above), sorted by WeightedJointDistance to
// q_current (stable, so ties keep the solver's order).
std::vector<JointVector> RankIkSolutions(const std::vector<JointVector>& solutions, const JointLimits& limits,
                                         const JointVector& q_current,
                                         const JointVector& weights = DefaultIkJointWeights());

// The first of RankIkSolutions; nullopt if no solution is within limits.
std::optional<JointVector> ChooseIkSolution(const std::vector<JointVector>& solutions, const JointLimits& limits,
                                            const JointVector& q_current);

}  // namespace control
