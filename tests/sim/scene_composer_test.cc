// Scene composition (sim/scene_composer.h) and the World's pose accessors (sim/world.h): the living
// room with shipped models composes and compiles, names are prefixed per instance, the model contract
// is enforced with errors naming file and field, and poses set per seed read back exactly.
#include "sim/scene_composer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "common/planar_pose.h"
#include "sim/world.h"
#include "sim_test_support.h"

namespace sim {
namespace {

using sim_test::Chair;
using sim_test::LivingRoom;
using sim_test::Omnibot;
using sim_test::ScratchDir;

// The living room with one static chair and one omnibot carrying a second chair.
SceneSpec TwoChairs() {
  SceneSpec spec;
  spec.scene_file = LivingRoom();
  spec.static_objects.push_back({"static_chair", Chair()});
  RobotSpec robot;
  robot.name = "bot";
  robot.model_file = Omnibot();
  robot.carried_name = "carried_chair";
  robot.carried_model_file = Chair();
  spec.robots.push_back(robot);
  return spec;
}

// Expects `fn` to throw SceneError and returns it (an empty error when it did not throw).
template <typename Fn>
SceneError CatchSceneError(Fn fn) {
  try {
    fn();
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected sim::SceneError";
  return SceneError("", "", "");
}

constexpr char kValidModel[] = R"(
<mujoco model="crate">
  <worldbody>
    <body name="crate" pos="0 0 0">
      <geom name="box" type="box" size="0.2 0.2 0.2" pos="0 0 0.203" contype="2" conaffinity="2" mass="3"/>
      <site name="kp_top" pos="0 0 0.403" size="0.01"/>
    </body>
  </worldbody>
</mujoco>)";

TEST(SceneComposer, LivingRoomWithStaticAndCarriedChairsCompiles) {
  World world(TwoChairs());
  const mjModel* m = world.model();
  // Every instance's names are prefixed; the model's local names do not leak into the scene.
  for (const char* site : {"static_chair/kp_foot_fl", "carried_chair/kp_foot_fl", "carried_chair/kp_back_tr",
                           "bot/wheel_0", "bot/payload"}) {
    EXPECT_GE(mj_name2id(m, mjOBJ_SITE, site), 0) << site;
  }
  EXPECT_LT(mj_name2id(m, mjOBJ_SITE, "kp_foot_fl"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "static_chair/seat"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "carried_chair/seat"), 0);
  EXPECT_LT(mj_name2id(m, mjOBJ_GEOM, "seat"), 0);
  EXPECT_EQ(world.KeypointSites("static_chair").size(), 10u);
  EXPECT_EQ(world.KeypointSites("carried_chair").size(), 10u);

  // Static furniture is mocap; the carried chair hangs under the robot but is its own instance.
  const int static_chair = world.BodyId("static_chair");
  const int carried = world.BodyId("carried_chair");
  const int bot = world.BodyId("bot");
  EXPECT_GE(m->body_mocapid[static_chair], 0);
  EXPECT_LT(m->body_mocapid[carried], 0);
  EXPECT_EQ(m->body_parentid[carried], bot);
  EXPECT_EQ(world.InstanceOfBody(carried), carried);
  EXPECT_EQ(world.InstanceOfBody(bot), bot);
  EXPECT_EQ(world.InstanceOfBody(static_chair), static_chair);
  const int carried_seat = mj_name2id(m, mjOBJ_GEOM, "carried_chair/seat");
  EXPECT_EQ(world.InstanceOfBody(m->geom_bodyid[carried_seat]), carried);

  // The robot has its three planar joints and velocity actuators.
  const World::RobotHandles h = world.Robot("bot");
  EXPECT_EQ(h.body, bot);
  EXPECT_EQ(m->nu, 3);
  EXPECT_GE(mj_name2id(m, mjOBJ_JOINT, "bot/yaw"), 0);
}

TEST(SceneComposer, DuplicateInstanceNameNamesTheSceneAndTheName) {
  SceneSpec spec = TwoChairs();
  spec.static_objects.push_back({"static_chair", Chair()});
  const SceneError e = CatchSceneError([&] { ComposeScene(spec); });
  EXPECT_EQ(e.file(), LivingRoom());
  EXPECT_EQ(e.field(), "instance name");
  EXPECT_NE(std::string(e.what()).find("static_chair"), std::string::npos) << e.what();

  // A carried piece of furniture shares the namespace with everything else.
  SceneSpec carried = TwoChairs();
  carried.robots[0].carried_name = "static_chair";
  const SceneError e2 = CatchSceneError([&] { ComposeScene(carried); });
  EXPECT_EQ(e2.field(), "instance name");
  EXPECT_NE(std::string(e2.what()).find("static_chair"), std::string::npos) << e2.what();
}

TEST(SceneComposer, MissingModelFileNamesTheModelFile) {
  ScratchDir dir;
  SceneSpec spec = TwoChairs();
  const std::string missing = dir.Path("no_such_model.xml");
  spec.static_objects.push_back({"ghost", missing});
  const SceneError e = CatchSceneError([&] { ComposeScene(spec); });
  EXPECT_EQ(e.file(), missing);
  EXPECT_EQ(e.field(), "file");
}

TEST(SceneComposer, MissingSceneFileNamesTheSceneFile) {
  ScratchDir dir;
  SceneSpec spec = TwoChairs();
  spec.scene_file = dir.Path("no_such_room.xml");
  const SceneError e = CatchSceneError([&] { ComposeScene(spec); });
  EXPECT_EQ(e.file(), spec.scene_file);
  EXPECT_EQ(e.field(), "file");
}

TEST(SceneComposer, ModelWithTwoTopLevelBodiesIsRejected) {
  ScratchDir dir;
  const std::string file = dir.Write("two_bodies.xml", R"(
<mujoco model="pair">
  <worldbody>
    <body name="pair" pos="0 0 0"><geom type="box" size="0.1 0.1 0.1" mass="1"/></body>
    <body name="second" pos="1 0 0"><geom type="box" size="0.1 0.1 0.1" mass="1"/></body>
  </worldbody>
</mujoco>)");
  SceneSpec spec = TwoChairs();
  spec.static_objects.push_back({"pair", file});
  const SceneError e = CatchSceneError([&] { ComposeScene(spec); });
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.field(), "<worldbody>");
  EXPECT_NE(std::string(e.what()).find("exactly one"), std::string::npos) << e.what();
}

TEST(SceneComposer, ModelWithoutBodyIsRejected) {
  ScratchDir dir;
  const std::string file = dir.Write("no_body.xml", R"(
<mujoco model="flat"><worldbody><geom type="box" size="0.1 0.1 0.1"/></worldbody></mujoco>)");
  SceneSpec spec = TwoChairs();
  spec.static_objects.push_back({"flat", file});
  const SceneError e = CatchSceneError([&] { ComposeScene(spec); });
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.field(), "<worldbody>");
}

