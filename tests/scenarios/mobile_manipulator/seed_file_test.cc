// The mobile manipulator's SaveSeed / LoadSeed on synthetic seeds (envelope cell, trajectories, paths, obstacles,
// a behaviour trace): saved, loaded and saved again is the same JSON; pooling and the report (aimm.json,
// report.html) from the loaded results equal those from the originals.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/mobile_manipulator/runner.h"
#include "scenarios/mobile_manipulator/system.h"
#include "test_support/seed_round_trip.h"

namespace scenarios {
namespace {

std::unique_ptr<MobileManipulatorSeedResult> Synthetic(int seed, bool success) {
  auto r = std::make_unique<MobileManipulatorSeedResult>();
  r->record.seed = seed;
  r->record.completed = true;
  r->record.metrics = {{"dock_success", success ? 1.0 : 0.0}, {"dock_position_error_m", 0.004 + seed / 3e3},
                       {"dock_yaw_error_deg", 0.3}, {"attack_angle_deg", 10.0 * seed}};
  r->cell = {0.1745329251994 * seed, 1.0 + 1.0 / 3.0, seed, seed % 2 == 0};
  r->outcome = success ? "docked" : "marker_lost";
  r->success = success;
  for (int i = 0; i < 4; ++i) {
    r->t.push_back(i / 30.0);
    r->truth.push_back({1.0 - i * 0.1, 0.2 / 3.0, 0.1 * i});
    r->marker_seen.push_back(i != 2);
    r->nav_truth.push_back({i * 0.3, 0.0, 1e-9});
    r->nav_estimate.push_back({i * 0.3 + 0.01, NAN, 0.0});
    r->planned_path.emplace_back(i * 0.5, 1.0 / 7.0);
  }
  r->start = {1.0, 0.2, -3.14159};
  r->final_pose = {0.01, 0.002, 0.001};
  r->docked_pose = {0.0, 0.0, 0.0};
  r->predock_goal = {0.8, 0.1, 0.05};
  MobileManipulatorSeedResult::PlacedObstacle o;
  o.model = "box";
  o.pose = {2.0, 1.0, 0.7};
  o.half_extents = {0.2, 0.3};
  o.center = {0.01, -0.02};
  for (int c = 0; c < 4; ++c) o.corners_world[c] = {c * 1.1, c * -0.3};
  r->obstacles = {o};
  r->obstacle_route = r->planned_path;
  r->replanned_paths = {r->planned_path, {}};
  r->marked_obstacle_points = {{2.1, 0.9}};
  r->report = {{"seed", seed}, {"outcome", r->outcome}};
  r->part = "part_1";
  r->behaviour_trace.steps = {{"navigate", "navigate", "arrived", 1, 0.0, 12.5}, {"dock", "dock", "docked", 1, 12.5, 20.25}};
  r->behaviour_trace.outcome = "done";
  return r;
}

TEST(MobileManipulatorSeedFile, SyntheticSeedsRoundTripExactly) {
  const std::unique_ptr<Scenario> scenario = MakeMobileManipulatorSystem()->Load(
      std::string(TESTBED_SOURCE_DIR) + "/scenarios/mobile_manipulator/dock_envelope.yaml");
  const auto a = Synthetic(1, true), b = Synthetic(2, false);
  SeedResult threw;
  threw.record.seed = 3;
  threw.record.failure_reason = "unplaceable start";
  const nlohmann::json saved = scenario->SaveSeed(*a);
  EXPECT_TRUE(saved["nav_estimate"][0][1].is_null());  // NaN as null
  EXPECT_EQ(saved["behaviour_trace"]["steps"].size(), 2u);
  test_support::ExpectSeedResultsRoundTrip(*scenario, {a.get(), b.get(), &threw}, "mobile_manipulator");
}

}  // namespace
}  // namespace scenarios
