// A learned multi-object semantic keypoint detector: the network the testbed trains on its own rendered data
// (scripts/train/train_keypoints.py), run with OpenCV's DNN module on the colour image, decoded into exactly what
// the simulated detector emits (perception::KeypointDetection). It stands where the reference's extended
// OpenPifPaf stands (paper 000 Sec. III-A); its head is CenterNet's multi-pose head (Zhou et al. 2019, "Objects as
// Points", Sec. 4.1): a centre heatmap per class, a heatmap per keypoint of every class, and each keypoint's offset
// from its instance's centre; a regressed keypoint snaps to the nearest heatmap peak. Timed per stage as the
// reference's Table IV (pre-process, inference, decode).
//
// The model card (JSON beside the ONNX file) declares what the network was trained for:
//   {"format": "testbed-keypoint-centernet-1", "onnx": "file.onnx", "input": {"width": W, "height": H},
//    "stride": S, "classes": [{"name": "chair", "keypoints": ["foot_fl", ...]}, ...], "training": {...}}
// The input is RGB scaled to [0, 1], NCHW, resized from the camera's image with area averaging. The one output is
// [1, C + 3K, H/S, W/S]: C centre heatmaps (sigmoid applied), K keypoint heatmaps (sigmoid applied, classes'
// keypoints in card order), then (dx, dy) per keypoint in output cells from its instance's centre cell.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/stage_timer.h"
#include "perception/types.h"

namespace perception {

// A model card or ONNX file that cannot be used: names the file and the field.
class ModelFileError : public std::invalid_argument {
 public:
  ModelFileError(const std::string& file, const std::string& field, const std::string& what)
      : std::invalid_argument(file + ": " + field + ": " + what), file_(file), field_(field), detail_(what) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string file_, field_, detail_;
};

struct KeypointModelCard {
  std::string file;       // the card itself
  std::string onnx_file;  // resolved beside the card
  int input_width = 0, input_height = 0, stride = 0;
  struct Class {
    std::string name;
    std::vector<std::string> keypoints;
  };
  std::vector<Class> classes;
  int keypoint_channels() const;  // K
  int output_channels() const;    // C + 3K
};

// Reads and checks a card (format, sizes, a non-empty keypoint set per class); throws ModelFileError.
KeypointModelCard LoadKeypointModelCard(const std::string& file);

struct LearnedKeypointDetectorConfig {
  double centre_threshold = 0.3;     // an instance is a centre-heatmap peak at least this high
  double keypoint_threshold = 0.2;   // a keypoint is reported (score > 0) when its heatmap peak is this high
  double snap_radius_cells = 2.5;    // a regressed keypoint snaps to its heatmap's nearest peak this near ...
  double snap_radius_fraction = 0.3; // ... or within this fraction of the regressed skeleton's extent if larger
  int max_instances = 20;
};

class LearnedKeypointDetector {
 public:
  // Loads the card and its network and runs it once on a blank image to check the output's shape against the
  // card; throws ModelFileError naming the file and the field.
  explicit LearnedKeypointDetector(const std::string& model_card, LearnedKeypointDetectorConfig config = {});
  ~LearnedKeypointDetector();
  LearnedKeypointDetector(const LearnedKeypointDetector&) = delete;
  LearnedKeypointDetector& operator=(const LearnedKeypointDetector&) = delete;

  // rgb: CV_8UC3, RGB, any size (keypoints come back in its pixels). Stages: detector_preprocess,
  // detector_inference, detector_decode.
  std::vector<KeypointDetection> Detect(const cv::Mat& rgb, StageTimer* timer = nullptr);

  const KeypointModelCard& card() const { return card_; }
  // Throws ModelFileError when a class the caller tracks is absent from the card or has another keypoint count.
  void CheckClasses(const std::vector<KeypointModel>& classes) const;

 private:
  struct Net;
  KeypointModelCard card_;
  LearnedKeypointDetectorConfig config_;
  std::unique_ptr<Net> net_;
};

}  // namespace perception
