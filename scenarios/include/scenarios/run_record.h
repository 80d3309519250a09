// What one scenario run (one seed) and the whole scenario produced: the plain records that the runner
// fills and the report writers turn into summary.json, runs.jsonl, TUM trajectories, junit.xml and
// report.html. No simulator type appears here.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/planar_pose.h"

namespace scenarios {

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

// Wall-clock cost of one pipeline stage over a run.
struct StageTiming {
  std::string stage;  // "render", "segmentation", "detection", "lifting", "registration", "tracking", "control", "physics"
  int count = 0;
  double mean_ms = 0.0;
  double p95_ms = 0.0;
  double max_ms = 0.0;
};

// One seed of a scenario.
struct RunRecord {
  int seed = 0;
  bool completed = false;      // false: the run was aborted (e.g. physics instability); see failure_reason
  std::string failure_reason;  // empty when completed
  double sim_duration_s = 0.0;
  double wall_s = 0.0;
  std::map<std::string, double> metrics;  // flat name -> number, units in the names (..._m, ..._deg, ..._s)
  std::vector<ObjectTrajectory> objects;  // scored objects only
  std::vector<StageTiming> timings;
  // Static furniture of this seed as an SVG fragment in world metres (y up), drawn under the top view.
  std::string scene_svg;
};

// One pass criterion of a scenario: metric OP threshold.
struct Criterion {
  std::string name;       // e.g. "mean_ate_x"
  std::string metric;     // key into ScenarioSummary::metrics
  std::string op;         // "<=" or ">="
  double threshold = 0.0;
  std::string reference;  // where the threshold comes from, e.g. "reference Sec. V-B3: mean ATE x 0.042 m"
  double value = 0.0;     // measured
  bool passed = false;
};

struct ScenarioSummary {
  std::string scenario_name;  // e.g. "furniture/two_chairs_swap"
  std::string scenario_file;
  std::vector<int> seeds;
  std::map<std::string, double> metrics;  // aggregated over seeds
  std::vector<Criterion> criteria;
  bool passed = false;
  double wall_s = 0.0;
};

}  // namespace scenarios
