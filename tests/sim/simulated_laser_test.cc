// The laser's ray casts and the map survey (sim/simulated_laser.h, sim/occupancy_map_recorder.h) on a small inline
// room with a known layout: a 6 x 4 m room (walls' inner faces at x = +-3, y = +-2), a 0.4 m box pillar at (1, 1),
// a robot body carrying the scanner site. Beams read the exact distances to the walls and the pillar, pass through
// the robot's own geoms when told to, turn with the site, carry seeded noise; the survey marks the walls and the
// pillar occupied, the room free and the space outside unknown.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <string>

#include "sim/occupancy_map_recorder.h"
#include "sim/simulated_laser.h"
#include "sim/world.h"
#include "sim_test_support.h"

namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

constexpr char kRoom[] = R"(
<mujoco model="laser_room">
  <worldbody>
    <geom name="floor" type="plane" size="4 3 0.1"/>
    <geom name="wall_px" type="box" size="0.1 2.2 1" pos="3.1 0 1"/>
    <geom name="wall_nx" type="box" size="0.1 2.2 1" pos="-3.1 0 1"/>
    <geom name="wall_py" type="box" size="3.2 0.1 1" pos="0 2.1 1"/>
    <geom name="wall_ny" type="box" size="3.2 0.1 1" pos="0 -2.1 1"/>
    <geom name="pillar" type="box" size="0.2 0.2 1" pos="1 1 1"/>
    <body name="robot" mocap="true" pos="0 0 0">
      <geom name="robot_shell" type="cylinder" size="0.3 0.15" pos="0 0 0.15"/>
      <geom name="robot_mast" type="box" size="0.02 0.02 0.3" pos="0.25 0 0.3"/>
      <site name="laser" pos="0 0 0.2"/>
    </body>
  </worldbody>
</mujoco>)";

class SimulatedLaserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SceneSpec spec;
    spec.scene_file = dir_.Write("room.xml", kRoom);
    world_.emplace(spec);
    world_->Forward();
    robot_geoms_ = world_->GeomsOf("robot");
  }
  sim_test::ScratchDir dir_;
  std::optional<World> world_;
  std::vector<int> robot_geoms_;
};

// The beam nearest a bearing.
double RangeAt(const perception::LaserScan& s, double bearing) {
  const int i = static_cast<int>(std::lround((bearing - s.angle_min) / s.angle_increment));
  return s.ranges.at(i);
}

