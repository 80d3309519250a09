// The dataset cell as the composer builds it: the UR5 model's forward kinematics equals control/'s DH
// kinematics (so kinematic labels mean what they say), the eye-in-hand camera sits at the model's hand-eye
// transform, the simulated arm tracks a planned move and settles at its end, and the part's ground-truth
// geometry matches its MJCF.
#include <gtest/gtest.h>

#include <random>

#include "control/joint_move.h"
#include "control/ur5_kinematics.h"
#include "sim/instance_geometry.h"
#include "sim/offscreen_renderer.h"
#include "sim/simulated_arm.h"
#include "sim/world.h"
#include "sim_test_support.h"

namespace {

using sim_test::SourcePath;

sim::SceneSpec CellSpec() {
  sim::SceneSpec spec;
  spec.scene_file = SourcePath("scenes/dataset_cell.xml");
  spec.static_objects.push_back({"part_a0", SourcePath("models/connectors/a0.xml")});
  sim::ArticulatedSpec arm;
  arm.name = "ur5";
  arm.model_file = SourcePath("models/robots/ur5.xml");
  arm.base_position = {0.0, 0.0, 0.80};
  arm.tool_name = "d435_eye_in_hand";
  arm.tool_model_file = SourcePath("models/sensors/d435_eye_in_hand.xml");
  spec.articulated.push_back(arm);
  return spec;
}

void SetArm(sim::World& w, const control::JointVector& q) {
  const auto h = w.Arm("ur5");
  for (int i = 0; i < 6; ++i) w.data()->qpos[h.qpos_adr[i]] = q[i];
  w.Forward();
}

TEST(DatasetCell, ModelForwardKinematicsEqualsDh) {
  sim::World w(CellSpec());
  const auto h = w.Arm("ur5");
  ASSERT_EQ(h.joint.size(), 6u);
  const control::Ur5Kinematics kin;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  Eigen::Isometry3d X_world_base = Eigen::Isometry3d::Identity();
  X_world_base.translation() = Eigen::Vector3d(0, 0, 0.80);
  for (int trial = 0; trial < 200; ++trial) {
    control::JointVector q;
    for (int i = 0; i < 6; ++i) q[i] = u(rng);
    SetArm(w, q);
    const Eigen::Isometry3d sim_pose = w.BodyPose(h.flange_body);
    const Eigen::Isometry3d dh_pose = X_world_base * kin.Forward(q);
    EXPECT_LT((sim_pose.translation() - dh_pose.translation()).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((sim_pose.linear() - dh_pose.linear()).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(DatasetCell, CameraSitsAtTheModelsHandEyeTransform) {
  sim::World w(CellSpec());
  const int cam = w.CameraId("d435_eye_in_hand/color");
  control::JointVector q;
  q << 0.3, -1.2, 1.1, -0.4, 0.7, -0.2;
  SetArm(w, q);
  const auto cal = sim::CameraCalibrationOf(w.model(), w.data(), cam, 640, 480);
  const Eigen::Isometry3d X_ee_camera = w.BodyPose(w.Arm("ur5").flange_body).inverse() * cal.X_world_camera;
  // models/sensors/d435_eye_in_hand.xml: optical centre (0.015, 0, 0.033) in tool0, optical axes = tool0 axes.
  EXPECT_LT((X_ee_camera.translation() - Eigen::Vector3d(0.015, 0, 0.033)).norm(), 1e-9);
  EXPECT_LT((X_ee_camera.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_NEAR(cal.intrinsics.fx, 615.0, 2.0);  // D435 colour at 640 x 480
}

TEST(DatasetCell, SimulatedArmTracksAMoveAndSettles) {
  sim::World w(CellSpec());
  sim::SimulatedArm arm(&w, "ur5");
  control::JointVector q0, q1;
  q0 << -M_PI / 2, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  q1 = q0 + (control::JointVector() << 0.3, -0.2, 0.25, 0.2, -0.3, 0.5).finished();
  arm.TeleportTo(q0);
  const control::Ur5Kinematics kin;
  const control::JointMove move = control::PlanJointMove(kin, q0, q1, control::MotionLimits{});
  const sim::ArmMoveResult r = arm.Execute(move);
  ASSERT_FALSE(r.failure.has_value()) << *r.failure;
  EXPECT_GT(r.motion_s, 0.2);
  EXPECT_LT(r.settle_s, 1.0);
  EXPECT_LT((arm.TrueJointPositions() - q1).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(DatasetCell, EncoderOffsetMovesTheTrueArm) {
  sim::World w(CellSpec());
  sim::SimulatedArm arm(&w, "ur5");
  control::JointVector q0, offset;
  q0 << -M_PI / 2, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  offset << 0.01, -0.01, 0.01, -0.01, 0.01, -0.01;
  arm.SetJointOffsets(offset);
  arm.TeleportTo(q0);
  const control::JointMove move = control::PlanJointMove(control::Ur5Kinematics(), q0, q0, control::MotionLimits{});
  ASSERT_FALSE(arm.Execute(move).failure.has_value());
  EXPECT_LT((arm.TrueJointPositions() - (q0 + offset)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(DatasetCell, PartGeometryMatchesItsModel) {
  sim::World w(CellSpec());
  const sim::InstanceGeometry g(w, "part_a0");
  // models/README.md: A0 is 45.9 (x) x 14.5 (y) x 33.8 (z) mm, origin at the bounding box centre.
  const Eigen::Vector3d size = g.bounds().sizes();
  EXPECT_NEAR(size.x(), 0.0459, 1e-6);
  EXPECT_NEAR(size.y(), 0.0145, 1e-6);
  EXPECT_NEAR(size.z(), 0.0338, 1e-6);
  EXPECT_LT(g.bounds().center().norm(), 1e-6);
  EXPECT_LT(g.SignedDistance(Eigen::Vector3d::Zero()), 0.0);
  EXPECT_NEAR(g.SignedDistance(Eigen::Vector3d(0.0459 / 2 + 0.01, 0, 0)), 0.01, 1e-3);
  const auto samples = g.SampleSurface(0.001);
  ASSERT_GT(samples.size(), 1000u);
  for (const auto& s : samples) EXPECT_LT(std::abs(g.SignedDistance(s.point)), 1.1e-4);  // kept unless buried deeper than 0.1 mm
}

}  // namespace
