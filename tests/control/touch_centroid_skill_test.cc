#include "control/touch_centroid_skill.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "control/ur10_link_capsules.h"

namespace control {
namespace {

using common::kPi;
using common::PrimitiveShape;

Eigen::Isometry3d Pose(const Eigen::Vector3d& t, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = t;
  return X;
}

Eigen::Isometry3d At(double x, double y, double z) { return Pose(Eigen::Vector3d(x, y, z)); }

// The docked AIMM of scenes/workshop.xml: dock_station at (-9.85, 3), its site dock_pose at (1.182, 0, 0) with
// xyaxes (-1 0 0, 0 -1 0): the base origin at (-8.668, 3, 0) facing -x (yaw pi). part_table: centre (-9.25, 4.1),
// 1.2 x 0.8 m, top at 0.80 m, near edge y = 3.70, 0.30 m from the base's right side (y = 3.40).
Eigen::Isometry3d WorldRobot() {
  return Pose(Eigen::Vector3d(-8.668, 3.0, 0.0), Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix());
}

// aimm.xml at lift 0, rotation 0: torso_column (0.35, 0, 0.95) + torso_shoulder (0, 0, 0.03) + right_ur10
// (0.05, -0.17, 0.17) with xyaxes "0.866025 0.5 0  0 0 1": DH frame 0 at (0.40, -0.17, 1.15), x = (cos 30, sin 30, 0),
// y = up, z = x cross y = (0.5, -0.866, 0), horizontal, 30 deg forward of -y.
Eigen::Matrix3d ArmAxes() {
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(c, s, 0);
  R.col(1) = Eigen::Vector3d(0, 0, 1);
  R.col(2) = R.col(0).cross(R.col(1));
  return R;
}
Eigen::Isometry3d RobotArmBase() { return Pose(Eigen::Vector3d(0.40, -0.17, 1.15), ArmAxes()); }
Eigen::Isometry3d WorldArmBase() { return WorldRobot() * RobotArmBase(); }

// n.p + d = 0 for the horizontal plane z = height (world), in the arm base frame.
Eigen::Vector4d TablePlane(double height) {
  const Eigen::Isometry3d X_world_armbase = WorldArmBase();
  const Eigen::Vector3d n_world(0, 0, 1);
  const Eigen::Vector3d n = X_world_armbase.linear().transpose() * n_world;
  const double d = n_world.dot(X_world_armbase.translation()) - height;
  return Eigen::Vector4d(n.x(), n.y(), n.z(), d);
}

// The robot's own body from aimm.xml (the base, the torso and the right arm's mount), in the arm base frame.
std::vector<PrimitiveShape> RobotShapes() {
  const Eigen::Isometry3d X_armbase_robot = RobotArmBase().inverse();
  std::vector<PrimitiveShape> s = {
      PrimitiveShape::Box("chassis_upper", At(0, 0, 0.375), Eigen::Vector3d(0.6, 0.4, 0.125)),
      PrimitiveShape::Box("column_base", At(0.35, 0, 0.725), Eigen::Vector3d(0.13, 0.13, 0.225)),
      PrimitiveShape::Box("torso_inner_column", At(0.35, 0, 0.62), Eigen::Vector3d(0.1, 0.1, 0.36)),
      PrimitiveShape::Cylinder("torso_turntable", At(0.35, 0, 1.00), 0.12, 0.02),
      PrimitiveShape::Box("shoulder_block", At(0.35, 0, 1.15), Eigen::Vector3d(0.12, 0.14, 0.13)),
      PrimitiveShape::Box("mount_right", Pose(Eigen::Vector3d(0.39, -0.1527, 1.15), ArmAxes()),
                          Eigen::Vector3d(0.1, 0.1, 0.02)),
  };
  for (auto& shape : s) shape.pose = X_armbase_robot * shape.pose;
  return s;
}

// A box part lying on the table: frame at its bottom centre (as models/parts/), yawed about the world z.
struct BoxPart {
  Eigen::Vector3d size;                // full extents, part frame
  Eigen::Vector3d foot_world;          // bottom centre
  double yaw_rad = 0.0;
};

TouchCentroidInput InputFor(const BoxPart& part, double table_height = 0.80) {
  TouchCentroidInput in;
  const Eigen::Isometry3d X_world_part =
      Pose(part.foot_world, Eigen::AngleAxisd(part.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  in.X_armbase_part = WorldArmBase().inverse() * X_world_part;
  in.centroid_part = Eigen::Vector3d(0, 0, part.size.z() / 2);
  in.part_shapes = {PrimitiveShape::Box("block", At(0, 0, part.size.z() / 2), part.size / 2)};
  in.table_plane_armbase = TablePlane(table_height);
  in.robot_shapes = RobotShapes();
  // A ready pose: the TCP 0.35 m above the table's near half, pointing down, elbow up (highest elbow of the IK
  // solutions), so the arm starts over the table rather than folded over the deck.
  const Eigen::Isometry3d X_armbase_world = WorldArmBase().inverse();
  const Eigen::Matrix3d down = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Isometry3d X_armbase_tool0 =
      X_armbase_world * Pose(Eigen::Vector3d(-9.10, 3.85, 1.15 + 0.22), down);
  const Ur5Kinematics kin(DhParameters::Ur10());
  double best_z = -1e9;
  for (const JointVector& q : kin.InverseAll(X_armbase_tool0)) {
    const double elbow_z = (WorldArmBase() * kin.LinkFrames(q)[2].translation()).z();
    const double wrist_z = (WorldArmBase() * kin.LinkFrames(q)[4].translation()).z();
    if (wrist_z < 1.15 + 0.22 + 0.05) continue;  // wrist above the flange: the wrist-down branch
    if (elbow_z > best_z) {
      best_z = elbow_z;
      in.q_current = q;
    }
  }
  EXPECT_GT(best_z, 1.2) << "no elbow-up ready pose";
  return in;
}

BoxPart ReachableBox() { return {Eigen::Vector3d(0.08, 0.05, 0.045), Eigen::Vector3d(-9.15, 3.95, 0.80), 0.35}; }

Eigen::Isometry3d FkTcp(const JointVector& q, double tcp_offset = kAimmTcpOffsetM) {
  return Ur5Kinematics(DhParameters::Ur10()).Forward(q) * At(0, 0, tcp_offset);
}

TEST(TouchCentroidSkill, BoxInReachTouchesItsCentroidAcrossTheNarrowSide) {
  const BoxPart part = ReachableBox();
  const TouchCentroidInput in = InputFor(part);
  const TouchCentroidConfig config;
  const auto t0 = std::chrono::steady_clock::now();
  const TouchPlan plan = PlanTouchCentroid(in, config);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("one plan: %.1f ms, %d candidate(s) checked, yaw %.1f deg, min clearance %.1f mm (%s)\n", ms,
              plan.candidates_tried, plan.yaw_rad * 180 / kPi, plan.min_clearance_m * 1e3,
              plan.min_clearance_pair.c_str());
  ASSERT_EQ(plan.status, TouchPlanStatus::kOk) << plan.reason;
  ASSERT_EQ(plan.waypoints.size(), 5u);
  const std::vector<std::string> names = {"approach", "pre_contact", "contact", "close", "retreat"};
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(plan.waypoints[i].name, names[i]);

  const Eigen::Vector3d centroid = in.X_armbase_part * in.centroid_part;
  const Eigen::Vector3d n = in.table_plane_armbase.head<3>().normalized();
  const Eigen::Isometry3d contact = FkTcp(plan.waypoints[2].q);
  EXPECT_LT((contact.translation() - centroid).norm(), 1e-6);
  EXPECT_LT((contact.translation() - plan.waypoints[2].X_armbase_tcp.translation()).norm(), 1e-6);
  EXPECT_GT(contact.linear().col(2).dot(-n), 1.0 - 1e-9);  // approach axis down the table normal
  // Fingers close along tool y: across the part's 50 mm side (its y axis), not the 80 mm one.
  const Eigen::Vector3d part_y = in.X_armbase_part.linear().col(1);
  EXPECT_GT(std::abs(contact.linear().col(1).dot(part_y)), std::cos(1e-3));
  EXPECT_NEAR(plan.closing_width_m, 0.05, 1e-9);
  // The close waypoint: same joints, fingers at the part's half width (pad faces 1 mm off their slide origin).
  EXPECT_EQ(plan.waypoints[3].q, plan.waypoints[2].q);
  EXPECT_NEAR(plan.waypoints[3].finger_opening_m, 0.025 - kAimmPadClosedOffsetM, 1e-9);
  EXPECT_NEAR(plan.waypoints[2].finger_opening_m, config.finger_open_m, 1e-12);
  // Approach and pre-contact straight above the contact along the normal.
  const Eigen::Isometry3d approach = FkTcp(plan.waypoints[0].q);
  const Eigen::Isometry3d pre = FkTcp(plan.waypoints[1].q);
  const Eigen::Isometry3d retreat = FkTcp(plan.waypoints[4].q);
  EXPECT_LT((approach.translation() - (centroid + config.approach_height_m * n)).norm(), 1e-6);
  EXPECT_LT((pre.translation() - (centroid + config.precontact_height_m * n)).norm(), 1e-6);
  EXPECT_LT((retreat.translation() - (centroid + config.retreat_height_m * n)).norm(), 1e-6);
  EXPECT_LT((approach.linear() - contact.linear()).norm(), 1e-6);
  // Clear of everything by the clearance.
  EXPECT_GE(plan.min_clearance_m, config.clearance_m);
  EXPECT_FALSE(plan.min_clearance_pair.empty());
  // One IK branch throughout: small joint steps between consecutive waypoints.
  for (size_t i = 0; i + 1 < plan.waypoints.size(); ++i) {
    const double step = (plan.waypoints[i + 1].q - plan.waypoints[i].q).cwiseAbs().maxCoeff();
    EXPECT_LT(step, 0.5) << plan.waypoints[i].name << " -> " << plan.waypoints[i + 1].name;
  }
  for (const auto& w : plan.waypoints) EXPECT_TRUE(config.limits.Contains(w.q)) << w.name;
}

TEST(TouchCentroidSkill, PartRotatedOnTheTableStillClosesAcrossItsNarrowSide) {
  BoxPart part = ReachableBox();
  part.yaw_rad = -1.1;
  part.size = Eigen::Vector3d(0.05, 0.09, 0.06);  // now the narrow side is the part's x
  const TouchCentroidInput in = InputFor(part);
  const TouchPlan plan = PlanTouchCentroid(in, TouchCentroidConfig{});
  ASSERT_EQ(plan.status, TouchPlanStatus::kOk) << plan.reason;
  const Eigen::Isometry3d contact = FkTcp(plan.waypoints[2].q);
  EXPECT_GT(std::abs(contact.linear().col(1).dot(in.X_armbase_part.linear().col(0))), std::cos(1e-3));
  EXPECT_NEAR(plan.closing_width_m, 0.05, 1e-9);
  EXPECT_LT((contact.translation() - in.X_armbase_part * in.centroid_part).norm(), 1e-6);
}

TEST(TouchCentroidSkill, PartOutOfReachIsUnreachable) {
  BoxPart part = ReachableBox();
  part.foot_world = Eigen::Vector3d(-9.60, 5.30, 0.80);  // ~2.2 m from the arm base: beyond the UR10's 1.3 m
  const TouchPlan plan = PlanTouchCentroid(InputFor(part), TouchCentroidConfig{});
  EXPECT_EQ(plan.status, TouchPlanStatus::kUnreachable);
  EXPECT_NE(plan.reason.find("no IK solution"), std::string::npos) << plan.reason;
  EXPECT_TRUE(plan.waypoints.empty());
}

TEST(TouchCentroidSkill, PartWiderThanTheOpenFingersCollidesWithTheFingers) {
  BoxPart part = ReachableBox();
  part.size = Eigen::Vector3d(0.11, 0.11, 0.045);  // the open pads are 2 (0.05 + 0.001) = 102 mm apart
  const TouchCentroidConfig config;
  const TouchPlan plan = PlanTouchCentroid(InputFor(part), config);
  ASSERT_EQ(plan.status, TouchPlanStatus::kInCollision) << plan.reason;
  EXPECT_NE(plan.min_clearance_pair.find("finger_"), std::string::npos) << plan.reason;
  EXPECT_NE(plan.min_clearance_pair.find("part:block"), std::string::npos) << plan.reason;
  EXPECT_LT(plan.min_clearance_m, config.clearance_m);
  EXPECT_GT(plan.candidates_tried, 1);  // every yaw was tried before giving up
}

TEST(TouchCentroidSkill, ATablePlaneAtTheCentroidCollidesWithTheTable) {
  const BoxPart part = ReachableBox();
  const TouchCentroidInput in = InputFor(part, 0.80 + part.size.z() / 2);
  const TouchPlan plan = PlanTouchCentroid(in, TouchCentroidConfig{});
  ASSERT_EQ(plan.status, TouchPlanStatus::kInCollision) << plan.reason;
  EXPECT_NE(plan.min_clearance_pair.find("vs table"), std::string::npos) << plan.reason;
  EXPECT_NE(plan.failed_at.find("contact"), std::string::npos) << plan.failed_at;
}

TEST(TouchCentroidSkill, ARobotShapeOverThePartBlocksTheApproach) {
  const BoxPart part = ReachableBox();
  TouchCentroidInput in = InputFor(part);
  const Eigen::Vector3d centroid = in.X_armbase_part * in.centroid_part;
  const Eigen::Vector3d n = in.table_plane_armbase.head<3>().normalized();
  // A 40 cm sphere ("the other arm") centred 0.25 m above the centroid: every yaw's approach or descent meets it.
  in.robot_shapes.push_back(PrimitiveShape::Sphere("left_arm", Pose(centroid + 0.25 * n), 0.2));
  const TouchPlan plan = PlanTouchCentroid(in, TouchCentroidConfig{});
  ASSERT_EQ(plan.status, TouchPlanStatus::kInCollision) << plan.reason;
  EXPECT_NE(plan.min_clearance_pair.find("robot:left_arm"), std::string::npos) << plan.reason;
}

TEST(TouchCentroidSkill, ClearanceIsHonouredAtTheWaypointsAndMoves) {
  // The open pads pass 26 mm beside the 50 mm side, and the fingertips (at the centroid) are 22.5 mm above the
  // table: a 30 mm clearance cannot be met, a 20 mm one can.
  TouchCentroidConfig config;
  config.clearance_m = 0.03;
  const TouchPlan plan = PlanTouchCentroid(InputFor(ReachableBox()), config);
  EXPECT_EQ(plan.status, TouchPlanStatus::kInCollision) << plan.reason;
  config.clearance_m = 0.02;
  const TouchPlan ok = PlanTouchCentroid(InputFor(ReachableBox()), config);
  ASSERT_EQ(ok.status, TouchPlanStatus::kOk) << ok.reason;
  EXPECT_GE(ok.min_clearance_m, 0.02);
  EXPECT_NEAR(ok.min_clearance_m, 0.0225, 1e-6);  // the fingertips over the table, exactly
}

TEST(TouchCentroidSkill, MovesExecuteThePlanFromTheCurrentPose) {
  const TouchCentroidInput in = InputFor(ReachableBox());
  const TouchPlan plan = PlanTouchCentroid(in, TouchCentroidConfig{});
  ASSERT_EQ(plan.status, TouchPlanStatus::kOk) << plan.reason;
  MotionLimits limits;
  const std::vector<JointMove> moves = TouchPlanMoves(plan, in.q_current, limits);
  ASSERT_EQ(moves.size(), plan.waypoints.size());
  EXPECT_EQ(moves.front().q0, in.q_current);
  for (size_t i = 0; i < moves.size(); ++i) {
    EXPECT_EQ(moves[i].q1, plan.waypoints[i].q);
    if (i > 0) {
      EXPECT_EQ(moves[i].q0, plan.waypoints[i - 1].q);
    }
  }
  EXPECT_GT(moves[1].duration_s, 0.0);   // approach -> pre_contact
  EXPECT_EQ(moves[3].duration_s, 0.0);   // close: the gripper alone moves
  TouchPlan failed = plan;
  failed.status = TouchPlanStatus::kInCollision;
  EXPECT_THROW(TouchPlanMoves(failed, in.q_current, limits), std::invalid_argument);
}

TEST(TouchCentroidSkill, ConfigValidationNamesTheField) {
  TouchCentroidConfig c;
  c.precontact_height_m = 0.2;  // above the approach
  try {
    c.Validate();
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("approach_height_m"), std::string::npos) << e.what();
  }
  c = TouchCentroidConfig{};
  c.finger_open_m = 0.06;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = TouchCentroidConfig{};
  c.yaw_step_rad = 0.0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  TouchCentroidInput in = InputFor(ReachableBox());
  in.part_shapes.clear();
  EXPECT_THROW(PlanTouchCentroid(in, TouchCentroidConfig{}), std::invalid_argument);
}

// The capsules contain the housing cylinders they are built from (sampled on the cylinders' rims).
TEST(Ur10LinkCapsules, ContainTheirHousingsWithTheMargin) {
  const std::vector<LinkCapsule> caps = Ur10LinkCapsules(0.005);
  ASSERT_EQ(caps.size(), 8u);
  struct Cyl { const char* name; Eigen::Vector3d a, b; double r; };
  const std::vector<Cyl> cyl = {
      {"pan", {0, -0.0873, 0}, {0, 0, 0}, 0.075},
      {"shoulder", {0, 0, -0.088}, {0, 0, 0.298}, 0.075},
      {"upper_arm", {0.582, 0, 0.220941}, {0.027, 0, 0.220941}, 0.06},
      {"elbow", {0, 0, -0.017}, {0, 0, 0.292}, 0.062},
      {"forearm", {0.5423, 0, 0.049041}, {0.0323, 0, 0.049041}, 0.045},
      {"wrist_1", {0, -0.1739, 0}, {0, 0, 0}, 0.046},
      {"wrist_2", {0, 0, 0}, {0, 0.1727, 0}, 0.046},
      {"wrist_3", {0, 0, -0.1492}, {0, 0, 0.025}, 0.0465},
  };
  for (size_t i = 0; i < cyl.size(); ++i) {
    const LinkCapsule& c = caps[i];
    ASSERT_EQ(c.name, cyl[i].name);
    const Eigen::Vector3d u = (cyl[i].b - cyl[i].a).normalized();
    const Eigen::Vector3d v = u.unitOrthogonal(), w = u.cross(v);
    double worst = 1e9;
    for (int k = 0; k < 64; ++k) {
      const double t = 2 * kPi * k / 64;
      for (const Eigen::Vector3d& end : {cyl[i].a, cyl[i].b}) {
        const Eigen::Vector3d p = end + cyl[i].r * (std::cos(t) * v + std::sin(t) * w);
        const Eigen::Vector3d ab = c.b - c.a;
        const double s = ab.squaredNorm() > 0 ? std::clamp((p - c.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        worst = std::min(worst, c.radius_m - (c.a + s * ab - p).norm());
      }
    }
    EXPECT_GT(worst, -1e-12) << c.name;  // rims inside
    EXPECT_LT(worst, 1e-9) << c.name;    // and tight: the rim touches the capsule exactly (inset formula)
  }
}

TEST(AimmGripperShapes, FingersStraddleTheCentrePlaneAtTheOpening) {
  const GripperShapes g = AimmGripperShapes(0.03);
  ASSERT_EQ(g.fingers.size(), 4u);
  for (const auto& f : g.fingers) {
    if (f.name.rfind("finger_", 0) != 0) continue;
    const double inner = std::abs(f.pose.translation().y()) - f.half_size.y();
    EXPECT_NEAR(inner, 0.03 + kAimmPadClosedOffsetM, 1e-12) << f.name;
    EXPECT_NEAR(f.pose.translation().z() + f.half_size.z(), kAimmTcpOffsetM, 1e-12) << f.name;  // tips at the TCP
  }
  EXPECT_THROW(AimmGripperShapes(0.051), std::invalid_argument);
}

}  // namespace
}  // namespace control
