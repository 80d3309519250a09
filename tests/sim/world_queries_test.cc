// The World's lookups and ground-truth queries (sim/world.h) on a small inline scene: Find* return the id of the
// named object of their own type and -1 otherwise, SitePose is the site's full pose, DeepestPenetration is 0 without
// contacts and the (negative) overlap of two interpenetrating boxes, and the offscreen size is the scene's
// <visual><global offwidth/offheight>. ArmChain picks one arm of a two-arm instance.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <optional>
#include <string>

#include "sim/world.h"
#include "sim_test_support.h"

namespace sim {
namespace {

// A 0.2 m box on a vertical hinge at (0, 0, 1), carrying a site and a 0.1 m ball at (0, 0.5, 1); a mocap box of the
// same size and a mocap ball of radius 0.12 m, both clear of it until a test places them.
constexpr char kScene[] = R"(
<mujoco model="queries">
  <visual>
    <global offwidth="800" offheight="600"/>
  </visual>
  <worldbody>
    <camera name="overview" pos="0 0 3"/>
    <body name="spinner" pos="0 0 1">
      <joint name="spin" type="hinge" axis="0 0 1"/>
      <geom name="spinner_geom" type="box" size="0.1 0.1 0.1" mass="1"/>
      <geom name="spinner_ball" type="sphere" size="0.1" pos="0 0.5 0" mass="1"/>
      <site name="tip" pos="0.3 0.1 0.2" euler="0 0 30"/>
    </body>
    <body name="block" mocap="true" pos="1 0 1">
      <geom name="block_geom" type="box" size="0.1 0.1 0.1"/>
    </body>
    <body name="ball" mocap="true" pos="1 1 1">
      <geom name="ball_geom" type="sphere" size="0.12"/>
    </body>
  </worldbody>
  <actuator>
    <velocity name="spin_servo" joint="spin" kv="1"/>
  </actuator>
</mujoco>)";

class WorldQueries : public ::testing::Test {
 protected:
  void SetUp() override {
    SceneSpec spec;
    spec.scene_file = dir_.Write("queries.xml", kScene);
    world_.emplace(spec);
  }
  int Id(mjtObj type, const char* name) const { return mj_name2id(world_->model(), type, name); }

