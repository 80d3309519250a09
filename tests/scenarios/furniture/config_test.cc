// The scenario file loader (scenarios/furniture/config.h): the shipped scenarios load, and every kind
// of mistake in a file is an error naming the file and the field, never a silent default.
#include "scenarios/furniture/config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace scenarios {
namespace {

namespace fs = std::filesystem;

std::string SourcePath(const std::string& relative) { return std::string(TESTBED_SOURCE_DIR) + "/" + relative; }

// A minimal valid scenario; the error cases below change one thing in it.
std::string ValidYaml() {
  return "kind: furniture\n"
         "name: test/minimal\n"
         "scene: " + SourcePath("scenes/living_room.xml") + "\n"
         "duration_s: 5\n"
         "camera: {name: kinect, width: 64, height: 48}\n"
         "control:\n"
         "  controller: translate_then_rotate\n"
         "  params: {linear_speed_mps: 0.1}\n"
         "static_objects:\n"
         "  - {name: shelf, model: bookshelf, pose: {x: 2.5, y: [0.1, 0.3], yaw_deg: 180}}\n"
         "robots:\n"
         "  - name: bot\n"
         "    model: omnibot\n"
         "    carries: {name: chair, model: chair}\n"
         "    start: {x: [-0.1, 0.1], y: 0, yaw_deg: [-5, 5]}\n"
         "    goal: {x: 1, y: 0.5, yaw_deg: 90}\n"
         "criteria:\n"
         "  - {metric: success_rate, op: \">=\", threshold: 0.9}\n";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the base scenario";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Removes the line that starts with `prefix` (and, for a list or mapping, the indented lines under it).
std::string RemoveKey(const std::string& text, const std::string& prefix) {
  std::string out, line;
  std::istringstream in(text);
  bool skipping = false, found = false;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) == 0) {
      skipping = found = true;
      continue;
    }
    if (skipping && !line.empty() && (line[0] == ' ' || line[0] == '-')) continue;
    skipping = false;
    out += line + "\n";
  }
  EXPECT_TRUE(found) << "test bug: no line starts with '" << prefix << "'";
  return out;
}

class ScenarioConfigTest : public ::testing::Test {
 protected:
  ScenarioConfigTest() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("testbed_scenario_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "." + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~ScenarioConfigTest() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  std::string Write(const std::string& text, const std::string& name = "scenario.yaml") {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  // Loads `text` and returns the ScenarioError (fails the test when loading succeeds or throws
  // anything else).
  ScenarioError Error(const std::string& text) {
    const std::string path = Write(text);
    try {
      LoadFurnitureScenario(path);
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), path);
      // The message starts with "file: field: " so that one line tells the user where to look.
      EXPECT_EQ(std::string(e.what()).rfind(path + ": " + e.field() + ": ", 0), 0u) << e.what();
      return e;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "expected ScenarioError, got: " << e.what();
      return ScenarioError("", "", "");
    }
    ADD_FAILURE() << "loaded without an error:\n" << text;
    return ScenarioError("", "", "");
  }

  fs::path dir_;
};

