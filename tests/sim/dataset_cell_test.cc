// The dataset cell as the composer builds it: the UR5 model's forward kinematics equals control/'s DH
// kinematics (so kinematic labels mean what they say), the eye-in-hand camera sits at the model's hand-eye
// transform, the simulated arm tracks a planned move and settles at its end, and the part's ground-truth
// geometry (and its triangle mesh, the exact model of the BOP export) matches its MJCF.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "control/joint_move.h"
#include "control/ur5_kinematics.h"
#include "sim/instance_geometry.h"
#include "sim/offscreen_renderer.h"
#include "sim/simulated_arm.h"
#include "sim/world.h"
#include "sim_test_support.h"

namespace {

using sim_test::ScratchDir;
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

// One primitive of each kind, offset and turned, so that the mesh's frames and windings are all exercised.
constexpr char kPrimitivesModel[] = R"(
<mujoco model="primitives">
  <worldbody>
    <body name="primitives" pos="0 0 0">
      <geom name="box" type="box" size="0.01 0.02 0.03" pos="0.001 0.002 0.003" euler="10 20 30"/>
      <geom name="cylinder" type="cylinder" size="0.005 0.004" pos="0.03 0 0" euler="90 0 0"/>
      <geom name="sphere" type="sphere" size="0.006" pos="-0.03 0 0"/>
      <geom name="capsule" type="capsule" size="0.003 0.007" pos="0 0.04 0" euler="0 90 0"/>
    </body>
  </worldbody>
</mujoco>)";

double SignedVolume(const sim::TriangleMesh& m, size_t t0, size_t t1) {
  double v = 0;
  for (size_t t = t0; t < t1; ++t) {
    const auto& f = m.triangles[t];
    v += m.vertices[f[0]].dot(m.vertices[f[1]].cross(m.vertices[f[2]])) / 6;
  }
  return v;
}

