// Renders one image of a keypoint dataset and its labels: the seed draws which objects of the pool appear, where
// (the file's layout), their colours, the lights and the camera's placement (sim/appearance_randomiser.h); the
// labels come from the rendered depth and segmentation by the simulated detector's own visibility rule
// (sim/keypoint_labels.h).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/types.h"
#include "scenarios/keypoint_dataset/config.h"

namespace sim {
class GlContext;
}

namespace scenarios {

// One instance's label, as a COCO keypoints annotation. Coordinates are COCO's continuous image coordinates: (0, 0)
// is the top-left corner of the top-left pixel, so a keypoint at the testbed's pixel (u, v) is at x = u + 0.5.
struct KeypointAnnotation {
  std::string instance;
  std::string class_name;
  std::vector<double> keypoints;  // x, y, v per keypoint; v: 2 visible, 1 in the frame but hidden, 0 outside (x = y = 0)
  int num_keypoints = 0;          // keypoints with v > 0
  int visible_keypoints = 0;      // keypoints with v = 2
  std::array<double, 4> bbox{0, 0, 0, 0};  // x, y, w, h of the visible mask (pixel corners); zeros without one
  double area = 0.0;              // visible mask pixels
  double range_m = 0.0;           // mean depth of its in-frame keypoints (0 without one)
  bool detectable = false;        // at least min_visible_keypoints visible: what a detector should find
};

struct RenderedSample {
  int seed = 0;
  cv::Mat rgb;    // CV_8UC3, RGB
  cv::Mat depth;  // CV_32FC1, metres (exact)
  std::vector<KeypointAnnotation> annotations;
  int objects_placed = 0;
};

class KeypointDatasetRunner {
 public:
  KeypointDatasetRunner(const KeypointDatasetConfig& config, sim::GlContext& gl);
  ~KeypointDatasetRunner();
  RenderedSample Render(int seed);
  // The classes with a keypoint set, in the order the pool first names them (COCO category ids 1, 2, ...).
  const std::vector<perception::KeypointModel>& classes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scenarios
