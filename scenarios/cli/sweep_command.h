// `testbed sweep SWEEP.yaml [--ci] [--jobs N] [--out DIR]` (issue 12 item 1; the file format: scenarios/core/sweep.h).
// Every point is loaded and prepared before any runs (a value the scenario refuses is bad input naming the sweep file
// and the field); then each point runs as a normal scenario run into DIR.partial/points/NNN (with --jobs, in N
// worker processes), a progress line after each; the sweep's summary files are written and DIR.partial becomes DIR.
// An interrupted sweep resumes: a point folder that an earlier run of the same build completed for the same command
// is kept, not rerun (and --jobs workers resume their shards).
#pragma once

#include <string>

#include "scenarios/core/system_registry.h"

namespace scenarios::cli {

struct SweepCommandOptions {
  std::string file;
  std::string out_dir;  // default out/<sweep name with '/' as '_'>
  std::string gl = "osmesa", log_level = "info";
  std::string command;  // this command line, for sweep.json
  bool ci = false;
  int jobs = 1;
};

// Returns the exit code: 0 when every point passed its criteria, 1 otherwise. Throws ScenarioError / sim::SceneError
// for bad input (before anything is written), WorkerFailure or std::exception otherwise.
int RunSweepCommand(const SystemRegistry& registry, const SweepCommandOptions& options);

}  // namespace scenarios::cli
