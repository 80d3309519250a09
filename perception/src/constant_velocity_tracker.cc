#include "perception/constant_velocity_tracker.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace perception {

ConstantVelocityTracker::ConstantVelocityTracker(TrackerConfig config) : config_(config) {
  const auto require = [](bool ok, const char* field, const char* expected, double got) {
    if (!ok) {
      throw std::invalid_argument(std::string("TrackerConfig.") + field + ": expected " + expected + ", got " +
                                  std::to_string(got));
    }
  };
  const TrackerConfig& c = config_;
  require(c.max_speed_mps >= 0.0, "max_speed_mps", ">= 0", c.max_speed_mps);
  require(c.gate_base_m > 0.0, "gate_base_m", "> 0", c.gate_base_m);
  require(c.gate_max_m >= c.gate_base_m, "gate_max_m", ">= gate_base_m", c.gate_max_m);
  require(c.yaw_gate_base_rad > 0.0, "yaw_gate_base_rad", "> 0", c.yaw_gate_base_rad);
  require(c.full_quality_inliers >= 1, "full_quality_inliers", ">= 1", c.full_quality_inliers);
  require(c.coast_yaw_rate_decay_s > 0.0, "coast_yaw_rate_decay_s", "> 0", c.coast_yaw_rate_decay_s);
  require(c.max_yaw_rate_radps >= 0.0, "max_yaw_rate_radps", ">= 0", c.max_yaw_rate_radps);
  require(c.confirm_hits >= 1, "confirm_hits", ">= 1", c.confirm_hits);
  require(c.max_missed_frames >= 0, "max_missed_frames", ">= 0", c.max_missed_frames);
  require(c.accel_noise_mps2 > 0.0, "accel_noise_mps2", "> 0", c.accel_noise_mps2);
  require(c.yaw_accel_noise_radps2 > 0.0, "yaw_accel_noise_radps2", "> 0", c.yaw_accel_noise_radps2);
  require(c.meas_sigma_xy_m > 0.0, "meas_sigma_xy_m", "> 0", c.meas_sigma_xy_m);
  require(c.meas_sigma_yaw_rad > 0.0, "meas_sigma_yaw_rad", "> 0", c.meas_sigma_yaw_rad);
  require(c.initial_velocity_sigma_mps > 0.0, "initial_velocity_sigma_mps", "> 0", c.initial_velocity_sigma_mps);
  require(c.initial_yaw_rate_sigma_radps > 0.0, "initial_yaw_rate_sigma_radps", "> 0", c.initial_yaw_rate_sigma_radps);
}

void ConstantVelocityTracker::Reset() {
  tracks_.clear();
  filters_.clear();
  next_id_ = 1;
  has_stamp_ = false;
  stamp_ = 0.0;
}

void ConstantVelocityTracker::Predict(Filter& f, double dt) const {
  Matrix6d F = Matrix6d::Identity();
  F(0, 3) = F(1, 4) = F(2, 5) = dt;  // Eq. 6
  // Piecewise-constant white acceleration (Bar-Shalom): G = [dt^2/2, dt], Q = G G^T sigma^2 per axis.
  Matrix6d Q = Matrix6d::Zero();
  const double sigma2[3] = {config_.accel_noise_mps2 * config_.accel_noise_mps2,
                            config_.accel_noise_mps2 * config_.accel_noise_mps2,
                            config_.yaw_accel_noise_radps2 * config_.yaw_accel_noise_radps2};
  for (int i = 0; i < 3; ++i) {
    Q(i, i) = 0.25 * dt * dt * dt * dt * sigma2[i];
    Q(i, i + 3) = Q(i + 3, i) = 0.5 * dt * dt * dt * sigma2[i];
    Q(i + 3, i + 3) = dt * dt * sigma2[i];
  }
  f.x = F * f.x;
  f.x(2) = common::WrapAngle(f.x(2));
  f.P = F * f.P * F.transpose() + Q;
}

void ConstantVelocityTracker::Correct(Filter& f, const common::PlanarPose& z, int num_inliers) const {
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.leftCols<3>().setIdentity();
  const double quality = num_inliers > 0 && num_inliers < config_.full_quality_inliers
                             ? static_cast<double>(config_.full_quality_inliers) / num_inliers
                             : 1.0;  // variance scale
  const Eigen::Vector3d R_diag(quality * config_.meas_sigma_xy_m * config_.meas_sigma_xy_m,
                               quality * config_.meas_sigma_xy_m * config_.meas_sigma_xy_m,
                               quality * config_.meas_sigma_yaw_rad * config_.meas_sigma_yaw_rad);
  // The yaw innovation is taken the short way round so crossing +-pi is a small correction.
  const Eigen::Vector3d innovation(z.x - f.x(0), z.y - f.x(1), common::AngleDiff(z.yaw, f.x(2)));
  const Eigen::Matrix3d S = H * f.P * H.transpose() + Eigen::Matrix3d(R_diag.asDiagonal());
  const Eigen::Matrix<double, 6, 3> K = S.ldlt().solve(H * f.P).transpose();
  f.x += K * innovation;
  f.x(2) = common::WrapAngle(f.x(2));
  // Joseph form keeps P symmetric positive definite over long runs.
  const Matrix6d I_KH = Matrix6d::Identity() - K * H;
  f.P = I_KH * f.P * I_KH.transpose() + K * R_diag.asDiagonal() * K.transpose();
}

