// SIMULATED multi-object semantic keypoint detector: stands in for the learned detector (extended
// OpenPifPaf of the reference, Sec. III-A) until one exists, and outputs exactly its type
// (perception::KeypointDetection). What it sees is derived from the rendered images: a keypoint site
// is visible only if it projects inside the frame, the rendered depth there is not nearer than the
// site (nothing in front), and the segmentation around it shows the object itself. Error model
// (all rates configurable, all randomness from the seed): Gaussian pixel noise, per-keypoint misses
// growing beyond a range, whole-instance misses, class confusion and false instances.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "perception/types.h"
#include "sim/keypoint_labels.h"
#include "sim/offscreen_renderer.h"
#include "sim/world.h"

namespace sim {

struct SimulatedKeypointDetectorConfig {
  double pixel_noise_px = 1.5;               // sigma of the keypoint position
  double keypoint_miss_rate = 0.05;          // visible keypoint not reported
  double far_range_start_m = 4.0;            // beyond it keypoints get lost more often ...
  double keypoint_miss_rate_per_m = 0.10;    // ... by this much per metre
  double far_pixel_noise_per_m = 0.5;        // ... and noisier by this many px per metre
  double instance_miss_rate = 0.02;          // a detectable instance not reported at all
  double class_confusion_rate = 0.01;        // reported with another class's label
  double false_instances_per_frame = 0.02;   // expected spurious detections per frame
  double visibility_depth_tolerance_m = 0.05;
  int visibility_window_px = 1;              // segmentation checked in a (2w+1)^2 window
  int min_visible_keypoints = 3;             // fewer: the instance is not detectable
};

// Ground truth of what could be seen in a frame, for scoring (never given to perception).
struct DetectorGroundTruth {
  std::map<std::string, int> visible_keypoints;  // instance -> visible keypoint count
};

class SimulatedKeypointDetector {
 public:
  SimulatedKeypointDetector(std::vector<DetectableObject> objects, std::vector<perception::KeypointModel> classes,
                            SimulatedKeypointDetectorConfig config);

  std::vector<perception::KeypointDetection> Detect(const World& world, const RenderedImages& exact_images,
                                                    const perception::CameraCalibration& true_calibration,
                                                    uint64_t seed, DetectorGroundTruth* truth = nullptr) const;

 private:
  std::vector<DetectableObject> objects_;
  std::vector<perception::KeypointModel> classes_;
  SimulatedKeypointDetectorConfig config_;
};

}  // namespace sim
