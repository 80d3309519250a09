#include "control/marker_docking_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "config_checks.h"

namespace control {
namespace {

void RequirePositiveCount(const char* key, int value) {
  if (value < 1) throw ControllerConfigError(key, std::string(key) + " must be >= 1, got " + std::to_string(value));
}

bool IsFiniteRigid(const Eigen::Isometry3d& X) {
  if (!X.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = X.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0;
}

}  // namespace

common::PlanarPose GroundPlanePose(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.linear();
  return {X.translation().x(), X.translation().y(), std::atan2(R(1, 0), R(0, 0))};
}

void MarkerDockingConfig::Validate() const {
  RequirePositive("k_x_per_s", k_x_per_s);
  RequirePositive("k_y_per_s", k_y_per_s);
  RequirePositive("k_yaw_per_s", k_yaw_per_s);
  RequirePositive("max_vx_mps", max_vx_mps);
  RequirePositive("max_vy_mps", max_vy_mps);
  RequirePositive("max_wz_radps", max_wz_radps);
  RequirePositive("position_tolerance_m", position_tolerance_m);
  RequirePositive("yaw_tolerance_rad", yaw_tolerance_rad);
  RequirePositiveCount("settle_frames", settle_frames);
  RequirePositiveCount("max_missed_frames", max_missed_frames);
  RequirePositive("timeout_s", timeout_s);
}

MarkerDockingController::MarkerDockingController(const Eigen::Isometry3d& X_base_marker_ref,
                                                 MarkerDockingConfig config)
    : config_(config) {
  config_.Validate();
  SetReference(X_base_marker_ref);
}

Eigen::Isometry3d MarkerDockingController::RecordReference(const Eigen::Isometry3d& X_camera_marker,
                                                           const Eigen::Isometry3d& X_base_camera) {
  return X_base_camera * X_camera_marker;
}

void MarkerDockingController::SetReference(const Eigen::Isometry3d& X_base_marker_ref) {
  if (!IsFiniteRigid(X_base_marker_ref))
    throw std::invalid_argument("MarkerDockingController: X_base_marker_ref must be a finite rigid transform");
  X_base_marker_ref_ = X_base_marker_ref;
}

void MarkerDockingController::Reset() {
  status_ = Status::kDocking;
  started_ = false;
  start_t_ = last_t_ = 0.0;
  missed_ = 0;
  within_ = 0;
}

std::string MarkerDockingController::StatusName(Status status) {
  switch (status) {
    case Status::kDocking:
      return "docking";
    case Status::kDocked:
      return "docked";
    case Status::kMarkerLost:
      return "marker_lost";
    case Status::kTimeout:
      return "timeout";
  }
  return "unknown";
}

MarkerDockingController::Output MarkerDockingController::Update(const std::optional<Eigen::Isometry3d>& X_camera_marker,
                                                                const Eigen::Isometry3d& X_base_camera, double t) {
  if (!std::isfinite(t)) throw std::invalid_argument("MarkerDockingController::Update: t must be finite");
  if (started_ && t < last_t_)
    throw std::invalid_argument("MarkerDockingController::Update: t went backward (" + std::to_string(t) + " < " +
                                std::to_string(last_t_) + ")");
  if (!IsFiniteRigid(X_base_camera))
    throw std::invalid_argument("MarkerDockingController::Update: X_base_camera must be a finite rigid transform");
  if (X_camera_marker && !IsFiniteRigid(*X_camera_marker))
    throw std::invalid_argument("MarkerDockingController::Update: X_camera_marker must be a finite rigid transform");
  if (!started_) {
    started_ = true;
    start_t_ = t;
  }
  last_t_ = t;

  Output out;
  out.marker_seen = X_camera_marker.has_value();
  missed_ = out.marker_seen ? 0 : missed_ + 1;
  out.missed_frames = missed_;
  if (status_ == Status::kMarkerLost || status_ == Status::kTimeout) {
    out.status = status_;
    return out;
  }

  if (!out.marker_seen) {
    // Stop at once: driving on a stale error would take the marker further out of view. A docked base stands
    // still anyway and stays docked.
    within_ = 0;
    if (status_ == Status::kDocking && missed_ >= config_.max_missed_frames) status_ = Status::kMarkerLost;
    if (status_ == Status::kDocking && t - start_t_ > config_.timeout_s) status_ = Status::kTimeout;
    out.status = status_;
    return out;
  }

  // Where the base stands when docked, seen from where it stands now. A wrong X_base_camera E conjugates this
  // transform (E X E^-1) without changing where it is the identity, which is why no accurate calibration is needed.
  const Eigen::Isometry3d X_base_marker = X_base_camera * *X_camera_marker;
  const Eigen::Isometry3d X_base_dock = X_base_marker * X_base_marker_ref_.inverse();
  const common::PlanarPose e = GroundPlanePose(X_base_dock);
  out.error_x_m = e.x;
  out.error_y_m = e.y;
  out.error_yaw_rad = e.yaw;

  const double band = status_ == Status::kDocked ? 2.0 : 1.0;
  const bool within = std::hypot(e.x, e.y) <= band * config_.position_tolerance_m &&
                      std::abs(e.yaw) <= band * config_.yaw_tolerance_rad;
  if (status_ == Status::kDocked) {
    if (!within) {
      status_ = Status::kDocking;
      within_ = 0;
    }
  } else {
    within_ = within ? within_ + 1 : 0;
    if (within_ >= config_.settle_frames) status_ = Status::kDocked;
  }
  if (status_ == Status::kDocking && t - start_t_ > config_.timeout_s) status_ = Status::kTimeout;
  out.status = status_;
  if (status_ != Status::kDocking) return out;

  out.twist.vx = std::clamp(config_.k_x_per_s * e.x, -config_.max_vx_mps, config_.max_vx_mps);
  out.twist.vy = std::clamp(config_.k_y_per_s * e.y, -config_.max_vy_mps, config_.max_vy_mps);
  out.twist.wz = std::clamp(config_.k_yaw_per_s * e.yaw, -config_.max_wz_radps, config_.max_wz_radps);
  return out;
}

void UndockingConfig::Validate() const {
  RequirePositive("distance_m", distance_m);
  RequirePositive("speed_mps", speed_mps);
  RequirePositive("k_heading_per_s", k_heading_per_s);
  RequirePositive("k_lateral_per_s", k_lateral_per_s);
  RequirePositive("max_wz_radps", max_wz_radps);
  RequirePositive("max_vy_mps", max_vy_mps);
  RequirePositive("tolerance_m", tolerance_m);
}

UndockingController::UndockingController(UndockingConfig config) : config_(config) { config_.Validate(); }

void UndockingController::Start(const common::PlanarPose& docked) {
  if (!std::isfinite(docked.x) || !std::isfinite(docked.y) || !std::isfinite(docked.yaw))
    throw std::invalid_argument("UndockingController::Start: pose must be finite");
  start_ = docked;
  done_ = false;
}

std::string UndockingController::StatusName(Status status) {
  return status == Status::kUndocked ? "undocked" : "undocking";
}

UndockingController::Output UndockingController::Update(const common::PlanarPose& pose) {
  if (!start_) throw std::logic_error("UndockingController::Update called before Start");
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw))
    throw std::invalid_argument("UndockingController::Update: pose must be finite");
  // Position relative to the docked pose, in the docked frame: backing out is -x.
  const double c = std::cos(start_->yaw), s = std::sin(start_->yaw);
  const double dx = pose.x - start_->x, dy = pose.y - start_->y;
  const double along = c * dx + s * dy, lateral = -s * dx + c * dy;
  Output out;
  out.remaining_m = config_.distance_m + along;  // along is negative while backing
  if (done_ || out.remaining_m <= config_.tolerance_m) {
    done_ = true;
    out.status = Status::kUndocked;
    return out;
  }
  // Back at speed, slowing near the end (1/s times the distance left, at least 2 cm/s so it finishes); hold the
  // docked line and heading.
  const double v_back = -std::min(config_.speed_mps, std::max(0.02, 1.0 * out.remaining_m));
  const double heading_error = common::AngleDiff(start_->yaw, pose.yaw);
  const double v_lat_docked = std::clamp(-config_.k_lateral_per_s * lateral, -config_.max_vy_mps, config_.max_vy_mps);
  // Docked-frame velocity (v_back, v_lat_docked) into the body frame (rotated by -heading difference).
  const double rel = pose.yaw - start_->yaw;
  const double cr = std::cos(rel), sr = std::sin(rel);
  out.twist.vx = cr * v_back + sr * v_lat_docked;
  out.twist.vy = -sr * v_back + cr * v_lat_docked;
  out.twist.wz = std::clamp(config_.k_heading_per_s * heading_error, -config_.max_wz_radps, config_.max_wz_radps);
  return out;
}

}  // namespace control
