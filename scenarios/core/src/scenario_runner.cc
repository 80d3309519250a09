#include "scenarios/core/scenario_runner.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "scenarios/core/metric_intervals.h"
#include "scenarios/core/result_files.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/seed_files.h"
#include "scenarios/core/shards.h"
#include "scenarios/core/yaml_fields.h"
#include "scenarios/core/text_format.h"

namespace scenarios {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string Duration(double s) {
  if (!std::isfinite(s)) return "?";
  const int total = static_cast<int>(std::lround(s));
  if (total < 60) return std::to_string(total) + " s";
  return std::to_string(total / 60) + " min " + std::to_string(total % 60) + " s";
}

int ParseSeed(const std::string& file, const std::string& text) {
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || v < 1) {
    throw ScenarioError(file, "--seed", "'" + text + "' is not a seed number >= 1 (expected K, K-L or a list K,M-N)");
  }
  return v;
}

// What a set of seeds pools to, made the same way for the whole run and for the flakiness check's halves: the
// catalogue's pooling, then the system's PoolSeeds on the completed ones, runs_completed, the intervals, and the
// criteria (plus runs_completed >= 1) on them.
struct PooledVerdict {
  std::map<std::string, double> metrics;
  std::map<std::string, MetricInterval> intervals;
  std::vector<Criterion> criteria;
  bool passed = false;
};

PooledVerdict PoolAndJudge(const Scenario& scenario, const std::vector<const SeedResult*>& seeds, bool plain = false) {
  std::vector<const SeedResult*> completed;
  std::vector<const RunRecord*> records;
  for (const SeedResult* r : seeds) {
    records.push_back(&r->record);
    if (r->record.completed) completed.push_back(r);
  }
  PooledVerdict v;
  v.metrics = scenario.metrics().PoolSeedMetrics(records);
  for (const auto& [k, x] : scenario.PoolSeeds(completed)) v.metrics[k] = x;
  v.metrics["runs_completed"] = seeds.empty() ? 0.0 : static_cast<double>(completed.size()) / seeds.size();
  const std::map<std::string, MetricSample> samples = CollectMetricSamples(scenario.metrics(), records);
  v.intervals = SampleIntervals(samples);
  // A criterion's own confidence may differ from the summary's 95 %: its interval is made at that level.
  const IntervalSource intervals = [&](const std::string& metric, double confidence) -> std::optional<ConfidenceInterval> {
    const auto it = samples.find(metric);
    if (it == samples.end()) return std::nullopt;
    const std::optional<MetricInterval> m = SampleInterval(metric, it->second, confidence);
    if (!m) return std::nullopt;
    return ConfidenceInterval{m->low, m->high};
  };
  std::vector<CriterionConfig> criteria = scenario.info().criteria;
  if (plain)
    for (CriterionConfig& c : criteria) c.confidence = 0.0;  // one seed's interval says nothing
  criteria.push_back(RunsCompletedCriterion());
  v.criteria = EvaluateCriteria(criteria, v.metrics, intervals);
  v.passed = std::all_of(v.criteria.begin(), v.criteria.end(), [](const Criterion& c) { return c.passed; });
  return v;
}

// Flaky: a criterion whose verdict on the odd-numbered seeds, the even-numbered seeds and the whole run is not the
// same (a half without the metric has no verdict). Checked with at least 4 completed seeds and a completed seed in each half. Not for scenarios whose seeds are
// distinct cases (max_seed > 0, a dataset's): their halves measure different things, not the same thing twice.
void CheckFlaky(const Scenario& scenario, const std::vector<const SeedResult*>& all, ScenarioSummary* summary) {
  if (scenario.info().max_seed > 0) return;
  std::vector<const SeedResult*> halves[2];
  int completed[2] = {0, 0};
  for (const SeedResult* r : all) {
    const int h = r->record.seed % 2;
    halves[h].push_back(r);
    if (r->record.completed) ++completed[h];
  }
  if (completed[0] + completed[1] < 4 || completed[0] == 0 || completed[1] == 0) return;
  const PooledVerdict odd = PoolAndJudge(scenario, halves[1]), even = PoolAndJudge(scenario, halves[0]);
  summary->flaky = false;
  // A half without the metric (a metric only some seeds have, e.g. far goals) gives no verdict, not a flip.
  const auto disagrees = [](const Criterion& half, bool full) { return std::isfinite(half.value) && half.passed != full; };
  for (size_t i = 0; i < summary->criteria.size(); ++i) {
    const bool full = summary->criteria[i].passed;
    if (disagrees(odd.criteria[i], full) || disagrees(even.criteria[i], full)) {
      summary->flaky = true;
      summary->flaky_criteria.push_back(summary->criteria[i].name);
    }
  }
}

