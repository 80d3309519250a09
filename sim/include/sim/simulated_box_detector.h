// SIMULATED 2D box detector of doors and handles: stands in for the retrained YOLOv3 of the reference (paper 001,
// Sec. 4.1 and 5.1, Table 1) and hands over exactly its output type (perception::BoxDetection). What it can see
// comes from the rendered instance segmentation; how well it sees follows an error model calibrated on Table 1.
//
// Per frame, each known instance (ObjectTable) with visible pixels is a candidate when it shows at least
// min_pixels pixels and at least min_visible_fraction of its unoccluded silhouette. Its exact box is the extreme
// pixels of its visible mask (perception::BoxDetection's convention: pixels 10..14 give x = 9.5, width = 5), its
// distance the mean rendered depth over those pixels. A candidate of class c is reported with probability
//   p = clamp(base_recall - recall_drop_per_m * max(0, distance - far_start_m), 0, 1) * size_factor,
//   size_factor = clamp((s - min_box_px / 2) / (min_box_px / 2), 0, 1),  s = sqrt(width * height) of its box,
// i.e. 1 from min_box_px up, falling linearly to 0 at half of it; then each box edge moves by
// N(0, jitter_frac * width) (left, right) or N(0, jitter_frac * height) (top, bottom), the box is clipped to the
// image, the class is swapped for another configured one with probability class_confusion_rate, and the score is
// N(score_mean, score_std) clipped to [0, 1]. On top, Poisson(false_positives_per_frame) boxes of no object appear
// at uniformly random places, their class drawn by false_positive_share, their size the class's typical
// false_positive_{width,height}_px times one factor log-uniform in [1/2, 2], their score from the class's score
// distribution (so a score threshold cannot tell them apart: the conservative choice). Output is sorted by
// decreasing score, as a detector after non-maximum suppression hands it over.
//
// Calibration of the defaults (PaperDoorClass / PaperHandleClass), for a 640 x 480 camera with fy = 615 px
// (D435 colour) at the height of the door's centre, seeing a door (0.9 x 2.0 m) and its handle (0.12 x 0.04 m,
// 5 cm in front of it) at d ~ U(1, 6) m, one door and its handle per frame (Table 1's 866 images against
// Sec. 4.3's 804 door detections suggest about one door per image), scored per class with greedy IoU >= 0.5
// matching as Sec. 5.1 does. Measured by tests/sim/simulated_box_detector_test.cc
// (SimulatedBoxDetectorCalibration; paper vs measured in its comment). How each figure maps to a parameter:
//  - door recall 0.80: doors are >= 137 px (sqrt area) at 6 m, far above min_box_px, so recall is base_recall
//    0.85 less the far-range drop (0.075 / m beyond 4 m: 0.03 on average over 1-6 m) less the 2 % confused into
//    handles: (0.85 - 0.03) * 0.98 = 0.80.
//  - door IoU mean 0.89, median 0.89, std 0.05: the jitter alone. For small jitter j, 1 - IoU is about the sum of
//    the four relative edge errors |N(0, j)|, mean 3.19 j (a little less exactly); j = 0.04 gives a door inside
//    the image a mean IoU of 0.88 (std 0.041), and the doors nearer than 2.6 m, cut by the top and bottom of the
//    image, keep those edges exact: 0.89 over all (std 0.049, the mixture widening it). No door box falls below
//    IoU 0.5; the paper's "89 % above 0.5" cannot come from its own mean and std (0.5 is 8 std below the mean),
//    so it likely counts the false positives too, and indeed matches its 0.90 precision.
//  - handle recall 0.29: mostly the small-box falloff. A handle is sqrt(0.12 * 0.04) * 615 / d = 42.6 / d px,
//    so with min_box_px 20 it is fully detectable up to 2.1 m and never beyond 4.3 m: base_recall 0.74 times
//    0.40 (the mean size_factor over 1-6 m) times 0.98 (confusion) = 0.29.
//  - precision (doors 0.90, handles 0.85): the false positives per frame. With one door and one handle per
//    frame, 0.80 true door boxes need 0.089 false ones, 0.29 true handle boxes 0.051; confusion brings 0.006
//    (handles called doors) and 0.016 (doors called handles), the rest is false_positives_per_frame 0.12 split
//    0.715 / 0.285 between doors and handles (a few random door boxes land on a missed door and count as true).
//    Precision depends on how many objects a frame holds: a scene with more doors per frame gets a higher
//    precision from the same rate of false boxes.
//  - handle IoU is not in the paper (NA); jitter_frac 0.06 (mean IoU 0.83) reflects that small boxes are located
//    worse, and keeps almost every handle box above IoU 0.5 so the recall stays the falloff's.
// Not modelled: misses correlated over consecutive frames (each frame is an independent draw), duplicate boxes,
// boxes of unknown objects merged with known ones.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/box_detection.h"
#include "perception/types.h"
#include "sim/world.h"

