#include "control/ur5_kinematics.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace control {
namespace {

using common::kPi;
using common::WrapAngle;

JointVector Q(double a, double b, double c, double d, double e, double f) {
  JointVector q;
  q << a, b, c, d, e, f;
  return q;
}

// Rotation angle that stays accurate near 0 (acos of the trace does not).
double AngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  const Eigen::Matrix3d R = A.transpose() * B;
  const Eigen::Vector3d skew(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * skew.norm(), 0.5 * (R.trace() - 1.0));
}

double PoseError(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  return std::max((A.translation() - B.translation()).norm(), AngleBetween(A.linear(), B.linear()));
}

template <typename A, typename B>
bool SameModTwoPi(const A& a, const B& b, double tol) {
  for (Eigen::Index j = 0; j < a.size(); ++j)
    if (std::abs(WrapAngle(a(j) - b(j))) > tol) return false;
  return true;
}

TEST(Ur5Kinematics, ZeroConfigurationMatchesUrDh) {
  // At q = 0 UR's DH arm is stretched along -x with the wrist offsets along -y: a well-known check value.
  const Ur5Kinematics kin;
  const Eigen::Isometry3d X = kin.Forward(JointVector::Zero());
  EXPECT_NEAR(X.translation().x(), -0.425 - 0.39225, 1e-12);
  EXPECT_NEAR(X.translation().y(), -(0.10915 + 0.0823), 1e-12);
  EXPECT_NEAR(X.translation().z(), 0.089159 - 0.09465, 1e-12);
}

TEST(Ur5Kinematics, LinkFramesChainToForward) {
  const Ur5Kinematics kin;
  const JointVector q = Q(0.3, -1.2, 0.9, -0.4, 1.1, 2.0);
  const auto frames = kin.LinkFrames(q);
  EXPECT_TRUE(frames[0].isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_LT(PoseError(frames[6], kin.Forward(q)), 1e-15);
  // Frame 1 sits on the shoulder axis at the shoulder height whatever q1 is.
  EXPECT_NEAR(frames[1].translation().z(), 0.089159, 1e-12);
  EXPECT_NEAR(frames[1].translation().head<2>().norm(), 0.0, 1e-12);
  // Frame 2 is the elbow, a2 = 0.425 from the shoulder.
  EXPECT_NEAR((frames[2].translation() - frames[1].translation()).norm(), 0.425, 1e-12);
}

TEST(Ur5Kinematics, RejectsNonUrStructure) {
  DhParameters dh = DhParameters::Ur5();
  dh.alpha[1] = 0.1;
  EXPECT_THROW(Ur5Kinematics{dh}, std::invalid_argument);
  dh = DhParameters::Ur5();
  dh.d[5] = 0.0;
  EXPECT_THROW(Ur5Kinematics{dh}, std::invalid_argument);
}

TEST(Ur5Kinematics, InverseRoundTripsAtRandomConfigurations) {
  const Ur5Kinematics kin;
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int total_solutions = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    JointVector q;
    for (int j = 0; j < 6; ++j) q(j) = angle(rng);
    const Eigen::Isometry3d target = kin.Forward(q);
    const std::vector<JointVector> solutions = kin.InverseAll(target);
    ASSERT_FALSE(solutions.empty()) << "trial " << trial;
    ASSERT_LE(solutions.size(), 8u);
    bool contains_original = false;
    for (const JointVector& s : solutions) {
      EXPECT_LT(PoseError(kin.Forward(s), target), 1e-8) << "trial " << trial;
      for (int j = 0; j < 6; ++j) {
        EXPECT_GT(s(j), -kPi);
        EXPECT_LE(s(j), kPi);
      }
      contains_original = contains_original || SameModTwoPi(s, q, 1e-6);
    }
    EXPECT_TRUE(contains_original) << "trial " << trial << " q = " << q.transpose();
    total_solutions += static_cast<int>(solutions.size());
  }
  // A generic pose inside the workspace has all eight branches.
  EXPECT_GT(total_solutions, 1500 * 6);
}

// The AIMM's arms (paper 002) are UR10s: the same closed form with UR10 CB3 lengths.
TEST(Ur5Kinematics, Ur10ForwardAndInverseRoundTrip) {
  const Ur5Kinematics kin(DhParameters::Ur10());
  const Eigen::Isometry3d zero = kin.Forward(JointVector::Zero());
  EXPECT_NEAR(zero.translation().x(), -0.612 - 0.5723, 1e-12);
  EXPECT_NEAR(zero.translation().y(), -(0.163941 + 0.0922), 1e-12);
  EXPECT_NEAR(zero.translation().z(), 0.1273 - 0.1157, 1e-12);
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 500; ++trial) {
    JointVector q;
    for (int j = 0; j < 6; ++j) q(j) = angle(rng);
    const Eigen::Isometry3d target = kin.Forward(q);
    const std::vector<JointVector> solutions = kin.InverseAll(target);
    ASSERT_FALSE(solutions.empty()) << "trial " << trial;
    bool contains_original = false;
    for (const JointVector& s : solutions) {
      EXPECT_LT(PoseError(kin.Forward(s), target), 1e-8) << "trial " << trial;
      contains_original = contains_original || SameModTwoPi(s, q, 1e-6);
    }
    EXPECT_TRUE(contains_original) << "trial " << trial << " q = " << q.transpose();
  }
  // Beyond the UR10's reach (1.18 m from the shoulder) there is no solution.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.4, 0.0, 0.1273);
  EXPECT_TRUE(kin.InverseAll(far).empty());
}

