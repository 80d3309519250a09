// A run compared with a baseline run of the same scenario (`testbed run FILE --baseline SUMMARY.json`, issue 12,
// item 5): every metric with an interval in both summaries is tested for a change that seed noise does not explain
// (Fisher's exact test for two Wilson rates, Welch's t-test otherwise, two-sided), and a significant change against
// the direction the scenario's criteria give is a regression that fails the run.
#pragma once

#include <map>
#include <string>

#include "scenarios/core/run_record.h"

namespace scenarios {

// What a baseline summary.json holds for the comparison.
struct BaselineSummary {
  std::string file;
  std::string kind;
  std::string scenario;
  std::map<std::string, MetricInterval> intervals;
};

// Reads a summary.json written by this testbed. Throws ScenarioError(file, field, what) for a file that is missing or
// not JSON ("file"), or lacks or garbles a field ("kind", "scenario", "intervals", "intervals.<metric>.<key>").
BaselineSummary ReadBaselineSummary(const std::string& file);

// A baseline of another scenario cannot be compared: ScenarioError(baseline.file, "kind" or "scenario", ...).
void CheckBaselineIsOf(const BaselineSummary& baseline, const std::string& kind, const std::string& scenario);

// The verdict of every metric with an interval in both (`current.intervals` and `current.criteria` must be filled):
// significant when p < alpha; "better" / "worse" when the criteria on the metric agree on a direction (">=": higher
// is better, "<=": lower is better), "changed" when none does.
BaselineComparison CompareWithBaseline(const BaselineSummary& baseline, const ScenarioSummary& current,
                                       double alpha = 0.05);

}  // namespace scenarios
