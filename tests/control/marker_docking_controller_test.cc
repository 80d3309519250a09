// The marker docking law (control/marker_docking_controller.h) in a kinematic loop: a holonomic base whose camera sees
// a marker fixed in the world. From starts around the station it reaches the docked pose within the tolerance; a
// wrong stated camera mounting (5 cm, 3 deg) still docks at the true pose, because the reference is recorded through
// the same mounting; the marker missing for lost_frames frames ends in marker_lost; a goal it cannot reach ends in
// timeout; the error is the base's pose toward the goal.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "control/marker_docking_controller.h"
#include "control/planar_controller.h"

namespace control {
namespace {

Eigen::Isometry3d Planar(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(x, y, 0.0));
  X.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return X;
}

// Camera at the base front, optical frame (z forward = base x, x right = -base y, y down = -base z).
Eigen::Isometry3d TrueBaseCamera() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.6, 0.0, 0.35);
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  X.linear() = R;
  return X;
}

// Marker on a wall at x = 2, facing -x (its z toward the room), at the camera's height.
Eigen::Isometry3d WorldMarker() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(2.0, 0.0, 0.35);
  Eigen::Matrix3d R;  // columns: marker x to the viewer's right (-y), y up (+z), z toward the room (-x)
  R << 0, 0, -1, -1, 0, 0, 0, 1, 0;
  X.linear() = R;
  return X;
}

struct LoopResult {
  MarkerDockingController::State state;
  common::PlanarPose base;
};

// Docked base pose: 0.4 m camera-to-marker, facing the marker.
const common::PlanarPose kDocked{2.0 - 0.4 - 0.6, 0.0, 0.0};

// half_fov_rad > 0: the camera sees the marker only within this horizontal angle of its optical axis.
LoopResult RunLoop(common::PlanarPose base, const Eigen::Isometry3d& stated_base_camera, MarkerDockingConfig config,
                   int blind_from = -1, int blind_frames = 0, double half_fov_rad = 0.0) {
  const Eigen::Isometry3d X_wm = WorldMarker(), X_bc_true = TrueBaseCamera();
  auto camera_marker = [&](const common::PlanarPose& b) {
    return (Planar(b.x, b.y, b.yaw) * X_bc_true).inverse() * X_wm;
  };
  // The reference is recorded once at the docked pose, through the stated mounting.
  const Eigen::Isometry3d ref = stated_base_camera * camera_marker(kDocked);
  MarkerDockingController controller(config, ref);
  const double dt = 0.05;
  MarkerDockingController::Output out;
  for (int k = 0; k < 2000; ++k) {
    bool blind = k >= blind_from && k < blind_from + blind_frames;
    const Eigen::Vector3d in_camera = camera_marker(base).translation();
    if (half_fov_rad > 0.0 && std::abs(std::atan2(in_camera.x(), in_camera.z())) > half_fov_rad) blind = true;
    std::optional<Eigen::Isometry3d> seen;
    if (!blind) seen = camera_marker(base);
    out = controller.Update(k * dt, seen, stated_base_camera);
    if (out.state != MarkerDockingController::State::kDocking) break;
    const double c = std::cos(base.yaw), s = std::sin(base.yaw);
    base.x += (c * out.twist.vx - s * out.twist.vy) * dt;
    base.y += (s * out.twist.vx + c * out.twist.vy) * dt;
    base.yaw += out.twist.wz * dt;
  }
  return {out.state, base};
}

TEST(MarkerDockingController, DocksFromStartsAroundTheStation) {
  MarkerDockingConfig config;
  for (const auto& start : {common::PlanarPose{-1.0, 0.5, 0.4}, common::PlanarPose{0.2, -0.3, -0.3},
                            common::PlanarPose{-0.5, 0.0, 0.0}}) {
    const LoopResult r = RunLoop(start, TrueBaseCamera(), config);
    ASSERT_EQ(r.state, MarkerDockingController::State::kDocked);
    EXPECT_LT(std::hypot(r.base.x - kDocked.x, r.base.y - kDocked.y), config.position_tolerance_m);
    EXPECT_LT(std::abs(r.base.yaw - kDocked.yaw), config.yaw_tolerance_rad);
  }
}

