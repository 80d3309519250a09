// Calibration as data (shared/CONVENTIONS.md): perception is handed the camera calibration a scenario states,
// never the simulator's exact values, which only scoring reads. The stated calibration is the camera's nominal
// one (what its datasheet and the robot's drawings say: the values in its model file) with the calibration error
// the scenario states, drawn per seed. Zero error states the nominal values exactly. The scenario file says
//   calibration: {intrinsics_scale_error: 0.01, translation_error_mm: 5, rotation_error_deg: 0.5}
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "perception/types.h"
#include "scenarios/core/yaml_fields.h"

namespace scenarios {

struct CalibrationErrorConfig {
  double intrinsics_scale = 0.0;  // focal lengths scaled by 1 + u, u uniform in [-intrinsics_scale, intrinsics_scale]
  double translation_m = 0.0;     // the camera's stated position off by this length, in a uniformly random direction
  double rotation_rad = 0.0;      // and its orientation by this angle, about a uniformly random axis
  bool zero() const { return intrinsics_scale == 0.0 && translation_m == 0.0 && rotation_rad == 0.0; }
};

// One seed's draw: stated = nominal with fx, fy times focal_scale, and X_parent_camera_stated =
// X_parent_camera_nominal * X_true_stated (the offset expressed in the camera's own frame).
struct CalibrationError {
  double focal_scale = 1.0;
  Eigen::Isometry3d X_true_stated = Eigen::Isometry3d::Identity();
  bool moves_pose = false;  // false: X_true_stated is exactly the identity and poses are stated as they are
};

// Every number is drawn whatever the magnitudes (so that turning one knob does not move the others); a zero
// config gives exactly the identity.
CalibrationError DrawCalibrationError(const CalibrationErrorConfig& config, uint64_t seed);

perception::CameraIntrinsics StatedIntrinsics(const perception::CameraIntrinsics& nominal, const CalibrationError& e);
Eigen::Isometry3d StatedPose(const Eigen::Isometry3d& X_parent_camera_nominal, const CalibrationError& e);

// Reads the mapping under `key` of `f` (absent: zero error). `extrinsics`: whether translation_error_mm and
// rotation_error_deg are allowed (a system whose extrinsics are stated elsewhere refuses them, naming the field).
CalibrationErrorConfig ReadCalibrationError(yaml_detail::Fields& f, const std::string& key, bool extrinsics = true);

}  // namespace scenarios
