// Tests of the result files every scenario writes (runs.jsonl, summary.json, junit.xml) and of the TUM writer: each
// output is read back the way its consumer would read it (TUM parser, JSON parser, an XML parser standing in for
// the CI's JUnit reader).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/core/result_files.h"
#include "scenarios/core/text_format.h"
#include "scenarios/reporting/tum.h"
#include "test_support/sample_summary.h"
#include "test_support/scenario_output_files.h"

namespace scenarios {
namespace {

using namespace test_support;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(StrictXmlParser, RejectsWhatTheWriterMustNotProduce) {
  // The JUnit test relies on this parser; make sure it is not a pushover.
  EXPECT_NO_THROW(StrictXmlParser("<a b=\"x&amp;y\"><c/>t&lt;</a>").ParseDocument());
  EXPECT_THROW(StrictXmlParser("<a b=\"x<y\"/>").ParseDocument(), std::runtime_error);
  EXPECT_THROW(StrictXmlParser("<a b=\"x&y\"/>").ParseDocument(), std::runtime_error);
  EXPECT_THROW(StrictXmlParser("<a>&</a>").ParseDocument(), std::runtime_error);
  EXPECT_THROW(StrictXmlParser("<a><b></a>").ParseDocument(), std::runtime_error);
  EXPECT_THROW(StrictXmlParser("<a b=\"1\" b=\"2\"/>").ParseDocument(), std::runtime_error);
}

// ---- Fixtures.


std::vector<RunRecord> MakeRuns() {
  std::vector<RunRecord> runs(3);
  for (int k = 0; k < 3; ++k) {
    RunRecord& r = runs[k];
    r.seed = k;
    r.completed = k != 2;
    r.sim_duration_s = k == 2 ? 2.0 : 5.0;
    r.wall_s = 4.0 + k;
    r.metrics = {{"mean_ate_x_m", 0.03 + 0.001 * k}, {"yaw_err_deg", k == 1 ? kNaN : 2.0}};
    r.timings = {{"render", 50, 4.0, 6.0, 9.0}, {"tracking", 50, 0.2, 0.3, 0.5}};
  }
  runs[2].failure_reason = "physics <unstable> & \"diverged\"";
  return runs;
}

// ---- TUM.

TEST(TumTrajectory, LinesParseBackToThePosesAndInvalidRowsAreSkipped) {
  const std::vector<double> t = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5};
  const std::vector<common::PlanarPose> poses = {
      {1.0, 2.0, 0.0}, {1.25, -2.5, common::kPi}, {-3.0, 0.125, -common::kPi / 2},
      {0.5, 0.5, 3.0}, {7.0, 8.0, 1.0},           {0.25, -0.75, 4.0},  // 4.0 rad is not wrapped
  };
  const std::vector<bool> valid = {true, true, true, true, false, true};
  const std::string path = TempPath("traj.tum");
  WriteTumTrajectory(path, t, poses, &valid);

  const std::vector<std::string> lines = Lines(ReadFile(path));
  ASSERT_EQ(lines.size(), 1u + 5u);
  EXPECT_EQ(lines[0].rfind("# ", 0), 0u);
  EXPECT_NE(lines[0].find("t x y z qx qy qz qw"), std::string::npos);

  std::size_t row = 1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!valid[i]) continue;
    ASSERT_LT(row, lines.size());
    std::istringstream in(lines[row++]);
    double tt, x, y, z, qx, qy, qz, qw;
    ASSERT_TRUE(in >> tt >> x >> y >> z >> qx >> qy >> qz >> qw) << lines[row - 1];
    std::string extra;
    EXPECT_FALSE(in >> extra) << "more than 8 columns: " << lines[row - 1];
    EXPECT_NEAR(tt, t[i], 1e-6);
    EXPECT_NEAR(x, poses[i].x, 1e-6);
    EXPECT_NEAR(y, poses[i].y, 1e-6);
    EXPECT_EQ(z, 0.0);
    EXPECT_EQ(qx, 0.0);
    EXPECT_EQ(qy, 0.0);
    EXPECT_NEAR(qz * qz + qw * qw, 1.0, 1e-5);
    EXPECT_GE(qw, 0.0);
    const double yaw = 2.0 * std::atan2(qz, qw);
    EXPECT_NEAR(common::AngleDiff(yaw, poses[i].yaw), 0.0, 1e-5) << "row for t=" << t[i];
  }
  // The skipped pose (7, 8) must not appear anywhere.
  EXPECT_EQ(ReadFile(path).find("7.000000 8.000000"), std::string::npos);
}