TEST(SceneComposer, ModelWithJointIsRejected) {
  ScratchDir dir;
  const std::string hinge = dir.Write("hinged.xml", R"(
<mujoco model="hinged">
  <worldbody>
    <body name="hinged" pos="0 0 0">
      <joint name="door" type="hinge" axis="0 0 1"/>
      <geom type="box" size="0.1 0.1 0.1" mass="1"/>
    </body>
  </worldbody>
</mujoco>)");
  const std::string free = dir.Write("free.xml", R"(
<mujoco model="free">
  <worldbody>
    <body name="free" pos="0 0 0"><freejoint/><geom type="box" size="0.1 0.1 0.1" mass="1"/></body>
  </worldbody>
</mujoco>)");

  SceneSpec spec = TwoChairs();
  spec.static_objects.push_back({"hinged", hinge});
  const SceneError e = CatchSceneError([&] { ComposeScene(spec); });
  EXPECT_EQ(e.file(), hinge);
  EXPECT_EQ(e.field(), "<joint>");

  // The same contract holds for robots and carried furniture.
  SceneSpec robot = TwoChairs();
  robot.robots[0].carried_model_file = free;
  const SceneError e2 = CatchSceneError([&] { ComposeScene(robot); });
  EXPECT_EQ(e2.file(), free);
  EXPECT_EQ(e2.field(), "<freejoint>");
}

TEST(SceneComposer, FileThatIsNotMjcfIsRejected) {
  ScratchDir dir;
  const std::string not_xml = dir.Write("not_xml.xml", "<mujoco><worldbody><body name='x'>");
  const std::string not_mjcf = dir.Write("not_mjcf.xml", "<robot name='urdf'/>");
  for (const auto& [file, field] : {std::pair{not_xml, "file"}, std::pair{not_mjcf, "<mujoco>"}}) {
    SceneSpec spec = TwoChairs();
    spec.static_objects.push_back({"thing", file});
    const SceneError e = CatchSceneError([&] { ComposeScene(spec); });
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.field(), field);
  }
}

