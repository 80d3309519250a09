// A keypoint training set (kind: keypoint_dataset): images of a closed-loop room rendered by the testbed with the
// furniture, their poses, colours, lights and the camera's placement drawn per image, labelled in COCO keypoints
// format from the rendered depth and segmentation (issue 11, item 1; the reference's synthetic furniture set,
// paper 000 Sec. III-A). With `evaluate`, a learned detector runs on every image and is scored against the labels
// (PCK, OKS AP; item 4). One image per seed, so a set renders in shards like any scenario.
// Schema and an example: scenarios/README.md ("Keypoint datasets").
#pragma once

#include <string>
#include <vector>

#include "scenarios/core/criteria.h"
#include "scenarios/core/yaml_fields.h"
#include "sim/appearance_randomiser.h"
#include "sim/keypoint_labels.h"

namespace scenarios {

// One object of the pool an image draws from.
struct DatasetObjectConfig {
  std::string name;
  std::string model;          // models/furniture or models/robots
  std::string carried_name;   // a robot's carried furniture
  std::string carried_model;
  double probability = 1.0;   // it appears in an image with this probability
};

enum class DatasetLayout {
  kScatter,      // anywhere on the floor area, any yaw
  kLineOfSight,  // along the camera's central line of sight (the crossing of two_chairs_swap): a held-out arrangement
};
DatasetLayout ParseDatasetLayout(const std::string& name);  // throws std::invalid_argument

struct KeypointDatasetConfig : yaml_detail::ScenarioHead {
  int images = 100;     // seeds 1..images, one image each
  int ci_images = 8;
  int seed_offset = 0;  // image i draws from stream seed i + seed_offset: held-out sets use other seeds
  std::string camera = "kinect";
  int width = 640, height = 480;
  int multisamples = 4;  // a real colour camera's image is not aliased
  DatasetLayout layout = DatasetLayout::kScatter;
  double area_x_min = -2.6, area_x_max = 2.6, area_y_min = -2.1, area_y_max = 2.1;  // floor area objects stand in (m)
  std::vector<DatasetObjectConfig> objects;
  sim::AppearanceRandomisationConfig appearance;
  sim::KeypointVisibilityConfig visibility;
  int min_visible_keypoints = 3;  // fewer: the instance is not counted as detectable (its label is still written)
  std::string evaluate_model;     // a learned detector's model card (JSON beside its ONNX); empty: no evaluation
  double oks_sigma = 0.05;        // per-keypoint OKS constant (COCO's sigma; furniture corners have no published one)
  std::vector<CriterionConfig> criteria;
};

KeypointDatasetConfig LoadKeypointDatasetScenario(const std::string& path);

}  // namespace scenarios