TEST(TumTrajectory, WithoutMaskEveryFiniteRowIsWritten) {
  const std::string path = TempPath("all.tum");
  WriteTumTrajectory(path, {0.0, 1.0, 2.0}, {{0, 0, 0}, {kNaN, 0, 0}, {1, 1, 1}});
  EXPECT_EQ(Lines(ReadFile(path)).size(), 1u + 2u);
}

TEST(TumTrajectory, MismatchedLengthsAreRejected) {
  const std::string path = TempPath("bad.tum");
  EXPECT_THROW(WriteTumTrajectory(path, {0.0, 1.0}, {{0, 0, 0}}), std::invalid_argument);
  const std::vector<bool> valid = {true};
  EXPECT_THROW(WriteTumTrajectory(path, {0.0, 1.0}, {{0, 0, 0}, {1, 1, 1}}, &valid), std::invalid_argument);
}

// ---- JSON.

TEST(SummaryJson, ParsesBackWithCriteriaAndNullForNonFinite) {
  ScenarioSummary s = MakeSummary("furniture/two_chairs_swap");
  s.metrics["inf_metric"] = std::numeric_limits<double>::infinity();
  const std::string path = TempPath("summary.json");
  WriteSummaryJson(path, s);

  const std::string text = ReadFile(path);
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(text);  // throws on invalid JSON
  EXPECT_EQ(j.at("scenario"), "furniture/two_chairs_swap");
  EXPECT_EQ(j.at("scenario_file"), s.scenario_file);
  EXPECT_EQ(j.at("seeds"), nlohmann::json::array({0, 1, 2}));
  EXPECT_EQ(j.at("passed"), false);
  EXPECT_DOUBLE_EQ(j.at("wall_s").get<double>(), 12.5);
  EXPECT_EQ(j.at("kind"), "furniture");
  EXPECT_EQ(j.at("revision"), "0123abc");
  EXPECT_EQ(j.at("command"), "testbed run 'a b.yaml' --seed 3");

  const nlohmann::json& m = j.at("metrics");
  ASSERT_TRUE(m.is_object());
  EXPECT_DOUBLE_EQ(m.at("mean_ate_x_m").get<double>(), 0.031);
  EXPECT_TRUE(m.at("yaw_err_deg").is_null());
  EXPECT_TRUE(m.at("inf_metric").is_null());

  const nlohmann::json& c = j.at("criteria");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].at("name"), "mean_ate_x");
  EXPECT_EQ(c[0].at("metric"), "mean_ate_x_m");
  EXPECT_EQ(c[0].at("op"), "<=");
  EXPECT_DOUBLE_EQ(c[0].at("threshold").get<double>(), 0.042);
  EXPECT_DOUBLE_EQ(c[0].at("value").get<double>(), 0.031);
  EXPECT_EQ(c[0].at("passed"), true);
  EXPECT_EQ(c[0].at("reference"), "reference Sec. V-B3: mean ATE x 0.042 m");
  EXPECT_EQ(c[1].at("name"), "yaw <&\" check");
  EXPECT_TRUE(c[1].at("value").is_null());
  EXPECT_EQ(c[1].at("passed"), false);
  EXPECT_EQ(c[2].at("op"), ">=");

  // In memory too, not only after dump(): callers may embed the object in other JSON.
  const nlohmann::json mem = SummaryToJson(s);
  EXPECT_TRUE(mem.at("metrics").at("yaw_err_deg").is_null());
  EXPECT_TRUE(mem.at("criteria")[1].at("value").is_null());
}