::testing::AssertionResult Mentions(const std::string& message, const std::string& part) {
  if (message.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << message << "' does not mention '" << part << "'";
}

TEST_F(ScenarioConfigTest, ShippedScenariosLoad) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(SourcePath("scenarios/furniture"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++n;
    SCOPED_TRACE(entry.path().string());
    FurnitureScenarioConfig c;
    ASSERT_NO_THROW(c = LoadFurnitureScenario(entry.path().string()));
    EXPECT_FALSE(c.name.empty());
    EXPECT_FALSE(c.robots.empty());
    EXPECT_FALSE(c.criteria.empty());
    EXPECT_TRUE(fs::is_regular_file(c.scene_file)) << c.scene_file;
    EXPECT_TRUE(fs::is_directory(c.models_dir)) << c.models_dir;
    EXPECT_GE(c.seeds, c.ci_seeds);
    EXPECT_GE(c.ci_seeds, 1);
  }
  EXPECT_GE(n, 1);
}

TEST_F(ScenarioConfigTest, TwoChairsSwapIsReadAsWritten) {
  const FurnitureScenarioConfig c = LoadFurnitureScenario(SourcePath("scenarios/furniture/two_chairs_swap.yaml"));
  EXPECT_EQ(c.name, "furniture/two_chairs_swap");
  EXPECT_EQ(fs::path(c.scene_file), fs::path(SourcePath("scenes/living_room.xml")).lexically_normal());
  EXPECT_DOUBLE_EQ(c.duration_s, 45.0);
  EXPECT_EQ(c.seeds, 10);
  EXPECT_EQ(c.ci_seeds, 4);
  EXPECT_EQ(c.camera.name, "kinect");
  EXPECT_EQ(c.camera.width, 640);
  EXPECT_EQ(c.camera.depth_noise.kind, sim::DepthNoiseKind::kTimeOfFlight);
  EXPECT_EQ(c.camera.multisamples, 0);  // not asked: single-sampled
  EXPECT_EQ(c.control.controller, "translate_then_rotate");
  EXPECT_DOUBLE_EQ(c.control.params.at("linear_speed_mps"), 0.15);
  ASSERT_EQ(c.static_objects.size(), 6u);
  EXPECT_EQ(c.static_objects[0].name, "static_chair_near");
  EXPECT_EQ(c.static_objects[0].model, "chair");
  EXPECT_DOUBLE_EQ(c.static_objects[0].pose.x.min, -0.74);
  EXPECT_DOUBLE_EQ(c.static_objects[0].pose.x.max, -0.64);
  EXPECT_NEAR(c.static_objects[0].pose.yaw.min, -60.0 * M_PI / 180.0, 1e-12);  // degrees in the file
  EXPECT_DOUBLE_EQ(c.static_objects[2].pose.y.min, 1.95);                       // a scalar is [v, v]
  EXPECT_DOUBLE_EQ(c.static_objects[2].pose.y.max, 1.95);
  ASSERT_EQ(c.robots.size(), 2u);
  EXPECT_EQ(c.robots[0].carried_name, "mobile_chair_left");
  EXPECT_EQ(c.robots[0].carried_model, "chair");
  ASSERT_TRUE(c.robots[0].goal.has_value());
  EXPECT_NEAR(c.robots[0].goal->yaw.min, M_PI / 2, 1e-12);
  EXPECT_NEAR(c.robots[0].goal->yaw.max, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(c.robots[0].goal->x.min, 0.96);
  EXPECT_TRUE(c.robots[0].path.empty());
  ASSERT_EQ(c.criteria.size(), 3u);
  EXPECT_EQ(c.criteria[0].metric, "success_rate");
  EXPECT_EQ(c.criteria[0].op, ">=");
  EXPECT_DOUBLE_EQ(c.criteria[0].threshold, 0.9);
  EXPECT_NEAR(c.scoring.success_yaw_tolerance_rad, 9.4 * M_PI / 180.0, 1e-12);
}

TEST_F(ScenarioConfigTest, BaseScenarioOfTheErrorCasesLoads) {
  const FurnitureScenarioConfig c = LoadFurnitureScenario(Write(ValidYaml()));
  EXPECT_EQ(c.name, "test/minimal");
  EXPECT_EQ(c.camera.width, 64);
  ASSERT_EQ(c.robots.size(), 1u);
  EXPECT_EQ(c.robots[0].carried_name, "chair");
  EXPECT_EQ(ResolveModelFile(c, "chair", "x"), (fs::path(c.models_dir) / "furniture" / "chair.xml").string());
}

TEST_F(ScenarioConfigTest, MissingRequiredFieldsAreNamed) {
  for (const std::string key : {"name", "robots", "criteria", "scene"}) {
    SCOPED_TRACE(key);
    const ScenarioError e = Error(RemoveKey(ValidYaml(), key + ":"));
    EXPECT_EQ(e.field(), key);
    EXPECT_TRUE(Mentions(e.what(), "required"));
  }
  const ScenarioError start = Error(RemoveKey(ValidYaml(), "    start:"));
  EXPECT_EQ(start.field(), "robots[0].start");
}

TEST_F(ScenarioConfigTest, UnknownTopLevelKeyIsNamed) {
  const ScenarioError e = Error(Replace(ValidYaml(), "duration_s: 5", "duraton_s: 5"));
  EXPECT_EQ(e.field(), "duraton_s");
  EXPECT_TRUE(Mentions(e.what(), "unknown key"));
}

// Found by tests/fuzz: a list or mapping as a key escaped yaml-cpp's conversion exception, and a scene name longer
// than the file system allows escaped std::filesystem_error; both are the user's error, naming the field.
TEST_F(ScenarioConfigTest, KeysThatAreNotNamesAreNamed) {
  EXPECT_EQ(Error(Replace(ValidYaml(), "duration_s: 5", "[duration_s, 5]: 5")).field(), "(top level)");
  EXPECT_EQ(Error(Replace(ValidYaml(), "  params: {linear_speed_mps: 0.1}", "  params:\n    ? [a]\n    : 0.1")).field(),
            "control.params");
}

TEST_F(ScenarioConfigTest, SceneNameTooLongForTheFileSystemIsNamed) {
  const ScenarioError e = Error(Replace(ValidYaml(), "scenes/living_room.xml", "scenes/" + std::string(300, 'x')));
  EXPECT_EQ(e.field(), "scene");
}

TEST_F(ScenarioConfigTest, UnknownNestedKeyIsNamedWithItsPath) {
  const ScenarioError e = Error(Replace(ValidYaml(), "width: 64", "widht: 64"));
  EXPECT_EQ(e.field(), "camera.widht");
  EXPECT_TRUE(Mentions(e.what(), "unknown key"));

  const ScenarioError robot = Error(Replace(ValidYaml(), "    model: omnibot\n", "    model: omnibot\n    path_sped_mps: 0.3\n"));
  EXPECT_EQ(robot.field(), "robots[0].path_sped_mps");
  EXPECT_TRUE(Mentions(robot.what(), "unknown key"));

  const ScenarioError carried = Error(Replace(ValidYaml(), "carries: {name: chair, model: chair}",
                                              "carries: {name: chair, model: chair, colour: red}"));
  EXPECT_EQ(carried.field(), "robots[0].carries.colour");
}

TEST_F(ScenarioConfigTest, WrongTypeSaysWhatWasExpected) {
  const ScenarioError e = Error(Replace(ValidYaml(), "duration_s: 5", "duration_s: fast"));
  EXPECT_EQ(e.field(), "duration_s");
  EXPECT_TRUE(Mentions(e.what(), "expected a number"));

  const ScenarioError width = Error(Replace(ValidYaml(), "width: 64", "width: wide"));
  EXPECT_EQ(width.field(), "camera.width");
  EXPECT_TRUE(Mentions(width.what(), "integer"));
}

TEST_F(ScenarioConfigTest, NegativeValueIsRejected) {
  const ScenarioError e = Error(Replace(ValidYaml(), "duration_s: 5", "duration_s: -5"));
  EXPECT_EQ(e.field(), "duration_s");
  EXPECT_TRUE(Mentions(e.what(), "> 0"));
  EXPECT_TRUE(Mentions(e.what(), "-5"));
}

TEST_F(ScenarioConfigTest, RangeWithMinAboveMaxIsRejected) {
  const ScenarioError e = Error(Replace(ValidYaml(), "start: {x: [-0.1, 0.1]", "start: {x: [2, 1]"));
  EXPECT_EQ(e.field(), "robots[0].start.x");
  EXPECT_TRUE(Mentions(e.what(), "min > max"));

  const ScenarioError three = Error(Replace(ValidYaml(), "start: {x: [-0.1, 0.1]", "start: {x: [1, 2, 3]"));
  EXPECT_EQ(three.field(), "robots[0].start.x");
  EXPECT_TRUE(Mentions(three.what(), "[min, max]"));
}

TEST_F(ScenarioConfigTest, UnknownModelNameIsNamed) {
  const ScenarioError robot = Error(Replace(ValidYaml(), "model: omnibot", "model: omnibott"));
  EXPECT_EQ(robot.field(), "robots[0].model");
  EXPECT_TRUE(Mentions(robot.what(), "omnibott"));

  const ScenarioError carried = Error(Replace(ValidYaml(), "model: chair}", "model: chiar}"));
  EXPECT_EQ(carried.field(), "robots[0].carries.model");
  EXPECT_TRUE(Mentions(carried.what(), "chiar"));

  const ScenarioError shelf = Error(Replace(ValidYaml(), "model: bookshelf", "model: bookcase"));
  EXPECT_EQ(shelf.field(), "static_objects[0].model");
  EXPECT_TRUE(Mentions(shelf.what(), "bookcase"));
}

TEST_F(ScenarioConfigTest, UnknownControllerIsNamed) {
  const ScenarioError e = Error(Replace(ValidYaml(), "controller: translate_then_rotate", "controller: pid"));
  EXPECT_EQ(e.field(), "control.controller");
  EXPECT_TRUE(Mentions(e.what(), "pid"));
  EXPECT_TRUE(Mentions(e.what(), "translate_then_rotate"));  // lists the valid ones
}

TEST_F(ScenarioConfigTest, UnknownControllerParameterIsNamed) {
  const ScenarioError e = Error(Replace(ValidYaml(), "linear_speed_mps: 0.1", "linear_sped_mps: 0.1"));
  EXPECT_EQ(e.field(), "control.params.linear_sped_mps");
  EXPECT_TRUE(Mentions(e.what(), "linear_speed_mps"));  // lists the valid ones

  const ScenarioError type = Error(Replace(ValidYaml(), "linear_speed_mps: 0.1", "linear_speed_mps: quick"));
  EXPECT_EQ(type.field(), "control.params.linear_speed_mps");
}

TEST_F(ScenarioConfigTest, RobotNeedsExactlyOneOfGoalAndPath) {
  const ScenarioError both = Error(Replace(ValidYaml(), "    goal: {x: 1, y: 0.5, yaw_deg: 90}\n",
                                           "    goal: {x: 1, y: 0.5, yaw_deg: 90}\n"
                                           "    path: [{x: 1, y: 0}, {x: 1, y: 1}]\n"));
  EXPECT_EQ(both.field(), "robots[0]");
  EXPECT_TRUE(Mentions(both.what(), "goal"));
  EXPECT_TRUE(Mentions(both.what(), "path"));

  const ScenarioError neither = Error(RemoveKey(ValidYaml(), "    goal:"));
  EXPECT_EQ(neither.field(), "robots[0]");

  // A path alone is fine.
  const std::string path_only = Replace(ValidYaml(), "    goal: {x: 1, y: 0.5, yaw_deg: 90}\n",
                                        "    path: [{x: 1, y: 0}, {x: 1, y: 1, yaw_deg: 45}]\n");
  const FurnitureScenarioConfig c = LoadFurnitureScenario(Write(path_only, "path_only.yaml"));
  ASSERT_EQ(c.robots[0].path.size(), 2u);
  EXPECT_NEAR(c.robots[0].path[1].pose.yaw, M_PI / 4, 1e-12);
}

TEST_F(ScenarioConfigTest, WaypointMustBeAFixedPose) {
  const ScenarioError e = Error(Replace(ValidYaml(), "    goal: {x: 1, y: 0.5, yaw_deg: 90}\n",
                                        "    path: [{x: 1, y: 0}, {x: [1, 2], y: 1}]\n"));
  EXPECT_EQ(e.field(), "robots[0].path[1]");
  EXPECT_TRUE(Mentions(e.what(), "fixed pose"));
}

TEST_F(ScenarioConfigTest, DuplicateInstanceNamesAreRejected) {
  const ScenarioError e = Error(Replace(ValidYaml(), "carries: {name: chair,", "carries: {name: shelf,"));
  EXPECT_EQ(e.field(), "robots[0].carries.name");
  EXPECT_TRUE(Mentions(e.what(), "shelf"));
}

TEST_F(ScenarioConfigTest, MalformedYamlNamesTheLine) {
  // Line 4 opens a flow mapping that is never closed.
  std::string text = Replace(ValidYaml(), "camera: {name: kinect, width: 64, height: 48}", "camera: {name: kinect, width: 64");
  const ScenarioError e = Error(text);
  EXPECT_EQ(e.field().rfind("line ", 0), 0u) << e.field();
  EXPECT_TRUE(Mentions(e.what(), "YAML"));

  // A bad indentation on line 14: the line is the one reported.
  std::string lines = Replace(ValidYaml(), "    model: omnibot\n", "    model: omnibot\n   bad: indent\n");
  const ScenarioError e2 = Error(lines);
  EXPECT_EQ(e2.field(), "line 14") << e2.what();
}

TEST_F(ScenarioConfigTest, EmptyFileIsAnError) {
  const ScenarioError e = Error("");
  EXPECT_TRUE(Mentions(e.what(), "empty"));
  const ScenarioError comments = Error("# nothing here\n");
  EXPECT_TRUE(Mentions(comments.what(), "empty"));
}

TEST_F(ScenarioConfigTest, TopLevelThatIsNotAMappingIsAnError) {
  const ScenarioError e = Error("- just\n- a list\n");
  EXPECT_EQ(e.field(), "(top level)");
}

TEST_F(ScenarioConfigTest, NonexistentFileIsNamed) {
  const std::string path = (dir_ / "no_such_scenario.yaml").string();
  try {
    LoadFurnitureScenario(path);
    FAIL() << "loaded a file that does not exist";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), "file");
    EXPECT_TRUE(Mentions(e.what(), "does not exist"));
  }
}

