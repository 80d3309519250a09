// The wheelchair's simulated drive train (sim/simulated_differential_drive.h), the chair composed into the lab as an
// articulated robot (as the wheelchair runner does): Command sets the two velocity servos, LeftAngle / RightAngle read
// the wheel joints, and a robot model without a wheel joint or servo is a SceneError naming it.
#include "sim/simulated_differential_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_test_support.h"

namespace sim {
namespace {

using sim_test::SourcePath;

SceneSpec LabWithChair(const std::string& model_file) {
  SceneSpec spec;
  spec.scene_file = SourcePath("scenes/wheelchair_lab.xml");
  ArticulatedSpec chair;
  chair.name = "wheelchair";
  chair.model_file = model_file;
  chair.base_position = {-1.0, 0.0, 0.0};
  spec.articulated.push_back(chair);
  return spec;
}

std::string WheelchairModel() { return SourcePath("models/robots/wheelchair.xml"); }

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with every `from` replaced by `to`; at least one must be there.
std::string ReplaceAll(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' to replace";
  for (; at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

int QposOf(const World& world, const std::string& joint) {
  const int j = world.FindJoint(joint);
  EXPECT_GE(j, 0) << joint;
  return world.model()->jnt_qposadr[j];
}

TEST(SimulatedDifferentialDrive, CommandWritesBothServosControls) {
  World world(LabWithChair(WheelchairModel()));
  const SimulatedDifferentialDrive drive(world, "wheelchair");
  const int left = world.FindActuator("wheelchair/drive_left"), right = world.FindActuator("wheelchair/drive_right");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  drive.Command(world, {1.5, -2.25});
  EXPECT_EQ(world.data()->ctrl[left], 1.5);
  EXPECT_EQ(world.data()->ctrl[right], -2.25);
  drive.Command(world, {0.0, 0.75});
  EXPECT_EQ(world.data()->ctrl[left], 0.0);
  EXPECT_EQ(world.data()->ctrl[right], 0.75);
}

TEST(SimulatedDifferentialDrive, AnglesReadTheWheelJoints) {
  World world(LabWithChair(WheelchairModel()));
  const SimulatedDifferentialDrive drive(world, "wheelchair");
  world.data()->qpos[QposOf(world, "wheelchair/wheel_left")] = 0.7;
  world.data()->qpos[QposOf(world, "wheelchair/wheel_right")] = -1.3;
  EXPECT_EQ(drive.LeftAngle(world), 0.7);
  EXPECT_EQ(drive.RightAngle(world), -1.3);
}

TEST(SimulatedDifferentialDrive, CommandedSpinTurnsTheWheelsTheCommandedWays) {
  World world(LabWithChair(WheelchairModel()));
  const SimulatedDifferentialDrive drive(world, "wheelchair");
  world.Forward();
  ASSERT_EQ(drive.LeftAngle(world), 0.0);
  ASSERT_EQ(drive.RightAngle(world), 0.0);
  // Turning left on the spot for 0.5 s: the left wheel rolls back, the right one forward, about 1 rad each.
  drive.Command(world, {-2.0, 2.0});
  const int steps = static_cast<int>(std::lround(0.5 / world.timestep()));
  for (int i = 0; i < steps; ++i) {
    const auto report = world.Step();
    ASSERT_FALSE(report.has_value()) << *report;
  }
  EXPECT_LT(drive.LeftAngle(world), -0.7);
  EXPECT_GT(drive.RightAngle(world), 0.7);
  EXPECT_EQ(drive.LeftAngle(world), world.data()->qpos[QposOf(world, "wheelchair/wheel_left")]);
  EXPECT_EQ(drive.RightAngle(world), world.data()->qpos[QposOf(world, "wheelchair/wheel_right")]);
}

TEST(SimulatedDifferentialDrive, ModelWithoutAWheelJointIsASceneErrorNamingIt) {
  sim_test::ScratchDir dir;
  // The right wheel's hinge renamed (its servo drives the renamed joint, so the model still compiles).
  std::string text = ReadText(WheelchairModel());
  text = ReplaceAll(text, "<joint name=\"wheel_right\"", "<joint name=\"rear_right_hinge\"");
  text = ReplaceAll(text, "joint=\"wheel_right\"", "joint=\"rear_right_hinge\"");
  World world(LabWithChair(dir.Write("wheelchair_renamed_joint.xml", text)));
  ASSERT_LT(world.FindJoint("wheelchair/wheel_right"), 0);
  try {
    SimulatedDifferentialDrive drive(world, "wheelchair");
    FAIL() << "a chair without its right wheel joint was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("'wheelchair/wheel_right'"), std::string::npos) << e.what();
  }
}

TEST(SimulatedDifferentialDrive, ModelWithoutAWheelServoIsASceneErrorNamingIt) {
  sim_test::ScratchDir dir;
  std::string text = ReadText(WheelchairModel());
  text = ReplaceAll(text, "<velocity name=\"drive_left\"", "<velocity name=\"left_motor\"");
  World world(LabWithChair(dir.Write("wheelchair_renamed_servo.xml", text)));
  try {
    SimulatedDifferentialDrive drive(world, "wheelchair");
    FAIL() << "a chair without its left wheel servo was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("'wheelchair/drive_left'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sim
