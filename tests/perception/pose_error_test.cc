#include "perception/pose_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A cylinder's side and caps, sampled at `n_around` equal angular steps so that turning it by a multiple of
// 2 pi / n_around about z maps the sample set onto itself.
std::vector<Eigen::Vector3d> CylinderSamples(double radius, double height, int n_around) {
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < n_around; ++k) {
    const double a = 2 * kPi * k / n_around;
    for (int j = 0; j <= 10; ++j) points.emplace_back(radius * std::cos(a), radius * std::sin(a), height * j / 10);
    for (int ring = 1; ring < 5; ++ring) {
      for (const double z : {0.0, height}) {
        points.emplace_back(radius * ring / 5 * std::cos(a), radius * ring / 5 * std::sin(a), z);
      }
    }
  }
  return points;
}

std::vector<Eigen::Vector3d> RandomBoxSamples(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) points.emplace_back(u(rng), 0.6 * u(rng), 0.3 * u(rng));
  return points;
}

Eigen::Isometry3d Pose(double roll, double pitch, double yaw, const Eigen::Vector3d& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = t;
  return X;
}

TEST(PoseErrorTest, IdenticalPosesHaveZeroError) {
  const auto points = RandomBoxSamples(500, 1);
  const Eigen::Isometry3d X = Pose(0.3, -0.2, 1.1, {0.6, -0.2, 0.8});
  EXPECT_NEAR(AddError(points, X, X), 0.0, 1e-12);
  EXPECT_NEAR(AddSError(points, X, X), 0.0, 1e-7);
}

TEST(PoseErrorTest, PureTranslationGivesItsLengthAsAdd) {
  const auto points = RandomBoxSamples(500, 2);
  const Eigen::Isometry3d X_true = Pose(0.1, 0.2, -2.0, {0.5, 0.1, 0.7});
  const Eigen::Vector3d t(0.003, -0.004, 0.012);  // 13 mm
  Eigen::Isometry3d X_est = X_true;
  X_est.translation() += t;
  EXPECT_NEAR(AddError(points, X_est, X_true), t.norm(), 1e-12);
  // ADD-S finds closer neighbours than the corresponding points, but not closer than zero.
  const double adds = AddSError(points, X_est, X_true);
  EXPECT_LE(adds, t.norm() + 1e-9);
  EXPECT_GT(adds, 0.0);
}

TEST(PoseErrorTest, RotationOfASymmetricCylinderAboutItsAxis) {
  constexpr int kAround = 72;
  const auto points = CylinderSamples(0.03, 0.05, kAround);
  const Eigen::Isometry3d X_true = Pose(0.2, -0.1, 0.4, {0.4, 0.3, 0.75});
  // Turned by 10 sample steps about the model's own axis: the same surface.
  const Eigen::Isometry3d X_est = X_true * Eigen::AngleAxisd(2 * kPi * 10 / kAround, Eigen::Vector3d::UnitZ());
  const double add = AddError(points, X_est, X_true);
  const double adds = AddSError(points, X_est, X_true);
  EXPECT_GT(add, 0.01);  // side points move by 2 r sin(50 deg / 2) = 25 mm
  EXPECT_NEAR(adds, 0.0, 1e-6);
  EXPECT_NEAR(AddOrAddSError(points, true, X_est, X_true), adds, 1e-12);
  EXPECT_NEAR(AddOrAddSError(points, false, X_est, X_true), add, 1e-12);
  // Turned about an axis across it, the cylinder is a different surface: ADD-S sees that.
  const Eigen::Isometry3d X_tilted = X_true * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX());
  EXPECT_GT(AddSError(points, X_tilted, X_true), 0.003);
}

TEST(PoseErrorTest, AddSNeverExceedsAdd) {
  const auto points = RandomBoxSamples(300, 3);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> angle(-kPi, kPi), shift(-0.05, 0.05);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Isometry3d X_true = Pose(angle(rng), angle(rng), angle(rng), {shift(rng), shift(rng), shift(rng)});
    const Eigen::Isometry3d X_est = Pose(angle(rng), angle(rng), angle(rng), {shift(rng), shift(rng), shift(rng)});
    EXPECT_LE(AddSError(points, X_est, X_true), AddError(points, X_est, X_true) + 1e-9) << i;
  }
}

TEST(PoseErrorTest, AcceptanceAtATenthOfTheDiameter) {
  EXPECT_TRUE(AddSAccepted(0.0099, 0.1));
  EXPECT_FALSE(AddSAccepted(0.0101, 0.1));
  EXPECT_TRUE(AddSAccepted(0.019, 0.1, 0.2));
  EXPECT_THROW(AddSAccepted(0.01, 0.0), std::invalid_argument);
  EXPECT_THROW(AddSAccepted(0.01, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(AddError({}, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(AddSError({}, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()), std::invalid_argument);
}

}  // namespace
}  // namespace perception