TEST(MarkerDockingController, AWrongCameraMountingStillDocksAtTheTruePose) {
  Eigen::Isometry3d wrong = TrueBaseCamera();
  wrong.translation() += Eigen::Vector3d(0.03, -0.04, 0.0);  // 5 cm
  wrong.rotate(Eigen::AngleAxisd(3.0 * M_PI / 180.0, Eigen::Vector3d(0.3, 0.9, 0.1).normalized()));
  MarkerDockingConfig config;
  const LoopResult r = RunLoop({-0.8, 0.4, 0.3}, wrong, config);
  ASSERT_EQ(r.state, MarkerDockingController::State::kDocked);
  // The stated error tolerance is in the (wrong) base frame; the true pose error is of the same size.
  EXPECT_LT(std::hypot(r.base.x - kDocked.x, r.base.y - kDocked.y), 2 * config.position_tolerance_m);
  EXPECT_LT(std::abs(r.base.yaw - kDocked.yaw), 2 * config.yaw_tolerance_rad);
  // With the wrong mounting but no reference recorded through it, the same law would stop elsewhere: the error
  // computed from the true reference through the wrong mounting is not zero at the docked pose.
  const Eigen::Isometry3d X_cm = (Planar(kDocked.x, kDocked.y, 0) * TrueBaseCamera()).inverse() * WorldMarker();
  const common::PlanarPose e = DockingError(wrong * X_cm, TrueBaseCamera() * X_cm);
  EXPECT_GT(std::hypot(e.x, e.y), 0.02);
}

TEST(MarkerDockingController, MarkerMissingTooLongIsMarkerLostAndShortGapsAreBridged) {
  MarkerDockingConfig config;
  config.lost_frames = 10;
  EXPECT_EQ(RunLoop({-1.0, 0.3, 0.2}, TrueBaseCamera(), config, 5, 9).state, MarkerDockingController::State::kDocked);
  EXPECT_EQ(RunLoop({-1.0, 0.3, 0.2}, TrueBaseCamera(), config, 5, 10).state,
            MarkerDockingController::State::kMarkerLost);
}

// From 50 deg off the station's normal at 1.2 m, with a 58 deg wide camera: the plain proportional law turns to the
// docked heading while it translates and swings the camera off the marker; following the marker's bearing and
// slowing the translation that turns the line of sight keep it in view to the end.
TEST(MarkerDockingController, KeepsTheMarkerInViewFromLargeAttackAngles) {
  const double half_fov = 29.0 * M_PI / 180.0;
  const double a = 50.0 * M_PI / 180.0, d = 1.2;
  // Camera on the ray at 50 deg from the marker's normal (-x), looking at the marker.
  const Eigen::Vector2d marker(2.0, 0.0), ray(-std::cos(a), std::sin(a));
  const Eigen::Vector2d camera = marker + d * ray;
  const double yaw = std::atan2(-ray.y(), -ray.x());
  const common::PlanarPose start{camera.x() - 0.6 * std::cos(yaw), camera.y() - 0.6 * std::sin(yaw), yaw};
  MarkerDockingConfig plain;
  plain.bearing_blend_m = 0.0;
  plain.line_of_sight_rate_share = 0.0;
  EXPECT_EQ(RunLoop(start, TrueBaseCamera(), plain, -1, 0, half_fov).state, MarkerDockingController::State::kMarkerLost);
  const LoopResult r = RunLoop(start, TrueBaseCamera(), MarkerDockingConfig{}, -1, 0, half_fov);
  ASSERT_EQ(r.state, MarkerDockingController::State::kDocked);
  EXPECT_LT(std::hypot(r.base.x - kDocked.x, r.base.y - kDocked.y), 0.005);
}

TEST(MarkerDockingController, TimesOut) {
  MarkerDockingConfig config;
  config.timeout_s = 1.0;
  EXPECT_EQ(RunLoop({-2.0, 0.5, 0.2}, TrueBaseCamera(), config).state, MarkerDockingController::State::kTimeout);
}

