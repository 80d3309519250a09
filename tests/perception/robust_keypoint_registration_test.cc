#include "perception/robust_keypoint_registration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

namespace perception {
namespace {

// Sofa-sized benchmark keypoint set, object frame (origin on the floor, z up).
std::vector<Eigen::Vector3d> SofaKeypoints(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> x(-0.9, 0.9), y(-0.45, 0.45), z(0.0, 0.85);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(x(rng), y(rng), z(rng));
  return pts;
}

Eigen::Isometry3d RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-common::kPi, common::kPi), pos(-3.0, 3.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d axis = Eigen::Vector3d(pos(rng), pos(rng), pos(rng)).normalized();
  X.linear() = Eigen::AngleAxisd(angle(rng), axis).toRotationMatrix();
  X.translation() = Eigen::Vector3d(pos(rng), pos(rng), std::abs(pos(rng)));
  return X;
}

double RotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return common::RadToDeg(Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
}

double TranslationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

std::vector<Eigen::Vector3d> Transform(const Eigen::Isometry3d& X, const std::vector<Eigen::Vector3d>& pts,
                                       double noise_sigma, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, noise_sigma);
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : pts) out.push_back(X * p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  return out;
}

TEST(RobustKeypointRegistration, RecoversPoseFromNoisyInliers) {
  std::mt19937 rng(1);
  const auto source = SofaKeypoints(10, rng);
  const Eigen::Isometry3d X_true = RandomPose(rng);
  const auto target = Transform(X_true, source, 0.003, rng);
  const RegistrationResult r = RegisterWithCorrespondences(source, target, RegistrationConfig{});
  ASSERT_EQ(r.status, RegistrationStatus::kOk) << r.message;
  EXPECT_EQ(r.inliers, std::vector<int>({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_LT(TranslationError(r.X_target_source, X_true), 0.01);
  EXPECT_LT(RotationErrorDeg(r.X_target_source, X_true), 0.5);
  EXPECT_GT(r.rms_residual_m, 0.001);  // noise sigma 3 mm per axis: rms ~ 5 mm
  EXPECT_LT(r.rms_residual_m, 0.01);
  EXPECT_TRUE(r.message.empty());
}

TEST(RobustKeypointRegistration, ExactDataGivesExactPoseAndProperRotation) {
  std::mt19937 rng(2);
  const auto source = SofaKeypoints(6, rng);
  const Eigen::Isometry3d X_true = RandomPose(rng);
  const auto target = Transform(X_true, source, 0.0, rng);
  const RegistrationResult r = RegisterWithCorrespondences(source, target, RegistrationConfig{});
  ASSERT_EQ(r.status, RegistrationStatus::kOk) << r.message;
  EXPECT_TRUE(r.X_target_source.isApprox(X_true, 1e-9));
  EXPECT_NEAR(r.X_target_source.linear().determinant(), 1.0, 1e-12);
  EXPECT_LT(r.rms_residual_m, 1e-9);
}

TEST(RobustKeypointRegistration, NeverReturnsAReflection) {
  // A mirrored target is best fitted by a reflection; the solver must still return a rotation.
  std::mt19937 rng(3);
  const auto source = SofaKeypoints(8, rng);
  std::vector<Eigen::Vector3d> target;
  for (const auto& p : source) target.emplace_back(p.x(), p.y(), -p.z());
  RegistrationConfig config;
  config.noise_bound_m = 10.0;  // accept everything so only the fit is tested
  const RegistrationResult r = RegisterWithCorrespondences(source, target, config);
  ASSERT_EQ(r.status, RegistrationStatus::kOk) << r.message;
  EXPECT_NEAR(r.X_target_source.linear().determinant(), 1.0, 1e-9);
  EXPECT_TRUE(r.X_target_source.linear().isUnitary(1e-9));
}

// Gross outliers: uniform in a 3 m box around the object, but never near their true position.
void RunOutlierTrials(double outlier_fraction, int num_points, int trials, unsigned seed) {
  std::mt19937 rng(seed);
  const int num_outliers = static_cast<int>(std::round(outlier_fraction * num_points));
  for (int trial = 0; trial < trials; ++trial) {
    const auto source = SofaKeypoints(num_points, rng);
    const Eigen::Isometry3d X_true = RandomPose(rng);
    auto target = Transform(X_true, source, 0.002, rng);
    std::vector<int> order(num_points);
    for (int i = 0; i < num_points; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::set<int> outliers(order.begin(), order.begin() + num_outliers);
    std::uniform_real_distribution<double> box(-1.5, 1.5);
    for (int i : outliers) {
      const Eigen::Vector3d truth = target[i];
      do {
        target[i] = X_true.translation() + Eigen::Vector3d(box(rng), box(rng), box(rng));
      } while ((target[i] - truth).norm() < 0.3);
    }
    std::vector<int> true_inliers;
    for (int i = 0; i < num_points; ++i) {
      if (!outliers.count(i)) true_inliers.push_back(i);
    }

    const RegistrationResult r = RegisterWithCorrespondences(source, target, RegistrationConfig{});
    ASSERT_EQ(r.status, RegistrationStatus::kOk) << "trial " << trial << ": " << r.message;
    EXPECT_EQ(r.inliers, true_inliers) << "trial " << trial;
    EXPECT_LT(TranslationError(r.X_target_source, X_true), 0.02) << "trial " << trial;
    EXPECT_LT(RotationErrorDeg(r.X_target_source, X_true), 1.0) << "trial " << trial;
  }
}

TEST(RobustKeypointRegistration, FiftyPercentGrossOutliers) { RunOutlierTrials(0.5, 12, 30, 11); }

TEST(RobustKeypointRegistration, SixtyPercentGrossOutliers) { RunOutlierTrials(0.6, 15, 30, 12); }

// Beyond what GNC-TLS alone tolerates; the pairwise-consistency clique still isolates the inliers.
TEST(RobustKeypointRegistration, EightyPercentGrossOutliers) { RunOutlierTrials(0.8, 25, 20, 13); }

// Outliers that pass every pairwise test: a thin occluder shifts some keypoints by the same 11 cm, so
// all distances change by less than twice the bound and the clique is the whole set.
TEST(RobustKeypointRegistration, RejectsOutliersThatAgreePairwise) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 10; ++trial) {
    const auto source = SofaKeypoints(10, rng);
    const Eigen::Isometry3d X_true = RandomPose(rng);
    auto target = Transform(X_true, source, 0.002, rng);
    const Eigen::Vector3d shift = 0.11 * Eigen::Vector3d(1.0, -0.5, 0.3).normalized();
    for (int i : {1, 4, 7, 8}) target[i] += shift;
    const RegistrationResult r = RegisterWithCorrespondences(source, target, RegistrationConfig{});
    ASSERT_EQ(r.status, RegistrationStatus::kOk) << r.message;
    EXPECT_EQ(r.inliers, std::vector<int>({0, 2, 3, 5, 6, 9})) << "trial " << trial;
    EXPECT_LT(TranslationError(r.X_target_source, X_true), 0.02) << "trial " << trial;
    EXPECT_LT(RotationErrorDeg(r.X_target_source, X_true), 1.0) << "trial " << trial;
  }
}

TEST(RobustKeypointRegistration, MissingPointsAreSkipped) {
  std::mt19937 rng(4);
  const auto source = SofaKeypoints(10, rng);
  const Eigen::Isometry3d X_true = RandomPose(rng);
  auto target = Transform(X_true, source, 0.002, rng);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i : {0, 2, 3, 5, 7, 8}) target[i] = Eigen::Vector3d(nan, nan, nan);
  const RegistrationResult r = RegisterWithCorrespondences(source, target, RegistrationConfig{});
  ASSERT_EQ(r.status, RegistrationStatus::kOk) << r.message;
  EXPECT_EQ(r.inliers, std::vector<int>({1, 4, 6, 9}));
  EXPECT_LT(TranslationError(r.X_target_source, X_true), 0.02);
  EXPECT_LT(RotationErrorDeg(r.X_target_source, X_true), 1.0);
}

TEST(RobustKeypointRegistration, ReportsTooFewPoints) {
  std::mt19937 rng(5);
  const auto source = SofaKeypoints(5, rng);
  auto target = Transform(Eigen::Isometry3d::Identity(), source, 0.0, rng);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  target[0].x() = nan;
  target[3].z() = nan;
  target[4].y() = nan;
  const RegistrationResult r = RegisterWithCorrespondences(source, target, RegistrationConfig{});
  EXPECT_EQ(r.status, RegistrationStatus::kTooFewPoints);
  EXPECT_NE(r.message.find("2 valid"), std::string::npos) << r.message;
  EXPECT_EQ(RegisterWithCorrespondences({}, {}, RegistrationConfig{}).status, RegistrationStatus::kTooFewPoints);
}

TEST(RobustKeypointRegistration, ReportsTooFewInliersWhenNothingAgrees) {
  // Only two of five distances are preserved: the largest consistent set is a pair.
  const std::vector<Eigen::Vector3d> source = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  const std::vector<Eigen::Vector3d> target = {{0, 0, 0}, {1, 0, 0}, {0, 3, 0}, {0, 0, -4}, {5, 5, 5}};
  const RegistrationResult r = RegisterWithCorrespondences(source, target, RegistrationConfig{});
  EXPECT_EQ(r.status, RegistrationStatus::kTooFewInliers) << r.message;
}

TEST(RobustKeypointRegistration, ReportsCollinearInliersAsDegenerate) {
  std::vector<Eigen::Vector3d> source;
  for (int i = 0; i < 6; ++i) source.emplace_back(0.2 * i, 0.0, 0.5);
  std::mt19937 rng(6);
  const auto target = Transform(RandomPose(rng), source, 0.0, rng);
  const RegistrationResult r = RegisterWithCorrespondences(source, target, RegistrationConfig{});
  EXPECT_EQ(r.status, RegistrationStatus::kDegenerate) << r.message;
}

TEST(RobustKeypointRegistration, RejectsBadInput) {
  const std::vector<Eigen::Vector3d> three(3, Eigen::Vector3d::Zero()), two(2, Eigen::Vector3d::Zero());
  EXPECT_THROW(RegisterWithCorrespondences(three, two, RegistrationConfig{}), std::invalid_argument);
  RegistrationConfig bad;
  bad.noise_bound_m = 0.0;
  try {
    RegisterWithCorrespondences(three, three, bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("noise_bound_m"), std::string::npos) << e.what();
  }
  bad = RegistrationConfig{};
  bad.min_inliers = 2;
  EXPECT_THROW(Validate(bad), std::invalid_argument);
}

TEST(PlanarPoseFromIsometry, ExtractsGroundPositionAndWrappedYaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(common::DegToRad(170.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(1.5, -2.0, 0.4);
  common::PlanarPose p = PlanarPoseFromIsometry(X);
  EXPECT_DOUBLE_EQ(p.x, 1.5);
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_NEAR(p.yaw, common::DegToRad(170.0), 1e-12);

  X.linear() = Eigen::AngleAxisd(common::DegToRad(-100.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(PlanarPoseFromIsometry(X).yaw, common::DegToRad(-100.0), 1e-12);

  // A small tilt (object on a slightly uneven floor) must not change the heading.
  X.linear() = (Eigen::AngleAxisd(common::DegToRad(60.0), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(common::DegToRad(3.0), Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  EXPECT_NEAR(PlanarPoseFromIsometry(X).yaw, common::DegToRad(60.0), 1e-12);

  // Heading exactly backwards maps to +pi, the closed end of (-pi, pi].
  X.linear() = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  EXPECT_DOUBLE_EQ(PlanarPoseFromIsometry(X).yaw, common::kPi);
}

}  // namespace
}  // namespace perception
