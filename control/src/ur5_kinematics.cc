#include "control/ur5_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "rotation_angle.h"

namespace control {
namespace {

using common::kPi;
using common::WrapAngle;

// The IK keeps a solution only if Forward reproduces the target this closely.
constexpr double kVerifyTolerance = 1e-9;
// Below this |sin q5| the wrist axes 4 and 6 are parallel and q6 is taken as given.
constexpr double kWristSingularSin = 1e-9;
// Closed-form cosines a few ulps outside [-1, 1] are boundary poses, not unreachable ones.
constexpr double kCosineSlack = 1e-9;

Eigen::Isometry3d DhTransform(double q, double d, double a, double alpha) {
  Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
  A.linear() = (Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  A.translation() = Eigen::Vector3d(a * std::cos(q), a * std::sin(q), d);
  return A;
}

Eigen::Matrix3d Rz(double q) { return Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
Eigen::Matrix3d Ry(double q) { return Eigen::AngleAxisd(q, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

bool Near(double x, double target) { return std::abs(x - target) < 1e-12; }

}  // namespace

DhParameters DhParameters::Ur5() {
  DhParameters p;
  p.d = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
  p.a = {0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
  p.alpha = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};
  return p;
}

DhParameters DhParameters::Ur10() {
  DhParameters p;
  p.d = {0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922};
  p.a = {0.0, -0.612, -0.5723, 0.0, 0.0, 0.0};
  p.alpha = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};
  return p;
}

JointLimits JointLimits::Ur5() { return JointLimits{}; }

bool JointLimits::Contains(const JointVector& q) const {
  return (q.array() >= lower.array()).all() && (q.array() <= upper.array()).all();
}

Ur5Kinematics::Ur5Kinematics(DhParameters dh) : dh_(dh) {
  const auto& al = dh_.alpha;
  const bool structure = Near(al[0], kPi / 2) && Near(al[1], 0) && Near(al[2], 0) && Near(al[3], kPi / 2) &&
                         Near(al[4], -kPi / 2) && Near(al[5], 0) && dh_.a[0] == 0 && dh_.a[3] == 0 &&
                         dh_.a[4] == 0 && dh_.a[5] == 0 && dh_.d[1] == 0 && dh_.d[2] == 0;
  if (!structure)
    throw std::invalid_argument(
        "Ur5Kinematics: DhParameters must have the UR structure (alpha = pi/2, 0, 0, pi/2, -pi/2, 0; "
        "a1 = a4 = a5 = a6 = 0; d2 = d3 = 0)");
  if (dh_.a[1] == 0 || dh_.a[2] == 0 || dh_.d[5] == 0)
    throw std::invalid_argument("Ur5Kinematics: a2, a3 and d6 must be non-zero");
}

Eigen::Isometry3d Ur5Kinematics::Forward(const JointVector& q) const { return LinkFrames(q)[6]; }

std::array<Eigen::Isometry3d, 7> Ur5Kinematics::LinkFrames(const JointVector& q) const {
  std::array<Eigen::Isometry3d, 7> X;
  X[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) X[i + 1] = X[i] * DhTransform(q(i), dh_.d[i], dh_.a[i], dh_.alpha[i]);
  return X;
}

// Derivation (frame k = DH frame k, c_i = cos q_i, s_i = sin q_i):
//  * z1 = (s1, -c1, 0) is horizontal, and the wrist centre p05 = p06 - d6 z6 lies in the plane z1 . p = d4
//    (the shoulder offset), which fixes q1 up to the two shoulder branches.
//  * R_1_6 = Rz(q2+q3+q4) Ry(-q5) Rz(q6), whose last row (s5 c6, -s5 s6, c5) is z1 . (x6, y6, z6): q5 up to the
//    wrist flip (sign of s5), then q6. (Hawkins takes c5 from the position, z1 . p06 = d4 + d6 c5; same value.)
//  * Removing Ry(-q5) Rz(q6) leaves Rz(q2+q3+q4); removing the wrist offsets from p16 leaves the wrist-1 centre
//    p14 = (a2 c2 + a3 c23, a2 s2 + a3 s23, d4), a planar two-link problem for q2, q3 (elbow up/down).
std::vector<JointVector> Ur5Kinematics::InverseAll(const Eigen::Isometry3d& X_base_tool0,
                                                   double q6_when_singular) const {
  const auto& d = dh_.d;
  const auto& a = dh_.a;
  const Eigen::Matrix3d R06 = X_base_tool0.linear();
  const Eigen::Vector3d p06 = X_base_tool0.translation();
  const Eigen::Vector3d p05 = p06 - d[5] * R06.col(2);

  std::vector<JointVector> solutions;
  const double reach_xy = std::hypot(p05.x(), p05.y());
  if (reach_xy < std::abs(d[3]) * (1.0 - kCosineSlack) || reach_xy == 0.0) return solutions;
  const double psi = std::atan2(p05.y(), p05.x());
  const double beta = std::asin(std::clamp(d[3] / reach_xy, -1.0, 1.0));

  for (const double q1 : {psi + beta, psi + kPi - beta}) {
    const Eigen::Vector3d z1(std::sin(q1), -std::cos(q1), 0.0);
    // Row 3 of R_1_6 = (s5 c6, -s5 s6, c5). With q1 from the wrist centre, z1 . z6 equals the position form
    // (z1 . p06 - d4) / d6 exactly; atan2 of the row keeps full precision near the wrist singularity, where
    // acos(c5) would lose half the digits.
    const double r31 = z1.dot(R06.col(0)), r32 = z1.dot(R06.col(1)), r33 = z1.dot(R06.col(2));
    const double abs_s5 = std::hypot(r31, r32);
    const Eigen::Isometry3d X16 = DhTransform(q1, d[0], a[0], dh_.alpha[0]).inverse() * X_base_tool0;
    const Eigen::Matrix3d R16 = X16.linear();
    const Eigen::Vector3d p16 = X16.translation();

    for (const double sign5 : {1.0, -1.0}) {
      const double q5 = std::atan2(sign5 * abs_s5, r33);
      const double s5 = std::sin(q5), c5 = std::cos(q5);
      double q6 = q6_when_singular;
      if (abs_s5 >= kWristSingularSin) q6 = std::atan2(-r32 / (sign5 * abs_s5), r31 / (sign5 * abs_s5));
      const Eigen::Matrix3d R14_z = R16 * Rz(-q6) * Ry(q5);  // = Rz(q2 + q3 + q4)
      const double q234 = std::atan2(R14_z(1, 0), R14_z(0, 0));
      const Eigen::Vector3d p14 = p16 - Rz(q234) * Eigen::Vector3d(-d[5] * s5, -d[4], d[5] * c5);

      const double x = p14.x(), y = p14.y();
      const double c3_raw = (x * x + y * y - a[1] * a[1] - a[2] * a[2]) / (2.0 * a[1] * a[2]);
      if (std::abs(c3_raw) > 1.0 + kCosineSlack) continue;
      const double acos3 = std::acos(std::clamp(c3_raw, -1.0, 1.0));
      for (const double q3 : {acos3, -acos3}) {
        const double q2 = std::atan2(y, x) - std::atan2(a[2] * std::sin(q3), a[1] + a[2] * std::cos(q3));
        JointVector q;
        q << q1, q2, q3, q234 - q2 - q3, q5, q6;
        for (int j = 0; j < 6; ++j) q(j) = WrapAngle(q(j));

        const Eigen::Isometry3d X = Forward(q);
        if ((X.translation() - p06).norm() >= kVerifyTolerance) continue;
        if (RotationAngle(X.linear().transpose() * R06) >= kVerifyTolerance) continue;
        const bool duplicate = std::any_of(solutions.begin(), solutions.end(), [&](const JointVector& other) {
          for (int j = 0; j < 6; ++j)
            if (std::abs(WrapAngle(other(j) - q(j))) > 1e-9) return false;
          return true;
        });
        if (!duplicate) solutions.push_back(q);
      }
    }
  }
  return solutions;
}

JointVector DefaultIkJointWeights() {
  JointVector w;
  w << 3, 3, 2, 1, 1, 1;
  return w;
}

double WeightedJointDistance(const JointVector& a, const JointVector& b, const JointVector& weights) {
  return (weights.array() * (a - b).array().abs()).sum();
}

std::optional<JointVector> NearestEquivalentWithinLimits(const JointVector& q, const JointLimits& limits,
                                                         const JointVector& q_reference) {
  JointVector out;
  for (int j = 0; j < 6; ++j) {
    // Equivalent angles q + 2 pi k; start from the one nearest the reference and step outwards until both
    // directions have left the limits.
    const double nearest = q_reference(j) + WrapAngle(q(j) - q_reference(j));
    std::optional<double> best;
    for (int k = 0; k <= 8 && !best; ++k) {
      for (const double candidate : {nearest + 2.0 * kPi * k, nearest - 2.0 * kPi * k}) {
        if (candidate < limits.lower(j) || candidate > limits.upper(j)) continue;
        if (!best || std::abs(candidate - q_reference(j)) < std::abs(*best - q_reference(j))) best = candidate;
      }
    }
    if (!best) return std::nullopt;
    out(j) = *best;
  }
  return out;
}

std::vector<JointVector> RankIkSolutions(const std::vector<JointVector>& solutions, const JointLimits& limits,
                                         const JointVector& q_current, const JointVector& weights) {
  std::vector<JointVector> shifted;
  for (const JointVector& s : solutions)
    if (auto q = NearestEquivalentWithinLimits(s, limits, q_current)) shifted.push_back(*q);
  std::vector<double> cost;
  for (const JointVector& q : shifted) cost.push_back(WeightedJointDistance(q, q_current, weights));
  std::vector<size_t> order(shifted.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return cost[i] < cost[j]; });
  std::vector<JointVector> ranked;
  for (size_t i : order) ranked.push_back(shifted[i]);
  return ranked;
}

std::optional<JointVector> ChooseIkSolution(const std::vector<JointVector>& solutions, const JointLimits& limits,
                                            const JointVector& q_current) {
  std::vector<JointVector> ranked = RankIkSolutions(solutions, limits, q_current);
  if (ranked.empty()) return std::nullopt;
  return ranked.front();
}

}  // namespace control
