// Accurate docking on a fiducial marker (paper 002, Sec. 2.1.1 "Accurate Docking"): a proportional law at the docking
// camera's 20 Hz that drives the marker's pose in the robot frame toward the one recorded once at the calibrated
// docked position. The marker pose is taken to the base frame with the camera's stated mounting, and the reference
// was recorded through the same mounting, so a mounting error moves neither the goal nor the fixed point of the law:
// "it is not necessary to perform an accurate calibration of the camera's position". Holonomic: the swerve base
// closes the lateral, longitudinal and heading errors together.
#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "common/planar_pose.h"

namespace control {

struct MarkerDockingConfig {
  double linear_gain = 0.8;           // 1/s: twist = gain * pose error
  double angular_gain = 0.8;          // 1/s
  double max_linear_mps = 0.25;       // the docking speed (the paper makes it a parameter)
  double max_angular_radps = 0.35;
  // Floors of the commanded speeds while outside the tolerance: a proportional law's command shrinks with the error,
  // and a 350 kg base on four scrubbing wheels stops answering commands of a few mm/s long before the tolerance is
  // reached (the way deadband compensation works on real drives). 0: no floor.
  double min_linear_mps = 0.01;
  double min_angular_radps = 0.01;
  double position_tolerance_m = 0.005;  // docked when within both tolerances ...
  double yaw_tolerance_rad = 0.005;
  int settle_frames = 3;              // ... for this many consecutive frames (marker noise)
  int lost_frames = 10;               // frames without the marker before giving up (0.5 s at 20 Hz)
  double timeout_s = 40.0;
  // Keep the marker in view: far from the goal the heading follows the marker's bearing (relative to its bearing at
  // the reference) instead of the final heading, so turning never swings the camera off the marker; within this
  // distance of the goal the heading blends linearly into the docked heading. 0: always the docked heading (the
  // plain proportional law, which loses the marker from large attack angles).
  double bearing_blend_m = 0.3;
  // The translation turns the camera's line of sight to the marker at |v_perpendicular| / range; it is slowed so that this
  // stays within this share of max_angular_radps, so the heading can keep up and the marker stays in view.
  // 0: no limit.
  double line_of_sight_rate_share = 0.5;
  // Never closer to the marker than this share of the camera's distance to it at the reference: nearer, the marker
  // outgrows the camera's view (at the AIMM's docking camera, the bottom of the print leaves the image first). The
  // translation toward the marker is cut to what keeps that range. 0: no limit.
  double min_range_share = 0.95;

  // Throws ControllerConfigError (field = the member name) on a non-positive or non-finite value.
  void Validate() const;
};

// The base's pose error toward the docked pose, from the marker's pose in the base frame now and at the reference:
// X_base_goal = X_base_marker * X_base_marker_ref^-1, reduced to the ground plane (its x, y and yaw about base z).
common::PlanarPose DockingError(const Eigen::Isometry3d& X_base_marker, const Eigen::Isometry3d& X_base_marker_ref);

class MarkerDockingController {
 public:
  enum class State { kDocking, kDocked, kMarkerLost, kTimeout };

  struct Output {
    State state = State::kDocking;
    common::BodyTwist twist;        // zero unless kDocking with the marker in view
    common::PlanarPose error;       // the last error computed (base frame, toward the docked pose)
    double bearing_error_rad = 0.0;  // the marker's bearing from the camera minus its bearing at the reference
    bool marker_seen = false;       // this frame
    int missed_frames = 0;          // consecutive frames without the marker
  };

  // X_base_marker_ref: the marker pose in the base frame recorded at the docked position (through the same stated
  // camera mounting as the frames that follow). Throws ControllerConfigError from Validate.
  MarkerDockingController(MarkerDockingConfig config, const Eigen::Isometry3d& X_base_marker_ref);

  // One camera frame at time t (s): the marker's pose in the camera's optical frame when detected, and the camera's
  // stated mounting on the base. Terminal states (docked, marker lost, timeout) stay and command zero.
  Output Update(double t, const std::optional<Eigen::Isometry3d>& X_camera_marker, const Eigen::Isometry3d& X_base_camera);

  State state() const { return last_.state; }
  void Reset();
  const MarkerDockingConfig& config() const { return config_; }

 private:
  MarkerDockingConfig config_;
  Eigen::Isometry3d X_base_marker_ref_;
  std::optional<double> start_t_;
  int within_ = 0;
  Output last_;
};

const char* ToString(MarkerDockingController::State state);

}  // namespace control
