// Field overrides (scenarios/core/scenario_overrides.h): parsing `--set PATH=VALUE`, setting dotted paths in a
// scenario's YAML, and the scope through which every loader's LoadScenarioFile sees them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenarios/core/scenario_error.h"
#include "scenarios/core/scenario_overrides.h"
#include "scenarios/core/yaml_fields.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;

YAML::Node Doc() {
  return YAML::Load(
      "name: x\n"
      "control:\n  params:\n    linear_speed_mps: 0.3\n"
      "criteria:\n  - {metric: a, op: '<=', threshold: 1}\n  - {metric: b, op: '>=', threshold: 2}\n");
}

TEST(Overrides, ParsesPathAndYamlValue) {
  const FieldOverride o = ParseOverride("f.yaml", "--set", "control.params.linear_speed_mps=0.45");
  EXPECT_EQ(o.path, "control.params.linear_speed_mps");
  EXPECT_DOUBLE_EQ(o.value.as<double>(), 0.45);
  EXPECT_EQ(OverrideText(o), "control.params.linear_speed_mps=0.45");
  const FieldOverride list = ParseOverride("f.yaml", "--set", "envelope.distances_m=[0.4, 2]");
  ASSERT_TRUE(list.value.IsSequence());
  EXPECT_EQ(list.value.size(), 2u);
  EXPECT_EQ(OverrideText(list), "envelope.distances_m=[0.4, 2]");
  // '=' inside the value belongs to the value.
  EXPECT_EQ(ParseOverride("f.yaml", "--set", "name=a=b").value.as<std::string>(), "a=b");
}

TEST(Overrides, MalformedTextNamesFileAndField) {
  for (const char* bad : {"noequals", "=1", "a..b=1", "a.=1", "a[x]=1", "a[1=1", "a b=1", "a=", "a=[1,"}) {
    try {
      ParseOverride("f.yaml", "--set", bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), "f.yaml") << bad;
      EXPECT_EQ(e.field(), "--set") << bad;
    }
  }
}

TEST(Overrides, SetsExistingNewAndListFields) {
  YAML::Node root = Doc();
  ApplyOverrides("f.yaml", root,
                 {ParseOverride("f", "s", "control.params.linear_speed_mps=0.2"),
                  ParseOverride("f", "s", "camera.depth_noise=none"),  // a mapping the file does not have
                  ParseOverride("f", "s", "criteria[1].threshold=5")});
  EXPECT_DOUBLE_EQ(root["control"]["params"]["linear_speed_mps"].as<double>(), 0.2);
  EXPECT_EQ(root["camera"]["depth_noise"].as<std::string>(), "none");
  EXPECT_DOUBLE_EQ(root["criteria"][1]["threshold"].as<double>(), 5.0);
  EXPECT_DOUBLE_EQ(root["criteria"][0]["threshold"].as<double>(), 1.0);  // the other element untouched
  EXPECT_EQ(root["name"].as<std::string>(), "x");
}

TEST(Overrides, UnsettablePathsNameTheOverride) {
  const auto fails = [](const std::string& text) {
    YAML::Node root = Doc();
    try {
      ApplyOverrides("f.yaml", root, {ParseOverride("f.yaml", "--set", text)});
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.field(), text.substr(0, text.find('='))) << text;
      return true;
    }
    return false;
  };
  EXPECT_TRUE(fails("name.first=1"));             // through a value
  EXPECT_TRUE(fails("criteria.threshold=1"));     // through a list as if a mapping
  EXPECT_TRUE(fails("criteria[2].threshold=1"));  // past the list's end
  EXPECT_TRUE(fails("control[0]=1"));             // a mapping indexed as a list
  EXPECT_TRUE(fails("missing[0]=1"));             // a list the file does not have
}

TEST(Overrides, ValuesAreCopiesNotShared) {
  const FieldOverride o = ParseOverride("f", "s", "a=[1, 2]");
  YAML::Node r1 = Doc(), r2 = Doc();
  ApplyOverrides("f", r1, {o});
  ApplyOverrides("f", r2, {o});
  r1["a"][0] = 9;
  EXPECT_EQ(r2["a"][0].as<int>(), 1);
  EXPECT_EQ(o.value[0].as<int>(), 1);
}

TEST(Overrides, ScopeAppliesToItsFileOnlyAndEnds) {
  const fs::path dir = fs::temp_directory_path() / "testbed_overrides_test";
  fs::create_directories(dir);
  const std::string a = (dir / "a.yaml").string(), b = (dir / "b.yaml").string();
  std::ofstream(a) << "x: 1\n";
  std::ofstream(b) << "x: 1\n";
  {
    ScopedOverrides scope((dir / "." / "a.yaml").string(), {ParseOverride(a, "s", "x=2")});
    EXPECT_EQ(yaml_detail::LoadScenarioFile(a)["x"].as<int>(), 2);
    EXPECT_EQ(yaml_detail::LoadScenarioFile(b)["x"].as<int>(), 1);
    {
      ScopedOverrides inner(a, {ParseOverride(a, "s", "x=3")});
      EXPECT_EQ(yaml_detail::LoadScenarioFile(a)["x"].as<int>(), 3);
    }
    EXPECT_EQ(yaml_detail::LoadScenarioFile(a)["x"].as<int>(), 2);
  }
  EXPECT_EQ(yaml_detail::LoadScenarioFile(a)["x"].as<int>(), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace scenarios