TEST(SceneComposer, TwoInstancesOfAModelShareItsAssetsAndCompile) {
  // Two static chairs and a carried one: the chair's materials are copied once and shared.
  SceneSpec spec = TwoChairs();
  spec.static_objects.push_back({"second_chair", Chair()});
  World world(spec);
  EXPECT_GE(mj_name2id(world.model(), mjOBJ_MATERIAL, "chair_wood"), 0);
  EXPECT_GE(mj_name2id(world.model(), mjOBJ_SITE, "second_chair/kp_back_tl"), 0);
}

TEST(SceneComposer, CustomModelFromTempFileComposes) {
  ScratchDir dir;
  SceneSpec spec;
  spec.scene_file = LivingRoom();
  spec.static_objects.push_back({"crate_a", dir.Write("crate.xml", kValidModel)});
  World world(spec);
  ASSERT_EQ(world.KeypointSites("crate_a").size(), 1u);
  EXPECT_EQ(world.model()->nu, 0);  // no robot, no actuators
}

// Asset files: the composed scene is compiled from memory, so the composer makes every `file` absolute,
// relative to the MJCF file that names it.

// A 16 x 8 PNG in `dir`/`relative` (folders created), returned as its absolute path.
std::string WritePng(const ScratchDir& dir, const std::string& relative) {
  const std::filesystem::path p = std::filesystem::absolute(dir.Path(relative));
  std::filesystem::create_directories(p.parent_path());
  cv::Mat img(8, 16, CV_8UC3, cv::Scalar(40, 120, 200));
  EXPECT_TRUE(cv::imwrite(p.string(), img));
  return p.lexically_normal().string();
}

std::string SceneWithTexture(const std::string& file, const std::string& compiler = "") {
  return R"(<mujoco model="textured_room">)" + compiler + R"(
  <asset>
    <texture name="room_tex" type="2d" file=")" + file + R"("/>
    <material name="room_mat" texture="room_tex"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1" material="room_mat" contype="1" conaffinity="1"/>
  </worldbody>
</mujoco>)";
}

std::string ModelWithTexture(const std::string& file) {
  return R"(<mujoco model="poster">
  <asset>
    <texture name="poster_print" type="2d" file=")" + file + R"("/>
    <material name="poster_paper" texture="poster_print"/>
  </asset>
  <worldbody>
    <body name="poster" pos="0 0 0">
      <geom name="board" type="box" size="0.3 0.01 0.4" pos="0 0 0.403" material="poster_paper" contype="2" conaffinity="2" mass="1"/>
    </body>
  </worldbody>
</mujoco>)";
}

// The compiled size of a named texture: proof that MuJoCo read the file.
std::pair<int, int> TextureSize(const World& w, const char* name) {
  const int t = mj_name2id(w.model(), mjOBJ_TEXTURE, name);
  if (t < 0) return {-1, -1};
  return {w.model()->tex_width[t], w.model()->tex_height[t]};
}

TEST(SceneComposerAssets, SceneTextureRelativeToTheSceneFileLoads) {
  ScratchDir dir;
  const std::string png = WritePng(dir, "textures/room.png");
  SceneSpec spec;
  spec.scene_file = dir.Write("room.xml", SceneWithTexture("textures/room.png"));
  const std::string xml = ComposeScene(spec);
  EXPECT_NE(xml.find("file=\"" + png + "\""), std::string::npos) << xml;
  World w(spec);
  EXPECT_EQ(TextureSize(w, "room_tex"), std::make_pair(16, 8));
}

TEST(SceneComposerAssets, ModelTextureIsResolvedFromTheModelsFolderNotTheScenes) {
  ScratchDir dir;
  // The model lives in a folder of its own; its texture path is relative to that folder.
  const std::string png = WritePng(dir, "models/textures/print.png");
  std::filesystem::create_directories(dir.Path("models/posters"));
  SceneSpec spec;
  spec.scene_file = LivingRoom();
  spec.static_objects.push_back({"poster_a", dir.Write("models/posters/poster.xml", ModelWithTexture("../textures/print.png"))});
  spec.static_objects.push_back({"poster_b", dir.Path("models/posters/poster.xml")});
  const std::string xml = ComposeScene(spec);
  EXPECT_NE(xml.find("file=\"" + png + "\""), std::string::npos) << xml;
  World w(spec);
  EXPECT_EQ(TextureSize(w, "poster_print"), std::make_pair(16, 8));
}

TEST(SceneComposerAssets, AbsolutePathsAreLeftAlone) {
  ScratchDir dir;
  const std::string png = WritePng(dir, "elsewhere/room.png");
  SceneSpec spec;
  spec.scene_file = dir.Write("room.xml", SceneWithTexture(png));
  EXPECT_NE(ComposeScene(spec).find("file=\"" + png + "\""), std::string::npos);
  World w(spec);
  EXPECT_EQ(TextureSize(w, "room_tex"), std::make_pair(16, 8));
}

