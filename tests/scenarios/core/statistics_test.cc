// Tests of the statistical verdicts (issue 12, item 5): the statistics against textbook values, the metric
// intervals as the catalogue pools seeds, criteria with a confidence, the loader's refusal of a confidence on a metric
// without an interval, and the comparison with a baseline summary.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/core/baseline.h"
#include "scenarios/core/criteria.h"
#include "scenarios/core/metric_catalogue.h"
#include "scenarios/core/metric_intervals.h"
#include "scenarios/core/result_files.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/statistics.h"
#include "scenarios/core/yaml_fields.h"
#include "test_support/scenario_output_files.h"

namespace scenarios {
namespace {

using test_support::TempPath;

// ---- Statistics against known values (reference values from R / closed forms, see each line).

TEST(Statistics, NormalQuantileMatchesTables) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.025), -1.959963984540054, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.9), 1.2815515655446004, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.995), 2.5758293035489004, 1e-12);  // tail branch
  EXPECT_NEAR(NormalQuantile(1e-10), -6.361340902404056, 1e-9);
  EXPECT_NEAR(TwoSidedZ(0.95), 1.959963984540054, 1e-12);
  EXPECT_THROW(NormalQuantile(0.0), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(1.0), std::invalid_argument);
  EXPECT_THROW(TwoSidedZ(1.5), std::invalid_argument);
}

TEST(Statistics, WilsonIntervalTextbookValues) {
  const ConfidenceInterval nine = WilsonInterval(9, 10, 0.95);
  EXPECT_NEAR(nine.low, 0.5958500, 1e-6);
  EXPECT_NEAR(nine.high, 0.9821238, 1e-6);
  const ConfidenceInterval none = WilsonInterval(0, 10, 0.95);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.2775328, 1e-6);
  const ConfidenceInterval all = WilsonInterval(10, 10, 0.95);
  EXPECT_NEAR(all.low, 0.7224672, 1e-6);
  EXPECT_EQ(all.high, 1.0);
  // More seeds, narrower interval; higher confidence, wider.
  const ConfidenceInterval ninety = WilsonInterval(90, 100, 0.95);
  EXPECT_GT(ninety.low, nine.low);
  EXPECT_LT(ninety.high, nine.high);
  const ConfidenceInterval wide = WilsonInterval(9, 10, 0.99);
  EXPECT_LT(wide.low, nine.low);
  EXPECT_THROW(WilsonInterval(11, 10, 0.95), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(0, 0, 0.95), std::invalid_argument);
}

TEST(Statistics, BootstrapCoversTheMeanShrinksWithNAndRepeatsForASeed) {
  std::vector<double> small, large;
  for (int i = 0; i < 10; ++i) small.push_back(i % 3);        // mean 0.9
  for (int i = 0; i < 200; ++i) large.push_back(i % 3);       // mean ~1
  const ConfidenceInterval a = BootstrapMeanInterval(small, 0.95, 2000, 7);
  EXPECT_LT(a.low, 0.9);
  EXPECT_GT(a.high, 0.9);
  const ConfidenceInterval b = BootstrapMeanInterval(large, 0.95, 2000, 7);
  EXPECT_LT(b.low, 199.0 / 200.0);
  EXPECT_GT(b.high, 199.0 / 200.0);
  EXPECT_LT(b.high - b.low, 0.5 * (a.high - a.low));  // ~1/sqrt(20) as wide
  const ConfidenceInterval again = BootstrapMeanInterval(small, 0.95, 2000, 7);
  EXPECT_EQ(a.low, again.low);
  EXPECT_EQ(a.high, again.high);
  // The percentile interval of the mean of n values of sd s is close to mean +- 1.96 s / sqrt(n).
  const double sd = std::sqrt(2.0 / 3.0 * 200.0 / 199.0);
  EXPECT_NEAR(b.high - b.low, 2 * 1.96 * sd / std::sqrt(200.0), 0.03);
  const ConfidenceInterval one = BootstrapMeanInterval({0.4}, 0.95);
  EXPECT_EQ(one.low, 0.4);
  EXPECT_EQ(one.high, 0.4);
  EXPECT_THROW(BootstrapMeanInterval({}, 0.95), std::invalid_argument);
}

