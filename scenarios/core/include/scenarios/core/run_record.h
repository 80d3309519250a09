// What one seed of a scenario and the whole scenario produced, as every system reports it: the plain records
// behind runs.jsonl, summary.json and junit.xml. A system keeps whatever else it needs (trajectories, frames,
// maps) in its own SeedResult (scenarios/core/scenario_system.h). No simulator type appears here.
#pragma once

#include <map>
#include <optional>
#include <set>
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
  // A fingerprint of the first frames the seed rendered (sim/frame_hash.h; 16 hex digits), so two runs of one command
  // can be shown to have rendered the same pixels; empty when the seed rendered nothing or failed before.
  std::string frames_hash;
};

// A pooled metric's confidence interval over seeds, with the sample it summarises (what a comparison with a baseline
// needs): core/metric_intervals.h makes them, summary.json carries them.
struct MetricInterval {
  std::string method;       // "wilson": a rate whose seeds are 0 or 1; "bootstrap": percentile bootstrap of the mean
  double confidence = 0.95;
  double low = 0.0;
  double high = 0.0;
  int n = 0;                // seeds in the sample
  double mean = 0.0;        // the sample's mean (the pooled value)
  double sd = 0.0;          // sample standard deviation (n - 1); NaN for n < 2
  int successes = -1;       // seeds that scored 1 ("wilson" only; -1 otherwise)
};

// One metric compared with a baseline run (core/baseline.h).
struct BaselineVerdict {
  std::string verdict;  // "better", "worse" (significant, in the criterion's direction), "changed" (significant, no
                        // criterion gives a direction) or "unchanged"
  double p_value = 1.0;  // two-sided: Fisher's exact test for two Wilson rates, Welch's t-test otherwise
  double baseline_value = 0.0;
  double value = 0.0;
};

struct BaselineComparison {
  std::string file;  // the baseline summary.json
  std::map<std::string, BaselineVerdict> metrics;
  // Metrics significantly worse than the baseline: each fails the run (a junit testcase "regression: <metric>").
  std::vector<std::string> Regressions() const {
    std::vector<std::string> out;
    for (const auto& [name, v] : metrics) {
      if (v.verdict == "worse") out.push_back(name);
    }
    return out;
  }
};

struct ScenarioSummary {
  std::string kind;           // the system, e.g. "furniture"
  std::string scenario_name;  // e.g. "furniture/two_chairs_swap"
  std::string scenario_file;
  std::vector<int> seeds;
  std::map<std::string, double> metrics;  // pooled over seeds (MetricCatalogue)
  // Those of `metrics` that measure the host's speed (MetricSpec::wall_clock): summary.json writes them in their own
  // section, "timings", so that its "metrics" are a function of the command alone (the same bytes every run).
  std::set<std::string> wall_clock_metrics;
  std::vector<Criterion> criteria;
  bool passed = false;
  double wall_s = 0.0;
  std::string revision;  // the build's git revision ("<hash>", "<hash>-dirty" or "unknown")
  std::string command;   // the exact command line that produced it
  // Intervals of the rate and mean metrics (not of wall-clock ones), at 95 %.
  std::map<std::string, MetricInterval> intervals;
  std::optional<BaselineComparison> baseline;  // with --baseline
  // Whether a criterion's verdict differs between the odd- and the even-numbered seeds or from the whole run;
  // nullopt when not checked (fewer than 4 completed seeds, a half without a completed seed, or seeds that are a
  // dataset's distinct cases).
  std::optional<bool> flaky;
  std::vector<std::string> flaky_criteria;  // their names
};

}  // namespace scenarios
