// Multi-object tracking of planar furniture poses: one Kalman filter per object over
// (x, y, yaw, vx, vy, yaw_rate) with constant-velocity prediction, greedy nearest-first association,
// birth and deletion. Follows the reference paper, section III-D (tracking management, Eq. 6).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "common/planar_pose.h"

namespace perception {

struct TrackerConfig {
  double max_speed_mps = 0.5;           // fastest an object moves; widens the gate while a track goes unseen
  double gate_base_m = 0.3;             // gate right after an update
  double gate_max_m = 2.0;              // the gate stops growing here, so a long-lost track cannot grab a far object
  double yaw_gate_base_rad = 0.6;       // yaw gate right after an update ...
  double max_yaw_rate_radps = 0.6;      // ... widened at the fastest turn rate, so a wrong-yaw registration of
                                        // another object cannot capture a track that has gone unseen
  bool class_aware_association = true;  // a measurement only updates a track of its class (majority vote)
  double birth_min_score = 0.5;         // unmatched measurements below this do not start a track
  int confirm_hits = 3;                 // matched measurements (the birth one included) before a track is confirmed
  int max_missed_frames = 90;           // deleted after more consecutive misses than this: 6 s at 15 Hz. In
                                        // track_occluded_chair a 3 s full occlusion costs 5 s without a pose,
                                        // counting the partial views on either side that give none
  double accel_noise_mps2 = 0.5;        // white linear acceleration, per axis
  double yaw_accel_noise_radps2 = 1.0;  // white angular acceleration
  double meas_sigma_xy_m = 0.03;
  double meas_sigma_yaw_rad = 0.06;
  double initial_velocity_sigma_mps = 0.5;
  double initial_yaw_rate_sigma_radps = 0.5;
  // A pose from few keypoints is less accurate: its measurement noise is scaled by
  // sqrt(full_quality_inliers / num_inliers) when fewer keypoints support it.
  int full_quality_inliers = 8;
  // While a track goes unseen its yaw rate decays with this time constant: turns are short manoeuvres,
  // and integrating a yaw rate over a 3 s occlusion would spin the estimate (linear velocity is kept,
  // as in the reference's constant-velocity prediction).
  double coast_yaw_rate_decay_s = 1.0;
};

struct PoseMeasurement {
  std::string class_name;
  double score = 0.0;
  common::PlanarPose pose;  // world frame
  int num_inliers = 0;      // keypoints supporting the pose; 0: unknown, treated as full quality
};

struct Track {
  int id = 0;
  std::string class_name;     // majority vote over the matched measurements
  common::PlanarPose pose;    // filtered; the prediction when unmatched this frame
  double vx = 0.0, vy = 0.0;  // m/s, world frame
  double yaw_rate = 0.0;      // rad/s
  int hits = 0;
  int missed_frames = 0;           // consecutive updates without a match
  bool confirmed = false;          // stays true once reached
  double last_update_stamp = 0.0;  // s, last matched measurement
};

class ConstantVelocityTracker {
 public:
  // Throws std::invalid_argument naming the first bad field (negative speed, non-positive gate or sigma,
  // confirm_hits < 1, max_missed_frames < 0).
  explicit ConstantVelocityTracker(TrackerConfig config = {});

  // Predicts every track to `stamp`, associates, corrects, starts and deletes tracks.
  // Throws std::invalid_argument if stamp is earlier than the previous one or a pose is not finite.
  const std::vector<Track>& Update(double stamp, const std::vector<PoseMeasurement>& measurements);
  const std::vector<Track>& tracks() const { return tracks_; }
  void Reset();

 private:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  struct Filter {  // kept parallel to tracks_
    Vector6d x;
    Matrix6d P;
    std::map<std::string, int> class_votes;
  };

  void Predict(Filter& filter, double dt) const;
  void Correct(Filter& filter, const common::PlanarPose& z, int num_inliers) const;
  void Birth(double stamp, const PoseMeasurement& m);

  TrackerConfig config_;
  std::vector<Track> tracks_;
  std::vector<Filter> filters_;
  int next_id_ = 1;
  bool has_stamp_ = false;
  double stamp_ = 0.0;
};

}  // namespace perception
