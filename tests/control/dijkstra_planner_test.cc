#include "control/dijkstra_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "control/planar_controller.h"

namespace control {
namespace {

using common::OccupancyGrid;
using Status = PlanResult::Status;

// 10 x 6 m at 0.1 m, walled round, with an inner wall at x = 5 m open between y = 4 and 5.4 m.
OccupancyGrid WallWithGap(bool gap = true) {
  OccupancyGrid g;
  g.width = 100;
  g.height = 60;
  g.resolution = 0.1;
  g.cells.assign(6000, OccupancyGrid::kFree);
  for (int ix = 0; ix < g.width; ++ix) g.At(ix, 0) = g.At(ix, g.height - 1) = OccupancyGrid::kOccupied;
  for (int iy = 0; iy < g.height; ++iy) g.At(0, iy) = g.At(g.width - 1, iy) = OccupancyGrid::kOccupied;
  for (int iy = 0; iy < g.height; ++iy) {
    if (gap && iy >= 40 && iy < 54) continue;
    g.At(50, iy) = OccupancyGrid::kOccupied;
  }
  return g;
}

InflationConfig Inflation() {
  InflationConfig c;
  c.inscribed_radius_m = 0.4;
  c.inflation_radius_m = 1.0;
  return c;
}

// The smallest obstacle distance of points sampled along the path, and whether any lies in a blocked cell.
double MinClearance(const CostMap& m, const std::vector<Eigen::Vector2d>& path, bool* any_blocked) {
  double best = std::numeric_limits<double>::infinity();
  *any_blocked = false;
  for (size_t k = 1; k < path.size(); ++k) {
    const int samples = static_cast<int>((path[k] - path[k - 1]).norm() / 0.01) + 1;
    for (int s = 0; s <= samples; ++s) {
      const Eigen::Vector2d p = path[k - 1] + (path[k] - path[k - 1]) * (double(s) / samples);
      const int x = m.CellX(p.x()), y = m.CellY(p.y());
      if (m.IsBlocked(x, y)) *any_blocked = true;
      best = std::min<double>(best, m.DistanceAt(x, y));
    }
  }
  return best;
}

TEST(DijkstraPlanner, RoutesThroughTheGap) {
  const CostMap m = InflateObstacles(WallWithGap(), Inflation());
  const DijkstraPlanner planner;
  const Eigen::Vector2d start(1.0, 1.0), goal(9.0, 1.0);
  const PlanResult r = planner.Plan(m, start, goal);
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_EQ(r.path.front(), start);
  EXPECT_EQ(r.path.back(), goal);
  // It crosses x = 5 inside the gap (the wall is otherwise closed).
  bool crossed_in_gap = false;
  for (size_t k = 1; k < r.path.size(); ++k) {
    const Eigen::Vector2d a = r.path[k - 1], b = r.path[k];
    if ((a.x() - 5.05) * (b.x() - 5.05) <= 0.0 && a.x() != b.x()) {
      const double y = a.y() + (b.y() - a.y()) * (5.05 - a.x()) / (b.x() - a.x());
      crossed_in_gap = y > 4.0 && y < 5.4;
    }
  }
  EXPECT_TRUE(crossed_in_gap);
  bool blocked = true;
  const double clearance = MinClearance(m, r.path, &blocked);
  EXPECT_FALSE(blocked);
  EXPECT_GT(clearance, 0.4);
  // Up to (4, ~4.7), through, down to the goal: at least 2 x 3.7 m + 3 m.
  EXPECT_GT(r.length_m, 10.0);
  EXPECT_LT(r.length_m, 12.5);
  EXPECT_GT(r.expanded_cells, 0);
}

TEST(DijkstraPlanner, SimplificationKeepsClearanceAndDropsWaypoints) {
  const CostMap m = InflateObstacles(WallWithGap(), Inflation());
  DijkstraPlannerConfig raw_config;
  raw_config.simplify = false;
  const PlanResult raw = DijkstraPlanner(raw_config).Plan(m, {1.0, 1.0}, {9.0, 1.0});
  const PlanResult simple = DijkstraPlanner().Plan(m, {1.0, 1.0}, {9.0, 1.0});
  ASSERT_TRUE(raw.ok());
  ASSERT_TRUE(simple.ok());
  EXPECT_LT(simple.path.size(), raw.path.size() / 4);
  EXPECT_LE(simple.length_m, raw.length_m + 1e-9);
  bool blocked = true;
  EXPECT_GE(MinClearance(m, simple.path, &blocked) + 1e-6, MinClearance(m, raw.path, &blocked) - 0.1);
  EXPECT_FALSE(blocked);
}

TEST(DijkstraPlanner, InflationCostKeepsTheRouteAwayFromWalls) {
  // A 3 m wide open room, start and goal 0.6 m from the bottom wall: the costed route bows away from it.
  const CostMap m = InflateObstacles(WallWithGap(), Inflation());
  DijkstraPlannerConfig no_cost;
  no_cost.cost_factor = 0.0;
  no_cost.simplify = false;
  DijkstraPlannerConfig with_cost = no_cost;
  with_cost.cost_factor = 3.0;
  const PlanResult a = DijkstraPlanner(no_cost).Plan(m, {1.0, 0.7}, {4.0, 0.7});
  const PlanResult b = DijkstraPlanner(with_cost).Plan(m, {1.0, 0.7}, {4.0, 0.7});
  ASSERT_TRUE(a.ok() && b.ok());
  auto max_y = [](const PlanResult& r) {
    double y = -1.0;
    for (const auto& p : r.path) y = std::max(y, p.y());
    return y;
  };
  EXPECT_NEAR(max_y(a), 0.75, 0.06);  // straight along the cell row
  EXPECT_GT(max_y(b), 1.0);
  EXPECT_LT(a.cost, b.cost);
}

TEST(DijkstraPlanner, UnreachableGoalIsNoPath) {
  const CostMap m = InflateObstacles(WallWithGap(false), Inflation());
  const PlanResult r = DijkstraPlanner().Plan(m, {1.0, 1.0}, {9.0, 1.0});
  EXPECT_EQ(r.status, Status::kNoPath);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(StatusName(r.status), "no_path");
  // A gap narrower than the robot (0.5 m < 2 x 0.4 m) is closed too.
  OccupancyGrid narrow = WallWithGap(false);
  for (int iy = 30; iy < 35; ++iy) narrow.At(50, iy) = OccupancyGrid::kFree;
  EXPECT_EQ(DijkstraPlanner().Plan(InflateObstacles(narrow, Inflation()), {1.0, 1.0}, {9.0, 1.0}).status,
            Status::kNoPath);
}

TEST(DijkstraPlanner, StartOrGoalInObstacle) {
  const CostMap m = InflateObstacles(WallWithGap(), Inflation());
  const DijkstraPlanner planner;
  EXPECT_EQ(planner.Plan(m, {5.05, 1.0}, {9.0, 1.0}).status, Status::kStartInObstacle);  // on the wall
  EXPECT_EQ(planner.Plan(m, {-1.0, 1.0}, {9.0, 1.0}).status, Status::kStartInObstacle);  // off the map
  EXPECT_EQ(planner.Plan(m, {1.0, 1.0}, {5.05, 2.0}).status, Status::kGoalInObstacle);
  EXPECT_EQ(planner.Plan(m, {1.0, 1.0}, {5.3, 2.0}).status, Status::kGoalInObstacle);  // inscribed: 0.25 m off
  EXPECT_EQ(planner.Plan(m, {1.0, 1.0}, {20.0, 2.0}).status, Status::kGoalInObstacle);
  EXPECT_EQ(StatusName(Status::kStartInObstacle), "start_in_obstacle");
}

TEST(DijkstraPlanner, StartInInscribedZoneEscapes) {
  const CostMap m = InflateObstacles(WallWithGap(), Inflation());
  // 0.25 m from the inner wall, as a robot docked against it would stand.
  const Eigen::Vector2d start(4.75, 2.0);
  ASSERT_EQ(m.At(m.CellX(start.x()), m.CellY(start.y())), CostMap::kInscribed);
  PlanResult r = DijkstraPlanner().Plan(m, start, {1.0, 1.0});
  ASSERT_TRUE(r.ok()) << r.message;
  DijkstraPlannerConfig strict;
  strict.start_escape_radius_m = 0.0;
  r = DijkstraPlanner(strict).Plan(m, start, {1.0, 1.0});
  EXPECT_EQ(r.status, Status::kStartInObstacle);
}

TEST(DijkstraPlanner, RejectsBadConfigAndInput) {
  DijkstraPlannerConfig c;
  c.cost_factor = -1.0;
  EXPECT_THROW(DijkstraPlanner{c}, ControllerConfigError);
  CostMap broken;
  broken.width = 3;
  broken.height = 3;
  EXPECT_THROW(DijkstraPlanner().Plan(broken, {0, 0}, {0.1, 0.1}), std::invalid_argument);
  const CostMap m = InflateObstacles(WallWithGap(), Inflation());
  EXPECT_THROW(DijkstraPlanner().Plan(m, {std::nan(""), 0}, {1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace control