void ConstantVelocityTracker::Birth(double stamp, const PoseMeasurement& m) {
  Filter f;
  f.x << m.pose.x, m.pose.y, common::WrapAngle(m.pose.yaw), 0.0, 0.0, 0.0;
  const double sv = config_.initial_velocity_sigma_mps, sw = config_.initial_yaw_rate_sigma_radps;
  const double sxy = config_.meas_sigma_xy_m, syaw = config_.meas_sigma_yaw_rad;
  f.P = Vector6d(sxy * sxy, sxy * sxy, syaw * syaw, sv * sv, sv * sv, sw * sw).asDiagonal();
  f.class_votes[m.class_name] = 1;
  Track t;
  t.id = next_id_++;
  t.class_name = m.class_name;
  t.hits = 1;
  t.confirmed = t.hits >= config_.confirm_hits;
  t.last_update_stamp = stamp;
  tracks_.push_back(t);
  filters_.push_back(f);
}

const std::vector<Track>& ConstantVelocityTracker::Update(double stamp,
                                                          const std::vector<PoseMeasurement>& measurements) {
  if (has_stamp_ && stamp < stamp_) {
    throw std::invalid_argument("ConstantVelocityTracker::Update: stamp " + std::to_string(stamp) +
                                " s is earlier than the previous " + std::to_string(stamp_) + " s");
  }
  for (const PoseMeasurement& m : measurements) {
    if (!std::isfinite(m.pose.x) || !std::isfinite(m.pose.y) || !std::isfinite(m.pose.yaw)) {
      throw std::invalid_argument("ConstantVelocityTracker::Update: non-finite pose in a '" + m.class_name +
                                  "' measurement");
    }
  }
  const double dt = has_stamp_ ? stamp - stamp_ : 0.0;
  has_stamp_ = true;
  stamp_ = stamp;
  for (Filter& f : filters_) Predict(f, dt);

  // Greedy bipartite matching: globally shortest predicted-to-measured xy distance first. The gate grows
  // with the time a track has gone unseen, at the fastest speed an object can move, up to gate_max_m.
  // Matching within a class keeps a chair's track from jumping to the table it passes.
  std::vector<std::tuple<double, size_t, size_t>> pairs;  // (distance, track, measurement)
  for (size_t t = 0; t < tracks_.size(); ++t) {
    const double gate = std::min(config_.gate_max_m, config_.gate_base_m + config_.max_speed_mps *
                                                                             (stamp - tracks_[t].last_update_stamp));
    const double yaw_gate = config_.yaw_gate_base_rad + config_.max_yaw_rate_radps * (stamp - tracks_[t].last_update_stamp);
    for (size_t m = 0; m < measurements.size(); ++m) {
      if (config_.class_aware_association && measurements[m].class_name != tracks_[t].class_name) continue;
      if (std::abs(common::AngleDiff(measurements[m].pose.yaw, filters_[t].x(2))) > yaw_gate) continue;
      const double d = std::hypot(measurements[m].pose.x - filters_[t].x(0), measurements[m].pose.y - filters_[t].x(1));
      if (d <= gate) pairs.emplace_back(d, t, m);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> track_matched(tracks_.size(), false), meas_matched(measurements.size(), false);
  for (const auto& [d, t, m] : pairs) {
    if (track_matched[t] || meas_matched[m]) continue;
    track_matched[t] = meas_matched[m] = true;
    Filter& f = filters_[t];
    Correct(f, measurements[m].pose, measurements[m].num_inliers);
    Track& track = tracks_[t];
    const int votes = ++f.class_votes[measurements[m].class_name];
    if (votes > f.class_votes[track.class_name]) track.class_name = measurements[m].class_name;
    ++track.hits;
    track.missed_frames = 0;
    track.confirmed = track.confirmed || track.hits >= config_.confirm_hits;
    track.last_update_stamp = stamp;
  }

  for (size_t t = 0; t < tracks_.size(); ++t) {
    if (!track_matched[t] && dt > 0.0) filters_[t].x(5) *= std::exp(-dt / config_.coast_yaw_rate_decay_s);
  }
  for (size_t t = tracks_.size(); t-- > 0;) {
    if (track_matched[t] || ++tracks_[t].missed_frames <= config_.max_missed_frames) continue;
    tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(t));
    filters_.erase(filters_.begin() + static_cast<std::ptrdiff_t>(t));
  }
  for (size_t m = 0; m < measurements.size(); ++m) {
    if (!meas_matched[m] && measurements[m].score >= config_.birth_min_score) Birth(stamp, measurements[m]);
  }

  for (size_t t = 0; t < tracks_.size(); ++t) {
    const Vector6d& x = filters_[t].x;
    tracks_[t].pose = {x(0), x(1), x(2)};
    tracks_[t].vx = x(3);
    tracks_[t].vy = x(4);
    tracks_[t].yaw_rate = x(5);
  }
  return tracks_;
}

}  // namespace perception
