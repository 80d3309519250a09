// Scores a run against ground truth (reference Sec. V-A2/A3): per-axis mean and maximum absolute
// trajectory error on x, y and yaw at every camera frame, lost-track frames, closed-loop success
// (reached the tolerance and stayed), steady-state errors and time to goal; then aggregates seeds.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scenarios/run_record.h"
#include "scenarios/scenario_config.h"

namespace scenarios {

// Every metric a scenario can put a criterion on, with how seeds are aggregated.
enum class Aggregation { kMean, kMax, kSum };
struct MetricInfo {
  Aggregation aggregation;
  const char* description;
};
const std::map<std::string, MetricInfo>& MetricCatalogue();

// Per-frame ground truth of what the detector could see, aligned with ObjectTrajectory::t.
struct VisibilityTrace {
  std::string object_name;
  std::vector<int> visible_keypoints;
};

// Adds trajectory, occlusion and closed-loop metrics to run->metrics.
void ScoreRun(const ScenarioConfig& config, const std::vector<VisibilityTrace>& visibility, RunRecord* run);

// Aggregates the completed runs' metrics and evaluates the criteria. Runs that did not complete
// fail the scenario (criterion "runs_completed").
ScenarioSummary Summarise(const ScenarioConfig& config, const std::vector<RunRecord>& runs, double wall_s);

}  // namespace scenarios
