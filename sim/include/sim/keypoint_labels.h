// Ground-truth keypoint labels of an object in a rendered frame: where each keypoint site projects and whether the
// camera sees it, decided from the rendered depth and segmentation (nothing nearer in front of the site, and the
// object itself around its pixel). One rule for the simulated detector (what it may report) and for the training
// datasets (COCO visibility flags), so that a learned detector is trained on what the simulated one sees.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perception/types.h"
#include "sim/offscreen_renderer.h"
#include "sim/world.h"

namespace sim {

// One object the camera may see: its instance body and keypoint sites (class order).
struct DetectableObject {
  std::string instance;
  std::string class_name;
  int body = -1;
  std::vector<int> keypoint_sites;
};

struct KeypointVisibilityConfig {
  double depth_tolerance_m = 0.05;  // rendered depth this much nearer than the site: something in front
  int window_px = 1;                // segmentation checked in a (2w+1)^2 window
};

struct KeypointLabel {
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();  // pixel (centre of the top-left pixel at 0, 0); valid when in_front
  double depth_m = 0.0;                          // along the optical axis
  bool in_front = false;  // more than 5 cm in front of the camera
  bool in_frame = false;  // in front and its rounded pixel inside the image
  bool visible = false;   // in frame, not occluded, and the segmentation shows the object there
};

// Labels in keypoint-site order. `calibration` is the true one of the camera that rendered `images`.
std::vector<KeypointLabel> LabelKeypoints(const World& world, const RenderedImages& images,
                                          const perception::CameraCalibration& calibration,
                                          const DetectableObject& object, const KeypointVisibilityConfig& config);

// A class's keypoint symmetry under a half turn about its vertical axis: perm[k] is the keypoint that a half turn
// brings onto keypoint k, when the whole set maps onto itself within `tolerance_m` (a rectangular table); empty when
// it does not (a chair, a sofa: their backs tell front from back).
std::vector<int> HalfTurnSymmetry(const perception::KeypointModel& model, double tolerance_m = 0.01);

// The labelling of a half-turn-symmetric object that an image can tell: the one whose front (+x) faces the camera,
// since nothing in the pixels says which of the two identical ends is the model's front. Reorders `labels` (site
// order) in place when the object's front faces away; a no-op for an empty `symmetry`.
void CanonicaliseSymmetricLabels(const std::vector<int>& symmetry, const Eigen::Isometry3d& X_world_object,
                                 const Eigen::Vector3d& camera_position_world, std::vector<KeypointLabel>* labels);

}  // namespace sim
