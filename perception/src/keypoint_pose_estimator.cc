#include "perception/keypoint_pose_estimator.h"

#include <cmath>

#include <limits>
#include <stdexcept>

namespace perception {

KeypointPoseEstimator::KeypointPoseEstimator(std::vector<KeypointModel> models, KeypointPoseEstimatorConfig config)
    : config_(config) {
  Validate(config_.lifting);
  Validate(config_.registration);
  if (!(config_.min_keypoint_score >= 0.0 && config_.min_keypoint_score <= 1.0)) {
    throw std::invalid_argument("KeypointPoseEstimatorConfig.min_keypoint_score: expected [0, 1], got " +
                                std::to_string(config_.min_keypoint_score));
  }
  for (KeypointModel& model : models) {
    if (model.class_name.empty()) throw std::invalid_argument("KeypointModel: class_name is empty");
    if (!model.keypoint_names.empty() && model.keypoint_names.size() != model.points_object.size()) {
      throw std::invalid_argument("KeypointModel '" + model.class_name +
                                  "': " + std::to_string(model.keypoint_names.size()) + " keypoint names but " +
                                  std::to_string(model.points_object.size()) + " points");
    }
    if (model.points_object.size() > 64) {
      throw std::invalid_argument("KeypointModel '" + model.class_name + "': at most 64 keypoints, got " +
                                  std::to_string(model.points_object.size()));
    }
    const std::string name = model.class_name;
    if (!models_.emplace(name, std::move(model)).second) {
      throw std::invalid_argument("KeypointModel '" + name + "' given twice");
    }
  }
}

std::vector<ObjectPoseEstimate> KeypointPoseEstimator::Estimate(const RgbdFrame& frame,
                                                                const CameraCalibration& calibration,
                                                                const std::vector<KeypointDetection>& detections,
                                                                StageTimer* timer) const {
  const CameraIntrinsics& K = calibration.intrinsics;
  if (frame.depth.type() != CV_32FC1 || frame.depth.cols != K.width || frame.depth.rows != K.height) {
    throw std::invalid_argument("KeypointPoseEstimator: depth must be CV_32FC1 of " + std::to_string(K.width) + "x" +
                                std::to_string(K.height) + " (the calibrated size), got type " +
                                std::to_string(frame.depth.type()) + " of " + std::to_string(frame.depth.cols) + "x" +
                                std::to_string(frame.depth.rows));
  }

  struct Candidate {
    const KeypointDetection* detection;
    const KeypointModel* model;
    std::vector<Eigen::Vector3d> points_world;  // NaN where not detected or without depth
    int detected = 0, lifted = 0;
  };
  std::vector<Candidate> candidates;
  {
    StageTimer::ScopedStage stage(timer, "lifting");
    const Eigen::Vector3d missing = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    for (const KeypointDetection& detection : detections) {
      const auto it = models_.find(detection.class_name);
      if (it == models_.end()) continue;
      const KeypointModel& model = it->second;
      if (detection.keypoints.size() != model.points_object.size()) {
        throw std::invalid_argument("KeypointPoseEstimator: detection of '" + detection.class_name + "' has " +
                                    std::to_string(detection.keypoints.size()) + " keypoints, its model has " +
                                    std::to_string(model.points_object.size()));
      }
      Candidate c{&detection, &model, std::vector<Eigen::Vector3d>(model.points_object.size(), missing)};
      for (size_t k = 0; k < detection.keypoints.size(); ++k) {
        const DetectedKeypoint& kp = detection.keypoints[k];
        if (kp.score < config_.min_keypoint_score) continue;
        ++c.detected;
        const auto p_camera = LiftKeypoint(frame.depth, K, kp.u, kp.v, config_.lifting);
        if (!p_camera) continue;
        ++c.lifted;
        c.points_world[k] = calibration.X_world_camera * *p_camera;
      }
      candidates.push_back(std::move(c));
    }
  }

  std::vector<ObjectPoseEstimate> estimates;
  StageTimer::ScopedStage stage(timer, "registration");
  for (const Candidate& c : candidates) {
    const RegistrationResult reg =
        RegisterWithCorrespondences(c.model->points_object, c.points_world, config_.registration);
    if (reg.status != RegistrationStatus::kOk) continue;
    const double cos_tilt = reg.X_target_source.linear()(2, 2);
    if (cos_tilt < std::cos(config_.max_tilt_rad)) continue;
    ObjectPoseEstimate& e = estimates.emplace_back();
    e.class_name = c.detection->class_name;
    e.score = c.detection->score;
    e.X_world_object = reg.X_target_source;
    e.pose = PlanarPoseFromIsometry(reg.X_target_source);
    e.num_keypoints_detected = c.detected;
    e.num_keypoints_lifted = c.lifted;
    e.inlier_keypoint_ids = reg.inliers;
    e.status = reg.status;
  }
  return estimates;
}

}  // namespace perception