namespace sim {

// The error model of one class. Validate (via SimulatedBoxDetectorConfig) rejects values outside the ranges given.
struct BoxDetectorClassConfig {
  double base_recall = 0.85;         // [0, 1]: probability of reporting a large, near candidate
  double min_box_px = 24.0;          // >= 0: sqrt(width * height) from which the box size costs no recall
  double far_start_m = 4.0;          // >= 0: beyond this distance ...
  double recall_drop_per_m = 0.0;    // >= 0: ... recall falls by this much per metre
  double jitter_frac = 0.04;         // >= 0: sigma of each box edge, as a fraction of the box's width / height
  double score_mean = 0.8;           // [0, 1]
  double score_std = 0.1;            // >= 0
  double false_positive_share = 1.0;       // >= 0: relative weight of this class among the false positives
  double false_positive_width_px = 100.0;  // > 0: typical size of a false box of this class
  double false_positive_height_px = 100.0;  // > 0
};

// Paper 001, Table 1: door P 0.90, R 0.80, IoU 0.89 +- 0.05; handle P 0.85, R 0.29 (see the header comment).
BoxDetectorClassConfig PaperDoorClass();
BoxDetectorClassConfig PaperHandleClass();

struct SimulatedBoxDetectorConfig {
  std::map<std::string, BoxDetectorClassConfig> classes = {{"door", PaperDoorClass()},
                                                           {"handle", PaperHandleClass()}};
  double false_positives_per_frame = 0.12;  // >= 0: Poisson mean of boxes of no object per frame
  double class_confusion_rate = 0.02;       // [0, 1]: a reported instance carries another class's name
  int min_pixels = 20;                      // >= 1: fewer visible pixels and the instance is no candidate
  double min_visible_fraction = 0.3;        // [0, 1]: visible / unoccluded silhouette pixels
  // [0, 1]: share of the object's projected extent (the bounding box of its whole silhouette, also the parts outside
  // the image) that lies inside the image; below it the object is no candidate. A detector trained on whole doors
  // (ref 001's dataset: doors photographed whole) does not fire on the sliver of a door cut by the image border,
  // whose box would put the median depth on the wall behind. 0 = off (truncation costs nothing, as before).
  // Needs the geometry: Detect(..., model, data, calibration, ...) computes it (ProjectedInImageFraction).
  double min_in_image_fraction = 0.0;
  uint64_t seed = 0;                        // with the frame index, seeds every draw of a frame

  // Throws std::invalid_argument naming the first bad field, e.g. "classes.handle.min_box_px".
  void Validate() const;
};

// Which geoms belong to which detectable instance. Instance ids are >= 0; every geom of an instance carries
// the same class.
struct ObjectLabel {
  int instance_id = -1;
  std::string class_name;
};
struct ObjectTable {
  std::map<int, ObjectLabel> by_geom;          // MuJoCo geom id -> label
  std::map<int, std::string> instance_names;   // instance id -> name (reports only)

