// Tests of the scenario core on a fake system (no simulator): seed selection, the seed loop with a failing seed,
// staging and what lands in the output folder, pooling by the catalogue and by the system, criteria, and the kind
// registry's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <typeinfo>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/baseline.h"
#include "scenarios/core/criteria.h"
#include "scenarios/core/metric_catalogue.h"
#include "scenarios/core/output_dir.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/scenario_runner.h"
#include "scenarios/core/seed_files.h"
#include "scenarios/core/shards.h"
#include "scenarios/core/statistics.h"
#include "scenarios/core/system_registry.h"
#include "test_support/scenario_output_files.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;
using test_support::Lines;
using test_support::ReadFile;

fs::path Scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("scenario_core_test_" + name);
  fs::remove_all(p);
  fs::remove_all(p.string() + ".partial");
  return p;
}

// A system whose seed k scores k / 10 and takes the pooled metric from its results; seed `throw_on` throws and
// seed `fail_on` reports a failure.
class FakeSeed : public SeedResult {
 public:
  double payload = 0;
};

class FakeScenario : public Scenario {
 public:
  FakeScenario() {
    info_.kind = "fake";
    info_.file = "fake.yaml";
    info_.name = "fake/scenario";
    info_.seeds = 5;
    info_.ci_seeds = 2;
    info_.criteria = {{"score_mean", ">=", 0.1, "unit"}, {"payload_sum", "<=", 100, ""}};
    catalogue_ = {{"score_mean", "1", Pooling::kMean, "k / 10"},
                  {"score_max", "1", Pooling::kMax, ""},
                  {"success_rate", "1", Pooling::kRate, ""},
                  {"odd_score", "1", Pooling::kMean, "only odd seeds have it"},
                  {"payload_sum", "count", Pooling::kPooled, "sum of the seeds' payloads"},
                  {"step_ms", "ms", Pooling::kMean, "a timing (the fake's is a function of the seed)", true}};
  }
  const ScenarioInfo& info() const override { return info_; }
  const MetricCatalogue& metrics() const override { return catalogue_; }
  void Prepare(const RunContext&) override { prepared = true; }
  std::unique_ptr<SeedResult> RunSeed(const SeedContext& seed) override {
    ran.push_back(seed.seed);
    frames_every.push_back(seed.save_frames_every);
    if (seed.seed == throw_on) throw std::out_of_range("map::at");
    if (seed.seed == throw_int_on) throw 42;  // not a std::exception
    auto r = std::make_unique<FakeSeed>();
    r->record.completed = seed.seed != fail_on;
    if (!r->record.completed) r->record.failure_reason = "physics instability";
    const bool success = success_on_odd_only ? seed.seed % 2 == 1 : seed.seed > success_from;
    r->record.metrics = {
        {"score_mean", seed.seed / 10.0}, {"score_max", seed.seed / 10.0}, {"success_rate", success ? 1.0 : 0.0},
        {"step_ms", 2.0 * seed.seed}};
    if (seed.seed % 2 == 1) r->record.metrics["odd_score"] = 1.0;
    r->payload = seed.seed;
    // What a system writes per seed lands in the staging folder first.
    std::ofstream(seed.staging / ("seed" + std::to_string(seed.seed) + ".txt")) << seed.seed;
    // And a relative link to it in a subfolder, as the dataset cell's YOLO images point into its BOP folder.
    fs::create_directories(seed.staging / "links");
    fs::create_symlink("../seed" + std::to_string(seed.seed) + ".txt",
                       seed.staging / "links" / ("seed" + std::to_string(seed.seed) + ".txt"));
    return r;
  }
  std::map<std::string, double> PoolSeeds(const std::vector<const SeedResult*>& completed) const override {
    double sum = 0;
    for (const SeedResult* s : completed) sum += static_cast<const FakeSeed*>(s)->payload;
    pooled_seeds = completed.size();
    // A per-case metric as the dataset cell names them, "<case>.<metric>": a timing, whatever its prefix.
    return {{"payload_sum", sum}, {"case_a.step_ms", 3.0}};
  }
  void WriteReport(const ScenarioSummary& summary, const std::vector<const SeedResult*>& seeds,
                   const OutputDir& out) const override {
    reported_seeds = seeds.size();
    out.WriteFile("report.html", "<p>" + summary.scenario_name + "</p>");
  }

