// The fixed seed loop every scenario runs through (no system edits it): for each selected seed, run it,
// append its record to runs.jsonl and log a progress line; then pool the seeds by the catalogue and the
// system's PoolSeeds, make the rates' and means' intervals, evaluate the criteria (plus runs_completed >= 1), check
// them for flakiness on the odd and even seeds, compare with a baseline if given, and write summary.json, junit.xml
// and the system's report into DIR.partial, renamed to DIR at the end. The two halves are separate (RunSeeds,
// SummariseSeeds) so that seeds run in other processes (scenarios/core/shards.h) summarise exactly as these do.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/core/baseline.h"
#include "scenarios/core/scenario_overrides.h"
#include "scenarios/core/scenario_system.h"

namespace scenarios {

// What reruns one seed of a run (its replay bundle, failures/seed_<K>/): the form (--ci changes a dataset's cases and
// an envelope's grid), the --set overrides, and the build's library versions (the CLI's: the core knows no library).
struct ReplayContext {
  bool ci = false;
  std::vector<FieldOverride> overrides;
  nlohmann::json build = nlohmann::json::object();
};

struct RunOptions {
  std::vector<int> seeds;     // which seeds, in this order (SelectSeeds)
  int save_frames_every = 0;  // frames of the first seed run
  std::string command;        // the exact command line, for summary.json
  const BaselineSummary* baseline = nullptr;  // compare with it (CheckBaselineIsOf first: a mismatch is bad input)
  ReplayContext replay;
};

// The seeds to run: `seed_spec` ("K", "K-L", "K,M,N" or a mix: "1-3,7") if given, else 1..count if count > 0,
// else 1..ci_seeds with `ci`, else 1..seeds. Throws ScenarioError(file, "--seed" / "--seeds", ...) for a
// malformed spec or a seed beyond the scenario's max_seed.
std::vector<int> SelectSeeds(const ScenarioInfo& info, bool ci, int count, const std::string& seed_spec);

// The first half: runs `seeds` into `dir` (a staging folder or a shard's folder), each seed's result written to
// DIR/seeds/<seed>.json as soon as it ends and its record appended to DIR/runs.jsonl, with a progress line per seed.
// With `resume`, a seed whose seeds/<seed>.json is complete is loaded instead of run (logged as skipped) and
// runs.jsonl is first rewritten from those, so that it never holds a seed twice. Returns every seed's result, in
// the order of `seeds`.
struct SeedLoopOptions {
  std::vector<int> seeds;
  int frames_seed = 0;  // the seed that saves frames (the first of the whole run, wherever it runs); 0: none
  int save_frames_every = 0;
  bool resume = false;
  std::string progress_prefix;  // before the scenario name on progress lines, e.g. "shard 1/2 "
};
std::vector<std::unique_ptr<SeedResult>> RunSeeds(Scenario& scenario, const SeedLoopOptions& options,
                                                  const std::filesystem::path& dir);

// The second half: pools `results` (every seed of the run, in seed-list order), makes the intervals, evaluates the
// criteria, checks flakiness, compares with the baseline, and writes the report, summary.json, junit.xml and
// runs.jsonl (rewritten from the results, in order) into `out`'s staging folder. Does not commit `out`.
// Replay bundles (issue 12 item 6, first part): every seed that did not complete, or whose own numbers miss a criterion
// (each criterion judged on that seed alone, plainly, without its confidence; a metric the seed does not have gives
// no verdict), gets failures/seed_<K>/: bundle.json (seed, failure reason, the criteria it missed, the command that
// reruns it, scenario file and content hash, overrides, revision, library versions), replay.sh (that command),
// scenario.yaml (the file as it ran, overrides applied) and record.json (its runs.jsonl record and the system's saved
// result: trajectories, frames, whatever SaveSeed keeps).
struct SummaryOptions {
  std::vector<int> seeds;
  std::string command;
  const BaselineSummary* baseline = nullptr;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();  // for wall_s
  ReplayContext replay;
};
ScenarioSummary SummariseSeeds(const Scenario& scenario, const std::vector<const SeedResult*>& results,
                               const SummaryOptions& options, const OutputDir& out);

// Both halves: runs the seeds into `out_dir` (staged) and returns the summary that was written. Throws only for errors of
// the outputs themselves (disk); a seed's failure is a failed seed.
ScenarioSummary RunScenario(Scenario& scenario, const RunOptions& options, const std::filesystem::path& out_dir);

// The build's git revision, as the build recorded it ("unknown" outside a checkout).
const char* BuildRevision();

}  // namespace scenarios
