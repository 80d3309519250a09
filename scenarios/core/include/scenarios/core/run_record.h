// What one seed of a scenario and the whole scenario produced, as every system reports it: the plain records
// behind runs.jsonl, summary.json and junit.xml. A system keeps whatever else it needs (trajectories, frames,
// maps) in its own SeedResult (scenarios/core/scenario_system.h). No simulator type appears here.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scenarios/core/criteria.h"

namespace scenarios {

// Wall-clock cost of one pipeline stage over a run.
struct StageTiming {
  std::string stage;  // "render_rgbd", "detection_simulated", "tracking", "control", "physics", ...
  int count = 0;
  double mean_ms = 0.0;
  double p95_ms = 0.0;
  double max_ms = 0.0;
};

// One seed of a scenario (for dataset scenarios: one case).
struct RunRecord {
  int seed = 0;
  bool completed = false;      // false: the run was aborted (physics instability, a failure); see failure_reason
  std::string failure_reason;  // empty when completed
  double sim_duration_s = 0.0;
  double wall_s = 0.0;
  std::map<std::string, double> metrics;  // flat name -> number, units in the names (..._m, ..._deg, ..._s)
  std::vector<StageTiming> timings;
};

struct ScenarioSummary {
  std::string kind;           // the system, e.g. "furniture"
  std::string scenario_name;  // e.g. "furniture/two_chairs_swap"
  std::string scenario_file;
  std::vector<int> seeds;
  std::map<std::string, double> metrics;  // pooled over seeds (MetricCatalogue)
  std::vector<Criterion> criteria;
  bool passed = false;
  double wall_s = 0.0;
  std::string revision;  // the build's git revision ("<hash>", "<hash>-dirty" or "unknown")
  std::string command;   // the exact command line that produced it
};

}  // namespace scenarios
