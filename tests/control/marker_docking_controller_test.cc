#include "control/marker_docking_controller.h"

#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "control/planar_controller.h"
#include "ideal_holonomic_robot.h"

namespace control {
namespace {

using common::PlanarPose;
using Status = MarkerDockingController::Status;
using testing::PositionError;
using testing::Step;

constexpr double kDt = 1.0 / 20.0;  // the IDS camera's frame rate (paper 002, Sec. 2.1.1)

Eigen::Isometry3d FromColumns(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z,
                              const Eigen::Vector3d& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = t;
  return X;
}

Eigen::Isometry3d BaseInWorld(const PlanarPose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  return X;
}

// The station: a marker 0.5 m up at x = 3, its face toward -x (OpenCV marker frame: x to the right as seen facing
// it, y up, z out of the face toward the viewer); the base docks at (2.2, 0) facing +x.
struct Station {
  Eigen::Isometry3d X_world_marker =
      FromColumns({0, -1, 0}, {0, 0, 1}, {-1, 0, 0}, {3.0, 0.0, 0.5});
  PlanarPose dock{2.2, 0.0, 0.0};
  // The docking camera at the base front, 0.4 m up, optical axis along base +x (x right = -y, y down = -z).
  Eigen::Isometry3d X_base_camera_true = FromColumns({0, -1, 0}, {0, 0, -1}, {1, 0, 0}, {0.55, 0.0, 0.4});

