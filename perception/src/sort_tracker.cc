#include "perception/box_iou.h"
#include "perception/sort_tracker.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "hungarian_assignment.h"

namespace perception {
namespace {

using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;
using Matrix47d = Eigen::Matrix<double, 4, 7>;

void Require(bool ok, const char* field, const std::string& expected, double got) {
  if (!ok) {
    throw std::invalid_argument(std::string("SortConfig.") + field + ": expected " + expected + ", got " +
                                std::to_string(got));
  }
}

// SORT's convert_bbox_to_z: centre, area, aspect ratio.
Eigen::Vector4d BoxToMeasurement(const BoxDetection& b) {
  return {b.x + 0.5 * b.width, b.y + 0.5 * b.height, b.width * b.height, b.width / b.height};
}

// SORT's convert_x_to_bbox. Only called on states with s > 0 and r > 0.
void StateToBox(const Vector7d& x, BoxDetection* b) {
  const double w = std::sqrt(x(2) * x(3));
  const double h = x(2) / w;
  b->x = x(0) - 0.5 * w;
  b->y = x(1) - 0.5 * h;
  b->width = w;
  b->height = h;
}

bool StateIsBox(const Vector7d& x) { return x.allFinite() && x(2) > 0.0 && x(3) > 0.0; }

Matrix7d TransitionModel() {
  Matrix7d F = Matrix7d::Identity();
  F(0, 4) = F(1, 5) = F(2, 6) = 1.0;  // one frame per step
  return F;
}

Matrix47d MeasurementModel() {
  Matrix47d H = Matrix47d::Zero();
  H.leftCols<4>().setIdentity();
  return H;
}

// sort.py's KalmanBoxTracker noise, starting from filterpy's identity P, Q and R.
Eigen::Matrix4d MeasurementNoise() { return Eigen::Vector4d(1, 1, 10, 10).asDiagonal(); }  // R[2:, 2:] *= 10
Matrix7d InitialCovariance() {  // P[4:, 4:] *= 1000; P *= 10: the velocities are unobserved at birth
  return (Vector7d() << 10, 10, 10, 10, 1e4, 1e4, 1e4).finished().asDiagonal();
}
Matrix7d ProcessNoise() {  // Q[-1, -1] *= 0.01; Q[4:, 4:] *= 0.01
  return (Vector7d() << 1, 1, 1, 1, 0.01, 0.01, 1e-4).finished().asDiagonal();
}

}  // namespace

void SortConfig::Validate() const {
  Require(iou_threshold > 0.0 && iou_threshold <= 1.0, "iou_threshold", "in (0, 1]", iou_threshold);
  Require(max_age >= 0, "max_age", ">= 0", max_age);
  Require(min_hits >= 0, "min_hits", ">= 0", min_hits);
}

SortTracker::SortTracker(SortConfig config) : config_(config) { config_.Validate(); }

void SortTracker::Reset() {
  tracks_.clear();
  filters_.clear();
  frame_count_ = 0;
}

std::vector<SortTrack> SortTracker::Update(const std::vector<BoxDetection>& detections) {
  for (size_t d = 0; d < detections.size(); ++d) {
    const BoxDetection& b = detections[d];
    if (!(std::isfinite(b.x) && std::isfinite(b.y) && std::isfinite(b.width) && std::isfinite(b.height)) ||
        !(b.width > 0.0 && b.height > 0.0)) {
      throw std::invalid_argument("SortTracker::Update: detection " + std::to_string(d) +
                                  " must be finite with positive width and height");
    }
  }
  ++frame_count_;
  const Matrix7d F = TransitionModel(), Q = ProcessNoise();
  const Matrix47d H = MeasurementModel();

  // Predict. A track whose box degenerates is dropped, as sort.py drops NaN predictions.
  {
    size_t kept = 0;
    for (size_t t = 0; t < tracks_.size(); ++t) {
      Filter& f = filters_[t];
      if (f.x(6) + f.x(2) <= 0.0) f.x(6) = 0.0;  // the area must not go negative
      f.x = F * f.x;
      f.P = F * f.P * F.transpose() + Q;
      SortTrack& track = tracks_[t];
      ++track.age_since_update;
      track.detection_index = -1;
      if (!StateIsBox(f.x)) continue;
      StateToBox(f.x, &track.box);
      if (kept != t) {
        tracks_[kept] = std::move(tracks_[t]);
        filters_[kept] = filters_[t];
      }
      ++kept;
    }
    tracks_.resize(kept);
    filters_.resize(kept);
  }

  // Associate: rows are detections, columns tracks; maximise the total IoU over the allowed pairs.
  Eigen::MatrixXd cost(detections.size(), tracks_.size());
  for (size_t d = 0; d < detections.size(); ++d) {
    for (size_t t = 0; t < tracks_.size(); ++t) {
      const double iou = BoxIoU(detections[d], tracks_[t].box);
      const bool same_class = !config_.class_aware || detections[d].class_name == tracks_[t].class_name;
      cost(d, t) = same_class && iou >= config_.iou_threshold ? -iou : kForbiddenAssignment;
    }
  }
  const std::vector<int> assignment = MinCostAssignment(cost);

  // Correct the matched tracks (filterpy's update, Joseph form).
  const Eigen::Matrix4d R = MeasurementNoise();
  for (size_t d = 0; d < detections.size(); ++d) {
    if (assignment[d] < 0) continue;
    SortTrack& track = tracks_[assignment[d]];
    Filter& f = filters_[assignment[d]];
    const Eigen::Matrix4d S = H * f.P * H.transpose() + R;
    const Eigen::Matrix<double, 7, 4> K = S.ldlt().solve(H * f.P).transpose();
    f.x += K * (BoxToMeasurement(detections[d]) - H * f.x);
    const Matrix7d I_KH = Matrix7d::Identity() - K * H;
    f.P = I_KH * f.P * I_KH.transpose() + K * R * K.transpose();
    if (!config_.class_aware) track.class_name = detections[d].class_name;
    // A correction can in principle leave a degenerate box; keep the detection's then, until the next predict.
    if (StateIsBox(f.x)) {
      StateToBox(f.x, &track.box);
    } else {
      track.box.x = detections[d].x, track.box.y = detections[d].y;
      track.box.width = detections[d].width, track.box.height = detections[d].height;
    }
    track.box.class_name = track.class_name;
    track.box.score = detections[d].score;
    ++track.hits;
    track.age_since_update = 0;
    track.confirmed = track.confirmed || track.hits >= config_.min_hits;
    track.detection_index = static_cast<int>(d);
  }

  // Start a track per unassociated detection.
  for (size_t d = 0; d < detections.size(); ++d) {
    if (assignment[d] >= 0) continue;
    SortTrack track;
    track.id = next_id_++;
    track.class_name = detections[d].class_name;
    track.box = detections[d];
    track.hits = 1;
    track.age_since_update = 0;
    track.confirmed = track.hits >= config_.min_hits;
    track.detection_index = static_cast<int>(d);
    Filter f;
    f.x.setZero();
    f.x.head<4>() = BoxToMeasurement(detections[d]);
    f.P = InitialCovariance();
    tracks_.push_back(std::move(track));
    filters_.push_back(f);
  }

  std::vector<SortTrack> output;
  for (const SortTrack& track : tracks_) {
    if (track.age_since_update == 0 && (track.confirmed || frame_count_ <= config_.min_hits)) {
      output.push_back(track);
    }
  }

  // Delete the tracks unmatched for too long.
  {
    size_t kept = 0;
    for (size_t t = 0; t < tracks_.size(); ++t) {
      if (tracks_[t].age_since_update > config_.max_age) continue;
      if (kept != t) {
        tracks_[kept] = std::move(tracks_[t]);
        filters_[kept] = filters_[t];
      }
      ++kept;
    }
    tracks_.resize(kept);
    filters_.resize(kept);
  }
  return output;
}

}  // namespace perception