  nlohmann::json SaveSeed(const SeedResult& r) const override {
    return {{"payload", dynamic_cast<const FakeSeed&>(r).payload}};
  }
  std::unique_ptr<SeedResult> LoadSeed(const nlohmann::json& j) const override {
    auto r = std::make_unique<FakeSeed>();
    r->payload = j.at("payload").get<double>();
    return r;
  }

  ScenarioInfo& mutable_info() { return info_; }

  bool prepared = false;
  int throw_on = -1, fail_on = -1, throw_int_on = -1;
  bool success_on_odd_only = false;  // else seeds above success_from succeed
  int success_from = 0;
  std::vector<int> ran, frames_every;
  mutable size_t pooled_seeds = 0, reported_seeds = 0;

 private:
  ScenarioInfo info_;
  MetricCatalogue catalogue_;
};

TEST(SelectSeeds, DefaultCiCountAndSpecs) {
  FakeScenario s;
  EXPECT_EQ(SelectSeeds(s.info(), false, 0, ""), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(SelectSeeds(s.info(), true, 0, ""), (std::vector<int>{1, 2}));
  EXPECT_EQ(SelectSeeds(s.info(), true, 3, ""), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(SelectSeeds(s.info(), false, 0, "7"), (std::vector<int>{7}));
  EXPECT_EQ(SelectSeeds(s.info(), false, 0, "3-5"), (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(SelectSeeds(s.info(), false, 0, "9,2-3,2"), (std::vector<int>{9, 2, 3}));  // order kept, no repeats
  for (const char* bad : {"0", "x", "3-", "-2", "5-3", "1,,2", "2.5"}) {
    try {
      SelectSeeds(s.info(), false, 0, bad);
      ADD_FAILURE() << "accepted --seed " << bad;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.field(), "--seed") << bad;
      EXPECT_EQ(e.file(), "fake.yaml");
    }
  }
}

TEST(SelectSeeds, ASeedBeyondTheScenariosCasesIsBadInput) {
  ScenarioInfo info;
  info.file = "cases.yaml";
  info.seeds = info.ci_seeds = info.max_seed = 4;
  info.seed_noun = "case";
  EXPECT_EQ(SelectSeeds(info, false, 0, "4").size(), 1u);
  try {
    SelectSeeds(info, false, 0, "2-5");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("case 5 does not exist"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SelectSeeds(info, false, 6, ""), ScenarioError);
}

TEST(Criteria, OneNameFormatNanFailsAndUnknownMetricsAreNamed) {
  EXPECT_EQ(CriterionName({"ate_mean_x_m", "<=", 0.3, ""}), "ate_mean_x_m <= 0.3");
  EXPECT_EQ(CriterionName({"frames", ">=", 1500, ""}), "frames >= 1500");
  EXPECT_EQ(CriterionName({"x", "<=", 0.0421, ""}), "x <= 0.0421");
  const auto c = EvaluateCriteria({{"a", "<=", 1, "r"}, {"b", ">=", 1, ""}, {"missing", "<=", 1, ""}},
                                  {{"a", 1.0}, {"b", std::numeric_limits<double>::quiet_NaN()}});
  ASSERT_EQ(c.size(), 3u);
  EXPECT_TRUE(c[0].passed);  // bounds are inclusive
  EXPECT_EQ(c[0].reference, "r");
  EXPECT_FALSE(c[1].passed);
  EXPECT_FALSE(c[2].passed);
  const MetricCatalogue cat = {{"a", "1", Pooling::kMean, ""}, {"timing_*_ms", "ms", Pooling::kMean, ""}};
  EXPECT_NO_THROW(CheckCriteriaMetrics("f.yaml", "criteria", {{"timing_render_ms", "<=", 1, ""}}, cat));
  EXPECT_NO_THROW(CheckCriteriaMetrics("f.yaml", "criteria", {{"runs_completed", ">=", 1, ""}}, cat));
  try {
    CheckCriteriaMetrics("f.yaml", "cases[1].criteria", {{"a", "<=", 1, ""}, {"aa", "<=", 1, ""}}, cat);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "cases[1].criteria[1].metric");
    EXPECT_NE(std::string(e.what()).find("unknown metric 'aa' (known: runs_completed, a, timing_*_ms)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(MetricCatalogue({{"a", "1", Pooling::kMean, ""}, {"a", "1", Pooling::kMax, ""}}), std::logic_error);
}

TEST(RunScenario, SeedsRunInOrderAFailingSeedFailsAloneAndOutputsAreComplete) {
  FakeScenario s;
  s.throw_on = 2;
  const fs::path out = Scratch("full");
  fs::create_directories(out.string() + ".partial");  // a stale staging folder from a crashed run
  std::ofstream(out.string() + ".partial/stale.txt") << "x";
  RunOptions options;
  options.seeds = {1, 2, 3};
  options.save_frames_every = 5;
  options.command = "testbed run fake.yaml";
  const ScenarioSummary summary = RunScenario(s, options, out);

  EXPECT_EQ(s.ran, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(s.frames_every, (std::vector<int>{5, 0, 0}));  // frames of the first seed only
  EXPECT_EQ(s.pooled_seeds, 2u);                          // pooling sees the completed seeds
  EXPECT_EQ(s.reported_seeds, 3u);                        // the report every seed
  EXPECT_NEAR(summary.metrics.at("score_mean"), 0.2, 1e-12);
  EXPECT_NEAR(summary.metrics.at("score_max"), 0.3, 1e-12);
  EXPECT_NEAR(summary.metrics.at("success_rate"), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(summary.metrics.at("payload_sum"), 4.0, 1e-12);
  EXPECT_NEAR(summary.metrics.at("runs_completed"), 2.0 / 3.0, 1e-12);
  ASSERT_EQ(summary.criteria.size(), 3u);
  EXPECT_EQ(summary.criteria[2].metric, "runs_completed");
  EXPECT_FALSE(summary.criteria[2].passed);
  EXPECT_FALSE(summary.passed);
  EXPECT_EQ(summary.kind, "fake");
  EXPECT_EQ(summary.seeds, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(summary.command, "testbed run fake.yaml");
  EXPECT_EQ(summary.revision, BuildRevision());
  EXPECT_FALSE(summary.revision.empty());

  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  for (const char* f : {"runs.jsonl", "summary.json", "junit.xml", "report.html", "seed1.txt", "seed3.txt"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const auto lines = Lines(ReadFile((out / "runs.jsonl").string()));
  ASSERT_EQ(lines.size(), 3u);
  const auto second = nlohmann::json::parse(lines[1]);
  EXPECT_EQ(second.at("seed"), 2);
  EXPECT_EQ(second.at("completed"), false);
  EXPECT_EQ(second.at("failure_reason"), "map::at");
  const auto j = nlohmann::json::parse(ReadFile((out / "summary.json").string()));
  EXPECT_EQ(j.at("passed"), false);
  EXPECT_DOUBLE_EQ(j.at("metrics").at("payload_sum").get<double>(), 4.0);
}

TEST(RunScenario, ASeedThrowingSomethingThatIsNoStdExceptionFailsAlone) {
  FakeScenario s;
  s.throw_int_on = 2;
  RunOptions options;
  options.seeds = {1, 2, 3};
  const fs::path out = Scratch("int");
  const ScenarioSummary summary = RunScenario(s, options, out);
  EXPECT_EQ(s.ran, (std::vector<int>{1, 2, 3}));  // the seed after it still ran
  EXPECT_NEAR(summary.metrics.at("runs_completed"), 2.0 / 3.0, 1e-12);
  const auto second = nlohmann::json::parse(Lines(ReadFile((out / "runs.jsonl").string()))[1]);
  EXPECT_EQ(second.at("completed"), false);
  EXPECT_EQ(second.at("failure_reason"), "an exception that is not a std::exception");
}

TEST(RunScenario, ASubsetOfSeedsGivesTheSameSeedNumbersAsTheFullRun) {
  FakeScenario full, one;
  const fs::path all_dir = Scratch("all"), one_dir = Scratch("one");
  RunOptions options;
  options.seeds = {1, 2, 3, 4};
  RunScenario(full, options, all_dir);
  options.seeds = {3};
  const ScenarioSummary s = RunScenario(one, options, one_dir);
  EXPECT_EQ(one.ran, (std::vector<int>{3}));
  EXPECT_NEAR(s.metrics.at("score_mean"), 0.3, 1e-12);
  const auto three = nlohmann::json::parse(Lines(ReadFile((all_dir / "runs.jsonl").string()))[2]);
  const auto alone = nlohmann::json::parse(Lines(ReadFile((one_dir / "runs.jsonl").string()))[0]);
  EXPECT_EQ(three.at("seed"), 3);
  EXPECT_EQ(three.at("metrics"), alone.at("metrics"));
}

TEST(RunScenario, RatesAndMeansGetIntervalsInSummaryJson) {
  FakeScenario s;
  s.success_from = 1;  // seed 1 fails its success
  const fs::path out = Scratch("intervals");
  RunOptions options;
  options.seeds = {1, 2, 3};
  const ScenarioSummary summary = RunScenario(s, options, out);
  EXPECT_FALSE(summary.flaky.has_value());  // 3 seeds: not checked
  const auto j = nlohmann::json::parse(ReadFile((out / "summary.json").string()));
  const auto& rate = j.at("intervals").at("success_rate");
  EXPECT_EQ(rate.at("method"), "wilson");
  EXPECT_EQ(rate.at("n"), 3);
  EXPECT_EQ(rate.at("successes"), 2);
  EXPECT_NEAR(rate.at("mean").get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(rate.at("low").get<double>(), WilsonInterval(2, 3, 0.95).low, 1e-12);
  const auto& mean = j.at("intervals").at("score_mean");
  EXPECT_EQ(mean.at("method"), "bootstrap");
  EXPECT_NEAR(mean.at("mean").get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(mean.at("sd").get<double>(), 0.1, 1e-12);
  EXPECT_LE(mean.at("low").get<double>(), 0.2);
  EXPECT_GE(mean.at("high").get<double>(), 0.2);
  EXPECT_EQ(j.at("intervals").at("runs_completed").at("successes"), 3);
  EXPECT_FALSE(j.at("intervals").contains("score_max"));
  EXPECT_FALSE(j.at("intervals").contains("payload_sum"));
  EXPECT_TRUE(j.at("flaky").is_null());
  EXPECT_FALSE(j.contains("baseline"));
  // Wall-clock metrics have their own section, so that "metrics" is the same bytes for the same command.
  EXPECT_FALSE(j.at("metrics").contains("step_ms"));
  EXPECT_TRUE(j.at("timings").contains("step_ms"));
  EXPECT_FALSE(j.at("metrics").contains("case_a.step_ms"));
  EXPECT_TRUE(j.at("timings").contains("case_a.step_ms"));
  EXPECT_TRUE(j.at("metrics").contains("score_mean"));
  EXPECT_FALSE(j.at("timings").contains("score_mean"));
  for (const char* key : {"kind", "scenario", "scenario_file", "seeds", "metrics", "criteria", "passed", "wall_s",
                          "revision", "command"}) {
    EXPECT_TRUE(j.contains(key)) << key;  // every key of before
  }
}

TEST(RunScenario, ACriterionThatHoldsOnOneHalfOfTheSeedsOnlyIsFlaky) {
  FakeScenario s;
  s.success_on_odd_only = true;  // rate 0.5 over 1..4: odd half 1, even half 0
  s.mutable_info().criteria = {{"success_rate", ">=", 0.5, ""}, {"score_mean", ">=", 0.1, ""}};
  RunOptions options;
  options.seeds = {1, 2, 3, 4};
  const fs::path flaky_dir = Scratch("flaky");
  const ScenarioSummary flaky = RunScenario(s, options, flaky_dir);
  EXPECT_TRUE(flaky.passed);
  ASSERT_TRUE(flaky.flaky.has_value());
  EXPECT_TRUE(*flaky.flaky);
  EXPECT_EQ(flaky.flaky_criteria, (std::vector<std::string>{"success_rate >= 0.5"}));
  const auto j = nlohmann::json::parse(ReadFile((flaky_dir / "summary.json").string()));
  EXPECT_EQ(j.at("flaky"), true);
  EXPECT_EQ(j.at("flaky_criteria"), nlohmann::json::array({"success_rate >= 0.5"}));

  FakeScenario steady;
  // odd_score holds on the odd half and is missing from the even one: no verdict there, not a flip.
  steady.mutable_info().criteria = {{"success_rate", ">=", 0.5, ""}, {"odd_score", ">=", 0.5, ""}};
  const ScenarioSummary ok = RunScenario(steady, options, Scratch("steady"));
  ASSERT_TRUE(ok.flaky.has_value());
  EXPECT_FALSE(*ok.flaky);
  EXPECT_TRUE(ok.flaky_criteria.empty());
  // Only even seeds: the odd half is empty, nothing to compare.
  options.seeds = {2, 4, 6, 8};
  EXPECT_FALSE(RunScenario(steady, options, Scratch("even_only")).flaky.has_value());
}

TEST(RunScenario, ARunAgainstItsOwnSummaryIsUnchangedAndARegressionFailsJUnit) {
  RunOptions options;
  for (int k = 1; k <= 10; ++k) options.seeds.push_back(k);
  FakeScenario first;
  first.mutable_info().criteria = {{"success_rate", ">=", 0.1, ""}};
  const fs::path base_dir = Scratch("baseline_first");
  RunScenario(first, options, base_dir);
  const BaselineSummary baseline = ReadBaselineSummary((base_dir / "summary.json").string());
  EXPECT_NO_THROW(CheckBaselineIsOf(baseline, "fake", "fake/scenario"));

  FakeScenario again;
  again.mutable_info().criteria = first.info().criteria;
  options.baseline = &baseline;
  const fs::path again_dir = Scratch("baseline_again");
  const ScenarioSummary same = RunScenario(again, options, again_dir);
  ASSERT_TRUE(same.baseline.has_value());
  EXPECT_FALSE(same.baseline->metrics.empty());
  for (const auto& [name, v] : same.baseline->metrics) {
    EXPECT_EQ(v.verdict, "unchanged") << name;
    EXPECT_EQ(v.p_value, 1.0) << name;
  }
  const auto j = nlohmann::json::parse(ReadFile((again_dir / "summary.json").string()));
  EXPECT_EQ(j.at("baseline").at("file"), (base_dir / "summary.json").string());
  EXPECT_EQ(j.at("baseline").at("metrics").at("success_rate").at("verdict"), "unchanged");

  FakeScenario worse;
  worse.mutable_info().criteria = first.info().criteria;
  worse.success_from = 8;  // 2 of 10
  const fs::path worse_dir = Scratch("baseline_worse");
  const ScenarioSummary regressed = RunScenario(worse, options, worse_dir);
  EXPECT_TRUE(regressed.passed);  // the criterion still holds (0.2 >= 0.1): the regression alone fails it
  EXPECT_EQ(regressed.baseline->Regressions(), (std::vector<std::string>{"success_rate"}));
  const std::string junit = ReadFile((worse_dir / "junit.xml").string());
  EXPECT_NE(junit.find("name=\"regression: success_rate\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("failures=\"1\""), std::string::npos) << junit;
}

TEST(OutputDir, NothingUnderTheFinalNameUntilCommit) {
  const fs::path out = Scratch("staged");
  fs::create_directories(out);
  std::ofstream(out / "old.txt") << "previous result";
  OutputDir dir(out);
  dir.WriteFile("a/b.txt", "new");
  EXPECT_TRUE(fs::exists(out / "old.txt"));
  EXPECT_FALSE(fs::exists(out / "a"));
  dir.Commit();
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_EQ(ReadFile((out / "a/b.txt").string()), "new");
  EXPECT_THROW(dir.Commit(), std::logic_error);
}

class FakeSystem : public ScenarioSystem {
 public:
  std::string kind() const override { return "fake"; }
  std::string description() const override { return "a fake"; }
  std::unique_ptr<Scenario> Load(const std::string&) const override { return std::make_unique<FakeScenario>(); }
  MetricCatalogue Metrics() const override { return {}; }
};

// The fake's file: shards hash the scenario file they ran.
std::string FakeFile(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("scenario_core_test_" + name + ".yaml");
  std::ofstream(p) << "kind: fake\n";
  return p.string();
}

// summary.json without what depends on the clock or the command.
nlohmann::json Comparable(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(ReadFile((dir / "summary.json").string()));
  j.erase("wall_s");
  j.erase("command");
  return j;
}

TEST(Shards, TwoShardsMergedSummariseAsTheUnsplitRun) {
  const std::string file = FakeFile("merge");
  FakeScenario whole;
  whole.mutable_info().file = file;
  whole.fail_on = 2;
  whole.throw_on = 3;  // a plain SeedResult: saved by the core alone
  RunOptions options;
  options.seeds = {1, 2, 3, 4, 5};
  const fs::path unsplit = Scratch("unsplit");
  RunScenario(whole, options, unsplit);
  EXPECT_TRUE(fs::exists(unsplit / "seeds" / "4.json"));

  std::vector<fs::path> dirs;
  for (int k = 0; k < 2; ++k) {
    FakeScenario part;
    part.mutable_info().file = file;
    part.fail_on = 2;
    part.throw_on = 3;
    dirs.push_back(Scratch("shard" + std::to_string(k)));
    RunShard(part, MakeManifest(part, options.seeds, k, 2, false, 0, "osmesa"), dirs.back());
    EXPECT_EQ(part.ran, k == 0 ? (std::vector<int>{1, 3, 5}) : (std::vector<int>{2, 4}));
    EXPECT_TRUE(ReadManifest(dirs.back()).done);
  }
  FakeScenario merger;
  merger.mutable_info().file = file;
  const fs::path merged = Scratch("merged");
  OutputDir out(merged);
  MergeShards(merger, dirs, CheckShards(dirs), SummaryOptions{}, out);
  out.Commit();
  EXPECT_TRUE(merger.ran.empty());  // loaded, not run
  EXPECT_EQ(Comparable(merged), Comparable(unsplit));
  EXPECT_EQ(Comparable(merged)["metrics"]["payload_sum"], 1 + 4 + 5);  // the system's pooling saw loaded payloads
  EXPECT_EQ(Lines(ReadFile((merged / "runs.jsonl").string())).size(), 5u);
  EXPECT_TRUE(fs::exists(merged / "seed4.txt"));  // a seed's own file, carried over from its shard
  // Its link stays a link with the same relative target (not a copy, not the target's path).
  ASSERT_TRUE(fs::is_symlink(fs::symlink_status(merged / "links" / "seed4.txt")));
  EXPECT_EQ(fs::read_symlink(merged / "links" / "seed4.txt"), fs::path("../seed4.txt"));
  EXPECT_EQ(ReadFile((merged / "links" / "seed4.txt").string()), "4");
  // The junit files agree but for times.
  const auto untimed = [](std::string x) {
    for (size_t p; (p = x.find("time=\"")) != std::string::npos;) x.erase(p, x.find('"', p + 6) + 1 - p);
    return x;
  };
  EXPECT_EQ(untimed(ReadFile((merged / "junit.xml").string())), untimed(ReadFile((unsplit / "junit.xml").string())));
}

TEST(Shards, ARerunSkipsFinishedSeedsAndKeepsRunsJsonlFreeOfDuplicates) {
  const std::string file = FakeFile("resume");
  const fs::path dir = Scratch("resume");
  FakeScenario first;
  first.mutable_info().file = file;
  const ShardManifest m = MakeManifest(first, {1, 2, 3, 4}, 0, 1, false, 0, "osmesa");
  RunShard(first, m, dir);
  EXPECT_EQ(first.ran, (std::vector<int>{1, 2, 3, 4}));
  // A kill after seed 2: its later seeds' files gone, the manifest not done.
  fs::remove(SeedFilePath(dir, 3));
  fs::remove(SeedFilePath(dir, 4));
  ShardManifest killed = m;
  killed.done = false;
  std::ofstream(dir / "manifest.json") << ManifestToJson(killed).dump();
  FakeScenario again;
  again.mutable_info().file = file;
  RunShard(again, m, dir);
  EXPECT_EQ(again.ran, (std::vector<int>{3, 4}));
  FakeScenario third;
  third.mutable_info().file = file;
  RunShard(third, m, dir);
  EXPECT_TRUE(third.ran.empty());
  const std::vector<std::string> lines = Lines(ReadFile((dir / "runs.jsonl").string()));
  ASSERT_EQ(lines.size(), 4u);
  for (int s = 1; s <= 4; ++s) EXPECT_EQ(nlohmann::json::parse(lines[s - 1])["seed"], s);
}

TEST(Shards, AMismatchingManifestAMissingShardAndADuplicateAreBadInputNamed) {
  const std::string file = FakeFile("bad");
  FakeScenario s;
  s.mutable_info().file = file;
  const fs::path d0 = Scratch("bad0"), d1 = Scratch("bad1");
  RunShard(s, MakeManifest(s, {1, 2, 3}, 0, 2, false, 0, "osmesa"), d0);
  try {  // the same folder for other seeds
    RunShard(s, MakeManifest(s, {1, 2, 3, 4}, 0, 2, false, 0, "osmesa"), d0);
    ADD_FAILURE() << "reran a shard of other seeds into the same folder";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "seeds");
    EXPECT_EQ(e.file(), (d0 / "manifest.json").string());
  }
  try {  // --ci changes results
    RunShard(s, MakeManifest(s, {1, 2, 3}, 0, 2, true, 0, "osmesa"), d0);
    ADD_FAILURE() << "reran a shard with other options into the same folder";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "ci");
  }
  try {
    CheckShards({d0});
    ADD_FAILURE() << "merged without shard 1/2";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("seed 2 is missing"), std::string::npos) << e.what();
  }
  fs::copy(d0, d1, fs::copy_options::recursive);
  try {
    CheckShards({d0, d1});
    ADD_FAILURE() << "merged shard 0/2 twice";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), d1.string());
    EXPECT_NE(std::string(e.what()).find("seed 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseShardSpec(file, "2/2"), ScenarioError);
  EXPECT_THROW(ParseShardSpec(file, "1/2x"), ScenarioError);
  EXPECT_EQ(ParseShardSpec(file, "1/3"), std::make_pair(1, 3));
}

TEST(SeedFiles, NanAndShortestDoublesRoundTrip) {
  FakeScenario s;
  FakeSeed r;
  r.payload = 0.1 + 0.2;
  r.record.seed = 7;
  r.record.completed = true;
  r.record.metrics = {{"a", std::nan("")}, {"b", 1.0 / 3.0}, {"c", -0.0}, {"d", 1e-300}};
  const nlohmann::json j = SeedResultToJson(s, r);
  const auto back = SeedResultFromJson(s, nlohmann::json::parse(j.dump()));
  EXPECT_EQ(SeedResultToJson(s, *back).dump(), j.dump());
  EXPECT_TRUE(std::isnan(back->record.metrics.at("a")));
  EXPECT_EQ(back->record.metrics.at("b"), 1.0 / 3.0);
  EXPECT_EQ(dynamic_cast<const FakeSeed&>(*back).payload, 0.1 + 0.2);
  SeedResult plain;  // a seed that threw
  plain.record.seed = 3;
  EXPECT_TRUE(SeedResultToJson(s, plain)["system"].is_null());
  EXPECT_EQ(typeid(*SeedResultFromJson(s, SeedResultToJson(s, plain))), typeid(SeedResult));
}

TEST(SystemRegistry, KindSelectsTheSystemAndBadKindsAreNamed) {
  SystemRegistry r;
  r.Add(std::make_unique<FakeSystem>());
  EXPECT_THROW(r.Add(std::make_unique<FakeSystem>()), std::logic_error);
  const fs::path dir = Scratch("registry");
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  EXPECT_EQ(r.Load(write("ok.yaml", "kind: fake\nname: x\n"))->info().kind, "fake");
  for (const auto& [file, text, what] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"none.yaml", "name: x\n", "required field missing (one of: fake)"},
           {"other.yaml", "kind: rocket\n", "unknown kind 'rocket' (known: fake)"},
           {"list.yaml", "kind: [a, b]\n", "expected a string"}}) {
    const std::string path = write(file, text);
    try {
      r.Load(path);
      ADD_FAILURE() << file;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.field(), "kind");
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(r.Load((dir / "missing.yaml").string()), ScenarioError);
}

}  // namespace
}  // namespace scenarios