  // Geoms whose name starts with a key of `prefix_to_class` get that class (the longest matching prefix wins,
  // so {"door": "door", "door_handle": "handle"} tells the living room's door from its handle). The geoms of one
  // class under one body hanging from the world (with all the bodies below it) form one instance: a hinged door is
  // a frame body and a leaf body, yet one door to a detector, while its handle, on the leaf, is an instance of its
  // own by its class. An instance is named after the outermost body holding one of its geoms (door_1 for the
  // frame and leaf, handle_1 for the handle in the wheelchair lab). Geoms on the world body itself are each their
  // own instance, named after the geom (static scenery is one geom per object). Ids count from 0 in geom order.
  // Throws std::invalid_argument for an empty prefix or class, or a prefix that matches no geom (a typo would
  // otherwise silently detect nothing).
  static ObjectTable FromGeomNamePrefixes(const mjModel* model,
                                          const std::map<std::string, std::string>& prefix_to_class);
  static ObjectTable FromGeomNamePrefixes(const World& world, const std::map<std::string, std::string>& prefix_to_class) {
    return FromGeomNamePrefixes(world.model(), prefix_to_class);
  }
};

// Ground truth of one candidate instance, for scoring only (never given to perception).
struct BoxCandidateTruth {
  int instance_id = -1;
  std::string instance_name;
  std::string class_name;              // its true class
  perception::BoxDetection visible_box;  // exact extreme-pixel box of its visible mask (score 1)
  int visible_pixels = 0;
  double visible_fraction = 0.0;       // visible / unoccluded silhouette pixels, at most 1
  double in_image_fraction = 1.0;      // ProjectedInImageFraction (1 when not computed)
  double distance_m = 0.0;             // mean depth of its visible pixels; NaN where none had a valid depth
  double detection_probability = 0.0;  // p of the error model
  bool detected = false;               // reported (under its own or, confused, another class name)
  int detection_index = -1;            // its box in the returned detections; -1 when not reported
};
struct BoxDetectorGroundTruth {
  std::vector<BoxCandidateTruth> candidates;  // increasing instance id
  std::vector<int> false_positive_indices;    // returned detections that show no object, increasing
};

// Unoccluded silhouette pixels (inside the image) of each instance in `instance_ids` (all when empty), from the
// model's geometry instead of a second, amodal render. Each geom's silhouette is the convex hull of its projected
// shape: the corners of a box, the rims of a cylinder, points on the sphere(s) of a sphere, capsule or ellipsoid,
// the vertices of a mesh (its convex hull, so a concave mesh is overestimated); the instance's pixels are those
// whose centre lies in any of its geoms' silhouettes. Points less than 1 cm in front of the camera are left out,
// so an instance reaching behind the camera is underestimated (its visible fraction then errs high: it stays a
// candidate). Against an amodal render (OffscreenRenderer, tests/sim/simulated_box_detector_test.cc) boxes, a
// capsule and a cylinder match pixel for pixel, an ellipsoid within a pixel, a sphere renders 1.3 % smaller
// (MuJoCo tessellates it).
// Throws std::invalid_argument for plane and height-field geoms.
std::map<int, int> ProjectedSilhouettePixels(const ObjectTable& objects, const mjModel* model, const mjData* data,
                                             const perception::CameraCalibration& calibration,
                                             const std::vector<int>& instance_ids = {});

// Share of each instance's projected extent inside the image: the area of the bounding box of all its geoms'
// silhouette points (ProjectedSilhouettePixels' points, not clipped to the image) that lies within the image, over
// that box's area; halved when part of the instance lies behind the camera (its extent then reaches beyond what the
// points in front show). Throws std::invalid_argument as ProjectedSilhouettePixels.
std::map<int, double> ProjectedInImageFraction(const ObjectTable& objects, const mjModel* model, const mjData* data,
                                              const perception::CameraCalibration& calibration,
                                              const std::vector<int>& instance_ids = {});

class SimulatedBoxDetector {
 public:
  // Throws std::invalid_argument for an invalid config (Validate), an instance whose geoms disagree on the class,
  // a negative instance id, or a class of the table that the config does not describe.
  SimulatedBoxDetector(ObjectTable objects, SimulatedBoxDetectorConfig config = {});

  // One frame. `segmentation`: CV_32SC1 geom ids, -1 background (RenderedImages::segmentation); `depth`: CV_32FC1
  // metres, 0 or NaN invalid, same size (the exact render, so the distance is the truth); `amodal_pixels`:
  // instance id -> pixels of its unoccluded silhouette inside the image, e.g. counted on
  // OffscreenRenderer::RenderSegmentation with only_geoms = the instance's geoms. Draws depend on
  // (config.seed, frame_index, instance id) only, so an instance's fate does not change when others come and go.
  // Throws std::invalid_argument on wrong image types or sizes, or a visible instance without an amodal count.
  // `in_image_fraction` (instance id -> ProjectedInImageFraction) is required when config.min_in_image_fraction > 0.
  std::vector<perception::BoxDetection> Detect(const cv::Mat& segmentation, const cv::Mat& depth,
                                               const std::map<int, int>& amodal_pixels, uint64_t frame_index,
                                               BoxDetectorGroundTruth* truth = nullptr,
                                               const std::map<int, double>* in_image_fraction = nullptr) const;

  // As above, the unoccluded silhouettes estimated by ProjectedSilhouettePixels from the model's geometry at
  // `data` seen by `calibration` (CameraCalibrationOf the camera that rendered the images).
  std::vector<perception::BoxDetection> Detect(const cv::Mat& segmentation, const cv::Mat& depth,
                                               const mjModel* model, const mjData* data,
                                               const perception::CameraCalibration& calibration, uint64_t frame_index,
                                               BoxDetectorGroundTruth* truth = nullptr) const;
  std::vector<perception::BoxDetection> Detect(const cv::Mat& segmentation, const cv::Mat& depth, const World& world,
                                               const perception::CameraCalibration& calibration, uint64_t frame_index,
                                               BoxDetectorGroundTruth* truth = nullptr) const {
    return Detect(segmentation, depth, world.model(), world.data(), calibration, frame_index, truth);
  }

  const ObjectTable& objects() const { return objects_; }
  const SimulatedBoxDetectorConfig& config() const { return config_; }

 private:
  struct Instance {
    int id = -1;
    std::string name, class_name;
  };
  ObjectTable objects_;
  SimulatedBoxDetectorConfig config_;
  std::vector<Instance> instances_;  // increasing id
  std::vector<int> slot_of_geom_;    // dense geom id -> index into instances_ (-1: unknown), for the pixel pass
};

}  // namespace sim