TEST(SceneComposerAssets, CompilerTexturedirOfTheSceneIsHonouredOnce) {
  ScratchDir dir;
  const std::string png = WritePng(dir, "art/room.png");
  SceneSpec spec;
  spec.scene_file = dir.Write("room.xml", SceneWithTexture("room.png", "\n  <compiler texturedir=\"art\"/>"));
  const std::string xml = ComposeScene(spec);
  EXPECT_NE(xml.find("file=\"" + png + "\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find("texturedir"), std::string::npos) << "the folder must not apply a second time";
  World w(spec);
  EXPECT_EQ(TextureSize(w, "room_tex"), std::make_pair(16, 8));
}

TEST(SceneComposerAssets, MissingModelTextureNamesTheModelFileTheElementAndThePath) {
  ScratchDir dir;
  SceneSpec spec;
  spec.scene_file = LivingRoom();
  const std::string model = dir.Write("poster.xml", ModelWithTexture("prints/missing.png"));
  spec.static_objects.push_back({"poster_a", model});
  const SceneError e = CatchSceneError([&] { ComposeScene(spec); });
  EXPECT_EQ(e.file(), model);
  EXPECT_EQ(e.field(), "texture 'poster_print'");
  const std::string expected_path =
      (std::filesystem::absolute(dir.Path("prints/missing.png"))).lexically_normal().string();
  EXPECT_NE(std::string(e.what()).find("file not found: " + expected_path), std::string::npos) << e.what();
}

TEST(SceneComposerAssets, MissingSceneMeshNamesTheSceneFileAndTheMesh) {
  ScratchDir dir;
  SceneSpec spec;
  spec.scene_file = dir.Write("room.xml", R"(<mujoco model="room">
  <asset><mesh name="room_statue" file="statue.stl"/></asset>
  <worldbody><geom name="floor" type="plane" size="2 2 0.1"/></worldbody>
</mujoco>)");
  const SceneError e = CatchSceneError([&] { ComposeScene(spec); });
  EXPECT_EQ(e.file(), spec.scene_file);
  EXPECT_EQ(e.field(), "mesh 'room_statue'");
  EXPECT_NE(std::string(e.what()).find("file not found: "), std::string::npos) << e.what();
}

class WorldPoses : public ::testing::Test {
 protected:
  WorldPoses() : world_(TwoChairs()) {}
  World world_;
};

TEST_F(WorldPoses, RobotQposIsItsWorldPoseAcrossPlusMinusPi) {
  const World::RobotHandles h = world_.Robot("bot");
  const int carried = world_.BodyId("carried_chair");
  const double kPi = common::kPi;
  const std::vector<common::PlanarPose> poses = {
      {0.0, 0.0, 0.0},          {1.25, -0.8, 0.5},       {-2.0, 1.5, kPi - 1e-3}, {0.3, 0.4, -kPi + 1e-3},
      {-0.7, -1.1, kPi},        {2.1, 2.0, -2.5},        {0.0, -2.0, 3.0},        {0.5, 0.5, -3.0}};
  for (const auto& p : poses) {
    world_.SetRobotPose("bot", p);
    world_.Forward();
    const mjData* d = world_.data();
    EXPECT_DOUBLE_EQ(d->qpos[h.qpos_adr[0]], p.x);
    EXPECT_DOUBLE_EQ(d->qpos[h.qpos_adr[1]], p.y);
    EXPECT_DOUBLE_EQ(d->qpos[h.qpos_adr[2]], p.yaw);
    for (int body : {h.body, carried}) {
      const common::PlanarPose got = world_.BodyPlanarPose(body);
      EXPECT_NEAR(got.x, p.x, 1e-9) << "body " << body << " yaw " << p.yaw;
      EXPECT_NEAR(got.y, p.y, 1e-9) << "body " << body << " yaw " << p.yaw;
      EXPECT_NEAR(common::AngleDiff(got.yaw, p.yaw), 0.0, 1e-9) << "body " << body << " yaw " << p.yaw;
      EXPECT_GT(got.yaw, -kPi);
      EXPECT_LE(got.yaw, kPi);
      EXPECT_NEAR(world_.BodyPose(body).translation().z(), 0.0, 1e-12);
    }
  }
}

TEST_F(WorldPoses, UnwrappedRobotYawReadsBackWrapped) {
  world_.SetRobotPose("bot", {0.2, -0.3, 3.5});
  world_.Forward();
  const common::PlanarPose got = world_.BodyPlanarPose(world_.BodyId("bot"));
  EXPECT_NEAR(got.yaw, 3.5 - 2 * common::kPi, 1e-9);
}

TEST_F(WorldPoses, StaticMocapPoseRoundTrip) {
  const int body = world_.BodyId("static_chair");
  for (const common::PlanarPose& p :
       {common::PlanarPose{1.2, -0.7, 2.5}, common::PlanarPose{-2.4, 1.9, -2.9}, common::PlanarPose{0.0, 0.0, 0.0},
        common::PlanarPose{0.6, 0.5, common::kPi}}) {
    world_.SetStaticPose("static_chair", p);
    world_.Forward();
    const common::PlanarPose got = world_.BodyPlanarPose(body);
    EXPECT_NEAR(got.x, p.x, 1e-9);
    EXPECT_NEAR(got.y, p.y, 1e-9);
    EXPECT_NEAR(common::AngleDiff(got.yaw, p.yaw), 0.0, 1e-9);
    const Eigen::Isometry3d X = world_.BodyPose(body);
    EXPECT_NEAR(X.translation().z(), 0.0, 1e-12);
    EXPECT_NEAR(X.linear()(2, 2), 1.0, 1e-12);  // upright
  }
}

TEST_F(WorldPoses, SettingPosesOnTheWrongKindOfInstanceThrows) {
  EXPECT_THROW(world_.SetStaticPose("carried_chair", {0, 0, 0}), SceneError);
  EXPECT_THROW(world_.SetRobotPose("static_chair", {0, 0, 0}), SceneError);
  EXPECT_THROW(world_.SetStaticPose("no_such_chair", {0, 0, 0}), SceneError);
  EXPECT_THROW(world_.BodyId("no_such_body"), SceneError);
}

TEST_F(WorldPoses, KeypointModelIsInTheObjectFrameWherevertheInstanceStands) {
  // The chair's benchmark keypoints from models/README.md, in file (id) order.
  const std::vector<std::pair<std::string, Eigen::Vector3d>> expected = {
      {"kp_foot_fl", {0.225, 0.225, 0.003}},   {"kp_foot_fr", {0.225, -0.225, 0.003}},
      {"kp_foot_br", {-0.225, -0.225, 0.003}}, {"kp_foot_bl", {-0.225, 0.225, 0.003}},
      {"kp_seat_fl", {0.225, 0.225, 0.45}},    {"kp_seat_fr", {0.225, -0.225, 0.45}},
      {"kp_seat_br", {-0.19, -0.225, 0.45}},   {"kp_seat_bl", {-0.19, 0.225, 0.45}},
      {"kp_back_tl", {-0.2075, 0.225, 0.90}},  {"kp_back_tr", {-0.2075, -0.225, 0.90}}};

  auto check = [&](const perception::KeypointModel& km, const std::string& where) {
    EXPECT_EQ(km.class_name, "chair");
    ASSERT_EQ(km.points_object.size(), expected.size()) << where;
    ASSERT_EQ(km.keypoint_names.size(), expected.size()) << where;
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(km.keypoint_names[i], expected[i].first) << where;
      EXPECT_LT((km.points_object[i] - expected[i].second).norm(), 1e-9)
          << where << " " << expected[i].first << " at " << km.points_object[i].transpose();
    }
  };

  world_.SetStaticPose("static_chair", {1.3, -0.9, 2.2});
  world_.SetRobotPose("bot", {-1.0, 0.7, -1.9});
  world_.Forward();
  check(world_.KeypointModelOf("static_chair", "chair"), "static at (1.3, -0.9, 2.2)");
  check(world_.KeypointModelOf("carried_chair", "chair"), "carried at (-1.0, 0.7, -1.9)");

  world_.SetStaticPose("static_chair", {-2.0, 2.0, -0.4});
  world_.SetRobotPose("bot", {0.5, 0.1, 3.0});
  world_.Forward();
  check(world_.KeypointModelOf("static_chair", "chair"), "static at (-2.0, 2.0, -0.4)");
  check(world_.KeypointModelOf("carried_chair", "chair"), "carried at (0.5, 0.1, 3.0)");

  // And the sites really moved with the instance (the model is not just the compiled local positions).
  const int fl = world_.KeypointSites("static_chair")[0];
  const Eigen::Vector3d fl_world = world_.SitePosition(fl);
  const Eigen::Isometry3d X_world_object = world_.BodyPose(world_.BodyId("static_chair"));
  EXPECT_LT((fl_world - X_world_object * expected[0].second).norm(), 1e-9);
  EXPECT_GT((fl_world - expected[0].second).norm(), 1.0);
}

}  // namespace
}  // namespace sim