TEST(RunJsonl, AppendsOneCompactLinePerRunWithoutTrajectories) {
  const std::string path = TempPath("runs.jsonl");
  const std::vector<RunRecord> runs = MakeRuns();
  for (const RunRecord& r : runs) AppendRunJsonl(path, r);

  const std::vector<std::string> lines = Lines(ReadFile(path));
  ASSERT_EQ(lines.size(), runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const nlohmann::json j = nlohmann::json::parse(lines[k]);
    EXPECT_EQ(j.at("seed"), runs[k].seed);
    EXPECT_EQ(j.at("completed"), runs[k].completed);
    EXPECT_EQ(j.at("failure_reason"), runs[k].failure_reason);
    EXPECT_DOUBLE_EQ(j.at("sim_duration_s").get<double>(), runs[k].sim_duration_s);
    EXPECT_DOUBLE_EQ(j.at("wall_s").get<double>(), runs[k].wall_s);
    EXPECT_DOUBLE_EQ(j.at("metrics").at("mean_ate_x_m").get<double>(), runs[k].metrics.at("mean_ate_x_m"));
    ASSERT_EQ(j.at("timings").size(), 2u);
    EXPECT_EQ(j.at("timings")[0].at("stage"), "render");
    EXPECT_EQ(j.at("timings")[0].at("count"), 50);
    EXPECT_DOUBLE_EQ(j.at("timings")[0].at("p95_ms").get<double>(), 6.0);
    EXPECT_FALSE(j.contains("objects"));
    EXPECT_EQ(lines[k].find("ground_truth"), std::string::npos);
  }
  EXPECT_TRUE(nlohmann::json::parse(lines[1]).at("metrics").at("yaw_err_deg").is_null());
  // Read back as a tool that merges runs would.
  const RunRecord back = RunRecordFromJson(nlohmann::json::parse(lines[2]));
  EXPECT_EQ(back.seed, runs[2].seed);
  EXPECT_FALSE(back.completed);
  EXPECT_EQ(back.failure_reason, runs[2].failure_reason);
  EXPECT_DOUBLE_EQ(back.metrics.at("mean_ate_x_m"), runs[2].metrics.at("mean_ate_x_m"));
  ASSERT_EQ(back.timings.size(), 2u);
  EXPECT_DOUBLE_EQ(back.timings[1].max_ms, 0.5);
  EXPECT_TRUE(std::isnan(RunRecordFromJson(nlohmann::json::parse(lines[1])).metrics.at("yaw_err_deg")));
  EXPECT_THROW(RunRecordFromJson(nlohmann::json::parse("{\"completed\": true}")), std::invalid_argument);
}

// Found by tests/fuzz/run_record_fuzz.cc: a field of the wrong type escaped as nlohmann's type_error, and a seed out
// of int's range wrapped round; both are a malformed record (std::invalid_argument), like a missing seed.
TEST(RunJsonl, MistypedFieldsAreAMalformedRecord) {
  for (const char* line : {R"({"seed": 1, "completed": 1})", R"({"seed": 1, "completed": true, "timings": [1]})",
                           R"({"seed": 1, "completed": true, "timings": [{"stage": 2}]})",
                           R"({"seed": 1, "completed": true, "timings": [{"count": "x"}]})",
                           R"({"seed": 1, "completed": true, "timings": {"a": 1}})",
                           R"({"seed": 1, "completed": true, "metrics": 3})", R"({"seed": 4294967297, "completed": true})"}) {
    EXPECT_THROW(RunRecordFromJson(nlohmann::json::parse(line)), std::invalid_argument) << line;
  }
  EXPECT_EQ(RunRecordFromJson(nlohmann::json::parse(R"({"seed": -3, "completed": false})")).seed, -3);
}

// ---- JUnit.

