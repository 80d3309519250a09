// Robust rigid registration of a class's benchmark keypoint set onto lifted keypoints with KNOWN
// correspondences, tolerant to >= 50% outliers and missing points. Follows the reference paper, section
// III-C, which uses TEASER++ (Yang et al. 2020): max-clique pruning on pairwise-distance invariants, then
// GNC-TLS (Yang et al. 2020, "Graduated Non-Convexity for Robust Spatial Perception"), then a refit.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "common/planar_pose.h"

namespace perception {

struct RegistrationConfig {
  double noise_bound_m = 0.06;  // max residual of an inlier after alignment
  int min_inliers = 4;          // >= 3 for a rigid transform; 3 points fix a pose exactly and leave no
                                // redundancy to expose a wrong one, so 4 by default
  int max_gnc_iterations = 100;
  double gnc_factor = 1.4;  // growth of the GNC control parameter per iteration, > 1
};

enum class RegistrationStatus {
  kOk,
  kTooFewPoints,   // fewer than min_inliers finite correspondences
  kTooFewInliers,  // consensus smaller than min_inliers
  kDegenerate,     // inliers collinear or coincident: rotation is not determined
};

const char* ToString(RegistrationStatus status);

struct RegistrationResult {
  RegistrationStatus status = RegistrationStatus::kTooFewPoints;
  std::string message;                                                // why it failed, empty on kOk
  Eigen::Isometry3d X_target_source = Eigen::Isometry3d::Identity();  // target = X * source
  std::vector<int> inliers;                                           // indices into source/target, increasing
  double rms_residual_m = 0.0;                                        // over the inliers, after the refit
};

// Throws std::invalid_argument naming the first bad field (noise_bound_m > 0, min_inliers >= 3,
// max_gnc_iterations >= 0, gnc_factor > 1).
void Validate(const RegistrationConfig& config);

// Finds X_target_source with target[i] ~ X * source[i] for the inliers. A pair whose source or target
// has a non-finite coordinate counts as missing (e.g. a keypoint without depth) and is never an inlier.
// Every maximum clique is a hypothesis (and, when GNC-TLS rejects some of its members, so is the clique
// less each member in turn); inliers are the valid points within noise_bound_m of its estimate, and the
// hypothesis with the lowest truncated-least-squares cost is refitted on them.
// Throws std::invalid_argument on a size mismatch, more than 64 pairs, or an invalid config.
RegistrationResult RegisterWithCorrespondences(const std::vector<Eigen::Vector3d>& source,
                                               const std::vector<Eigen::Vector3d>& target,
                                               const RegistrationConfig& config);

// Ground-plane pose (x, y, yaw) of an object: yaw of its x axis projected on the ground, wrapped.
common::PlanarPose PlanarPoseFromIsometry(const Eigen::Isometry3d& X_world_object);

}  // namespace perception