// The replay bundles of the seeds whose own numbers fail (see scenario_runner.h).
void WriteReplayBundles(const Scenario& scenario, const std::vector<const SeedResult*>& all, const ScenarioSummary& summary,
                        const ReplayContext& replay, const OutputDir& out) {
  const ScenarioInfo& info = scenario.info();
  for (const SeedResult* r : all) {
    std::vector<const Criterion*> missed;
    const PooledVerdict alone = PoolAndJudge(scenario, {r}, true);
    for (const Criterion& c : alone.criteria) {
      if (std::isfinite(c.value) && !c.passed) missed.push_back(&c);
    }
    if (r->record.completed && missed.empty()) continue;
    const int seed = r->record.seed;
    const std::string dir = "failures/seed_" + std::to_string(seed) + "/";
    std::string command = "testbed run " + ShellQuote(info.file);
    for (const FieldOverride& o : replay.overrides) command += " --set " + ShellQuote(OverrideText(o));
    if (replay.ci) command += " --ci";
    command += " --seed " + std::to_string(seed);
    nlohmann::json crit = nlohmann::json::array();
    for (const Criterion* c : missed) {
      crit.push_back({{"name", c->name}, {"metric", c->metric}, {"op", c->op}, {"threshold", c->threshold},
                      {"value", c->value}, {"reference", c->reference}});
    }
    std::vector<std::string> overrides;
    for (const FieldOverride& o : replay.overrides) overrides.push_back(OverrideText(o));
    std::string file_hash;
    try {
      file_hash = FileContentHash(info.file);
    } catch (const ScenarioError&) {
      file_hash = "unreadable";
    }
    const nlohmann::json bundle = {
        {"seed", seed},
        {"completed", r->record.completed},
        {"failure_reason", r->record.failure_reason},
        {"missed_criteria", crit},
        {"command", command},
        {"scenario", info.name},
        {"scenario_file", info.file},
        {"file_hash", file_hash},
        {"overrides", overrides},
        {"ci", replay.ci},
        {"revision", summary.revision},
        {"build", replay.build},
        {"frames_hash", r->record.frames_hash}};
    out.WriteFile(dir + "bundle.json", bundle.dump(1) + "\n");
    out.WriteFile(dir + "replay.sh",
                  "#!/bin/sh\n# Reruns seed " + std::to_string(seed) + " of " + info.name +
                      " alone, with the numbers of the run it failed in (bundle.json). Usage: replay.sh [OUT_DIR]\n"
                      "# `testbed` is build/testbed of revision " + summary.revision + ".\nexec " + command +
                      " --out \"${1:-replay_seed_" + std::to_string(seed) + "}\"\n");
    try {
      ScopedOverrides scope(info.file, replay.overrides);
      YAML::Emitter e;
      e << yaml_detail::LoadScenarioFile(info.file);
      out.WriteFile(dir + "scenario.yaml", "# " + info.file + " as seed " + std::to_string(seed) +
                                               " ran it (overrides applied; relative paths are relative to that file)\n" +
                                               e.c_str() + "\n");
    } catch (const ScenarioError&) {
      // the file changed or went away since the run (a merge of old shards): the bundle says so by its absence
    }
    nlohmann::json record = {{"record", RunRecordToJson(r->record)}};
    if (r->record.completed) record["result"] = scenario.SaveSeed(*r);
    out.WriteFile(dir + "record.json", record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  }
}

}  // namespace

