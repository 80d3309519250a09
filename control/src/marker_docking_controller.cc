#include "control/marker_docking_controller.h"

#include <algorithm>
#include <cmath>

#include "control/planar_controller.h"

namespace control {

void MarkerDockingConfig::Validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw ControllerConfigError(name, std::string(name) + " must be > 0 and finite");
  };
  positive(linear_gain, "linear_gain");
  positive(angular_gain, "angular_gain");
  positive(max_linear_mps, "max_linear_mps");
  positive(max_angular_radps, "max_angular_radps");
  positive(position_tolerance_m, "position_tolerance_m");
  if (!(min_linear_mps >= 0.0) || !(min_linear_mps <= max_linear_mps)) {
    throw ControllerConfigError("min_linear_mps", "min_linear_mps must lie within [0, max_linear_mps]");
  }
  if (!(min_angular_radps >= 0.0) || !(min_angular_radps <= max_angular_radps)) {
    throw ControllerConfigError("min_angular_radps", "min_angular_radps must lie within [0, max_angular_radps]");
  }
  positive(yaw_tolerance_rad, "yaw_tolerance_rad");
  positive(timeout_s, "timeout_s");
  if (!(line_of_sight_rate_share >= 0.0) || !std::isfinite(line_of_sight_rate_share)) {
    throw ControllerConfigError("line_of_sight_rate_share", "line_of_sight_rate_share must be >= 0 and finite");
  }
  if (!(min_range_share >= 0.0) || !(min_range_share <= 1.0)) {
    throw ControllerConfigError("min_range_share", "min_range_share must lie within [0, 1]");
  }
  if (!(bearing_blend_m >= 0.0) || !std::isfinite(bearing_blend_m)) {
    throw ControllerConfigError("bearing_blend_m", "bearing_blend_m must be >= 0 and finite");
  }
  if (settle_frames < 1) throw ControllerConfigError("settle_frames", "settle_frames must be >= 1");
  if (lost_frames < 1) throw ControllerConfigError("lost_frames", "lost_frames must be >= 1");
}

common::PlanarPose DockingError(const Eigen::Isometry3d& X_base_marker, const Eigen::Isometry3d& X_base_marker_ref) {
  const Eigen::Isometry3d X_base_goal = X_base_marker * X_base_marker_ref.inverse();
  const Eigen::Matrix3d& R = X_base_goal.linear();
  return {X_base_goal.translation().x(), X_base_goal.translation().y(), std::atan2(R(1, 0), R(0, 0))};
}

MarkerDockingController::MarkerDockingController(MarkerDockingConfig config, const Eigen::Isometry3d& X_base_marker_ref)
    : config_(config), X_base_marker_ref_(X_base_marker_ref) {
  config_.Validate();
}

void MarkerDockingController::Reset() {
  start_t_.reset();
  within_ = 0;
  last_ = Output{};
}

MarkerDockingController::Output MarkerDockingController::Update(double t,
                                                                const std::optional<Eigen::Isometry3d>& X_camera_marker,
                                                                const Eigen::Isometry3d& X_base_camera) {
  if (!start_t_) start_t_ = t;
  Output out = last_;
  out.twist = {};
  out.marker_seen = X_camera_marker.has_value();
  if (out.state != State::kDocking) return last_ = out;
  if (!X_camera_marker) {
    // Stand still rather than drive on a stale error: the marker may be back next frame.
    ++out.missed_frames;
    within_ = 0;
    if (out.missed_frames >= config_.lost_frames) out.state = State::kMarkerLost;
  } else {
    out.missed_frames = 0;
    const Eigen::Isometry3d X_base_marker = X_base_camera * *X_camera_marker;
    out.error = DockingError(X_base_marker, X_base_marker_ref_);
    // Bearings seen from the camera (what decides whether the marker stays in the image), in the base frame.
    const Eigen::Vector3d camera = X_base_camera.translation();
    const Eigen::Vector3d p = X_base_marker.translation() - camera, p_ref = X_base_marker_ref_.translation() - camera;
    out.bearing_error_rad = common::AngleDiff(std::atan2(p.y(), p.x()), std::atan2(p_ref.y(), p_ref.x()));
    const double distance = std::hypot(out.error.x, out.error.y);
    const bool within = distance <= config_.position_tolerance_m && std::abs(out.error.yaw) <= config_.yaw_tolerance_rad;
    within_ = within ? within_ + 1 : 0;
    if (within_ >= config_.settle_frames) {
      out.state = State::kDocked;
    } else {
      // Proportional on each axis; the linear part scaled as a vector so the base heads straight for the goal.
      double vx = config_.linear_gain * out.error.x, vy = config_.linear_gain * out.error.y;
      const double speed = std::hypot(vx, vy);
      if (distance > config_.position_tolerance_m && speed > 0.0 && speed < config_.min_linear_mps) {
        vx *= config_.min_linear_mps / speed;
        vy *= config_.min_linear_mps / speed;
      }
      if (speed > config_.max_linear_mps) {
        vx *= config_.max_linear_mps / speed;
        vy *= config_.max_linear_mps / speed;
      }
      const double range = std::hypot(p.x(), p.y());
      const double min_range = config_.min_range_share * std::hypot(p_ref.x(), p_ref.y());
      if (range > 1e-6) {
        // The closing speed toward the marker, cut so that the range does not drop below min_range within a frame
        // at the proportional rate.
        const double ux = p.x() / range, uy = p.y() / range;
        const double toward = vx * ux + vy * uy;
        const double allowed = std::max(0.0, config_.linear_gain * (range - min_range));
        if (toward > allowed) {
          vx -= (toward - allowed) * ux;
          vy -= (toward - allowed) * uy;
        }
      }
      if (config_.line_of_sight_rate_share > 0.0 && range > 1e-6) {
        const double v_perpendicular = std::abs(vx * p.y() - vy * p.x()) / range;
        const double allowed = config_.line_of_sight_rate_share * config_.max_angular_radps * range;
        if (v_perpendicular > allowed) {
          vx *= allowed / v_perpendicular;
          vy *= allowed / v_perpendicular;
        }
      }
      // Heading: the marker's bearing far out, the docked heading near the goal (see bearing_blend_m).
      const double blend = config_.bearing_blend_m > 0.0 ? std::clamp(1.0 - distance / config_.bearing_blend_m, 0.0, 1.0) : 1.0;
      const double heading_error = blend * out.error.yaw + (1.0 - blend) * out.bearing_error_rad;
      double wz = std::clamp(config_.angular_gain * heading_error, -config_.max_angular_radps,
                             config_.max_angular_radps);
      if (std::abs(heading_error) > config_.yaw_tolerance_rad && std::abs(wz) < config_.min_angular_radps) {
        wz = std::copysign(config_.min_angular_radps, heading_error);
      }
      out.twist = {vx, vy, wz};
    }
  }
  if (out.state == State::kDocking && t - *start_t_ > config_.timeout_s) {
    out.state = State::kTimeout;
    out.twist = {};
  }
  return last_ = out;
}

const char* ToString(MarkerDockingController::State state) {
  switch (state) {
    case MarkerDockingController::State::kDocking: return "docking";
    case MarkerDockingController::State::kDocked: return "docked";
    case MarkerDockingController::State::kMarkerLost: return "marker_lost";
    case MarkerDockingController::State::kTimeout: return "timeout";
  }
  return "?";
}

}  // namespace control