TEST(JUnit, OneTestcasePerSeedWithItsTimeAndPerCriterionWithEscaping) {
  const ScenarioSummary s = MakeSummary("furniture/<two>&\"chairs\"");
  const std::vector<RunRecord> runs = MakeRuns();
  const std::string path = TempPath("junit.xml");
  WriteJUnit(path, s, runs);

  const std::string text = ReadFile(path);
  const XmlElement root = StrictXmlParser(text).ParseDocument();
  const std::vector<const XmlElement*> suites =
      root.name == "testsuite" ? std::vector<const XmlElement*>{&root} : root.All("testsuite");
  ASSERT_EQ(suites.size(), 1u);
  const XmlElement& suite = *suites[0];
  EXPECT_EQ(suite.attributes.at("name"), "furniture/<two>&\"chairs\"");
  EXPECT_EQ(suite.attributes.at("tests"), "6");     // 3 seeds + 3 criteria
  EXPECT_EQ(suite.attributes.at("failures"), "3");  // 1 aborted seed + 2 failed criteria
  EXPECT_DOUBLE_EQ(std::stod(suite.attributes.at("time")), 12.5);

  const std::vector<const XmlElement*> cases = suite.All("testcase");
  ASSERT_EQ(cases.size(), 6u);
  std::size_t failures = 0;
  for (const XmlElement* c : cases) {
    EXPECT_EQ(c->attributes.at("classname"), s.scenario_name);
    failures += c->All("failure").size();
  }
  EXPECT_EQ(failures, 3u);
  // Seeds first, each with its own wall time (CI dashboards chart them), the aborted one failed.
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(cases[k]->attributes.at("name"), "seed_" + std::to_string(k));
    EXPECT_DOUBLE_EQ(std::stod(cases[k]->attributes.at("time")), 4.0 + k);
    EXPECT_EQ(cases[k]->All("failure").size(), k == 2 ? 1u : 0u);
  }
  const std::vector<const XmlElement*> f_seed = cases[2]->All("failure");
  ASSERT_EQ(f_seed.size(), 1u);
  EXPECT_NE(f_seed[0]->attributes.at("message").find("physics <unstable> & \"diverged\""), std::string::npos);
  EXPECT_NE(f_seed[0]->text.find("physics <unstable> & \"diverged\""), std::string::npos);
  EXPECT_EQ(cases[3]->attributes.at("name"), "mean_ate_x");
  EXPECT_TRUE(cases[3]->All("failure").empty());
  EXPECT_EQ(cases[4]->attributes.at("name"), "yaw <&\" check");
  const std::vector<const XmlElement*> f5 = cases[5]->All("failure");
  ASSERT_EQ(f5.size(), 1u);
  EXPECT_EQ(f5[0]->attributes.at("message"), "0.5 >= 0.95 failed");
  // The properties say what produced the result.
  const std::vector<const XmlElement*> props = suite.All("properties");
  ASSERT_EQ(props.size(), 1u);
  std::map<std::string, std::string> p;
  for (const XmlElement* e : props[0]->All("property")) p[e->attributes.at("name")] = e->attributes.at("value");
  EXPECT_EQ(p.at("kind"), "furniture");
  EXPECT_EQ(p.at("revision"), "0123abc");
  EXPECT_EQ(p.at("command"), "testbed run 'a b.yaml' --seed 3");
  EXPECT_EQ(p.at("seeds"), "0,1,2");
  // Raw special characters must not survive in the file text.
  EXPECT_EQ(text.find("<two>"), std::string::npos);
  EXPECT_EQ(text.find("<unstable>"), std::string::npos);
}

TEST(EscapeXml, EscapesMarkupAndDropsWhatXmlCannotCarry) {
  EXPECT_EQ(EscapeXml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(EscapeXml("x\ny"), "x&#10;y");
  EXPECT_EQ(EscapeXml(std::string("bell\x07")), "bell?");
  EXPECT_EQ(EscapeXml("\xC3\xA9t\xC3\xA9"), "\xC3\xA9t\xC3\xA9");  // valid UTF-8 kept
  EXPECT_EQ(EscapeXml("bad\xFF\xC3"), "bad??");                      // invalid byte, truncated sequence
  EXPECT_EQ(EscapeXml("\xED\xA0\x80"), "???");                        // encoded surrogate
}

}  // namespace
}  // namespace scenarios
