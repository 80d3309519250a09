// The wheelchair scenario loader (scenarios/wheelchair_config.h): the shipped wheelchair scenarios load as written, and
// each kind of mistake in a file is a ScenarioError naming the file and the field.
#include "scenarios/wheelchair/config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>


namespace scenarios {
namespace {

namespace fs = std::filesystem;

std::string SourcePath(const std::string& relative) { return std::string(TESTBED_SOURCE_DIR) + "/" + relative; }

std::string ValidYaml() {
  return "kind: wheelchair\n"
         "name: test/wheelchair\n"
         "scene: " + SourcePath("scenes/wheelchair_lab.xml") + "\n"
         "seeds: 2\n"
         "camera: {width: 64, height: 48, rate_hz: 5}\n"
         "start: {position_m: [-1, 0], yaw_deg: 10}\n"
         "drive:\n"
         "  speed_mps: 0.4\n"
         "  path:\n"
         "    - {goto: [0, 0]}\n"
         "    - {turn_to_deg: 90}\n"
         "    - {wait_s: 1}\n"
         "criteria:\n"
         "  - {metric: door_precision, op: \">=\", threshold: 0.5}\n";
}

class WheelchairConfigTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const fs::path p = fs::temp_directory_path() / ("wheelchair_config_test_" + std::to_string(getpid()) + "_" +
                                                    std::to_string(n_++) + ".yaml");
    std::ofstream(p) << text;
    files_.push_back(p);
    return p.string();
  }
  void TearDown() override {
    for (const auto& f : files_) fs::remove(f);
  }
  // Loading `text` throws a ScenarioError whose field is `field` and whose message contains `what`.
  void ExpectError(const std::string& text, const std::string& field, const std::string& what = "") {
    const std::string file = Write(text);
    try {
      LoadWheelchairScenario(file);
      ADD_FAILURE() << "no error for field " << field;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_EQ(e.file(), file);
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  static std::string Replace(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the base scenario";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }

 private:
  int n_ = 0;
  std::vector<fs::path> files_;
};

TEST_F(WheelchairConfigTest, ShippedWheelchairScenariosLoad) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(SourcePath("scenarios/wheelchair"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++n;
    SCOPED_TRACE(entry.path().string());
    WheelchairScenarioConfig c;
    ASSERT_NO_THROW(c = LoadWheelchairScenario(entry.path().string()));
    EXPECT_FALSE(c.criteria.empty());
    EXPECT_GE(c.seeds, c.ci_seeds);
  }
  EXPECT_GE(n, 3);
}

TEST_F(WheelchairConfigTest, ValidFileIsReadAsWritten) {
  const WheelchairScenarioConfig c = LoadWheelchairScenario(Write(ValidYaml()));
  EXPECT_EQ(c.name, "test/wheelchair");
  EXPECT_EQ(c.seeds, 2);
  EXPECT_EQ(c.ci_seeds, 2);  // defaults to seeds
  EXPECT_EQ(c.width, 64);
  EXPECT_DOUBLE_EQ(c.camera_rate_hz, 5.0);
  EXPECT_TRUE(c.start_at_position);
  EXPECT_DOUBLE_EQ(c.start_x, -1.0);
  EXPECT_NEAR(c.start_yaw, 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(c.mode, WheelchairScenarioConfig::Mode::kScripted);
  ASSERT_EQ(c.path.size(), 3u);
  EXPECT_EQ(c.path[0].kind, DriveStep::Kind::kGoto);
  EXPECT_EQ(c.path[1].kind, DriveStep::Kind::kTurnTo);
  EXPECT_NEAR(c.path[1].yaw, M_PI / 2, 1e-12);
  EXPECT_EQ(c.path[2].kind, DriveStep::Kind::kWait);
  EXPECT_DOUBLE_EQ(c.drive_speed_mps, 0.4);
  // Box depth works within the depth sensor's range.
  EXPECT_DOUBLE_EQ(c.box_depth.min_depth_m, c.depth_noise.stereo.min_range_m);
}

TEST_F(WheelchairConfigTest, ApproachModeReadsTheControllerSettings) {
  std::string y = ValidYaml();
  y = Replace(y, "drive:\n  speed_mps: 0.4\n  path:\n    - {goto: [0, 0]}\n    - {turn_to_deg: 90}\n    - {wait_s: 1}\n",
              "approach: {target: door_2, stop_distance_m: 1.2, heading_tolerance_deg: 5, cruise_speed_mps: 0.3}\n");
  const WheelchairScenarioConfig c = LoadWheelchairScenario(Write(y));
  EXPECT_EQ(c.mode, WheelchairScenarioConfig::Mode::kApproach);
  EXPECT_EQ(c.approach.target, "door_2");
  EXPECT_DOUBLE_EQ(c.approach.controller.stop_distance_m, 1.2);
  EXPECT_NEAR(c.approach.controller.heading_tolerance_rad, 5.0 * M_PI / 180.0, 1e-12);
}

TEST_F(WheelchairConfigTest, MistakesNameTheField) {
  const std::string y = ValidYaml();
  ExpectError(Replace(y, "seeds: 2", "seeds: 2\nsede: 1"), "sede", "unknown key");
  ExpectError(Replace(y, "kind: wheelchair", "kind: wheelchairs"), "kind");
  ExpectError(Replace(y, "wheelchair_lab.xml", "no_such_lab.xml"), "scene", "no such file");
  ExpectError(Replace(y, "seeds: 2", "seeds: 2\nci_seeds: 3"), "ci_seeds");
  ExpectError(Replace(y, "rate_hz: 5", "rate_hz: -5"), "camera.rate_hz", "> 0");
  ExpectError(Replace(y, "width: 64", "width: 8"), "camera.width/height");
  ExpectError(Replace(y, "speed_mps: 0.4", "speed_mps: 1.5"), "drive.speed_mps", "1 m/s");
  ExpectError(Replace(y, "{goto: [0, 0]}", "{goto: [0]}"), "drive.path[0].goto", "2 numbers");
  ExpectError(Replace(y, "{wait_s: 1}", "{wait_s: 1, turn_to_deg: 3}"), "drive.path[2]", "exactly one");
  ExpectError(Replace(y, "door_precision", "door_precison"), "criteria[0].metric", "unknown metric 'door_precison'");
  ExpectError(Replace(y, "start: {position_m: [-1, 0], yaw_deg: 10}", "start: {site: s, position_m: [0, 0]}"), "start");
  ExpectError(Replace(y, "camera: {", "robot: {model: no_such_chair}\ncamera: {"), "robot.model", "unknown model");
  ExpectError(Replace(y, "camera: {", "tracker: {min_hits: -1}\ncamera: {"), "tracker");
  ExpectError(Replace(y, "camera: {", "detector: {classes: {window: {base_recall: 0.5}}}\ncamera: {"),
              "detector.classes.window", "unknown class");
  ExpectError(Replace(y, "camera: {", "detector: {false_positives_per_frame: -1}\ncamera: {"),
              "detector.false_positives_per_frame");
  ExpectError(Replace(y, "camera: {", "objects: {door_: window}\ncamera: {"), "objects.door_", "door or handle");
  ExpectError(Replace(y, "camera: {", "scoring: {depth_bands_m: [0, 3, 2]}\ncamera: {"), "scoring.depth_bands_m",
              "increasing");
  // Both modes, or neither.
  ExpectError(Replace(y, "criteria:", "approach: {target: door_1}\ncriteria:"), "drive/approach", "exactly one");
  ExpectError(Replace(y, "drive:\n  speed_mps: 0.4\n  path:\n    - {goto: [0, 0]}\n    - {turn_to_deg: 90}\n    - {wait_s: 1}\n", ""),
              "drive/approach", "exactly one");
  ExpectError(Replace(Replace(y, "drive:\n  speed_mps: 0.4\n  path:\n    - {goto: [0, 0]}\n    - {turn_to_deg: 90}\n    - {wait_s: 1}\n",
                              "approach: {target: door_2, stop_distance_m: -1}\n"), "", ""),
              "approach.stop_distance_m");
  // An angle is reported under the key the file uses (degrees), not the library's member name.
  ExpectError(Replace(y, "drive:\n  speed_mps: 0.4\n  path:\n    - {goto: [0, 0]}\n    - {turn_to_deg: 90}\n    - {wait_s: 1}\n",
                      "approach: {target: door_2, heading_tolerance_deg: 400}\n"),
              "approach.heading_tolerance_deg");
}

}  // namespace
}  // namespace scenarios