TEST(DatasetCell, PartMeshIsItsPrimitivesClosedAndWoundOutwards) {
  ScratchDir dir;
  sim::SceneSpec spec;
  spec.scene_file = dir.Write("scene.xml", "<mujoco model=\"empty\"><worldbody/></mujoco>");
  spec.static_objects.push_back({"part", dir.Write("primitives.xml", kPrimitivesModel)});
  sim::World w(spec);
  const sim::InstanceGeometry g(w, "part");
  const int n = 64;
  const sim::TriangleMesh m = g.Mesh(n);
  // Box 8 / 12; cylinder 2 rings + 2 poles, 4n triangles; sphere n/2 - 1 rings; capsule n/2 rings (the equator
  // twice), each ring 2n triangles but the poles' n.
  const size_t rings_sphere = n / 2 - 1, rings_capsule = n / 2;
  ASSERT_EQ(m.vertices.size(), 8 + (2 * n + 2) + (rings_sphere * n + 2) + (rings_capsule * n + 2));
  ASSERT_EQ(m.triangles.size(), 12 + 4 * n + 2 * n * rings_sphere + 2 * n * rings_capsule);
  ASSERT_EQ(m.normals.size(), m.vertices.size());

  // Closed and consistently wound: every directed edge has its reverse exactly once.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, count] : edges) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u);
  }
  // Outwards: each primitive's signed volume is its (inscribed) volume, positive.
  const double r_cyl = 0.005, h_cyl = 0.008, r_sph = 0.006, r_cap = 0.003, h_cap = 0.014;
  const double polygon = 0.5 * n * std::sin(2 * M_PI / n);  // area of the n-gon in a unit circle
  EXPECT_NEAR(SignedVolume(m, 0, 12), 0.02 * 0.04 * 0.06, 1e-15);
  EXPECT_NEAR(SignedVolume(m, 12, 12 + 4 * n), polygon * r_cyl * r_cyl * h_cyl, 1e-15);
  const double sphere = SignedVolume(m, 12 + 4 * n, 12 + 4 * n + 2 * n * rings_sphere);
  EXPECT_GT(sphere, 0.99 * 4.0 / 3 * M_PI * std::pow(r_sph, 3));
  EXPECT_LT(sphere, 4.0 / 3 * M_PI * std::pow(r_sph, 3));
  const double capsule = SignedVolume(m, 12 + 4 * n + 2 * n * rings_sphere, m.triangles.size());
  const double capsule_true = 4.0 / 3 * M_PI * std::pow(r_cap, 3) + M_PI * r_cap * r_cap * h_cap;
  EXPECT_GT(capsule, 0.99 * capsule_true);
  EXPECT_LT(capsule, capsule_true);

  // Every vertex on the union's surface or inside it (buried in another primitive); none outside. The mesh
  // reaches the bounds: each primitive's axis is along a body axis but the box's, whose corners define its own.
  Eigen::AlignedBox3d mesh_bounds;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    EXPECT_LT(g.SignedDistance(m.vertices[i]), 1e-12) << i;
    EXPECT_NEAR(m.normals[i].norm(), 1.0, 1e-12);
    mesh_bounds.extend(m.vertices[i]);
  }
  EXPECT_LT((mesh_bounds.min() - g.bounds().min()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((mesh_bounds.max() - g.bounds().max()).cwiseAbs().maxCoeff(), 1e-12);
  // A box corner's normal is the mean of its three faces' normals, whatever the split of the faces into
  // triangles: (-1, -1, -1) / sqrt(3) in the box's frame for corner 0, whose edges run along the box's axes.
  const Eigen::Vector3d ex = (m.vertices[1] - m.vertices[0]).normalized();
  const Eigen::Vector3d ey = (m.vertices[2] - m.vertices[0]).normalized();
  const Eigen::Vector3d ez = (m.vertices[4] - m.vertices[0]).normalized();
  EXPECT_LT((m.normals[0] + (ex + ey + ez) / std::sqrt(3.0)).norm(), 1e-12);

  // The cylinder: ring vertices at both ends are opposite each other across its axis: diameter sqrt(h^2 + d^2).
  double farthest = 0;
  for (size_t i = 8; i < 8 + 2 * n + 2; ++i)
    for (size_t j = i + 1; j < 8 + 2 * n + 2; ++j)
      farthest = std::max(farthest, (m.vertices[i] - m.vertices[j]).norm());
  EXPECT_NEAR(farthest, std::hypot(h_cyl, 2 * r_cyl), 1e-15);

  EXPECT_THROW(g.Mesh(6), std::invalid_argument);
  EXPECT_THROW(g.Mesh(10), std::invalid_argument);
}

TEST(DatasetCell, PrimitivesAreTheGeomsNamedAndPosedInTheBodyFrame) {
  ScratchDir dir;
  sim::SceneSpec spec;
  spec.scene_file = dir.Write("scene.xml", "<mujoco model=\"empty\"><worldbody/></mujoco>");
  spec.static_objects.push_back({"part", dir.Write("primitives.xml", kPrimitivesModel)});
  sim::World w(spec);
  const sim::InstanceGeometry g(w, "part");
  const std::vector<common::PrimitiveShape> p = g.Primitives();
  ASSERT_EQ(p.size(), 4u);
  using common::PrimitiveType;
  EXPECT_EQ(p[0].type, PrimitiveType::kBox);
  EXPECT_EQ(p[1].type, PrimitiveType::kCylinder);
  EXPECT_EQ(p[2].type, PrimitiveType::kSphere);
  EXPECT_EQ(p[3].type, PrimitiveType::kCapsule);
  EXPECT_NE(p[0].name.find("box"), std::string::npos) << p[0].name;
  EXPECT_NE(p[3].name.find("capsule"), std::string::npos) << p[3].name;
  EXPECT_LT((p[0].half_size - Eigen::Vector3d(0.01, 0.02, 0.03)).norm(), 1e-12);
  EXPECT_LT((p[0].pose.translation() - Eigen::Vector3d(0.001, 0.002, 0.003)).norm(), 1e-9);
  EXPECT_NEAR(p[1].radius_m, 0.005, 1e-12);
  EXPECT_NEAR(p[1].half_length_m, 0.004, 1e-12);
  EXPECT_NEAR(p[2].radius_m, 0.006, 1e-12);
  EXPECT_NEAR(p[3].radius_m, 0.003, 1e-12);
  EXPECT_NEAR(p[3].half_length_m, 0.007, 1e-12);
  // The cylinder's axis (euler 90 0 0) is the body's -y or +y; the capsule's (euler 0 90 0) the body's x.
  EXPECT_NEAR(std::abs(p[1].pose.linear().col(2).y()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(p[3].pose.linear().col(2).x()), 1.0, 1e-9);
  // Each shape's surface point along its local x and z lies on the instance's surface (poses agree with SignedDistance).
  for (const auto& s : p) {
    const Eigen::Vector3d e = s.LocalHalfExtents();
    for (const Eigen::Vector3d& local : {Eigen::Vector3d(e.x(), 0, 0), Eigen::Vector3d(0, 0, e.z())})
      EXPECT_NEAR(g.SignedDistance(s.pose * local), 0.0, 1e-9) << s.name;
  }
}

}  // namespace
