// Which mapped door the wheelchair approaches (control/door_target_selector.h): the door nearest the chair's heading
// within the pick cone, kept while its entry persists, followed to the nearby door entry when its id vanishes (a map
// merge), picked anew when none is near; and the estimate handed to the approach controller: from where the chair
// stood when it picked while the entry has few plane normals, the entry's own normal (facing the chair's side) once
// it has enough.
#include "control/door_target_selector.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace control {
namespace {

using common::PlanarPose;

MapLandmark Entry(int id, const char* cls, double x, double y, Eigen::Vector3d normal = Eigen::Vector3d::Zero(),
                  int normal_count = 0) {
  MapLandmark e;
  e.id = id;
  e.class_name = cls;
  e.position_odom = Eigen::Vector3d(x, y, 1.0);
  e.normal_odom = normal;
  e.normal_count = normal_count;
  return e;
}

// Default config: cone 0.6 rad, follow radius 0.6 m, 3 normals.
TEST(DoorTargetSelector, PicksTheDoorNearestTheHeadingInsideTheCone) {
  // From (0, 0) facing +x: the handle dead ahead does not count; door 3 is 0.0997 rad off the heading, door 2 0.197
  // rad; door 4 is the nearest door but 0.785 rad off (outside the cone); door 5 is behind.
  const std::vector<MapLandmark> map = {Entry(1, "handle", 2.0, 0.0), Entry(2, "door", 2.0, 0.4),
                                        Entry(3, "door", 2.0, -0.2), Entry(4, "door", 1.0, 1.0),
                                        Entry(5, "door", -2.0, 0.0)};
  DoorTargetSelector selector;
  selector.Update(map, {0.0, 0.0, 0.0});
  EXPECT_EQ(selector.target_id(), 3);
}

TEST(DoorTargetSelector, PickUsesTheChairsPositionAndHeading) {
  // From (1, -1) facing +y: door A at (1.1, 1) is 0.05 rad off the heading, door B at (3, -0.9) 1.52 rad.
  const std::vector<MapLandmark> map = {Entry(8, "door", 3.0, -0.9), Entry(9, "door", 1.1, 1.0)};
  DoorTargetSelector selector;
  selector.Update(map, {1.0, -1.0, M_PI / 2});
  EXPECT_EQ(selector.target_id(), 9);
}

TEST(DoorTargetSelector, PicksNothingWhenNoDoorIsInsideTheCone) {
  DoorTargetSelector selector;
  // Door 4 is 0.785 rad off the heading, the handle is dead ahead.
  selector.Update({Entry(4, "door", 1.0, 1.0), Entry(1, "handle", 2.0, 0.0)}, {0.0, 0.0, 0.0});
  EXPECT_EQ(selector.target_id(), -1);
  EXPECT_FALSE(selector.Door({Entry(4, "door", 1.0, 1.0)}, 1.0).valid);
}

TEST(DoorTargetSelector, KeepsItsChoiceWhileTheEntryPersists) {
  const std::vector<MapLandmark> map = {Entry(2, "door", 2.0, 0.4), Entry(3, "door", 2.0, -0.2)};
  DoorTargetSelector selector;
  selector.Update(map, {0.0, 0.0, 0.0});
  ASSERT_EQ(selector.target_id(), 3);
  // The chair turns to face door 2 exactly (door 3 is now 0.297 rad off): it keeps door 3.
  selector.Update(map, {0.0, 0.0, std::atan2(0.4, 2.0)});
  EXPECT_EQ(selector.target_id(), 3);
}

TEST(DoorTargetSelector, FollowsTheNearestDoorEntryNearTheVanishedOnesLastPosition) {
  DoorTargetSelector selector;
  selector.Update({Entry(3, "door", 2.0, -0.2)}, {0.0, 0.0, 0.0});
  ASSERT_EQ(selector.target_id(), 3);
  selector.Update({Entry(3, "door", 2.5, -0.2)}, {0.0, 0.0, 0.0});  // the entry's mean moved: last seen at (2.5, -0.2)
  ASSERT_EQ(selector.target_id(), 3);
  // Entry 3 merged away. Around (2.5, -0.2): handle 11 at 0 m (not a door), door 10 at 0.55 m, door 7 at 0.5 m
  // (1.0 m from where door 3 was first seen); door 8 lies dead ahead but 2.5 m away.
  const std::vector<MapLandmark> merged = {Entry(11, "handle", 2.5, -0.2), Entry(10, "door", 2.5, 0.35),
                                           Entry(7, "door", 3.0, -0.2), Entry(8, "door", 5.0, 0.0)};
  selector.Update(merged, {0.0, 0.0, 0.0});
  EXPECT_EQ(selector.target_id(), 7);
}

TEST(DoorTargetSelector, PicksAnewWhenNoDoorEntryIsWithinTheFollowRadius) {
  DoorTargetSelector selector;
  selector.Update({Entry(3, "door", 2.0, -0.2)}, {0.0, 0.0, 0.0});
  ASSERT_EQ(selector.target_id(), 3);
  // Entry 3 vanished; door 10 is 0.7 m from its last position (beyond 0.6 m), and 0.615 rad off the heading from
  // (1, 1); door 9 is 3 m away but 0.245 rad off: picked afresh.
  const std::vector<MapLandmark> map = {Entry(10, "door", 2.7, -0.2), Entry(9, "door", 5.0, 0.0)};
  selector.Update(map, {1.0, 1.0, 0.0});
  ASSERT_EQ(selector.target_id(), 9);
  // Picked from (1, 1): facing from there, (1 - 5, 1 - 0) / sqrt(17), not from where door 3 was picked.
  const DoorEstimate door = selector.Door(map, 2.0);
  ASSERT_TRUE(door.valid);
  EXPECT_NEAR((door.normal_odom - Eigen::Vector2d(-4.0, 1.0) / std::sqrt(17.0)).norm(), 0.0, 1e-12);

  // And when nothing is near and no door is in the cone, nothing is chosen.
  selector.Update({Entry(12, "door", -3.0, 0.0)}, {1.0, 1.0, 0.0});
  EXPECT_EQ(selector.target_id(), -1);
  EXPECT_FALSE(selector.Door({Entry(12, "door", -3.0, 0.0)}, 3.0).valid);
}

TEST(DoorTargetSelector, DoorIsInvalidWhenNothingIsChosenOrTheEntryIsNotInTheMap) {
  DoorTargetSelector selector;
  const std::vector<MapLandmark> map = {Entry(3, "door", 2.0, 0.0)};
  EXPECT_FALSE(selector.Door(map, 0.0).valid);  // before any Update
  selector.Update(map, {0.0, 0.0, 0.0});
  ASSERT_EQ(selector.target_id(), 3);
  EXPECT_TRUE(selector.Door(map, 0.0).valid);
  EXPECT_FALSE(selector.Door({Entry(4, "door", 2.0, 0.0)}, 0.0).valid);  // the chosen entry is not in this map
  selector.Reset();
  EXPECT_EQ(selector.target_id(), -1);
  EXPECT_FALSE(selector.Door(map, 0.0).valid);
}

// The chair picks door 1 at (4, 3) from the origin facing it, then drives to (2, -1).
DoorEstimate DoorAfterPickAndDrive(const MapLandmark& door, double stamp) {
  DoorTargetSelector selector;
  selector.Update({door}, {0.0, 0.0, std::atan2(3.0, 4.0)});
  EXPECT_EQ(selector.target_id(), 1);
  selector.Update({door}, {2.0, -1.0, 0.3});
  return selector.Door({door}, stamp);
}

TEST(DoorTargetSelector, FewNormalsFaceTheDoorFromWhereTheChairStoodWhenItPicked) {
  // Two normals (fewer than 3), pointing along +x: not used. From the origin the facing is (-0.8, -0.6); from
  // the chair's current (2, -1) it would be (-2, -4) / sqrt(20).
  const DoorEstimate door = DoorAfterPickAndDrive(Entry(1, "door", 4.0, 3.0, Eigen::Vector3d(1.0, 0.0, 0.0), 2), 12.5);
  ASSERT_TRUE(door.valid);
  EXPECT_NEAR((door.centre_odom - Eigen::Vector2d(4.0, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((door.normal_odom - Eigen::Vector2d(-0.8, -0.6)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(door.stamp, 12.5);
}

TEST(DoorTargetSelector, EnoughNormalsUseTheLandmarksNormalFlippedToTheChairsSide) {
  // Three normals along +x (away from the chair's side, with a vertical part and not unit length): (-1, 0).
  const DoorEstimate flipped = DoorAfterPickAndDrive(Entry(1, "door", 4.0, 3.0, Eigen::Vector3d(0.9, 0.0, 0.3), 3), 7.0);
  ASSERT_TRUE(flipped.valid);
  EXPECT_NEAR((flipped.normal_odom - Eigen::Vector2d(-1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((flipped.centre_odom - Eigen::Vector2d(4.0, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(flipped.stamp, 7.0);
  // Five normals already facing the chair's side: kept as they are.
  const DoorEstimate kept = DoorAfterPickAndDrive(Entry(1, "door", 4.0, 3.0, Eigen::Vector3d(-0.96, 0.28, 0.1), 5), 8.0);
  ASSERT_TRUE(kept.valid);
  EXPECT_NEAR((kept.normal_odom - Eigen::Vector2d(-0.96, 0.28)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(kept.stamp, 8.0);
}

}  // namespace
}  // namespace control
