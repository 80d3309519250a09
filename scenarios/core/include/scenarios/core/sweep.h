// Sweeps (issue 12 item 1): one scenario run at several settings of any of its fields, each setting (a point) a normal
// run of the scenario with those fields overridden (scenarios/core/scenario_overrides.h), all summarised side by side.
//
//   kind: sweep
//   name: furniture/two_chairs_swap_gains
//   scenario: two_chairs_swap.yaml        # relative to this file
//   seeds: 10                             # optional: every point's seeds (default: the scenario's)
//   ci_seeds: 2                           # optional: with --ci (default: the scenario's ci_seeds)
//   grid:                                 # every combination of the values (or `points:`, a list of mappings)
//     control.params.linear_speed_mps: [0.2, 0.3, 0.4]
//   objectives:                           # optional: directions for metrics that no criterion of the scenario has
//     - {metric: steady_state_position_error_m_mean, better: lower}
//
// The CLI (`testbed sweep`) loads and prepares every point before running any, so a value the scenario's schema
// refuses is bad input naming the sweep file and the field; then it runs the points into DIR/points/NNN (each a
// complete run folder: summary.json, runs.jsonl, junit.xml, the system's report, and scenario.yaml as resolved), and
// writes sweep.json, sweep.csv, junit.xml and sweep.html (scenarios/reporting/sweep_page.h) into DIR.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/scenario_overrides.h"

namespace scenarios {

struct SweepPoint {
  int index = 0;                        // 0-based, in grid order (the last parameter varies fastest)
  std::vector<FieldOverride> overrides;  // one per swept parameter, in the sweep's parameter order
  std::string Label() const { return OverridesText(overrides, ", "); }
  std::string Dir() const;               // "points/007"
};

struct SweepObjective {
  std::string metric;
  bool higher_is_better = true;
};

struct SweepConfig {
  std::string file, name, description;
  std::string scenario_file;             // resolved beside the sweep file
  std::vector<std::string> parameters;   // the swept paths, in order
  std::vector<SweepPoint> points;
  std::optional<int> seeds, ci_seeds;
  std::vector<SweepObjective> objectives;
  // The field of the sweep file that sets `path` at point `index`, for error messages: "grid.<path>" or
  // "points[<index>].<path>"; `path` empty: "grid" or "points[<index>]".
  std::string FieldOf(int index, const std::string& path) const;
  bool from_grid = true;
};

// Whether a YAML file's top level says `kind: sweep` (`testbed suite` skips sweeps: they are run by `testbed sweep`).
bool IsSweepFile(const std::string& file);

// Reads and checks a sweep file: every key known, `scenario` an existing file, exactly one of grid and points,
// neither empty, every value list non-empty, every path well formed, points with the same set of paths, seeds and
// ci_seeds >= 1, objectives with better: higher|lower. Throws ScenarioError(file, field, ...).
SweepConfig LoadSweep(const std::string& file);

// One point's outcome, as the sweep summary keeps it: the point's summary.json as written (SummaryToJson), so that a
// resumed sweep reads back the points an earlier run finished exactly as a fresh one sees them.
struct SweepPointResult {
  SweepPoint point;
  std::string command;   // `testbed run SCENARIO --set ... [--ci] --seed ...`: reruns this point alone
  nlohmann::json summary;
  bool passed() const;
  double Metric(const std::string& name) const;  // NaN when missing or null
  std::pair<double, double> Interval(const std::string& name) const;  // {NaN, NaN} when none
};

// The direction of each metric that has one: the scenario's criteria (>= : higher is better, <= : lower), then the
// sweep's objectives (which win for their metric).
std::vector<SweepObjective> SweepDirections(const SweepConfig& sweep, const std::vector<SweepPointResult>& results);

// The best point per metric with a direction, and the points whose 95 % interval overlaps the best one's (not
// distinguishable from it by these seeds).
struct SweepBest {
  std::string metric;
  bool higher_is_better = true;
  int point = -1;  // -1: no point has a finite value
  double value = 0.0, low = 0.0, high = 0.0;  // low/high: NaN without an interval
  std::vector<int> indistinguishable;         // other points' indices
};
std::vector<SweepBest> BestPoints(const SweepConfig& sweep, const std::vector<SweepPointResult>& results);

// sweep.json: {"kind": "sweep", "sweep", "sweep_file", "scenario", "scenario_file", "parameters", "seeds", "ci",
//  "revision", "command", "wall_s", "passed" (every point passed), "points": [{"index", "dir", "label",
//  "values": {path: value}, "command", "passed", "metrics", "timings", "intervals", "criteria"}],
//  "best": [{"metric", "better", "point", "value", "low", "high", "indistinguishable"}]}.
nlohmann::json SweepToJson(const SweepConfig& sweep, const std::vector<SweepPointResult>& results, bool ci,
                           const std::string& command, double wall_s);
// sweep.csv: a row per point: point, each parameter's value, passed, then per metric (sorted) its value and, where it
// has an interval, <metric>_low and <metric>_high. RFC 4180 quoting; empty cells for missing or non-finite values.
std::string SweepCsv(const SweepConfig& sweep, const std::vector<SweepPointResult>& results);
// junit.xml: one testsuite named after the sweep, a testcase per point ("point 3: path=value, ..."), failed when a
// criterion of that point failed (the message lists them) or a seed did not complete.
std::string SweepJUnit(const SweepConfig& sweep, const std::vector<SweepPointResult>& results, double wall_s);

}  // namespace scenarios
