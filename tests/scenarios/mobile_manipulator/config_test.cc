// The mobile-manipulator scenario loader (scenarios/mobile_manipulator/config.h): the shipped docking envelope loads
// as written with one seed per cell and the coarse grid as its CI seeds, seed numbers name the same cells in both
// forms, and each kind of mistake in a file is a ScenarioError naming the file and the field.
#include "scenarios/mobile_manipulator/config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace scenarios {
namespace {

namespace fs = std::filesystem;

std::string SourcePath(const std::string& relative) { return std::string(TESTBED_SOURCE_DIR) + "/" + relative; }

std::string Yaml(const std::string& task = "dock_envelope", const std::string& envelope =
                     "envelope: {attack_angles_deg: [-20, 0, 20], distances_m: [0.5, 1.0], ci_attack_angles_deg: [0],"
                     " ci_distances_m: [1.0]}\n",
                 const std::string& extra = "") {
  return "kind: mobile_manipulator\n"
         "name: test/aimm\n"
         "scene: " + SourcePath("scenes/workshop.xml") + "\n"
         "task: " + task + "\n" + envelope + extra +
         "criteria:\n"
         "  - {metric: dock_success_rate_outside_reference_region, op: \">=\", threshold: 1.0}\n";
}

class MobileManipulatorConfigTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const fs::path p = fs::temp_directory_path() / ("aimm_config_test_" + std::to_string(getpid()) + "_" +
                                                    std::to_string(n_++) + ".yaml");
    std::ofstream(p) << text;
    files_.push_back(p);
    return p.string();
  }
  void TearDown() override {
    for (const auto& f : files_) fs::remove(f);
  }
  void ExpectError(const std::string& text, const std::string& field, const std::string& what = "") {
    const std::string file = Write(text);
    try {
      LoadMobileManipulatorScenario(file);
      ADD_FAILURE() << "no error for field " << field;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_EQ(e.file(), file);
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  std::vector<fs::path> files_;
  int n_ = 0;
};

TEST_F(MobileManipulatorConfigTest, ShippedEnvelopeLoadsWithOneSeedPerCellAndTheCoarseGridFirst) {
  const auto c = LoadMobileManipulatorScenario(SourcePath("scenarios/mobile_manipulator/dock_envelope.yaml"));
  EXPECT_EQ(c.name, "aimm/dock_envelope");
  EXPECT_EQ(c.seeds, 11 * 6);
  EXPECT_EQ(c.ci_seeds, 6 * 3);
  std::set<std::pair<long, long>> cells;
  for (int s = 1; s <= c.seeds; ++s) {
    const EnvelopeCell k = c.CellOfSeed(s);
    cells.insert({std::lround(k.attack_angle_rad * 180 / M_PI), std::lround(k.distance_m * 100)});
    if (s <= c.ci_seeds) {  // the coarse grid
      EXPECT_NE(std::lround(std::abs(k.attack_angle_rad) * 180 / M_PI) % 20, 0) << s;
      EXPECT_TRUE(std::abs(k.distance_m - 0.4) < 1e-9 || std::abs(k.distance_m - 1.2) < 1e-9 ||
                  std::abs(k.distance_m - 2.0) < 1e-9) << s;
    }
    // The reference fails beyond 45 deg closer than 60 cm: only the +-50 deg cells at 0.4 m.
    EXPECT_EQ(k.in_reference_failure_region,
              std::abs(k.attack_angle_rad) > 46 * M_PI / 180 && k.distance_m < 0.59) << s;
  }
  EXPECT_EQ(cells.size(), 66u);  // every cell once
  EXPECT_GT(c.calibration_error.translation_m, 0.0);
}

TEST_F(MobileManipulatorConfigTest, SmallFileLoads) {
  const auto c = LoadMobileManipulatorScenario(Write(Yaml()));
  EXPECT_EQ(c.seeds, 6);
  EXPECT_EQ(c.ci_seeds, 1);
  EXPECT_NEAR(c.CellOfSeed(1).distance_m, 1.0, 1e-12);  // the CI cell first
  EXPECT_NEAR(c.CellOfSeed(1).attack_angle_rad, 0.0, 1e-12);
  EXPECT_EQ(c.CellOfSeed(7).repeat, 1);
}

// cells x repeats overflowed int (undefined behaviour) into a negative seed count before it was bounded.
TEST_F(MobileManipulatorConfigTest, SeedCountBeyondTheBoundIsNamed) {
  ExpectError(Yaml("dock_envelope",
                   "envelope: {attack_angles_deg: [-20, 0, 20], distances_m: [0.5, 1.0], repeats: 2000000000}\n"),
              "envelope.repeats");
}

TEST_F(MobileManipulatorConfigTest, MistakesNameTheField) {
  ExpectError(Yaml("fetch_everything"), "task", "unknown task");
  ExpectError(Yaml("dock_envelope", ""), "envelope", "required");
  ExpectError(Yaml("dock_envelope", "envelope: {attack_angles_deg: [], distances_m: [1]}\n"), "envelope.attack_angles_deg");
  ExpectError(Yaml("dock_envelope", "envelope: {attack_angles_deg: [0], distances_m: [1], ci_distances_m: [2]}\n"),
              "envelope.ci_distances_m", "subset");
  ExpectError(Yaml("dock_envelope", "envelope: {attack_angles_deg: [100], distances_m: [1]}\n"),
              "envelope.attack_angles_deg", "90");
  ExpectError(Yaml("dock_envelope", "envelope: {attack_angles_deg: [0], distances_m: [1], spacing: 2}\n"),
              "envelope.spacing", "unknown key");
  ExpectError(Yaml("dock_envelope", "envelope: {attack_angles_deg: [0], distances_m: [1]}\n",
                   "docking: {controller: {max_linear_mps: -1}}\n"),
              "docking.controller.max_linear_mps");
  ExpectError(Yaml("dock_envelope", "envelope: {attack_angles_deg: [0], distances_m: [1]}\n",
                   "docking: {controller: {min_range_share: 1.5}}\n"),
              "docking.controller.min_range_share");
  {
    const auto plain = LoadMobileManipulatorScenario(
        Write(Yaml("dock_envelope", "envelope: {attack_angles_deg: [0], distances_m: [1]}\n",
                   "docking: {controller: {bearing_blend_m: 0, line_of_sight_rate_share: 0, min_range_share: 0}}\n")));
    EXPECT_EQ(plain.docking.controller.bearing_blend_m, 0.0);
    EXPECT_EQ(plain.docking.controller.line_of_sight_rate_share, 0.0);
    EXPECT_EQ(plain.docking.controller.min_range_share, 0.0);
  }
  ExpectError(Yaml("dock_envelope", "envelope: {attack_angles_deg: [0], distances_m: [1]}\n", "robot: {model: tank}\n"),
              "robot.model", "unknown model");
  ExpectError(Yaml("dock_envelope", "envelope: {attack_angles_deg: [0], distances_m: [1]}\n",
                   "docking: {width: 4000}\n"),
              "docking.width/height");
}

TEST_F(MobileManipulatorConfigTest, ShippedNavDockLoadsAndNavigationMistakesNameTheField) {
  const auto c = LoadMobileManipulatorScenario(SourcePath("scenarios/mobile_manipulator/nav_dock.yaml"));
  EXPECT_EQ(c.name, "aimm/nav_dock");
  EXPECT_EQ(c.task, MobileManipulatorScenarioConfig::Task::kNavDock);
  EXPECT_EQ(c.seeds, 40);  // the reference's 40 runs
  EXPECT_NEAR(c.navigation.predock_min_angle_rad, -30 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.navigation.survey.start_x, -7.0, 1e-12);
  const std::string nav = "navigation: {survey_start: [-7, 0]}\n";
  EXPECT_EQ(LoadMobileManipulatorScenario(Write(Yaml("nav_dock", nav, "seeds: 3\n"))).seeds, 3);
  ExpectError(Yaml("nav_dock", "envelope: {attack_angles_deg: [0], distances_m: [1]}\n"), "envelope", "only for task");
  ExpectError(Yaml("dock_envelope", "envelope: {attack_angles_deg: [0], distances_m: [1]}\n", "seeds: 4\n"), "seeds",
              "one seed per envelope cell");
  ExpectError(Yaml("nav_dock", "navigation: {survey_start: [1, 2, 3]}\n"), "navigation.survey_start");
  ExpectError(Yaml("nav_dock", "navigation: {inscribed_radius_m: 1.5, inflation_radius_m: 1.0}\n"),
              "navigation.inflation_radius_m");
  ExpectError(Yaml("nav_dock", "navigation: {predock_min_angle_deg: 10, predock_max_angle_deg: -10}\n"),
              "navigation.predock_min_angle_deg");
  ExpectError(Yaml("nav_dock", "navigation: {particles: 3}\n"), "navigation.particles");
  ExpectError(Yaml("nav_dock", "navigation: {lidar: 1}\n"), "navigation.lidar", "unknown key");
}

TEST_F(MobileManipulatorConfigTest, UnmappedObstaclesAndTheTorsoCameraLoadAndNameTheirMistakes) {
  const auto c = LoadMobileManipulatorScenario(SourcePath("scenarios/mobile_manipulator/nav_dock.yaml"));
  ASSERT_EQ(c.navigation.obstacles.models.size(), 3u);
  EXPECT_EQ(c.navigation.obstacles.models[1].model, "pallet_empty");
  EXPECT_EQ(c.navigation.obstacles.per_seed, 2);
  EXPECT_TRUE(c.navigation.obstacle_camera.enabled);
  EXPECT_EQ(c.navigation.obstacle_camera.noise.kind, sim::DepthNoiseKind::kActiveStereo);
  EXPECT_EQ(c.navigation.obstacle_camera.detection.min_points_per_cell, 3);
  // fetch_part leaves them out: its numbers are the reference's operation without obstacles.
  const auto f = LoadMobileManipulatorScenario(SourcePath("scenarios/mobile_manipulator/fetch_part.yaml"));
  EXPECT_EQ(f.navigation.obstacles.per_seed, 0);
  EXPECT_FALSE(f.navigation.obstacle_camera.enabled);
  const std::string camera = "  obstacle_camera: {rate_hz: 5}\n";
  auto nav = [&](const std::string& body) { return Yaml("nav_dock", "navigation:\n" + body); };
  EXPECT_EQ(LoadMobileManipulatorScenario(Write(nav("  obstacles: {models: [carton_stack], per_seed: 1}\n" + camera)))
                .navigation.obstacles.models[0].model_file.find("obstacles/carton_stack.xml") != std::string::npos,
            true);
  ExpectError(nav("  obstacles: {models: [forklift], per_seed: 1}\n" + camera), "navigation.obstacles.models[0]",
              "unknown obstacle");
  ExpectError(nav("  obstacles: {models: [], per_seed: 0}\n"), "navigation.obstacles.models");
  ExpectError(nav("  obstacles: {models: [carton_stack, carton_stack]}\n"), "navigation.obstacles.models[1]", "twice");
  ExpectError(nav("  obstacles: {models: [carton_stack], per_seed: 2}\n" + camera), "navigation.obstacles.per_seed");
  ExpectError(nav("  obstacles: {models: [carton_stack], per_seed: 1}\n"), "navigation.obstacle_camera", "required");
  ExpectError(nav("  obstacle_camera: {depth_noise: lidar}\n"), "navigation.obstacle_camera.depth_noise");
  ExpectError(nav("  obstacle_camera: {width: 4000}\n"), "navigation.obstacle_camera.width/height");
  ExpectError(nav("  obstacle_camera: {min_height_m: 2.5, max_height_m: 2.0}\n"), "navigation.obstacle_camera.max_height_m");
  ExpectError(nav("  obstacle_camera: {stride_px: 0}\n"), "navigation.obstacle_camera.stride_px");
  ExpectError(nav("  obstacle_camera: {max_replans: -1}\n"), "navigation.obstacle_camera.max_replans");
  ExpectError(nav("  obstacle_camera: {fov: 90}\n"), "navigation.obstacle_camera.fov", "unknown key");
}

TEST_F(MobileManipulatorConfigTest, ShippedHandEyeLoadsAndHandEyeMistakesNameTheField) {
  const auto c = LoadMobileManipulatorScenario(SourcePath("scenarios/mobile_manipulator/hand_eye_calibration.yaml"));
  EXPECT_EQ(c.task, MobileManipulatorScenarioConfig::Task::kHandEyeCalibration);
  EXPECT_EQ(c.hand_eye.viewpoints.num_views, 15);
  EXPECT_NEAR(c.hand_eye.joint_offset_sigma_rad, 0.05 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.hand_eye.guess_pattern_translation_m, 0.03, 1e-12);
  ExpectError(Yaml("hand_eye_calibration", "hand_eye: {views: 2}\n"), "hand_eye.views");
  ExpectError(Yaml("hand_eye_calibration", "hand_eye: {torso_lift_m: 0.9}\n"), "hand_eye.torso_lift_m");
  ExpectError(Yaml("hand_eye_calibration", "hand_eye: {viewz: 2}\n"), "hand_eye.viewz", "unknown key");
  ExpectError(Yaml("nav_dock", "hand_eye: {views: 5}\n"), "hand_eye", "only for task");
}

// A small fetch_part file: two parts, the behaviour given by `behaviour` (a minimal valid one by default).
std::string FetchYaml(const std::string& fetch_extra = "", const std::string& behaviour = "",
                      const std::string& parts = "[{model: part_1, runs: 2}, {model: part_3, runs: 1, symmetric: true}]") {
  const std::string b = !behaviour.empty() ? behaviour :
      "behaviour:\n"
      "  initial: calibrate\n"
      "  states:\n"
      "    - {name: calibrate, skill: calibrate, transitions: {succeeded: estimate, failed: failed}}\n"
      "    - {name: estimate, skill: estimate, params: {view: 0},\n"
      "       transitions: {succeeded: grasp, no_part: failed, poor_fit: failed}}\n"
      "    - {name: grasp, skill: grasp, transitions: {succeeded: finished, unreachable: failed, missed: failed}}\n";
  return Yaml("fetch_part", "fetch: {parts: " + parts + fetch_extra + "}\n", b);
}

TEST_F(MobileManipulatorConfigTest, ShippedFetchPartLoadsWithTableTwosSplitAndOneOfEachPartFirst) {
  const auto c = LoadMobileManipulatorScenario(SourcePath("scenarios/mobile_manipulator/fetch_part.yaml"));
  EXPECT_EQ(c.task, MobileManipulatorScenarioConfig::Task::kFetchPart);
  ASSERT_EQ(c.fetch.parts.size(), 6u);
  EXPECT_EQ(c.seeds, 30);  // paper 002 Table 2: 30 executions
  const std::vector<int> runs = {7, 4, 5, 3, 6, 5};
  std::vector<int> counted(6, 0);
  for (int s = 1; s <= c.seeds; ++s) {
    const int p = c.fetch.PartOfSeed(s);
    ++counted[p];
    if (s <= 6) {
      EXPECT_EQ(p, s - 1) << "the first six seeds are one of each part";
    }
  }
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(c.fetch.parts[k].runs, runs[k]);
    EXPECT_EQ(counted[k], runs[k]) << c.fetch.parts[k].model;
  }
  EXPECT_TRUE(c.fetch.parts[2].symmetric && c.fetch.parts[4].symmetric && c.fetch.parts[5].symmetric);
  EXPECT_FALSE(c.fetch.parts[3].symmetric);
  EXPECT_FALSE(c.fetch.behaviour.states.empty());
  EXPECT_EQ(c.fetch.behaviour.initial, "navigate");
}

