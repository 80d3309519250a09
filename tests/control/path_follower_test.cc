#include "control/path_follower.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "control/dijkstra_planner.h"
#include "control/occupancy_grid_io.h"
#include "control/planar_controller.h"
#include "ideal_holonomic_robot.h"

namespace control {
namespace {

using common::kPi;
using common::PlanarPose;
using Status = PathFollowerOutput::Status;
using testing::PositionError;
using testing::Step;

constexpr double kDt = 0.05;  // 20 Hz

// Points of a world-frame obstacle as the base's sensors see them (within range, no occlusion).
std::vector<Eigen::Vector2d> Sense(const PlanarPose& pose, const std::vector<Eigen::Vector2d>& world,
                                   double range = 5.0) {
  std::vector<Eigen::Vector2d> seen;
  for (const auto& q : world) {
    const Eigen::Vector2d b = WorldToBase(pose, q);
    if (b.norm() < range) seen.push_back(b);
  }
  return seen;
}

// A square box outline of side `side` centred at c, sampled every 5 cm.
std::vector<Eigen::Vector2d> Box(const Eigen::Vector2d& c, double side) {
  std::vector<Eigen::Vector2d> pts;
  for (double u = -side / 2; u <= side / 2 + 1e-9; u += 0.05) {
    pts.push_back(c + Eigen::Vector2d(u, -side / 2));
    pts.push_back(c + Eigen::Vector2d(u, side / 2));
    pts.push_back(c + Eigen::Vector2d(-side / 2, u));
    pts.push_back(c + Eigen::Vector2d(side / 2, u));
  }
  return pts;
}

struct RunResult {
  PlanarPose pose;
  Status status = Status::kIdle;
  int ticks = 0;
  double max_speed = 0.0, max_accel = 0.0, max_cross_track_late = 0.0;
};

RunResult Drive(PathFollower& f, PlanarPose pose, const std::vector<Eigen::Vector2d>& obstacles_world, int max_ticks) {
  RunResult r;
  common::BodyTwist last;
  for (int i = 0; i < max_ticks; ++i) {
    const PathFollowerOutput out = f.Update(pose, Sense(pose, obstacles_world), kDt);
    r.status = out.status;
    r.ticks = i;
    if (out.status != Status::kFollowing) break;
    r.max_speed = std::max(r.max_speed, std::hypot(out.twist.vx, out.twist.vy));
    r.max_accel = std::max(r.max_accel, std::hypot(out.twist.vx - last.vx, out.twist.vy - last.vy) / kDt);
    if (i > 100) r.max_cross_track_late = std::max(r.max_cross_track_late, out.cross_track_m);
    last = out.twist;
    pose = Step(pose, out.twist, kDt);
  }
  r.pose = pose;
  return r;
}

TEST(PathFollower, FollowsAStraightPathAndArrives) {
  PathFollower f;
  f.SetPath({{0.0, 0.0}, {2.0, 0.0}, {6.0, 0.0}});
  const RunResult r = Drive(f, {0.0, 0.2, 0.3}, {}, 2000);
  ASSERT_EQ(r.status, Status::kArrived);
  EXPECT_LT(PositionError(r.pose, {6.0, 0.0, 0.0}), f.config().position_tolerance_m);
  EXPECT_LE(r.max_speed, f.config().max_speed_mps + 1e-9);
  EXPECT_GT(r.max_speed, 0.7);  // it does reach cruise on 6 m
  EXPECT_LE(r.max_accel, f.config().max_accel_mps2 + 1e-9);
  EXPECT_LT(r.max_cross_track_late, 0.02);  // converged onto the line
  EXPECT_NEAR(r.pose.yaw, 0.0, 0.1);          // heading along the path
  // Roughly 6 m at <= 0.8 m/s with ramps: 8 to 20 s.
  EXPECT_GT(r.ticks * kDt, 7.5);
  EXPECT_LT(r.ticks * kDt, 20.0);
}

TEST(PathFollower, ArrivesWithTheFinalYawAroundACorner) {
  PathFollower f;
  f.SetPath({{0.0, 0.0}, {3.0, 0.0}, {3.0, 3.0}}, kPi);
  const RunResult r = Drive(f, {0.0, 0.0, 0.0}, {}, 3000);
  ASSERT_EQ(r.status, Status::kArrived);
  EXPECT_LT(PositionError(r.pose, {3.0, 3.0, 0.0}), f.config().position_tolerance_m);
  EXPECT_LT(std::abs(common::AngleDiff(r.pose.yaw, kPi)), f.config().yaw_tolerance_rad);
  // Arrived is held with zero twist.
  const PathFollowerOutput again = f.Update(r.pose, {}, kDt);
  EXPECT_EQ(again.status, Status::kArrived);
  EXPECT_EQ(again.twist.vx, 0.0);
  EXPECT_EQ(again.twist.wz, 0.0);
}

TEST(PathFollower, TurnsTowardThePathBeforeDriving) {
  PathFollower f;
  f.SetPath({{0.0, 0.0}, {4.0, 0.0}});
  // Facing backward: the first ticks turn without translating (the D435 looks where the base will go).
  PlanarPose pose{0.0, 0.0, kPi};
  for (int i = 0; i < 10; ++i) {
    const PathFollowerOutput out = f.Update(pose, {}, kDt);
    EXPECT_NEAR(std::hypot(out.twist.vx, out.twist.vy), 0.0, 1e-12);
    EXPECT_GT(std::abs(out.twist.wz), 0.0);
    pose = Step(pose, out.twist, kDt);
  }
}

TEST(PathFollower, ObstacleOnThePathBlocksAndStopsInFront) {
  PathFollower f;
  f.SetPath({{0.0, 0.0}, {6.0, 0.0}});
  const std::vector<Eigen::Vector2d> box = Box({5.0, 0.0}, 0.3);
  const RunResult r = Drive(f, {0.0, 0.0, 0.0}, box, 2000);
  ASSERT_EQ(r.status, Status::kBlocked);
  EXPECT_GT(r.pose.x, 1.0);  // it drove until the box came within the checked stretch
  const PathFollowerOutput out = f.Update(r.pose, Sense(r.pose, box), kDt);
  EXPECT_EQ(out.status, Status::kBlocked);
  EXPECT_EQ(out.twist.vx, 0.0);
  EXPECT_FALSE(out.blocking_points_world.empty());
  for (const auto& q : out.blocking_points_world) EXPECT_LT((q - Eigen::Vector2d(5.0, 0.0)).norm(), 0.25);
  // Stopped well clear of the box: its near face (x = 4.85) entered the corridor check_distance_m ahead.
  const double face_ahead = 4.85 - r.pose.x;
  EXPECT_GT(face_ahead, f.config().check_distance_m - f.config().corridor_half_width_m - 0.05);
  EXPECT_LE(out.blocked_at_m, f.config().check_distance_m + 1e-9);
  EXPECT_GE(out.blocked_at_m, face_ahead - f.config().corridor_half_width_m - 1e-9);
  // The obstacle moves away: following resumes.
  EXPECT_EQ(f.Update(r.pose, {}, kDt).status, Status::kFollowing);
}

TEST(PathFollower, ObstacleBesideOrBehindDoesNotBlock) {
  PathFollower f;
  f.SetPath({{0.0, 0.0}, {6.0, 0.0}});
  // 0.8 m beside the path and just behind the start.
  std::vector<Eigen::Vector2d> world = Box({3.0, 0.8}, 0.3);
  for (const auto& q : Box({-0.4, 0.0}, 0.1)) world.push_back(q);
  const RunResult r = Drive(f, {0.0, 0.0, 0.0}, world, 2000);
  EXPECT_EQ(r.status, Status::kArrived);
}

TEST(PathFollower, BlockedThenReplannedAroundTheObstacle) {
  // 12 x 6 m room at 0.05 m; the planned route runs along y = 3; a box not in the map appears on it.
  common::OccupancyGrid grid;
  grid.width = 240;
  grid.height = 120;
  grid.resolution = 0.05;
  grid.cells.assign(240 * 120, common::OccupancyGrid::kFree);
  for (int ix = 0; ix < grid.width; ++ix) grid.At(ix, 0) = grid.At(ix, grid.height - 1) = common::OccupancyGrid::kOccupied;
  for (int iy = 0; iy < grid.height; ++iy) grid.At(0, iy) = grid.At(grid.width - 1, iy) = common::OccupancyGrid::kOccupied;
  std::vector<Eigen::Vector2d> walls;  // the mapped walls, which the sensors see too
  for (double x = 0.0; x <= 12.0; x += 0.05) walls.insert(walls.end(), {{x, 0.04}, {x, 5.96}});
  for (double y = 0.0; y <= 6.0; y += 0.05) walls.insert(walls.end(), {{0.04, y}, {11.96, y}});
  std::vector<Eigen::Vector2d> world = walls;
  const std::vector<Eigen::Vector2d> box = Box({6.0, 3.0}, 0.6);
  world.insert(world.end(), box.begin(), box.end());

  const InflationConfig inflation;
  const DijkstraPlanner planner;
  const Eigen::Vector2d goal(11.0, 3.0);
  PlanResult plan = planner.Plan(InflateObstacles(grid, inflation), {1.0, 3.0}, goal);
  ASSERT_TRUE(plan.ok()) << plan.message;
  PathFollower f;
  f.SetPath(plan.path, 0.0);
  PlanarPose pose{1.0, 3.0, 0.0};
  int replans = 0;
  double min_box_distance = 1e9;
  Status status = Status::kFollowing;
  for (int i = 0; i < 4000 && status != Status::kArrived; ++i) {
    const std::vector<Eigen::Vector2d> unmapped = FilterMappedObstacles(grid, pose, Sense(pose, world));
    const PathFollowerOutput out = f.Update(pose, unmapped, kDt);
    status = out.status;
    if (status == Status::kBlocked) {
      ASSERT_LT(replans, 5);
      ++replans;
      MarkObstacles(grid, out.blocking_points_world);
      // Mark everything unmapped that the sensors see, not only the points on the path.
      std::vector<Eigen::Vector2d> seen_world;
      for (const auto& q : unmapped) seen_world.push_back(BaseToWorld(pose, q));
      MarkObstacles(grid, seen_world);
      plan = planner.Plan(InflateObstacles(grid, inflation), {pose.x, pose.y}, goal);
      ASSERT_TRUE(plan.ok()) << plan.message;
      f.SetPath(plan.path, 0.0);
      continue;
    }
    pose = Step(pose, out.twist, kDt);
    for (const auto& q : box) min_box_distance = std::min(min_box_distance, (q - Eigen::Vector2d(pose.x, pose.y)).norm());
  }
  EXPECT_EQ(status, Status::kArrived);
  EXPECT_GE(replans, 1);
  EXPECT_LT(PositionError(pose, {goal.x(), goal.y(), 0.0}), 0.05);
  EXPECT_GT(min_box_distance, 0.45);  // never closer than the corridor half width
}

TEST(PathFollower, FilterMappedObstaclesKeepsOnlyNewPoints) {
  common::OccupancyGrid grid;
  grid.width = 20;
  grid.height = 20;
  grid.resolution = 0.1;
  grid.cells.assign(400, common::OccupancyGrid::kFree);
  grid.At(10, 10) = common::OccupancyGrid::kOccupied;  // the square [1.0, 1.1]^2
  const PlanarPose pose{0.5, 0.5, kPi / 2};
  // World (1.05, 1.05) and (1.5, 0.5) in the base frame of a base at (0.5, 0.5) facing +y.
  const std::vector<Eigen::Vector2d> pts = {WorldToBase(pose, {1.05, 1.05}), WorldToBase(pose, {1.5, 0.5})};
  const auto kept = FilterMappedObstacles(grid, pose, pts);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_NEAR((BaseToWorld(pose, kept[0]) - Eigen::Vector2d(1.5, 0.5)).norm(), 0.0, 1e-12);
}

TEST(PathFollower, MarkObstaclesCountsOnlyNewCells) {
  common::OccupancyGrid grid;
  grid.width = grid.height = 10;
  grid.resolution = 0.1;
  grid.cells.assign(100, common::OccupancyGrid::kFree);
  grid.At(2, 2) = common::OccupancyGrid::kOccupied;
  // (0.25, 0.25) is the occupied cell, two points share cell (5, 5), one is off the grid.
  EXPECT_EQ(MarkObstacles(grid, {{0.25, 0.25}, {0.51, 0.52}, {0.55, 0.58}, {3.0, 0.5}}), 1);
  EXPECT_EQ(grid.At(5, 5), common::OccupancyGrid::kOccupied);
  EXPECT_EQ(MarkObstacles(grid, {{0.51, 0.52}}), 0);
  // Padded around (0.75, 0.75), the centre of cell (7, 7): by 0.12 m the cell and its four edge neighbours (centres
  // 0.1 m away), by 0.15 m also the four diagonal ones (0.141 m).
  EXPECT_EQ(MarkObstacles(grid, {{0.75, 0.75}}, 0.12), 5);
  EXPECT_EQ(grid.At(6, 7), common::OccupancyGrid::kOccupied);
  EXPECT_EQ(grid.At(6, 6), common::OccupancyGrid::kFree);
  EXPECT_EQ(MarkObstacles(grid, {{0.75, 0.75}}, 0.15), 4);
  EXPECT_EQ(grid.At(6, 6), common::OccupancyGrid::kOccupied);
  EXPECT_EQ(grid.At(9, 7), common::OccupancyGrid::kFree);
  EXPECT_THROW(MarkObstacles(grid, {{0.5, 0.5}}, -0.1), std::invalid_argument);
}

TEST(PathFollower, FirstBlockedOnPathFindsAMarkedObstacleAheadOnly) {
  // 10 x 4 m free room; the path along y = 2 from x = 1 to 9.
  common::OccupancyGrid grid;
  grid.width = 200;
  grid.height = 80;
  grid.resolution = 0.05;
  grid.cells.assign(200 * 80, common::OccupancyGrid::kFree);
  InflationConfig inflation;
  inflation.inscribed_radius_m = 0.5;
  inflation.inflation_radius_m = 1.0;
  const std::vector<Eigen::Vector2d> path = {{1.0, 2.0}, {5.0, 2.0}, {9.0, 2.0}};
  EXPECT_FALSE(FirstBlockedOnPath(InflateObstacles(grid, inflation), path, {1.0, 2.0}, 0.0).has_value());
  // An obstacle cell at x = 6: the path enters its inscribed zone 0.5 m before it, 4.5 m from the start.
  MarkObstacles(grid, {{6.02, 2.02}});
  const CostMap costmap = InflateObstacles(grid, inflation);
  const auto blocked = FirstBlockedOnPath(costmap, path, {1.0, 2.0}, 0.0);
  ASSERT_TRUE(blocked.has_value());
  EXPECT_NEAR(*blocked, 4.5, 0.1);
  // Measured from the closest path point to the robot (off the path by 0.3 m at x = 3).
  EXPECT_NEAR(*FirstBlockedOnPath(costmap, path, {3.0, 2.3}, 0.0), 2.5, 0.1);
  // Past the obstacle the rest is clear; standing in its zone with skip_m covering it, too.
  EXPECT_FALSE(FirstBlockedOnPath(costmap, path, {7.0, 2.0}, 0.0).has_value());
  EXPECT_FALSE(FirstBlockedOnPath(costmap, path, {5.8, 2.0}, 0.8).has_value());
  EXPECT_TRUE(FirstBlockedOnPath(costmap, path, {5.8, 2.0}, 0.0).has_value());
  EXPECT_THROW(FirstBlockedOnPath(costmap, {}, {0.0, 0.0}, 0.0), std::invalid_argument);
}

TEST(PathFollower, IdleWithoutPathAndRejectsBadInput) {
  PathFollower f;
  EXPECT_EQ(f.Update({0, 0, 0}, {}, kDt).status, Status::kIdle);
  EXPECT_THROW(f.SetPath({}), std::invalid_argument);
  f.SetPath({{0, 0}, {1, 0}});
  EXPECT_THROW(f.Update({0, 0, 0}, {}, -1.0), std::invalid_argument);
  EXPECT_EQ(StatusName(Status::kBlocked), "blocked");
  PathFollowerConfig c;
  c.lookahead_m = 0.0;
  EXPECT_THROW(PathFollower{c}, ControllerConfigError);
}

}  // namespace
}  // namespace control