TEST(Statistics, FisherExactTwoSidedTextbookValues) {
  EXPECT_NEAR(FisherExactTwoSided(10, 0, 5, 5), 0.0325077, 1e-6);
  EXPECT_NEAR(FisherExactTwoSided(1, 9, 11, 3), 0.0027595, 1e-6);  // R's fisher.test example
  EXPECT_NEAR(FisherExactTwoSided(3, 1, 1, 3), 0.4857143, 1e-6);   // Fisher's tea tasting
  EXPECT_NEAR(FisherExactTwoSided(10, 0, 2, 8), 0.00071446, 1e-7);
  EXPECT_NEAR(FisherExactTwoSided(10, 0, 9, 1), 1.0, 1e-12);
  EXPECT_EQ(FisherExactTwoSided(1, 0, 0, 1), 1.0);  // one seed each: nothing to tell
  EXPECT_EQ(FisherExactTwoSided(3, 0, 4, 0), 1.0);  // an empty column
  EXPECT_THROW(FisherExactTwoSided(-1, 0, 0, 1), std::invalid_argument);
}

TEST(Statistics, IncompleteBetaAndStudentT) {
  EXPECT_NEAR(RegularizedIncompleteBeta(1, 1, 0.3), 0.3, 1e-14);
  EXPECT_NEAR(RegularizedIncompleteBeta(2.5, 1, 0.4), std::pow(0.4, 2.5), 1e-14);
  EXPECT_NEAR(RegularizedIncompleteBeta(2, 2, 0.5), 0.5, 1e-14);
  EXPECT_NEAR(RegularizedIncompleteBeta(2, 3, 0.2), 0.1808, 1e-12);  // 1 - (1-x)^3 (1+3x)
  EXPECT_NEAR(StudentTCdf(1.0, 1.0), 0.75, 1e-12);                   // Cauchy
  EXPECT_NEAR(StudentTCdf(0.0, 7.0), 0.5, 1e-14);
  EXPECT_NEAR(2.0 * (1.0 - StudentTCdf(2.0, 10.0)), 0.0733880, 1e-6);
  EXPECT_NEAR(StudentTCdf(2.228138851986, 10.0), 0.975, 1e-9);
  EXPECT_NEAR(StudentTCdf(-2.228138851986, 10.0), 0.025, 1e-9);
}

