// Per-frame object pose estimation from semantic keypoints: lift each keypoint with depth, register
// the class's benchmark keypoint set onto the lifted points robustly, and read off the planar pose.
// Follows the reference paper, section III-C (6D pose estimation).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "common/planar_pose.h"
#include "perception/depth_lifting.h"
#include "perception/robust_keypoint_registration.h"
#include "perception/stage_timer.h"
#include "perception/types.h"

namespace perception {

struct ObjectPoseEstimate {
  std::string class_name;
  double score = 0.0;  // the detection's instance score
  Eigen::Isometry3d X_world_object = Eigen::Isometry3d::Identity();
  common::PlanarPose pose;
  int num_keypoints_detected = 0;  // keypoints with score >= min_keypoint_score
  int num_keypoints_lifted = 0;    // of those, with a valid depth
  std::vector<int> inlier_keypoint_ids;
  RegistrationStatus status = RegistrationStatus::kOk;
};

struct KeypointPoseEstimatorConfig {
  DepthLiftingConfig lifting;
  RegistrationConfig registration;
  double min_keypoint_score = 0.3;  // weaker keypoints are treated as not detected
  // Furniture stands upright (the reference assumes it is never turned over): a registration whose z axis
  // tilts more than this is a wrong solution from too few or wrong keypoints, and is dropped.
  double max_tilt_rad = 0.25;
};

class KeypointPoseEstimator {
 public:
  // Throws std::invalid_argument on an invalid config, an empty or duplicate class name, a model with more
  // than 64 keypoints, or one whose keypoint names (when given) do not match its points.
  KeypointPoseEstimator(std::vector<KeypointModel> models, KeypointPoseEstimatorConfig config);

  // One estimate per detection whose class has a model and whose registration succeeds; the others
  // are dropped. Records the stages "lifting" and "registration" (once per frame) when timer is given.
  // Throws std::invalid_argument if a detection's keypoint count differs from its model's, or the
  // depth image is not CV_32FC1 of the calibrated size.
  std::vector<ObjectPoseEstimate> Estimate(const RgbdFrame& frame, const CameraCalibration& calibration,
                                           const std::vector<KeypointDetection>& detections,
                                           StageTimer* timer = nullptr) const;

 private:
  std::map<std::string, KeypointModel> models_;
  KeypointPoseEstimatorConfig config_;
};

}  // namespace perception