std::vector<int> SelectSeeds(const ScenarioInfo& info, bool ci, int count, const std::string& seed_spec) {
  std::vector<int> seeds;
  if (!seed_spec.empty()) {
    std::set<int> seen;
    size_t start = 0;
    while (start <= seed_spec.size()) {
      const size_t comma = std::min(seed_spec.find(',', start), seed_spec.size());
      const std::string item = seed_spec.substr(start, comma - start);
      const size_t dash = item.find('-');
      const int lo = ParseSeed(info.file, dash == std::string::npos ? item : item.substr(0, dash));
      const int hi = dash == std::string::npos ? lo : ParseSeed(info.file, item.substr(dash + 1));
      if (hi < lo) throw ScenarioError(info.file, "--seed", "range '" + item + "' ends before it starts");
      for (int s = lo; s <= hi; ++s) {
        if (seen.insert(s).second) seeds.push_back(s);
      }
      start = comma + 1;
    }
  } else {
    const int n = count > 0 ? count : (ci ? info.ci_seeds : info.seeds);
    for (int s = 1; s <= n; ++s) seeds.push_back(s);
  }
  if (info.max_seed > 0) {
    for (int s : seeds) {
      if (s > info.max_seed) {
        throw ScenarioError(info.file, seed_spec.empty() ? "--seeds" : "--seed",
                            info.seed_noun + " " + std::to_string(s) + " does not exist: this scenario has " +
                                std::to_string(info.max_seed) + " (1.." + std::to_string(info.max_seed) + ")");
      }
    }
  }
  return seeds;
}

std::vector<std::unique_ptr<SeedResult>> RunSeeds(Scenario& scenario, const SeedLoopOptions& options,
                                                  const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const ScenarioInfo& info = scenario.info();
  const std::string label = options.progress_prefix + info.name;
  const auto start = Clock::now();
  const std::string runs_jsonl = (dir / "runs.jsonl").string();
  std::vector<std::unique_ptr<SeedResult>> results(options.seeds.size());
  // Seeds a killed run finished: kept, and runs.jsonl rewritten from them (a kill between the seed file and the
  // runs.jsonl line, or a rerun appending again, would otherwise leave a line missing or twice).
  std::string kept_lines;
  size_t kept = 0;
  if (options.resume) {
    for (size_t i = 0; i < options.seeds.size(); ++i) {
      const fs::path file = SeedFilePath(dir, options.seeds[i]);
      if (!fs::exists(file)) continue;
      try {
        results[i] = ReadSeedFile(scenario, file, options.seeds[i]);
      } catch (const std::invalid_argument& e) {
        // A file cut short by a kill cannot be: it is renamed into place whole. Anything else is rerun.
        spdlog::warn("[{}] {} {}: {}; running it again", label, info.seed_noun, options.seeds[i], e.what());
        continue;
      }
      kept_lines += RunRecordToJson(results[i]->record).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
      ++kept;
      spdlog::info("[{}] {} {} already done ({}), skipped", label, info.seed_noun, options.seeds[i], file.string());
    }
  }
  fs::create_directories(dir);
  WriteFileAtomically(runs_jsonl, kept_lines);
  const size_t to_run = options.seeds.size() - kept;
  size_t ran = 0;
  for (size_t i = 0; i < options.seeds.size(); ++i) {
    if (results[i]) continue;
    const int seed = options.seeds[i];
    SeedContext context;
    context.seed = seed;
    context.staging = dir;
    context.save_frames_every = seed == options.frames_seed ? options.save_frames_every : 0;
    if (context.save_frames_every > 0) fs::create_directories(dir / "frames");
    const auto seed_start = Clock::now();
    std::unique_ptr<SeedResult> r;
    try {
      r = scenario.RunSeed(context);
      if (!r) throw std::logic_error("RunSeed returned no result");
    } catch (const std::exception& e) {
      // One seed going wrong (an unplaceable draw, a broken invariant) fails that seed, not the others.
      r = std::make_unique<SeedResult>();
      r->record.completed = false;
      r->record.failure_reason = e.what();
      r->record.wall_s = SecondsSince(seed_start);
    } catch (...) {
      // Not even a std::exception (a library throwing an int or its own type): still this seed's failure alone.
      r = std::make_unique<SeedResult>();
      r->record.completed = false;
      r->record.failure_reason = "an exception that is not a std::exception";
      r->record.wall_s = SecondsSince(seed_start);
    }
    r->record.seed = seed;
    WriteSeedFile(scenario, *r, dir);
    AppendRunJsonl(runs_jsonl, r->record);
    ++ran;
    const double elapsed = SecondsSince(start);
    const double remaining = elapsed / ran * (to_run - ran);
    const std::string headline = r->record.completed ? scenario.SeedHeadline(*r) : "";
    spdlog::info("[{}] {} {} ({}/{}) {}{}  {:.1f} s; elapsed {}, about {} left", label, info.seed_noun, seed, i + 1,
                 options.seeds.size(), r->record.completed ? "done" : "FAILED: " + r->record.failure_reason,
                 headline.empty() ? "" : "  " + headline, r->record.wall_s, Duration(elapsed), Duration(remaining));
    results[i] = std::move(r);
  }
  return results;
}