TEST_F(MobileManipulatorConfigTest, FetchPartMistakesNameTheField) {
  const auto ok = LoadMobileManipulatorScenario(Write(FetchYaml()));
  EXPECT_EQ(ok.seeds, 3);
  EXPECT_EQ(ok.fetch.PartOfSeed(1), 0);
  EXPECT_EQ(ok.fetch.PartOfSeed(2), 1);
  EXPECT_EQ(ok.fetch.PartOfSeed(3), 0);
  ExpectError(FetchYaml("", "", "[{model: part_9}]"), "fetch.parts[0].model", "unknown part");
  ExpectError(FetchYaml("", "", "[{model: part_1}, {model: part_1}]"), "fetch.parts[1].model", "twice");
  ExpectError(FetchYaml("", "", "[{model: part_1, runs: 0}]"), "fetch.parts[0].runs");
  ExpectError(FetchYaml("", "", "[]"), "fetch.parts");
  ExpectError(FetchYaml(", views: [{elevation_deg: 120}]"), "fetch.views[0].elevation_deg");
  ExpectError(FetchYaml(", gripper: 1"), "fetch.gripper", "unknown key");
  ExpectError(FetchYaml(", pose: {min_fitness: 2}"), "fetch.pose.min_fitness");
  ExpectError(Yaml("fetch_part", "fetch: {parts: [{model: part_1}]}\n"), "behaviour", "required");
  // The behaviour: an unknown skill, an unknown target, an outcome without a transition, an unreachable state.
  ExpectError(FetchYaml("", "behaviour: {initial: a, states: [{name: a, skill: teleport, transitions: {}}]}\n"),
              "behaviour.states[0].skill", "teleport");
  ExpectError(FetchYaml("", "behaviour: {initial: a, states: [{name: a, skill: undock,"
                            " transitions: {succeeded: b, failed: failed}}]}\n"),
              "behaviour.states[0].transitions.succeeded", "b");
  ExpectError(FetchYaml("", "behaviour: {initial: a, states: [{name: a, skill: undock,"
                            " transitions: {succeeded: finished}}]}\n"),
              "behaviour.states[0].transitions.failed");
  ExpectError(FetchYaml("", "behaviour: {initial: a, states: [{name: a, skill: undock,"
                            " transitions: {succeeded: finished, failed: failed}},"
                            " {name: b, skill: undock, transitions: {succeeded: finished, failed: failed}}]}\n"),
              "behaviour.states[1]", "unreachable");
  // The grasp must use the calibration the robot estimated: an estimate without a calibrate state is refused.
  ExpectError(FetchYaml("", "behaviour: {initial: e, states: [{name: e, skill: estimate,"
                            " transitions: {succeeded: finished, no_part: failed, poor_fit: failed}}]}\n"),
              "behaviour.states", "calibrate");
  ExpectError(FetchYaml("", "behaviour: {initial: c, states: ["
                            "{name: c, skill: calibrate, transitions: {succeeded: e, failed: failed}},"
                            "{name: e, skill: estimate, params: {view: 3},"
                            " transitions: {succeeded: finished, no_part: failed, poor_fit: failed}}]}\n"),
              "behaviour.states[1].params.view", "viewpoint");
  ExpectError(Yaml("nav_dock", "fetch: {parts: [{model: part_1}]}\n"), "fetch", "only for task");
}

}  // namespace
}  // namespace scenarios