TEST_F(ScenarioConfigTest, SceneThatDoesNotExistIsNamed) {
  const ScenarioError e = Error(Replace(ValidYaml(), "scenes/living_room.xml", "scenes/no_such_room.xml"));
  EXPECT_EQ(e.field(), "scene");
  EXPECT_TRUE(Mentions(e.what(), "no_such_room.xml"));
}

TEST_F(ScenarioConfigTest, OutOfRangeRatesAndCountsAreRejected) {
  const std::string base = ValidYaml();
  struct Case {
    std::string text, field;
  };
  const std::vector<Case> cases = {
      {base + "detector: {instance_miss_rate: 1.5}\n", "detector.instance_miss_rate"},
      {base + "detector: {min_visible_keypoints: 2}\n", "detector.min_visible_keypoints"},
      {base + "seeds: 0\n", "seeds"},
      {base + "seeds: 2\nci_seeds: 3\n", "ci_seeds"},
      {Replace(base, "width: 64", "width: 8"), "camera.width/height"},
      {Replace(base, "width: 64", "width: 64, multisamples: 3"), "camera.multisamples"},
      {base + "perception: {tracker: {confirm_hits: 0}}\n", "perception.tracker.confirm_hits"},
      {Replace(base, "op: \">=\"", "op: \"==\""), "criteria[0].op"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.field);
    EXPECT_EQ(Error(c.text).field(), c.field);
  }
}

}  // namespace
}  // namespace scenarios