TEST(Statistics, WelchTTest) {
  const WelchTest equal_var = WelchTTest(10, 0.0, 1.0, 10, 1.0, 1.0);
  EXPECT_NEAR(equal_var.t, std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(equal_var.df, 18.0, 1e-12);
  EXPECT_NEAR(equal_var.p_value, 0.0382496, 1e-6);
  const WelchTest unequal = WelchTTest(8, 5.0, 1.2, 12, 6.1, 2.0);
  EXPECT_NEAR(unequal.t, 1.5352989, 1e-6);
  EXPECT_NEAR(unequal.df, 17.889925, 1e-5);
  EXPECT_NEAR(unequal.p_value, 0.1422068, 1e-6);
  EXPECT_EQ(WelchTTest(1, 0.0, 0.0, 10, 5.0, 1.0).p_value, 1.0);  // one seed: not testable
  EXPECT_EQ(WelchTTest(5, 2.0, 0.0, 5, 2.0, 0.0).p_value, 1.0);
  EXPECT_EQ(WelchTTest(5, 2.0, 0.0, 5, 3.0, 0.0).p_value, 0.0);   // no noise at all: any difference is real
}

// ---- Intervals of pooled metrics.

MetricCatalogue Catalogue() {
  return {{"success_rate", "1", Pooling::kRate, ""},
          {"coverage", "1", Pooling::kRate, "a fractional rate"},
          {"err_m", "m", Pooling::kMean, ""},
          {"err_max_m", "m", Pooling::kMax, ""},
          {"real_time_factor", "1", Pooling::kMean, "", true}};
}

std::vector<RunRecord> Runs(int n, int successes) {
  std::vector<RunRecord> runs(n);
  for (int i = 0; i < n; ++i) {
    runs[i].seed = i + 1;
    runs[i].completed = true;
    runs[i].metrics = {{"success_rate", i < successes ? 1.0 : 0.0},
                       {"coverage", 0.5 + 0.05 * i},
                       {"err_m", 0.01 * (i + 1)},
                       {"err_max_m", 0.1},
                       {"real_time_factor", 3.0}};
  }
  return runs;
}

std::vector<const RunRecord*> Pointers(const std::vector<RunRecord>& runs) {
  std::vector<const RunRecord*> p;
  for (const auto& r : runs) p.push_back(&r);
  return p;
}

TEST(MetricIntervals, RatesGetWilsonMeansBootstrapAndTheRestNone) {
  std::vector<RunRecord> runs = Runs(10, 10);
  runs[3].completed = false;  // a failed seed counts 0 in a rate, and is left out of a mean
  runs[3].metrics["err_m"] = 100.0;
  runs[5].metrics.erase("success_rate");  // a seed without the value counts 0 too
  const auto samples = CollectMetricSamples(Catalogue(), Pointers(runs));
  const auto intervals = SampleIntervals(samples);
  ASSERT_TRUE(intervals.count("success_rate"));
  const MetricInterval& rate = intervals.at("success_rate");
  EXPECT_EQ(rate.method, "wilson");
  EXPECT_EQ(rate.n, 10);
  EXPECT_EQ(rate.successes, 8);
  EXPECT_DOUBLE_EQ(rate.mean, Catalogue().PoolSeedMetrics(Pointers(runs)).at("success_rate"));
  const ConfidenceInterval w = WilsonInterval(8, 10, 0.95);
  EXPECT_EQ(rate.low, w.low);
  EXPECT_EQ(rate.high, w.high);

  const MetricInterval& mean = intervals.at("err_m");
  EXPECT_EQ(mean.method, "bootstrap");
  EXPECT_EQ(mean.n, 9);
  EXPECT_EQ(mean.successes, -1);
  EXPECT_NEAR(mean.mean, Catalogue().PoolSeedMetrics(Pointers(runs)).at("err_m"), 1e-15);
  EXPECT_LT(mean.low, mean.mean);
  EXPECT_GT(mean.high, mean.mean);
  EXPECT_GT(mean.sd, 0.0);

  const MetricInterval& fractional = intervals.at("coverage");  // a rate whose seeds are not 0/1
  EXPECT_EQ(fractional.method, "bootstrap");
  EXPECT_EQ(fractional.n, 10);

  const MetricInterval& completed = intervals.at("runs_completed");
  EXPECT_EQ(completed.method, "wilson");
  EXPECT_EQ(completed.successes, 9);

  EXPECT_FALSE(intervals.count("err_max_m"));
  EXPECT_FALSE(intervals.count("real_time_factor"));  // wall clock
  // One seed: sd undefined, the interval is the point (bootstrap) or Wilson's.
  const std::vector<RunRecord> one = Runs(1, 1);
  const auto single = SampleIntervals(CollectMetricSamples(Catalogue(), Pointers(one)));
  EXPECT_TRUE(std::isnan(single.at("err_m").sd));
  EXPECT_EQ(single.at("err_m").low, single.at("err_m").high);
}

// ---- Criteria with a confidence.

TEST(CriteriaWithConfidence, TheIntervalNotOnlyTheMeanMustClearTheThreshold) {
  // 9 of 10 seeds: the rate 0.9 clears 0.8, Wilson's low bound 0.596 does not.
  const std::map<std::string, double> metrics = {{"success_rate", 0.9}, {"err_m", 0.02}};
  const IntervalSource intervals = [](const std::string& metric, double confidence) -> std::optional<ConfidenceInterval> {
    if (metric == "success_rate") return WilsonInterval(9, 10, confidence);
    if (metric == "err_m") return ConfidenceInterval{0.015, 0.025};
    return std::nullopt;
  };
  CriterionConfig plain{"success_rate", ">=", 0.8, "ref"};
  CriterionConfig strict = plain;
  strict.confidence = 0.95;
  CriterionConfig upper{"err_m", "<=", 0.03, ""};
  upper.confidence = 0.95;
  CriterionConfig upper_fails{"err_m", "<=", 0.022, ""};
  upper_fails.confidence = 0.9;
  CriterionConfig no_interval{"other", ">=", 0.0, ""};
  no_interval.confidence = 0.95;
  const auto c = EvaluateCriteria({plain, strict, upper, upper_fails, no_interval}, metrics, intervals);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_TRUE(c[0].passed);
  EXPECT_EQ(c[0].name, "success_rate >= 0.8");
  EXPECT_FALSE(c[1].passed);
  EXPECT_EQ(c[1].name, "success_rate >= 0.8 (95% interval)");
  EXPECT_NEAR(c[1].bound, 0.5958500, 1e-6);
  EXPECT_DOUBLE_EQ(c[1].value, 0.9);  // the value stays the pooled one
  EXPECT_EQ(c[1].confidence, 0.95);
  EXPECT_TRUE(c[2].passed);  // "<=" compares the high bound
  EXPECT_EQ(c[2].bound, 0.025);
  EXPECT_FALSE(c[3].passed);
  EXPECT_EQ(c[3].name, "err_m <= 0.022 (90% interval)");
  EXPECT_FALSE(c[4].passed);  // no interval: fails, like a missing value
  EXPECT_TRUE(std::isnan(c[4].bound));
  // Without a source every criterion with a confidence fails; plain ones are as before.
  const auto bare = EvaluateCriteria({plain, strict}, metrics);
  EXPECT_TRUE(bare[0].passed);
  EXPECT_FALSE(bare[1].passed);
}

TEST(CriteriaWithConfidence, JsonAndJUnitShowTheBound) {
  ScenarioSummary s;
  s.scenario_name = "t/confidence";
  CriterionConfig strict{"success_rate", ">=", 0.8, ""};
  strict.confidence = 0.95;
  s.criteria = EvaluateCriteria({strict}, {{"success_rate", 0.9}},
                                [](const std::string&, double c) { return std::optional<ConfidenceInterval>(WilsonInterval(9, 10, c)); });
  s.intervals["success_rate"] = {"wilson", 0.95, 0.59585, 0.98212, 10, 0.9, 0.316, 9};
  const nlohmann::json j = SummaryToJson(s);
  EXPECT_EQ(j.at("criteria")[0].at("confidence"), 0.95);
  EXPECT_NEAR(j.at("criteria")[0].at("bound").get<double>(), 0.59585, 1e-5);
  EXPECT_EQ(j.at("intervals").at("success_rate").at("successes"), 9);
  EXPECT_EQ(j.at("intervals").at("success_rate").at("method"), "wilson");
  EXPECT_TRUE(j.at("flaky").is_null());
  EXPECT_FALSE(j.contains("baseline"));
  const std::string path = TempPath("confidence_junit.xml");
  WriteJUnit(path, s, {});
  const std::string xml = test_support::ReadFile(path);
  EXPECT_NE(xml.find("0.59585 (95% interval low) &gt;= 0.8 failed"), std::string::npos) << xml;
}

// ---- The loader: `confidence` in the criteria list.

std::vector<CriterionConfig> Load(const std::string& yaml) {
  yaml_detail::Fields f("s.yaml", "", YAML::Load(yaml), {"criteria"});
  auto criteria = yaml_detail::ReadCriteria(f, "criteria");
  CheckCriteriaMetrics("s.yaml", "criteria", criteria, Catalogue());
  return criteria;
}

void ExpectRefused(const std::string& yaml, const std::string& field, const std::string& what) {
  try {
    Load(yaml);
    ADD_FAILURE() << "accepted " << yaml;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(CriteriaWithConfidence, LoaderReadsItAndRefusesMetricsWithoutAnInterval) {
  const auto c = Load(
      "criteria:\n"
      "  - {metric: success_rate, op: \">=\", threshold: 0.8, confidence: 0.95}\n"
      "  - {metric: err_m, op: \"<=\", threshold: 0.1, confidence: 0.9}\n"
      "  - {metric: err_max_m, op: \"<=\", threshold: 0.5}\n");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].confidence, 0.95);
  EXPECT_EQ(c[1].confidence, 0.9);
  EXPECT_EQ(c[2].confidence, 0.0);
  ExpectRefused("criteria:\n  - {metric: success_rate, op: \">=\", threshold: 0.8}\n"
                "  - {metric: err_max_m, op: \"<=\", threshold: 0.5, confidence: 0.95}\n",
                "criteria[1].confidence", "pooled as max over seeds");
  ExpectRefused("criteria:\n  - {metric: real_time_factor, op: \">=\", threshold: 1, confidence: 0.95}\n",
                "criteria[0].confidence", "wall clock");
  ExpectRefused("criteria:\n  - {metric: runs_completed, op: \">=\", threshold: 1, confidence: 0.95}\n",
                "criteria[0].confidence", "pooled from every seed's records");
  ExpectRefused("criteria:\n  - {metric: success_rate, op: \">=\", threshold: 0.8, confidence: 95}\n",
                "criteria[0].confidence", "(0.5, 1)");
  ExpectRefused("criteria:\n  - {metric: success_rate, op: \">=\", threshold: 0.8, confidence: 0.5}\n",
                "criteria[0].confidence", "(0.5, 1)");
  ExpectRefused("criteria:\n  - {metric: success_rate, op: \">=\", threshold: 0.8, confidence: high}\n",
                "criteria[0].confidence", "a number");
}

// ---- Comparison with a baseline.

// A summary of `successes` of `n` seeds on success_rate (criterion >= 0.1) and an error mean of `err` per seed
// (no criterion), written to a file and read back as a baseline the way --baseline reads it.
ScenarioSummary Summary(int n, int successes, double err_shift) {
  std::vector<RunRecord> runs = Runs(n, successes);
  for (auto& r : runs) r.metrics["err_m"] += err_shift;
  ScenarioSummary s;
  s.kind = "fake";
  s.scenario_name = "fake/baseline";
  s.metrics = Catalogue().PoolSeedMetrics(Pointers(runs));
  s.metrics["runs_completed"] = 1.0;  // what the runner adds
  s.intervals = SampleIntervals(CollectMetricSamples(Catalogue(), Pointers(runs)));
  s.criteria = EvaluateCriteria({{"success_rate", ">=", 0.1, ""}, RunsCompletedCriterion()}, s.metrics);
  return s;
}

BaselineSummary AsBaseline(const ScenarioSummary& s, const std::string& name) {
  const std::string path = TempPath(name);
  WriteSummaryJson(path, s);
  return ReadBaselineSummary(path);
}

TEST(Baseline, ARegressionIsDetectedAndSeedNoiseIsNot) {
  const BaselineSummary before = AsBaseline(Summary(10, 10, 0.0), "baseline_10_of_10.json");
  EXPECT_EQ(before.scenario, "fake/baseline");
  ASSERT_TRUE(before.intervals.count("success_rate"));
  EXPECT_EQ(before.intervals.at("success_rate").successes, 10);

  ScenarioSummary worse = Summary(10, 2, 0.0);
  const BaselineComparison bad = CompareWithBaseline(before, worse);
  const BaselineVerdict& rate = bad.metrics.at("success_rate");
  EXPECT_EQ(rate.verdict, "worse");
  EXPECT_NEAR(rate.p_value, 0.00071446, 1e-7);  // Fisher [[10, 0], [2, 8]]
  EXPECT_DOUBLE_EQ(rate.baseline_value, 1.0);
  EXPECT_DOUBLE_EQ(rate.value, 0.2);
  EXPECT_EQ(bad.metrics.at("err_m").verdict, "unchanged");
  EXPECT_EQ(bad.metrics.at("runs_completed").verdict, "unchanged");
  EXPECT_EQ(bad.Regressions(), (std::vector<std::string>{"success_rate"}));

  const BaselineComparison noise = CompareWithBaseline(before, Summary(10, 9, 0.0));
  EXPECT_EQ(noise.metrics.at("success_rate").verdict, "unchanged");
  EXPECT_NEAR(noise.metrics.at("success_rate").p_value, 1.0, 1e-12);
  EXPECT_TRUE(noise.Regressions().empty());

  // An improvement is "better"; a significant change of a metric no criterion orders is "changed".
  const BaselineSummary low = AsBaseline(Summary(10, 2, 0.0), "baseline_2_of_10.json");
  const BaselineComparison up = CompareWithBaseline(low, Summary(10, 10, 0.05));
  EXPECT_EQ(up.metrics.at("success_rate").verdict, "better");
  EXPECT_EQ(up.metrics.at("err_m").verdict, "changed");  // every seed 0.05 m more: Welch p < 0.05
  EXPECT_LT(up.metrics.at("err_m").p_value, 0.05);
  EXPECT_FALSE(up.metrics.count("err_max_m"));  // no interval, no comparison

  // One seed on each side: nothing can be told.
  const BaselineComparison one = CompareWithBaseline(AsBaseline(Summary(1, 1, 0.0), "baseline_1.json"), Summary(1, 0, 1.0));
  EXPECT_EQ(one.metrics.at("success_rate").verdict, "unchanged");
  EXPECT_EQ(one.metrics.at("success_rate").p_value, 1.0);
  EXPECT_EQ(one.metrics.at("err_m").p_value, 1.0);
}

TEST(Baseline, JUnitFailsOnARegressionAndSummaryJsonCarriesTheVerdicts) {
  ScenarioSummary s = Summary(10, 2, 0.0);
  s.baseline = CompareWithBaseline(AsBaseline(Summary(10, 10, 0.0), "baseline_junit.json"), s);
  const nlohmann::json j = SummaryToJson(s);
  EXPECT_EQ(j.at("baseline").at("metrics").at("success_rate").at("verdict"), "worse");
  EXPECT_EQ(j.at("baseline").at("regressions"), nlohmann::json::array({"success_rate"}));
  const std::string path = TempPath("baseline_junit.xml");
  WriteJUnit(path, s, {});
  const test_support::XmlElement root = test_support::StrictXmlParser(test_support::ReadFile(path)).ParseDocument();
  EXPECT_EQ(root.attributes.at("failures"), "1");  // both criteria hold; the regression fails
  int regression_cases = 0;
  for (const auto* c : root.All("testcase")) {
    if (c->attributes.at("name") != "regression: success_rate") continue;
    ++regression_cases;
    ASSERT_EQ(c->All("failure").size(), 1u);
    EXPECT_EQ(c->All("failure")[0]->attributes.at("type"), "Regression");
  }
  EXPECT_EQ(regression_cases, 1);
}

TEST(Baseline, BadFilesNameTheFileAndTheField) {
  auto expect = [](const std::string& name, const std::string& text, const std::string& field) {
    const std::string path = TempPath(name);
    if (!text.empty()) std::ofstream(path) << text;
    try {
      ReadBaselineSummary(path);
      ADD_FAILURE() << name;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  expect("baseline_missing.json", "", "file");
  expect("baseline_not_json.json", "{\"kind\": ", "file");
  expect("baseline_array.json", "[1, 2]", "file");
  expect("baseline_no_kind.json", "{\"scenario\": \"a\", \"intervals\": {}}", "kind");
  expect("baseline_no_intervals.json", "{\"kind\": \"fake\", \"scenario\": \"a\"}", "intervals");
  expect("baseline_bad_method.json",
         "{\"kind\": \"fake\", \"scenario\": \"a\", \"intervals\": {\"x\": {\"method\": \"t\"}}}",
         "intervals.x.method");
  expect("baseline_bad_n.json",
         "{\"kind\": \"fake\", \"scenario\": \"a\", \"intervals\": {\"x\": {\"method\": \"wilson\", \"confidence\": "
         "0.95, \"low\": 0, \"high\": 1, \"n\": -2, \"mean\": 1, \"sd\": null, \"successes\": 1}}}",
         "intervals.x.n");
  // 2^32 + 3 seeds read back as 3 through an int before the range check.
  expect("baseline_huge_n.json",
         "{\"kind\": \"fake\", \"scenario\": \"a\", \"intervals\": {\"x\": {\"method\": \"wilson\", \"confidence\": "
         "0.95, \"low\": 0, \"high\": 1, \"n\": 4294967299, \"mean\": 1, \"sd\": null, \"successes\": 1}}}",
         "intervals.x.n");
  const BaselineSummary b = AsBaseline(Summary(3, 3, 0.0), "baseline_other.json");
  EXPECT_NO_THROW(CheckBaselineIsOf(b, "fake", "fake/baseline"));
  try {
    CheckBaselineIsOf(b, "fake", "fake/other");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "scenario");
    EXPECT_EQ(e.file(), b.file);
  }
  EXPECT_THROW(CheckBaselineIsOf(b, "furniture", "fake/baseline"), ScenarioError);
}

}  // namespace
}  // namespace scenarios
