// Scores a furniture run against ground truth (ref 000, Sec. V-A2/A3): per-axis mean and maximum absolute
// trajectory error on x, y and yaw at every camera frame, lost-track frames, occlusion, closed-loop success
// (reached the tolerance and stayed), steady-state errors and time to goal. The metrics and how they pool over
// seeds: FurnitureMetrics().
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/planar_pose.h"
#include "scenarios/core/metric_catalogue.h"
#include "scenarios/core/run_record.h"
#include "scenarios/furniture/config.h"

namespace scenarios {

// Every metric of a furniture scenario: unit, meaning and pooling over seeds.
const MetricCatalogue& FurnitureMetrics();

// Ground truth and tracked estimate of one object, sampled at every camera frame.
// estimate_valid[i] is false where no track was bound to the object at t[i] (a lost track).
struct ObjectTrajectory {
  std::string object_name;  // instance name in the scene, e.g. "mobile_chair_left"
  std::string class_name;   // e.g. "chair"
  bool mobile = false;      // carried by a robot
  std::vector<double> t;    // s, simulation time
  std::vector<common::PlanarPose> ground_truth;
  std::vector<common::PlanarPose> estimate;
  std::vector<bool> estimate_valid;
  std::optional<common::PlanarPose> goal;  // closed-loop goal, if any
};

// One seed of a furniture scenario as its report shows it: the record plus the scored objects' trajectories and
// the seed's static furniture (an SVG fragment in world metres, y up, drawn under the top view).
struct FurnitureRun : RunRecord {
  std::vector<ObjectTrajectory> objects;
  std::string scene_svg;
};

// Per-frame ground truth of what the detector could see, aligned with ObjectTrajectory::t.
struct VisibilityTrace {
  std::string object_name;
  std::vector<int> visible_keypoints;
};

// Adds trajectory, occlusion and closed-loop metrics to run->metrics.
void ScoreFurnitureRun(const FurnitureScenarioConfig& config, const std::vector<VisibilityTrace>& visibility,
                       FurnitureRun* run);

}  // namespace scenarios
