#include "scenarios/core/stated_calibration.h"

#include <cmath>
#include <random>

namespace scenarios {

CalibrationError DrawCalibrationError(const CalibrationErrorConfig& config, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  const double scale_draw = u(rng);
  const Eigen::Vector3d direction = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  CalibrationError e;
  if (config.zero()) return e;
  e.focal_scale = 1.0 + config.intrinsics_scale * scale_draw;
  e.X_true_stated.translation() = config.translation_m * direction;
  e.X_true_stated.linear() = Eigen::AngleAxisd(config.rotation_rad, axis).toRotationMatrix();
  e.moves_pose = config.translation_m > 0.0 || config.rotation_rad > 0.0;
  return e;
}

perception::CameraIntrinsics StatedIntrinsics(const perception::CameraIntrinsics& nominal, const CalibrationError& e) {
  perception::CameraIntrinsics k = nominal;
  if (e.focal_scale != 1.0) {
    k.fx *= e.focal_scale;
    k.fy *= e.focal_scale;
  }
  return k;
}

Eigen::Isometry3d StatedPose(const Eigen::Isometry3d& X_parent_camera_nominal, const CalibrationError& e) {
  if (!e.moves_pose) return X_parent_camera_nominal;
  return X_parent_camera_nominal * e.X_true_stated;
}

CalibrationErrorConfig ReadCalibrationError(yaml_detail::Fields& f, const std::string& key, bool extrinsics) {
  CalibrationErrorConfig c;
  if (!f.Has(key)) return c;
  yaml_detail::Fields k(f.file(), f.Path(key), f.Node(key),
                        {"intrinsics_scale_error", "translation_error_mm", "rotation_error_deg"});
  c.intrinsics_scale = k.NonNegative("intrinsics_scale_error", 0.0);
  if (c.intrinsics_scale >= 0.5) k.Fail(k.Path("intrinsics_scale_error"), "must be < 0.5 (a relative focal length error)");
  if (!extrinsics) {
    for (const char* field : {"translation_error_mm", "rotation_error_deg"}) {
      if (k.Has(field)) {
        k.Fail(k.Path(field),
               "not for this kind: its camera's extrinsics are the hand-eye calibration, whose error is faults.hand_eye_*");
      }
    }
    return c;
  }
  c.translation_m = k.NonNegative("translation_error_mm", 0.0) * 1e-3;
  c.rotation_rad = k.NonNegative("rotation_error_deg", 0.0) * M_PI / 180.0;
  if (c.rotation_rad > M_PI) k.Fail(k.Path("rotation_error_deg"), "must be <= 180");
  return c;
}

}  // namespace scenarios