TEST(Ur5Kinematics, NearSingularWristIsHandled) {
  const Ur5Kinematics kin;
  for (const double q5 : {0.0, 1e-12, -3e-10, 1e-7}) {
    const JointVector q = Q(0.4, -1.3, 1.5, -0.9, q5, 0.7);
    const Eigen::Isometry3d target = kin.Forward(q);
    const std::vector<JointVector> solutions = kin.InverseAll(target, 0.7);
    ASSERT_FALSE(solutions.empty()) << "q5 = " << q5;
    bool found = false;
    for (const JointVector& s : solutions) {
      EXPECT_LT(PoseError(kin.Forward(s), target), 1e-8) << "q5 = " << q5;
      // Only q4 + q6 is defined at the singularity; with q6 given, the original is recovered.
      found = found || (SameModTwoPi(s.head<3>(), q.head<3>(), 1e-6) &&
                        std::abs(WrapAngle(s(3) + s(5) - q(3) - q(5))) < 1e-6);
    }
    EXPECT_TRUE(found) << "q5 = " << q5;
  }
  // Exactly singular: q6 is the caller's choice.
  const Eigen::Isometry3d target = kin.Forward(Q(0.4, -1.3, 1.5, -0.9, 0.0, 0.7));
  for (const JointVector& s : kin.InverseAll(target, 0.0))
    if (std::abs(std::sin(s(4))) < 1e-9) {
      EXPECT_EQ(s(5), 0.0);
    }
}

TEST(Ur5Kinematics, UnreachablePoseHasNoSolution) {
  const Ur5Kinematics kin;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(0.0, -1.5, 0.1);
  EXPECT_TRUE(kin.InverseAll(far).empty());
  far.translation() = Eigen::Vector3d(1.5, 0.0, 0.0);
  EXPECT_TRUE(kin.InverseAll(far).empty());
}

TEST(JointLimits, Ur5LimitsAndContains) {
  const JointLimits limits = JointLimits::Ur5();
  for (int j = 0; j < 6; ++j) {
    EXPECT_DOUBLE_EQ(limits.lower(j), -2 * kPi);
    EXPECT_DOUBLE_EQ(limits.upper(j), 2 * kPi);
    EXPECT_DOUBLE_EQ(limits.max_speed_radps(j), kPi);
  }
  EXPECT_TRUE(limits.Contains(JointVector::Constant(2 * kPi)));
  EXPECT_FALSE(limits.Contains(Q(0, 0, 0, 0, 0, 6.3)));
}

TEST(ChooseIkSolution, PicksNearestWeightedSolution) {
  const JointVector current = Q(0.1, -1.0, 1.0, 0.0, 0.5, 0.0);
  // `near_wrist` differs only in the wrist (weight 1), `near_base` only in the base (weight 3) by the same amount.
  const JointVector near_wrist = Q(0.1, -1.0, 1.0, 0.6, 0.5, 0.0);
  const JointVector near_base = Q(0.7, -1.0, 1.0, 0.0, 0.5, 0.0);
  const auto chosen = ChooseIkSolution({near_base, near_wrist}, JointLimits::Ur5(), current);
  ASSERT_TRUE(chosen.has_value());
  EXPECT_TRUE(chosen->isApprox(near_wrist));
}

TEST(ChooseIkSolution, ShiftsByTwoPiTowardTheCurrentConfiguration) {
  const JointVector current = Q(0, 0, 0, 0, 0, 5.9);
  const JointVector wrapped = Q(0, 0, 0, 0, 0, -0.3);  // = 5.983 on the real joint
  const auto chosen = ChooseIkSolution({wrapped}, JointLimits::Ur5(), current);
  ASSERT_TRUE(chosen.has_value());
  EXPECT_NEAR((*chosen)(5), -0.3 + 2 * kPi, 1e-12);
}

TEST(ChooseIkSolution, RespectsLimits) {
  JointLimits limits = JointLimits::Ur5();
  limits.lower(0) = -0.5;
  limits.upper(0) = 0.5;
  const JointVector current = JointVector::Zero();
  const JointVector outside = Q(1.0, 0, 0, 0, 0, 0);       // no 2 pi equivalent in [-0.5, 0.5]
  const JointVector farther = Q(0.4, 0.8, 0, 0, 0, 0);     // within limits, farther away
  const auto chosen = ChooseIkSolution({outside, farther}, limits, current);
  ASSERT_TRUE(chosen.has_value());
  EXPECT_TRUE(chosen->isApprox(farther));
  EXPECT_FALSE(ChooseIkSolution({outside}, limits, current).has_value());

  // The shift toward the current configuration must stay within limits: 3.0 - 2 pi would be nearer to -2.5
  // but is below a lower limit of -3.
  limits = JointLimits::Ur5();
  limits.lower(1) = -3.0;
  const auto shifted = ChooseIkSolution({Q(0, 3.0, 0, 0, 0, 0)}, limits, Q(0, -2.5, 0, 0, 0, 0));
  ASSERT_TRUE(shifted.has_value());
  EXPECT_NEAR((*shifted)(1), 3.0, 1e-12);
}

}  // namespace
}  // namespace control