TEST_F(SimulatedLaserTest, ReadsExactDistancesThroughTheRobotsOwnGeoms) {
  LaserConfig config;
  config.range_sigma_m = 0.0;
  SimulatedLaser laser(*world_, "laser", robot_geoms_, config);
  EXPECT_EQ(laser.beam_count(), 541);  // 270 deg at 0.5 deg, both ends included
  const perception::LaserScan scan = laser.Scan(*world_, nullptr);
  ASSERT_EQ(static_cast<int>(scan.ranges.size()), 541);
  EXPECT_NEAR(scan.angle_min, -135.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(RangeAt(scan, 0.0), 3.0, 1e-9);          // +x wall, through the robot's mast
  EXPECT_NEAR(RangeAt(scan, kPi / 2), 2.0, 1e-9);      // +y wall
  EXPECT_NEAR(RangeAt(scan, -kPi / 2), 2.0, 1e-9);     // -y wall
  EXPECT_NEAR(RangeAt(scan, kPi / 4), std::sqrt(2.0) * 0.8, 1e-9);  // the pillar's near corner (0.8, 0.8)
  // Behind the scanner (|bearing| > 135 deg) there are no beams; the last beams hit the -x wall obliquely.
  EXPECT_NEAR(scan.ranges.back(), 2.0 / std::sin(kPi / 4), 1e-9);
}

TEST_F(SimulatedLaserTest, SeesTheRobotWhenNotToldToIgnoreIt) {
  LaserConfig config;
  config.range_sigma_m = 0.0;
  SimulatedLaser laser(*world_, "laser", {}, config);
  EXPECT_LT(RangeAt(laser.Scan(*world_, nullptr), 0.0), 0.3);  // the shell around the site
}

TEST_F(SimulatedLaserTest, TurnsWithItsSiteAndDrawsSeededNoise) {
  world_->SetStaticPose("robot", common::PlanarPose{0.0, 0.0, kPi / 2});
  world_->Forward();
  LaserConfig config;
  config.range_sigma_m = 0.01;
  SimulatedLaser laser(*world_, "laser", robot_geoms_, config);
  std::mt19937_64 a(7), b(7);
  const perception::LaserScan s1 = laser.Scan(*world_, &a), s2 = laser.Scan(*world_, &b);
  EXPECT_EQ(s1.ranges, s2.ranges);
  EXPECT_NEAR(RangeAt(s1, 0.0), 2.0, 0.05);  // now bearing 0 looks along +y
  double sum_sq = 0;
  int n = 0;
  LaserConfig exact = config;
  exact.range_sigma_m = 0.0;
  const perception::LaserScan truth = SimulatedLaser(*world_, "laser", robot_geoms_, exact).Scan(*world_, nullptr);
  for (size_t i = 0; i < s1.ranges.size(); ++i) {
    sum_sq += std::pow(s1.ranges[i] - truth.ranges[i], 2);
    ++n;
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.01, 0.002);
}

TEST_F(SimulatedLaserTest, UnknownSiteIsASceneError) {
  EXPECT_THROW(SimulatedLaser(*world_, "no_such_site", {}), SceneError);
}

TEST_F(SimulatedLaserTest, SurveyMarksWallsAndPillarOccupiedAndTheRoomFree) {
  MapSurveyConfig c;
  c.x_min = -4;
  c.x_max = 4;
  c.y_min = -3;
  c.y_max = 3;
  c.resolution_m = 0.05;
  c.start_x = -1.5;
  c.start_y = -1.0;
  c.viewpoint_spacing_m = 0.5;
  const common::OccupancyGrid g = SurveyOccupancyMap(*world_, c, robot_geoms_);
  ASSERT_EQ(g.width, 160);
  ASSERT_EQ(g.height, 120);
  auto at = [&](double x, double y) { return g.At(g.CellX(x), g.CellY(y)); };
  EXPECT_EQ(at(3.01, 0.5), common::OccupancyGrid::kOccupied);   // wall faces
  EXPECT_EQ(at(-3.01, -1.3), common::OccupancyGrid::kOccupied);
  EXPECT_EQ(at(0.5, 2.01), common::OccupancyGrid::kOccupied);
  EXPECT_EQ(at(0.81, 1.0), common::OccupancyGrid::kOccupied);  // pillar faces
  EXPECT_EQ(at(1.0, 1.19), common::OccupancyGrid::kOccupied);
  EXPECT_EQ(at(0.0, 0.0), common::OccupancyGrid::kFree);       // under the ignored robot
  EXPECT_EQ(at(-2.5, 1.5), common::OccupancyGrid::kFree);
  EXPECT_EQ(at(2.5, -1.5), common::OccupancyGrid::kFree);
  EXPECT_EQ(at(3.6, 0.0), common::OccupancyGrid::kUnknown);    // behind the wall
  EXPECT_EQ(at(1.0, 1.0), common::OccupancyGrid::kUnknown);    // inside the pillar
  // Every cell of the room's interior that is not the pillar's is free: the survey reached the whole room.
  int interior = 0, free = 0;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double x = g.CenterX(ix), y = g.CenterY(iy);
      if (std::abs(x) > 2.9 || std::abs(y) > 1.9) continue;
      if (std::abs(x - 1) < 0.3 && std::abs(y - 1) < 0.3) continue;
      ++interior;
      free += g.At(ix, iy) == common::OccupancyGrid::kFree;
    }
  }
  EXPECT_EQ(free, interior);
}

TEST_F(SimulatedLaserTest, SurveyStartInsideAnObstacleIsASceneError) {
  MapSurveyConfig c;
  c.x_min = -4;
  c.x_max = 4;
  c.y_min = -3;
  c.y_max = 3;
  c.start_x = 1.0;
  c.start_y = 1.0;
  EXPECT_THROW(SurveyOccupancyMap(*world_, c, robot_geoms_), SceneError);
}

}  // namespace
}  // namespace sim
