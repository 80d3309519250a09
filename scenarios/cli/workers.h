// --jobs: a scenario's seeds in N worker processes of this binary, each `testbed run FILE --shard j/N` into its own
// shard folder with its own GL context, their progress lines streamed, and the shards merged into one run folder (the
// same numbers as one process). Used by `testbed run`, `suite` and `sweep` (scenarios/cli/testbed_main.cc).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/core/scenario_runner.h"

namespace scenarios::cli {

// A worker of --jobs that did not finish its shard.
class WorkerFailure : public std::runtime_error {
 public:
  WorkerFailure(const std::string& what, bool bad_input) : std::runtime_error(what), bad_input_(bad_input) {}
  bool bad_input() const { return bad_input_; }

 private:
  bool bad_input_;
};

// What a --jobs worker is told besides its shard: the options that change results (the manifest checks them).
struct WorkerOptions {
  std::string file;
  std::vector<int> seeds;
  bool ci = false;
  int save_frames = 0;
  std::string gl, log_level;
  std::vector<std::string> overrides;  // "path=value", passed as --set
};

// The seeds as a --seed list ("1,2,5").
std::string SeedSpec(const std::vector<int>& seeds);

// Runs `jobs` workers (`/proc/self/exe run FILE --shard j/N --out DIR/j`), forwarding their output line by line as
// it comes, and waits for all. Throws WorkerFailure naming every worker that did not exit 0.
void RunWorkers(const WorkerOptions& w, int jobs, const std::filesystem::path& shards_dir);

// The scenario's seeds in `jobs` worker processes, merged into `final_dir` as one run (staged: DIR.partial/shards/
// keeps what an interrupted run finished, and the same call again resumes it).
ScenarioSummary RunInWorkers(const Scenario& scenario, const WorkerOptions& w, int jobs, SummaryOptions summary_options,
                             const std::filesystem::path& final_dir);

}  // namespace scenarios::cli