  Eigen::Isometry3d Observe(const PlanarPose& base) const {
    return (BaseInWorld(base) * X_base_camera_true).inverse() * X_world_marker;
  }
};

// The extrinsic as stated: 5 cm and 3 deg off the true one.
Eigen::Isometry3d WrongExtrinsic(const Eigen::Isometry3d& X_true) {
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.linear() = Eigen::AngleAxisd(common::DegToRad(3.0), Eigen::Vector3d(0.3, 0.5, 0.8).normalized()).toRotationMatrix();
  // In the optical frame: 3 cm to the right and 4 cm along the axis, so all 5 cm lie in the ground plane.
  delta.translation() = Eigen::Vector3d(0.03, 0.0, 0.04);
  return X_true * delta;
}

struct DockRun {
  PlanarPose pose;
  Status status = Status::kDocking;
  double t = 0.0;
  double max_speed = 0.0;
};

DockRun Dock(MarkerDockingController& c, const Station& s, const Eigen::Isometry3d& X_base_camera_stated,
             PlanarPose pose, double max_t = 120.0) {
  DockRun r;
  for (double t = 0.0; t < max_t; t += kDt) {
    const MarkerDockingController::Output out = c.Update(s.Observe(pose), X_base_camera_stated, t);
    r.status = out.status;
    r.t = t;
    if (out.status != Status::kDocking) break;
    r.max_speed = std::max({r.max_speed, std::abs(out.twist.vx), std::abs(out.twist.vy)});
    pose = Step(pose, out.twist, kDt);
  }
  r.pose = pose;
  return r;
}

TEST(MarkerDockingController, WrongExtrinsicCancelsAtTheRecordedReference) {
  const Station s;
  const Eigen::Isometry3d stated = WrongExtrinsic(s.X_base_camera_true);
  ASSERT_NEAR((stated.translation() - s.X_base_camera_true.translation()).norm(), 0.05, 1e-9);
  // Recorded once with the robot at the docked pose, with the same (wrong) extrinsic.
  const Eigen::Isometry3d ref = MarkerDockingController::RecordReference(s.Observe(s.dock), stated);
  const std::vector<PlanarPose> starts = {{1.5, 0.3, 0.25}, {1.6, -0.25, -0.3}, {1.2, 0.0, 0.4}, {2.0, 0.1, -0.1}};
  for (const PlanarPose& start : starts) {
    MarkerDockingController c(ref);
    const DockRun r = Dock(c, s, stated, start);
    ASSERT_EQ(r.status, Status::kDocked) << "from " << start.x << ", " << start.y << ", " << start.yaw;
    EXPECT_LT(PositionError(r.pose, s.dock), 0.01);
    EXPECT_LT(std::abs(common::AngleDiff(r.pose.yaw, s.dock.yaw)), 0.01);
    EXPECT_LE(r.max_speed, 0.15 + 1e-12);
    EXPECT_LT(r.t, 60.0);
  }
}

TEST(MarkerDockingController, AReferenceComputedFromTheStatedExtrinsicDocksWrong) {
  // The contrast: expecting the marker where the design drawing puts it (true geometry), while measuring it through
  // the wrong extrinsic, docks centimetres off. Recording the reference is what removes the calibration error.
  const Station s;
  const Eigen::Isometry3d stated = WrongExtrinsic(s.X_base_camera_true);
  const Eigen::Isometry3d drawn_ref = BaseInWorld(s.dock).inverse() * s.X_world_marker;
  MarkerDockingController c(drawn_ref);
  const DockRun r = Dock(c, s, stated, {1.5, 0.3, 0.25});
  ASSERT_EQ(r.status, Status::kDocked);
  EXPECT_GT(PositionError(r.pose, s.dock), 0.03);
}

TEST(MarkerDockingController, CorrectExtrinsicAndDrawnReferenceAgree) {
  const Station s;
  const Eigen::Isometry3d drawn_ref = BaseInWorld(s.dock).inverse() * s.X_world_marker;
  MarkerDockingController c(drawn_ref);
  const DockRun r = Dock(c, s, s.X_base_camera_true, {1.5, -0.3, -0.2});
  ASSERT_EQ(r.status, Status::kDocked);
  EXPECT_LT(PositionError(r.pose, s.dock), 0.006);
}

TEST(MarkerDockingController, ErrorIsTheDockedPoseInTheBaseFrame) {
  const Station s;
  MarkerDockingController c(MarkerDockingController::RecordReference(s.Observe(s.dock), s.X_base_camera_true));
  // 0.4 m short of the dock and 0.1 m to its left, heading 0: the dock is 0.4 m ahead and 0.1 m to the right.
  const auto out = c.Update(s.Observe({1.8, 0.1, 0.0}), s.X_base_camera_true, 0.0);
  EXPECT_NEAR(out.error_x_m, 0.4, 1e-9);
  EXPECT_NEAR(out.error_y_m, -0.1, 1e-9);
  EXPECT_NEAR(out.error_yaw_rad, 0.0, 1e-9);
  EXPECT_NEAR(out.twist.vx, 0.15, 1e-12);  // clamped
  EXPECT_NEAR(out.twist.vy, -0.08, 1e-12);  // 0.8 * -0.1
}

TEST(MarkerDockingController, MarkerLostStopsThenReportsAfterNMissedFrames) {
  const Station s;
  MarkerDockingConfig config;
  config.max_missed_frames = 5;
  MarkerDockingController c(MarkerDockingController::RecordReference(s.Observe(s.dock), s.X_base_camera_true), config);
  const PlanarPose pose{1.5, 0.0, 0.0};
  auto out = c.Update(s.Observe(pose), s.X_base_camera_true, 0.0);
  EXPECT_GT(out.twist.vx, 0.0);
  for (int k = 1; k <= 4; ++k) {
    out = c.Update(std::nullopt, s.X_base_camera_true, k * kDt);
    EXPECT_EQ(out.status, Status::kDocking) << k;
    EXPECT_EQ(out.twist.vx, 0.0);
    EXPECT_EQ(out.missed_frames, k);
  }
  // Seen again: the count restarts.
  out = c.Update(s.Observe(pose), s.X_base_camera_true, 5 * kDt);
  EXPECT_EQ(out.missed_frames, 0);
  for (int k = 1; k <= 5; ++k) out = c.Update(std::nullopt, s.X_base_camera_true, (5 + k) * kDt);
  EXPECT_EQ(out.status, Status::kMarkerLost);
  EXPECT_EQ(MarkerDockingController::StatusName(out.status), "marker_lost");
  // Final until Reset, even when the marker comes back.
  out = c.Update(s.Observe(pose), s.X_base_camera_true, 1.0);
  EXPECT_EQ(out.status, Status::kMarkerLost);
  EXPECT_EQ(out.twist.vx, 0.0);
  c.Reset();
  EXPECT_EQ(c.Update(s.Observe(pose), s.X_base_camera_true, 2.0).status, Status::kDocking);
}

TEST(MarkerDockingController, TimesOut) {
  const Station s;
  MarkerDockingConfig config;
  config.timeout_s = 2.0;
  MarkerDockingController c(MarkerDockingController::RecordReference(s.Observe(s.dock), s.X_base_camera_true), config);
  const DockRun r = Dock(c, s, s.X_base_camera_true, {1.0, 0.0, 0.0});
  EXPECT_EQ(r.status, Status::kTimeout);
  EXPECT_NEAR(r.t, 2.0, 2 * kDt);
}

TEST(MarkerDockingController, RejectsBadInput) {
  MarkerDockingConfig config;
  config.max_missed_frames = 0;
  try {
    MarkerDockingController c(Eigen::Isometry3d::Identity(), config);
    FAIL();
  } catch (const ControllerConfigError& e) {
    EXPECT_EQ(e.field, "max_missed_frames");
  }
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.linear() *= 2.0;
  EXPECT_THROW(MarkerDockingController{bad}, std::invalid_argument);
  MarkerDockingController c(Eigen::Isometry3d::Identity());
  c.Update(std::nullopt, Eigen::Isometry3d::Identity(), 1.0);
  EXPECT_THROW(c.Update(std::nullopt, Eigen::Isometry3d::Identity(), 0.5), std::invalid_argument);
}

TEST(UndockingController, BacksOutAlongTheDockedHeading) {
  UndockingController u;
  const PlanarPose docked{2.2, 0.5, 0.3};
  u.Start(docked);
  // Start slightly rotated and off the line: it backs out, restoring both.
  PlanarPose pose{2.21, 0.49, 0.35};
  UndockingController::Output out;
  int ticks = 0;
  for (; ticks < 2000; ++ticks) {
    out = u.Update(pose);
    if (out.status == UndockingController::Status::kUndocked) break;
    EXPECT_LE(out.twist.vx, 0.0 + 1e-3);  // backing
    pose = Step(pose, out.twist, kDt);
  }
  ASSERT_EQ(out.status, UndockingController::Status::kUndocked);
  const double c = std::cos(docked.yaw), s = std::sin(docked.yaw);
  const double along = c * (pose.x - docked.x) + s * (pose.y - docked.y);
  const double lateral = -s * (pose.x - docked.x) + c * (pose.y - docked.y);
  EXPECT_NEAR(along, -0.8, 0.025);
  EXPECT_LT(std::abs(lateral), 0.01);
  EXPECT_LT(std::abs(common::AngleDiff(pose.yaw, docked.yaw)), 0.01);
  EXPECT_LT(ticks * kDt, 12.0);
  EXPECT_THROW(UndockingController().Update(pose), std::logic_error);
}

}  // namespace
}  // namespace control
