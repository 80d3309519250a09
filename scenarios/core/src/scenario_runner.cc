#include "scenarios/core/scenario_runner.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "scenarios/core/result_files.h"
#include "scenarios/core/scenario_error.h"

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

ScenarioSummary RunScenario(Scenario& scenario, const RunOptions& options, const std::filesystem::path& out_dir) {
  const ScenarioInfo& info = scenario.info();
  const auto start = Clock::now();
  OutputDir out(out_dir);
  const std::string runs_jsonl = out.Path("runs.jsonl").string();
  std::vector<std::unique_ptr<SeedResult>> results;
  for (size_t i = 0; i < options.seeds.size(); ++i) {
    const int seed = options.seeds[i];
    SeedContext context;
    context.seed = seed;
    context.staging = out.staging();
    context.save_frames_every = i == 0 ? options.save_frames_every : 0;
    if (context.save_frames_every > 0) std::filesystem::create_directories(out.staging() / "frames");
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
    }
    r->record.seed = seed;
    AppendRunJsonl(runs_jsonl, r->record);
    const double elapsed = SecondsSince(start);
    const double remaining = elapsed / (i + 1) * (options.seeds.size() - i - 1);
    const std::string headline = r->record.completed ? scenario.SeedHeadline(*r) : "";
    spdlog::info("[{}] {} {} ({}/{}) {}{}  {:.1f} s; elapsed {}, about {} left", info.name, info.seed_noun, seed, i + 1,
                 options.seeds.size(), r->record.completed ? "done" : "FAILED: " + r->record.failure_reason,
                 headline.empty() ? "" : "  " + headline, r->record.wall_s, Duration(elapsed), Duration(remaining));
    results.push_back(std::move(r));
  }

  std::vector<const SeedResult*> all, completed;
  std::vector<const RunRecord*> records;
  std::vector<RunRecord> runs;
  for (const auto& r : results) {
    all.push_back(r.get());
    records.push_back(&r->record);
    runs.push_back(r->record);
    if (r->record.completed) completed.push_back(r.get());
  }
  ScenarioSummary summary;
  summary.kind = info.kind;
  summary.scenario_name = info.name;
  summary.scenario_file = info.file;
  summary.seeds = options.seeds;
  summary.revision = BuildRevision();
  summary.command = options.command;
  summary.metrics = scenario.metrics().PoolSeedMetrics(records);
  for (const auto& [k, v] : scenario.PoolSeeds(completed)) summary.metrics[k] = v;
  summary.metrics["runs_completed"] = runs.empty() ? 0.0 : static_cast<double>(completed.size()) / runs.size();
  std::vector<CriterionConfig> criteria = info.criteria;
  criteria.push_back(RunsCompletedCriterion());
  summary.criteria = EvaluateCriteria(criteria, summary.metrics);
  summary.passed = std::all_of(summary.criteria.begin(), summary.criteria.end(), [](const Criterion& c) { return c.passed; });
  summary.wall_s = SecondsSince(start);
  scenario.WriteReport(summary, all, out);
  WriteJUnit(out.Path("junit.xml").string(), summary, runs);
  WriteSummaryJson(out.Path("summary.json").string(), summary);
  out.Commit();
  return summary;
}

}  // namespace scenarios
