// Renders and labels a dataset in the UR5 eye-in-hand cell (paper 003, Sec. 4.3 and 5): per part, the arm
// visits hemisphere viewpoints (control/), the camera captures RGB-D (sim/), the annotation pipeline
// labels every image (perception/), and the labels are scored against the simulator's exact ground truth
// (scenarios/dataset_scoring.h). Writes BOP (automatic labels, plus the exact ones under ground_truth/),
// COCO, YOLO and a PLY cloud per part. Prepare() checks everything a scenario file can get wrong (reachable
// viewpoints, joint ranges, hemisphere intrusion, the part inside the image) before any output exists.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenarios/dataset_cell/config.h"
#include "scenarios/dataset_cell/scoring.h"
#include "scenarios/core/criteria.h"
#include "sim/offscreen_renderer.h"

namespace scenarios {

struct DatasetCaseResult {
  std::string name;
  bool completed = false;
  std::string failure_reason;
  std::vector<ImageLabelError> images;
  std::vector<PartLabelSummary> parts;
  std::map<std::string, double> overall;                          // AggregateLabelErrors + timings
  std::map<std::string, std::map<std::string, double>> per_class;  // class -> metrics
  std::vector<Criterion> criteria;
  bool passed = false;
  nlohmann::json thumbnails = nlohmann::json::array();  // [{part, view, caption, png_base64}]
  double wall_s = 0;
  std::string frames_hash;  // of the case's first rendered views (sim/frame_hash.h)
};

class DatasetRunner {
 public:
  // `ci`: use the scenario's ci_parts. Compiles the cell (throws sim::SceneError for a broken model).
  DatasetRunner(const DatasetScenarioConfig& config, sim::GlContext& gl, bool ci);
  ~DatasetRunner();

  // Plans every case and part (IK, joint ranges, intrusion, part in view); throws ScenarioError naming the
  // file and the field (e.g. "cases[2].viewpoints") when a plan is impossible. Writes nothing.
  void Prepare();

  // Renders, labels, scores and exports case `index` into `case_dir` (created). `progress` gets a line per
  // part. Never throws for a failure inside the case: the result says completed = false and why.
  DatasetCaseResult RunCase(size_t index, const std::string& case_dir,
                            const std::function<void(const std::string&)>& progress = {});

  const DatasetScenarioConfig& config() const { return config_; }
  const std::vector<std::string>& parts() const { return parts_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  DatasetScenarioConfig config_;
  std::vector<std::string> parts_;
};

}  // namespace scenarios
