// The result files every scenario writes, whatever its system (shared/CONVENTIONS.md, Outputs): runs.jsonl
// (one line per seed, appended as each seed ends), summary.json and junit.xml (Jenkins / GitLab JUnit schema).
// Non-finite numbers become JSON null, since JSON has no NaN. Whole files are written atomically.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/run_record.h"

namespace scenarios {

// {"seed", "completed", "failure_reason", "sim_duration_s", "wall_s", "metrics": {name: number},
//  "timings": [{"stage", "count", "mean_ms", "p95_ms", "max_ms"}], "frames_hash": "<16 hex digits>" or ""}.
nlohmann::json RunRecordToJson(const RunRecord& run);
// The inverse, for tools that read runs.jsonl back; throws std::invalid_argument on a malformed line.
RunRecord RunRecordFromJson(const nlohmann::json& j);

// Appends RunRecordToJson(run) as one compact line and flushes, so a crash later keeps the runs so far.
void AppendRunJsonl(const std::string& path, const RunRecord& run);

// {"kind", "scenario", "scenario_file", "seeds", "metrics": {name: number} (those a seed determines),
//  "timings": {name: number} (the wall-clock ones: timings, real-time factor; they vary run to run),
//  "criteria": [{"name", "metric", "op", "threshold", "value", "passed", "reference"[, "confidence", "bound"]}],
//  "passed", "wall_s", "revision", "command",
//  "intervals": {name: {"method", "confidence", "low", "high", "n", "mean", "sd"[, "successes"]}},
//  "flaky": bool or null (not checked), "flaky_criteria": [name],
//  ["baseline": {"file", "metrics": {name: {"verdict", "p_value", "baseline_value", "value"}}, "regressions": [name]}]}.
nlohmann::json SummaryToJson(const ScenarioSummary& summary);
void WriteSummaryJson(const std::string& path, const ScenarioSummary& summary);

// One <testsuite name=scenario_name>: a <testcase> per criterion (a <failure> when it did not pass, time 0: a
// check costs nothing) and a <testcase name="seed_N"> per seed with its wall time (a <failure> when the seed
// did not complete), and with a baseline a failing <testcase name="regression: <metric>"> per metric significantly
// worse than the baseline. Suite time is the scenario's wall time.
void WriteJUnit(const std::string& path, const ScenarioSummary& summary, const std::vector<RunRecord>& runs);

}  // namespace scenarios