ScenarioSummary SummariseSeeds(const Scenario& scenario, const std::vector<const SeedResult*>& all,
                               const SummaryOptions& options, const OutputDir& out) {
  const ScenarioInfo& info = scenario.info();
  std::vector<RunRecord> runs;
  std::string lines;
  for (const SeedResult* r : all) {
    runs.push_back(r->record);
    lines += RunRecordToJson(r->record).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  }
  ScenarioSummary summary;
  summary.kind = info.kind;
  summary.scenario_name = info.name;
  summary.scenario_file = info.file;
  summary.seeds = options.seeds;
  summary.revision = BuildRevision();
  summary.command = options.command;
  // Before the run's own pooling: each failing seed judged alone (its bundle), then the whole run.
  WriteReplayBundles(scenario, all, summary, options.replay, out);
  PooledVerdict verdict = PoolAndJudge(scenario, all);
  summary.metrics = std::move(verdict.metrics);
  for (const auto& [name, value] : summary.metrics) {
    // A dataset's per-case metrics are "<case>.<metric>": the catalogue knows the metric.
    const MetricSpec* spec = scenario.metrics().Find(name);
    if (!spec && name.find('.') != std::string::npos) spec = scenario.metrics().Find(name.substr(name.rfind('.') + 1));
    if (spec && spec->wall_clock) summary.wall_clock_metrics.insert(name);
  }
  summary.intervals = std::move(verdict.intervals);
  summary.criteria = std::move(verdict.criteria);
  summary.passed = verdict.passed;
  CheckFlaky(scenario, all, &summary);
  if (options.baseline) summary.baseline = CompareWithBaseline(*options.baseline, summary);
  summary.wall_s = SecondsSince(options.start);
  scenario.WriteReport(summary, all, out);
  // In seed-list order whoever ran the seeds; the same lines RunSeeds appended as they ended.
  out.WriteFile("runs.jsonl", lines);
  WriteJUnit(out.Path("junit.xml").string(), summary, runs);
  WriteSummaryJson(out.Path("summary.json").string(), summary);
  return summary;
}

ScenarioSummary RunScenario(Scenario& scenario, const RunOptions& options, const std::filesystem::path& out_dir) {
  SummaryOptions summary_options;
  summary_options.start = Clock::now();
  summary_options.seeds = options.seeds;
  summary_options.command = options.command;
  summary_options.baseline = options.baseline;
  summary_options.replay = options.replay;
  OutputDir out(out_dir);
  SeedLoopOptions loop;
  loop.seeds = options.seeds;
  loop.frames_seed = options.seeds.empty() ? 0 : options.seeds.front();
  loop.save_frames_every = options.save_frames_every;
  const std::vector<std::unique_ptr<SeedResult>> results = RunSeeds(scenario, loop, out.staging());
  std::vector<const SeedResult*> all;
  for (const auto& r : results) all.push_back(r.get());
  const ScenarioSummary summary = SummariseSeeds(scenario, all, summary_options, out);
  out.Commit();
  return summary;
}

}  // namespace scenarios