TEST(MarkerDockingController, ErrorIsTheGoalInTheBaseFrameAndSpeedsAreLimited) {
  const Eigen::Isometry3d ref = Planar(1.0, 0.0, 0.0);
  // The marker seen 0.5 m farther and 0.2 m to the left than at the reference: the goal lies ahead-left.
  const common::PlanarPose e = DockingError(Planar(1.5, 0.2, 0.0), ref);
  EXPECT_NEAR(e.x, 0.5, 1e-12);
  EXPECT_NEAR(e.y, 0.2, 1e-12);
  EXPECT_NEAR(e.yaw, 0.0, 1e-12);
  // Turned by 0.1 rad: the goal is where the base must stand to see the marker as at the reference.
  const common::PlanarPose turned = DockingError(Planar(1.5, 0.2, 0.1), ref);
  EXPECT_NEAR(turned.x, 1.5 - std::cos(0.1), 1e-12);
  EXPECT_NEAR(turned.y, 0.2 - std::sin(0.1), 1e-12);
  EXPECT_NEAR(turned.yaw, 0.1, 1e-12);
  MarkerDockingConfig config;
  MarkerDockingController c(config, ref);
  const auto out = c.Update(0.0, Planar(3.0, 2.0, 1.0), Eigen::Isometry3d::Identity());
  EXPECT_NEAR(std::hypot(out.twist.vx, out.twist.vy), config.max_linear_mps, 1e-12);
  EXPECT_NEAR(out.twist.wz, config.max_angular_radps, 1e-12);
}

TEST(MarkerDockingController, SmallErrorsStillCommandTheMinimumSpeeds) {
  const Eigen::Isometry3d ref = Planar(1.0, 0.0, 0.0);
  MarkerDockingConfig config;
  MarkerDockingController c(config, ref);
  // 8 mm ahead and 0.4 deg turned: the proportional command (6.4 mm/s, 0.1 deg/s) is raised to the floors.
  const auto out = c.Update(0.0, Planar(1.008, 0.0, 0.007), Eigen::Isometry3d::Identity());
  EXPECT_NEAR(std::hypot(out.twist.vx, out.twist.vy), config.min_linear_mps, 1e-12);
  EXPECT_GT(out.twist.vx, 0.0);
  EXPECT_NEAR(std::abs(out.twist.wz), config.min_angular_radps, 1e-12);
  // Within the position tolerance the linear floor no longer applies.
  MarkerDockingController c2(config, ref);
  const auto near = c2.Update(0.0, Planar(1.002, 0.0, 0.0), Eigen::Isometry3d::Identity());
  EXPECT_LT(std::hypot(near.twist.vx, near.twist.vy), config.min_linear_mps);
}

TEST(MarkerDockingController, NeverClosesInOnTheMarkerBelowTheMinimumRange) {
  // Reference: the marker 1.0 m ahead. Now it is 0.9 m ahead and 0.3 m to the left: the goal lies ahead-left, but
  // the base is already nearer than 0.95 of the reference range, so it may not close in any further.
  const Eigen::Isometry3d ref = Planar(1.0, 0.0, 0.0);
  MarkerDockingConfig config;
  MarkerDockingController c(config, ref);
  const Eigen::Vector2d p(0.9, 0.3);
  const auto out = c.Update(0.0, Planar(p.x(), p.y(), 0.0), Eigen::Isometry3d::Identity());
  const double toward = (out.twist.vx * p.x() + out.twist.vy * p.y()) / p.norm();
  EXPECT_LE(toward, 1e-12);
  EXPECT_GT(std::hypot(out.twist.vx, out.twist.vy), 0.0);  // it still moves, around the marker
}

TEST(MarkerDockingController, InvalidConfigNamesTheField) {
  MarkerDockingConfig config;
  config.max_linear_mps = 0.0;
  try {
    MarkerDockingController c(config, Eigen::Isometry3d::Identity());
    FAIL() << "accepted max_linear_mps = 0";
  } catch (const ControllerConfigError& e) {
    EXPECT_EQ(e.field, "max_linear_mps");
  }
}

}  // namespace
}  // namespace control