  sim_test::ScratchDir dir_;
  std::optional<World> world_;
};

TEST_F(WorldQueries, FindReturnsTheIdOfItsOwnTypeAndMinusOneWhenAbsent) {
  const World& w = *world_;
  ASSERT_GE(Id(mjOBJ_CAMERA, "overview"), 0);
  EXPECT_EQ(w.FindCamera("overview"), Id(mjOBJ_CAMERA, "overview"));
  EXPECT_EQ(w.FindSite("tip"), Id(mjOBJ_SITE, "tip"));
  EXPECT_EQ(w.FindJoint("spin"), Id(mjOBJ_JOINT, "spin"));
  EXPECT_EQ(w.FindActuator("spin_servo"), Id(mjOBJ_ACTUATOR, "spin_servo"));
  EXPECT_GE(w.FindSite("tip"), 0);
  EXPECT_GE(w.FindJoint("spin"), 0);
  EXPECT_GE(w.FindActuator("spin_servo"), 0);
  // Absent names, and names of objects of another type.
  EXPECT_EQ(w.FindCamera("no_such_camera"), -1);
  EXPECT_EQ(w.FindSite("no_such_site"), -1);
  EXPECT_EQ(w.FindJoint("no_such_joint"), -1);
  EXPECT_EQ(w.FindActuator("no_such_actuator"), -1);
  EXPECT_EQ(w.FindCamera("tip"), -1);
  EXPECT_EQ(w.FindSite("spin"), -1);
  EXPECT_EQ(w.FindJoint("spin_servo"), -1);
  EXPECT_EQ(w.FindActuator("spin"), -1);
}

TEST_F(WorldQueries, SitePoseIsTheSitesPositionAndOrientation) {
  World& w = *world_;
  const int site = w.FindSite("tip");
  ASSERT_GE(site, 0);
  w.data()->qpos[w.model()->jnt_qposadr[w.FindJoint("spin")]] = 0.5;
  w.Forward();
  const Eigen::Isometry3d X = w.SitePose(site);
  EXPECT_EQ(X.translation(), w.SitePosition(site));
  // The body turned 0.5 rad about z at (0, 0, 1); the site sits at (0.3, 0.1, 0.2) on it, turned 30 degrees more.
  const Eigen::Matrix3d R_body = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d expected_p = Eigen::Vector3d(0, 0, 1) + R_body * Eigen::Vector3d(0.3, 0.1, 0.2);
  const Eigen::Matrix3d expected_R = Eigen::AngleAxisd(0.5 + M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR((X.translation() - expected_p).norm(), 0.0, 1e-12);
  EXPECT_NEAR((X.linear() - expected_R).norm(), 0.0, 1e-9) << X.linear();
}

TEST_F(WorldQueries, DeepestPenetrationIsZeroWithoutContacts) {
  World& w = *world_;
  w.Forward();  // the block 0.8 m clear of the spinner
  ASSERT_EQ(w.data()->ncon, 0);
  EXPECT_EQ(w.DeepestPenetration(), 0.0);
}

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

TEST_F(WorldQueries, DeepestPenetrationIsNegativeWhenTwoBoxesOverlap) {
  World& w = *world_;
  w.SetStaticPose("block", At(0.15, 0.0, 1.0));  // boxes spanning x in [-0.1, 0.1] and [0.05, 0.25]
  w.Forward();
  ASSERT_GT(w.data()->ncon, 0);
  EXPECT_LT(w.DeepestPenetration(), -0.01);
  EXPECT_GE(w.DeepestPenetration(), -0.05 - 1e-9);  // never deeper than the boxes overlap
}

TEST_F(WorldQueries, DeepestPenetrationIsTheDeepestOfAllContacts) {
  World& w = *world_;
  w.SetStaticPose("block", At(0.15, 0.0, 1.0));
  // The balls' centres 0.15 m apart against radii summing to 0.22 m: 7 cm deep, deeper than the boxes.
  w.SetStaticPose("ball", At(0.15, 0.5, 1.0));
  w.Forward();
  ASSERT_GT(w.data()->ncon, 1);
  EXPECT_NEAR(w.DeepestPenetration(), -0.07, 1e-9);
}

TEST_F(WorldQueries, ContactsAgainstCountsOnlyContactsWithGeomsNotAllowed) {
  World& w = *world_;
  const int spinner = Id(mjOBJ_GEOM, "spinner_geom"), ball = Id(mjOBJ_GEOM, "spinner_ball");
  const int block = Id(mjOBJ_GEOM, "block_geom"), other_ball = Id(mjOBJ_GEOM, "ball_geom");
  w.Forward();
  EXPECT_EQ(w.ContactsAgainst({spinner, ball}, {}), 0);  // nothing touches yet
  w.SetStaticPose("block", At(0.15, 0.0, 1.0));  // into the spinner's box
  w.Forward();
  EXPECT_GT(w.ContactsAgainst({spinner, ball}, {}), 0);
  EXPECT_EQ(w.ContactsAgainst({spinner, ball}, {block}), 0);  // the block is allowed
  EXPECT_EQ(w.ContactsAgainst({other_ball}, {}), 0);          // the other ball touches nothing
  EXPECT_GT(w.ContactsAgainst({block}, {}), 0);               // either side of a contact counts
  EXPECT_TRUE(w.GroundPlanes().empty());                      // this scene has no floor
}

TEST_F(WorldQueries, OffscreenSizeIsTheScenesOffscreenFramebuffer) {
  EXPECT_EQ(world_->offscreen_width(), 800);
  EXPECT_EQ(world_->offscreen_height(), 600);
}

// A robot with two arms in one instance (as the AIMM): World::ArmChain picks one arm's hinges, base first, skips
// joint-less bodies on the path, and names the body or joint when the chain is not an arm.
constexpr char kTwoArms[] = R"(
<mujoco model="two_arms">
  <worldbody>
    <body name="robot" pos="0 0 0.5">
      <joint name="lift" type="slide" axis="0 0 1"/>
      <geom type="box" size="0.1 0.1 0.1" mass="1"/>
      <body name="left_base" pos="0 0.2 0">
        <body name="left_link1">
          <joint name="left_j1" type="hinge" axis="0 0 1"/>
          <geom type="sphere" size="0.05" mass="1"/>
          <body name="left_tool0" pos="0.2 0 0">
            <joint name="left_j2" type="hinge" axis="0 1 0"/>
            <geom type="sphere" size="0.05" mass="1"/>
          </body>
        </body>
      </body>
      <body name="right_base" pos="0 -0.2 0">
        <body name="right_link1">
          <joint name="right_j1" type="hinge" axis="0 0 1"/>
          <geom type="sphere" size="0.05" mass="1"/>
          <body name="right_mount" pos="0.1 0 0">
            <body name="right_tool0" pos="0.1 0 0">
              <joint name="right_j2" type="hinge" axis="0 1 0"/>
              <joint name="right_unactuated" type="hinge" axis="1 0 0"/>
              <geom type="sphere" size="0.05" mass="1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="lift" joint="lift" kp="100"/>
    <position name="left_j1" joint="left_j1" kp="10"/>
    <position name="left_j2" joint="left_j2" kp="10"/>
    <position name="right_j1" joint="right_j1" kp="10"/>
    <position name="right_j2" joint="right_j2" kp="10"/>
  </actuator>
</mujoco>)";

TEST(WorldArmChain, PicksTheHingesOnThePathFromBaseToFlange) {
  sim_test::ScratchDir dir;
  SceneSpec spec;
  spec.scene_file = dir.Write("two_arms.xml", kTwoArms);
  const World w(spec);
  const auto id = [&](mjtObj t, const char* n) { return mj_name2id(w.model(), t, n); };
  const World::ArmHandles left = w.ArmChain("left_base", "left_tool0");
  EXPECT_EQ(left.base_body, id(mjOBJ_BODY, "left_base"));
  EXPECT_EQ(left.flange_body, id(mjOBJ_BODY, "left_tool0"));
  ASSERT_EQ(left.joint.size(), 2u);
  EXPECT_EQ(left.joint[0], id(mjOBJ_JOINT, "left_j1"));
  EXPECT_EQ(left.joint[1], id(mjOBJ_JOINT, "left_j2"));
  EXPECT_EQ(left.actuator[0], id(mjOBJ_ACTUATOR, "left_j1"));
  EXPECT_EQ(left.actuator[1], id(mjOBJ_ACTUATOR, "left_j2"));
  EXPECT_EQ(left.qpos_adr[1], w.model()->jnt_qposadr[left.joint[1]]);
  EXPECT_EQ(left.dof_adr[1], w.model()->jnt_dofadr[left.joint[1]]);
  // The base body's own joints (the slide on the robot's root) are not part of the chain.
  EXPECT_EQ(w.ArmChain("robot", "left_tool0").joint.size(), 2u);

  auto message = [&](const std::string& base, const std::string& flange) -> std::string {
    try {
      w.ArmChain(base, flange);
    } catch (const SceneError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message("left_base", "left_tool").find("left_tool"), std::string::npos);
  EXPECT_NE(message("left_base", "right_tool0").find("does not hang under"), std::string::npos);
  EXPECT_NE(message("right_base", "right_tool0").find("right_unactuated"), std::string::npos);
  EXPECT_NE(message("left_tool0", "left_tool0").find("no hinge joints"), std::string::npos);
}

}  // namespace
}  // namespace sim
