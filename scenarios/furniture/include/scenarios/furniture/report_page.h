// report.html of a furniture scenario: a single page with no external references: verdict, criteria,
// metrics, per-run table, stage timings, and per seed a top view of ground truth vs estimate (over the seed's
// static furniture) plus position / yaw error over time with the lost-track intervals shaded.
#pragma once

#include <string>
#include <vector>

#include "scenarios/core/run_record.h"
#include "scenarios/furniture/scoring.h"

namespace scenarios {

// scene_svg_background: optional SVG fragment drawn under every top view whose run has no scene_svg of its
// own, in world metres (x right, y up, i.e. the same coordinates as the poses); it is clipped to the plot and
// does not change the plot extent. Use vector-effect="non-scaling-stroke" on its strokes, as the fragment is
// scaled from metres to pixels. Throws std::invalid_argument for a trajectory whose t, ground_truth, estimate
// and estimate_valid differ in length, std::runtime_error naming the path when it cannot be written.
void WriteFurnitureReportHtml(const std::string& path, const ScenarioSummary& summary,
                              const std::vector<FurnitureRun>& runs, const std::string& scene_svg_background = "");

}  // namespace scenarios
