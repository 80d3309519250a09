// Accurate docking of the AIMM on a fiducial marker (paper 002, Sec. 2.1.1 "Accurate Docking"): proportional control,
// at the docking camera's 20 Hz, of the marker's pose in the base frame toward the one recorded once at the docked
// position. The camera extrinsic is only stated roughly: its error cancels against the recorded reference.
// Undocking (Sec. 2.4, "the same concept of docking but in the inverse way") drives back a set distance.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "common/planar_pose.h"

namespace control {

struct MarkerDockingConfig {
  // Twist = clamp(K * error) per axis, the error being the docked pose in the current base frame.
  double k_x_per_s = 0.8;
  double k_y_per_s = 0.8;
  double k_yaw_per_s = 1.0;
  double max_vx_mps = 0.15;  // docking speeds: slow, the marker must stay in the camera's view
  double max_vy_mps = 0.10;
  double max_wz_radps = 0.20;
  // Docked when both errors are within these for settle_frames consecutive frames; docking resumes when one
  // exceeds twice its tolerance (hysteresis, so estimate noise does not restart the base).
  double position_tolerance_m = 0.005;
  double yaw_tolerance_rad = 0.005;
  int settle_frames = 3;
  // The base stops at once on a missed frame; marker_lost after this many consecutive ones (10 = 0.5 s at 20 Hz).
  int max_missed_frames = 10;
  double timeout_s = 60.0;  // from the first Update after construction or Reset

  // Throws ControllerConfigError (field = the member name) on a non-positive or non-finite value.
  void Validate() const;
};

class MarkerDockingController {
 public:
  enum class Status { kDocking, kDocked, kMarkerLost, kTimeout };

  struct Output {
    Status status = Status::kDocking;
    common::BodyTwist twist;  // base frame; zero unless docking with the marker seen this frame
    // The docked pose in the current base frame (x, y, yaw on the ground plane): what is left to drive.
    double error_x_m = 0.0, error_y_m = 0.0, error_yaw_rad = 0.0;
    bool marker_seen = false;
    int missed_frames = 0;  // consecutive
  };

  // X_base_marker_ref: the marker's pose in the base frame as recorded at the docked position (RecordReference),
  // computed with the same stated X_base_camera that Update gets. Throws ControllerConfigError for an invalid
  // config, std::invalid_argument for a non-finite or non-rigid reference.
  MarkerDockingController(const Eigen::Isometry3d& X_base_marker_ref, MarkerDockingConfig config = {});

  // The reference, recorded once with the robot standing at the docked pose: X_base_camera * X_camera_marker.
  static Eigen::Isometry3d RecordReference(const Eigen::Isometry3d& X_camera_marker,
                                           const Eigen::Isometry3d& X_base_camera);

  // One camera frame (20 Hz): this frame's marker detection (nullopt when not detected) and the stated extrinsic;
  // t in seconds. With X_base_marker = X_base_camera * X_camera_marker, the docked pose in the base frame is
  // X_base_dock = X_base_marker * inverse(X_base_marker_ref), projected to the ground plane. A missed frame stops
  // the base at once (zero twist); max_missed_frames consecutive ones while docking give kMarkerLost, while docked
  // the base stays kDocked (it stands still anyway). kMarkerLost and kTimeout are final until Reset. Throws
  // std::invalid_argument when t goes backward or is not finite, or a pose is not finite.
  Output Update(const std::optional<Eigen::Isometry3d>& X_camera_marker, const Eigen::Isometry3d& X_base_camera,
                double t);

  void Reset();  // back to kDocking; the timeout restarts at the next Update
  void SetReference(const Eigen::Isometry3d& X_base_marker_ref);

  Status status() const { return status_; }
  static std::string StatusName(Status status);  // "docking", "docked", "marker_lost", "timeout"
  const MarkerDockingConfig& config() const { return config_; }
  const Eigen::Isometry3d& reference() const { return X_base_marker_ref_; }

 private:
  MarkerDockingConfig config_;
  Eigen::Isometry3d X_base_marker_ref_;
  Status status_ = Status::kDocking;
  bool started_ = false;
  double start_t_ = 0.0, last_t_ = 0.0;
  int missed_ = 0;
  int within_ = 0;  // consecutive frames within tolerance
};

// Planar (x, y, yaw) of a 3D pose: the translation's x, y and the heading of its x axis about +z.
common::PlanarPose GroundPlanePose(const Eigen::Isometry3d& X);

struct UndockingConfig {
  double distance_m = 0.8;  // straight back from the docked pose, out of the station
  double speed_mps = 0.15;
  double k_heading_per_s = 1.0;  // holds the docked heading while backing out
  double k_lateral_per_s = 1.0;  // holds the docked line (no drift sideways into the station's sides)
  double max_wz_radps = 0.2;
  double max_vy_mps = 0.05;
  double tolerance_m = 0.02;     // "less accuracy is required" than docking

  // Throws ControllerConfigError (field = the member name) on a non-positive or non-finite value.
  void Validate() const;
};

// Backs the base out of the station along its docked heading on odometry, the marker not needed.
class UndockingController {
 public:
  enum class Status { kUndocking, kUndocked };
  struct Output {
    Status status = Status::kUndocking;
    common::BodyTwist twist;
    double remaining_m = 0.0;  // distance still to back, along the docked heading
  };

  // Throws ControllerConfigError for an invalid config.
  explicit UndockingController(UndockingConfig config = {});

  // Records the docked pose (odometry frame) the distance is measured from. Throws std::invalid_argument when not
  // finite.
  void Start(const common::PlanarPose& docked_pose_odom);
  // Throws std::logic_error before Start, std::invalid_argument on a non-finite pose.
  Output Update(const common::PlanarPose& pose_odom);
  static std::string StatusName(Status status);  // "undocking", "undocked"

 private:
  UndockingConfig config_;
  std::optional<common::PlanarPose> start_;
  bool done_ = false;
};

}  // namespace control
