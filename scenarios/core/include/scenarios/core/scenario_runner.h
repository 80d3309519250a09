// The fixed seed loop every scenario runs through (no system edits it): for each selected seed, run it,
// append its record to runs.jsonl and log a progress line; then pool the seeds by the catalogue and the
// system's PoolSeeds, make the rates' and means' intervals, evaluate the criteria (plus runs_completed >= 1), check
// them for flakiness on the odd and even seeds, compare with a baseline if given, and write summary.json, junit.xml
// and the system's report into DIR.partial, renamed to DIR at the end. Sequential today; every seed is
// independent, so a later change can hand seeds to other processes and merge their records.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/core/baseline.h"
#include "scenarios/core/scenario_system.h"

namespace scenarios {

struct RunOptions {
  std::vector<int> seeds;     // which seeds, in this order (SelectSeeds)
  int save_frames_every = 0;  // frames of the first seed run
  std::string command;        // the exact command line, for summary.json
  const BaselineSummary* baseline = nullptr;  // compare with it (CheckBaselineIsOf first: a mismatch is bad input)
};

// The seeds to run: `seed_spec` ("K", "K-L", "K,M,N" or a mix: "1-3,7") if given, else 1..count if count > 0,
// else 1..ci_seeds with `ci`, else 1..seeds. Throws ScenarioError(file, "--seed" / "--seeds", ...) for a
// malformed spec or a seed beyond the scenario's max_seed.
std::vector<int> SelectSeeds(const ScenarioInfo& info, bool ci, int count, const std::string& seed_spec);

// Runs the seeds into `out_dir` (staged) and returns the summary that was written. Throws only for errors of
// the outputs themselves (disk); a seed's failure is a failed seed.
ScenarioSummary RunScenario(Scenario& scenario, const RunOptions& options, const std::filesystem::path& out_dir);

// The build's git revision, as the build recorded it ("unknown" outside a checkout).
const char* BuildRevision();

}  // namespace scenarios
