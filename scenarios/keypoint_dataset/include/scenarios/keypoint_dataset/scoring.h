// Scoring a keypoint detector against a rendered set's labels (issue 11, item 4), as the reference reports its
// detector (paper 000 Table I: PCK and AP per furniture class):
//   PCK   a visible labelled keypoint (v = 2) of a detectable instance is correct when the detection matched to the
//         instance puts it within 0.1 x max(w, h) of the instance's visible box; unmatched instances count wrong.
//   OKS AP / AR  COCO's keypoint evaluation per class (cocoeval.py: OKS over v > 0 keypoints with kappa = 2 sigma and
//         s^2 = the instance's area, thresholds 0.50:0.05:0.95, 101-point interpolated precision, at most 20
//         detections an image); instances with fewer than min_visible_keypoints visible are "ignore" regions.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "perception/types.h"
#include "scenarios/core/metric_catalogue.h"
#include "scenarios/keypoint_dataset/runner.h"
#include "sim/simulated_keypoint_detector.h"

namespace scenarios {

const MetricCatalogue& KeypointDatasetMetrics();

// One image's labels and what the detector reported on it.
struct EvaluatedImage {
  std::vector<KeypointAnnotation> truth;
  std::vector<perception::KeypointDetection> detections;  // the testbed's pixel convention (centre of pixel 0 at 0)
};

struct ClassEvaluation {
  int instances = 0;           // detectable labelled instances
  int visible_keypoints = 0;   // their v = 2 keypoints
  int correct_keypoints = 0;   // within the PCK threshold
  int matched_instances = 0;   // with a detection of the class matched (OKS >= 0.1)
  double pck = 0.0;            // NaN without instances
  double oks_ap = 0.0;         // NaN without instances
  double oks_ap50 = 0.0;
  double oks_ar = 0.0;
  int false_instances = 0;     // detections of the class matched to no labelled instance (OKS >= 0.1)
  std::vector<double> pixel_errors;  // per correct-or-not matched visible keypoint, px
  // Every visible keypoint of a detectable instance, for fitting the simulated detector's error model.
  struct Observation {
    double range_m = 0.0;     // the instance's
    bool matched = false;     // the instance has a matched detection
    bool correct = false;     // reported within the PCK threshold
    double du = 0.0, dv = 0.0;  // error when correct, px
  };
  std::vector<Observation> observations;
  // Detections of the class matched to no labelled instance of it: a confusion or a false instance.
  std::vector<std::pair<const EvaluatedImage*, const perception::KeypointDetection*>> unmatched;
};

// Per class in `classes` order.
std::map<std::string, ClassEvaluation> EvaluateKeypoints(const std::vector<const EvaluatedImage*>& images,
                                                         const std::vector<perception::KeypointModel>& classes,
                                                         double oks_sigma);

// The simulated keypoint detector's error model (sim/simulated_keypoint_detector.h) fitted to a learned detector's
// evaluation, so that the fast simulated detector predicts the learned one (issue 11 item 7). With r0 =
// far_range_start_m and b = max(0, range - r0) per instance:
//   pixel_noise_px + far_pixel_noise_per_m b      the per-axis RMS error of correct keypoints (least squares on
//                                                 0.5 m bins of b, through the near value at b = 0)
//   keypoint_miss_rate + keypoint_miss_rate_per_m b  visible keypoints of matched instances not reported within
//                                                 the PCK threshold (a far-off keypoint is a miss: the Gaussian
//                                                 model never puts one there)
//   instance_miss_rate                            detectable instances without a matched detection
//   class_confusion_rate                          unmatched detections inside another class's instance box, per
//                                                 detectable instance
//   false_instances_per_frame                     the other unmatched detections, per image
struct SimulatedDetectorFit {
  sim::SimulatedKeypointDetectorConfig config;
  int images = 0, instances = 0, keypoints = 0;
};
SimulatedDetectorFit FitSimulatedDetector(const std::vector<const EvaluatedImage*>& images,
                                          const std::map<std::string, ClassEvaluation>& evaluation,
                                          sim::SimulatedKeypointDetectorConfig base);

// COCO's object keypoint similarity of a detection with a labelled instance (its v > 0 keypoints); 0 when the
// instance has none.
double ObjectKeypointSimilarity(const KeypointAnnotation& truth, const perception::KeypointDetection& detection,
                                double oks_sigma);

}  // namespace scenarios
