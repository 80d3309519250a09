// Writers that turn RunRecords and a ScenarioSummary into the scenario outputs of shared/CONVENTIONS.md
// (Outputs): TUM trajectories (Sturm et al., IROS 2012, "file formats"), runs.jsonl, summary.json, JUnit XML
// for CI (Jenkins / GitLab schema) and a self-contained report.html with inline SVG plots.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/planar_pose.h"
#include "scenarios/run_record.h"

namespace scenarios {

// Every writer throws std::runtime_error naming the path when the file cannot be written, and
// std::invalid_argument when the records are inconsistent (e.g. a trajectory whose t, ground_truth, estimate
// and estimate_valid differ in length). Whole-file writers write `path + ".tmp"` and rename it into place,
// so a failure never leaves a half-written file under `path`.

// One line per pose, `t x y z qx qy qz qw` with z = 0 and the quaternion of the yaw about +z (qw >= 0), six
// decimals, after a `# t x y z qx qy qz qw` comment line. Rows whose valid[i] is false, or whose numbers are
// not finite, are skipped: TUM has no notion of a missing pose.
void WriteTumTrajectory(const std::string& path, const std::vector<double>& t,
                        const std::vector<common::PlanarPose>& poses, const std::vector<bool>* valid = nullptr);

// {"seed", "completed", "failure_reason", "sim_duration_s", "wall_s", "metrics": {name: number},
//  "timings": [{"stage", "count", "mean_ms", "p95_ms", "max_ms"}]}; trajectories go to TUM files instead.
// Non-finite numbers become null, since JSON has no NaN.
nlohmann::json RunRecordToJson(const RunRecord& run);

// Appends RunRecordToJson(run) as one compact line and flushes, so a crash later keeps the runs so far.
void AppendRunJsonl(const std::string& path, const RunRecord& run);

// {"scenario", "scenario_file", "seeds", "metrics": {name: number},
//  "criteria": [{"name", "metric", "op", "threshold", "value", "passed", "reference"}], "passed", "wall_s"}.
// Non-finite numbers become null.
nlohmann::json SummaryToJson(const ScenarioSummary& summary);
void WriteSummaryJson(const std::string& path, const ScenarioSummary& summary);

// One <testsuite name=scenario_name>: a <testcase> per criterion (a <failure> when it did not pass) and a
// <testcase name="seed_N"> with a <failure> for every run that did not complete.
void WriteJUnit(const std::string& path, const ScenarioSummary& summary, const std::vector<RunRecord>& runs);

// A single HTML page with no external references: verdict, criteria, metrics, per-run table, stage timings,
// and per seed a top view of ground truth vs estimate plus position / yaw error over time.
// scene_svg_background: optional SVG fragment drawn under every top view, in world metres (x right, y up,
// i.e. the same coordinates as the poses); it is clipped to the plot and does not change the plot extent.
// Use vector-effect="non-scaling-stroke" on its strokes, as the fragment is scaled from metres to pixels.
void WriteReportHtml(const std::string& path, const ScenarioSummary& summary, const std::vector<RunRecord>& runs,
                     const std::string& scene_svg_background = "");

// Escapes text for XML / HTML content and attribute values (& < > " ' and line breaks), replaces control
// characters and invalid UTF-8 that XML 1.0 cannot carry by '?'.
std::string EscapeXml(const std::string& text);

}  // namespace scenarios
