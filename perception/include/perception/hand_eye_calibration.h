// Eye-in-hand calibration of a wrist camera against a chessboard fixed in the robot base frame (paper 002,
// Sec. 2.3, Eq. 2-5, and the consistency figure of Sec. 3): viewpoint generation around a roughly known pattern
// (Eq. 2-3), chessboard corner detection (Eq. 4's camera_H_calpattern), and a joint Ceres optimisation of
// X_flange_camera and X_base_pattern (Eq. 5, here by default as the reprojection error of the corners).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/types.h"

namespace perception {

// The printed target. Pattern frame: origin at inner corner (0, 0), x along the first row of inner corners, y
// along the first column, z = x cross y, which points into the board (away from a camera that sees its printed
// face). Corner (i, j) (i along x, j along y) is corner number j * inner_corners_x + i, at (i, j, 0) * square_m:
// the order cv::findChessboardCorners returns. Of its two possible orders (the board turned by 180 deg) the one
// whose square diagonally outside inner corner (0, 0) is black is chosen, as on OpenCV's pattern.png; that needs
// inner_corners_x + inner_corners_y odd (else the board looks the same turned, and OpenCV's order stands).
// Validate throws std::invalid_argument naming the field.
struct ChessboardConfig {
  int inner_corners_x = 9;  // >= 2, OpenCV's patternSize.width
  int inner_corners_y = 6;  // >= 2, patternSize.height
  double square_m = 0.025;  // > 0

  int num_corners() const { return inner_corners_x * inner_corners_y; }
  Eigen::Vector3d Corner(int k) const {
    return {(k % inner_corners_x) * square_m, (k / inner_corners_x) * square_m, 0.0};
  }
  // Centre of the inner-corner grid, in the pattern frame: where the viewpoints look.
  Eigen::Vector3d Centre() const {
    return {0.5 * (inner_corners_x - 1) * square_m, 0.5 * (inner_corners_y - 1) * square_m, 0.0};
  }
  void Validate() const;
};

// ---- (a) Viewpoints, Eq. 2-3 ----

// Eq. 2: the rough pattern pose in the base frame from one detection with the rough camera mount.
Eigen::Isometry3d ApproximatePatternPose(const Eigen::Isometry3d& X_base_flange,
                                         const Eigen::Isometry3d& X_flange_camera_guess,
                                         const Eigen::Isometry3d& X_camera_pattern);

// The generated camera poses relative to the pattern (Eq. 3's calpattern_H_camera^i). Validate throws
// std::invalid_argument naming the field.
struct HandEyeViewpointConfig {
  int num_views = 15;             // >= 3 (the closed-form initialisation needs three rotations)
  double distance_m = 0.45;       // > 0, camera centre to the pattern centre
  double max_tilt_rad = 0.5;      // [0, 1.4]: half-angle of the spherical cap the cameras lie on
  double max_roll_rad = 0.35;     // [0, pi]: roll about the optical axis, uniform in +-
  double jitter_m = 0.01;         // >= 0: the paper's "small random translations", uniform per axis
  double jitter_rad = 0.02;       // >= 0: and rotations, about a random axis
  uint64_t seed = 0;

  void Validate() const;
};

// Flange poses X_base_flange_i = X_base_pattern_guess * X_pattern_camera_i * X_flange_camera_guess^-1 (Eq. 3).
// The cameras lie on a spherical cap of radius distance_m around the pattern centre, on the printed side (-z of
// the pattern frame), spread by a golden-angle spiral from the cap's pole (view 0: square on) to its rim, each
// looking at the centre with the image x axis along the pattern x axis, then rolled and jittered (seeded:
// deterministic). Reachability and IK are the caller's business. Throws std::invalid_argument on a bad config.
std::vector<Eigen::Isometry3d> GenerateHandEyeViewpoints(const Eigen::Isometry3d& X_base_pattern_guess,
                                                         const Eigen::Isometry3d& X_flange_camera_guess,
                                                         const ChessboardConfig& board,
                                                         const HandEyeViewpointConfig& config);

// ---- (b) Corner detection ----

struct ChessboardDetection {
  bool found = false;
  std::vector<Eigen::Vector2d> corners_px;  // num_corners(), in ChessboardConfig's order; empty when not found
  bool order_from_colour = false;           // the 180-deg ambiguity was settled by the square colours
};

// cv::findChessboardCorners (adaptive threshold, normalise) then cv::cornerSubPix (11 x 11 window, at most
// 30 iterations or 0.001 px). image: CV_8UC1, CV_8UC3 (RGB) or CV_8UC4. Throws std::invalid_argument on another
// type, an empty image, or a bad board config.
ChessboardDetection DetectChessboard(const cv::Mat& image, const ChessboardConfig& board);

// ---- (c) Joint optimisation, Eq. 4-5; (d) consistency ----

// One acquired view (Eq. 4): the measured flange pose from forward kinematics and the corners in that image.
struct HandEyeView {
  Eigen::Isometry3d X_base_flange = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector2d> corners_px;  // ChessboardConfig order (as detected, distorted); empty: not found
};

enum class HandEyeInitialisation {
  kFromGuess,   // start from the caller's rough X_flange_camera and X_base_pattern
  kClosedForm,  // per-view PnP, then cv::calibrateHandEye (Park) and the mean pattern pose; guesses unused
};

enum class HandEyeCost {
  // Reprojection error of every corner, in pixels, through X_camera_base_i = (X_base_flange_i *
  // X_flange_camera)^-1 and X_base_pattern: the maximum-likelihood form for pixel noise.
  kReprojection,
  // Eq. 5 literally: per view the pose residual (X_base_flange_i * X_flange_camera * X_camera_pattern_i)^-1 *
  // X_base_pattern, as (rotation vector / rotation_scale_rad, translation / translation_scale_m), with
  // X_camera_pattern_i from that view's PnP.
  kPoseChain,
};

// Validate throws std::invalid_argument naming the field.
struct HandEyeConfig {
  ChessboardConfig board;
  std::vector<double> distortion;  // OpenCV coefficients (0, 4, 5 or 8) of the camera; empty: none
  HandEyeInitialisation initialisation = HandEyeInitialisation::kClosedForm;
  HandEyeCost cost = HandEyeCost::kReprojection;
  double huber_px = 0.0;             // >= 0: Huber loss scale on each corner's residual (kReprojection); 0: none
  double translation_scale_m = 0.001;  // > 0: kPoseChain weights: 1 mm counts as much as
  double rotation_scale_rad = 0.001;   // > 0: 1 mrad
  int max_iterations = 100;          // >= 1
  int min_views = 3;                 // >= 2: views with a detected pattern needed

  void Validate() const;
};

enum class HandEyeStatus {
  kOk,
  kTooFewViews,     // fewer than min_views views with the pattern (or a failed PnP on every view)
  kNoConvergence,   // Ceres stopped without converging (see message)
  kBadInitialisation,  // the closed-form initialisation failed or put the pattern behind a camera
};

const char* ToString(HandEyeStatus status);

struct HandEyeCalibrationResult {
  HandEyeStatus status = HandEyeStatus::kTooFewViews;
  std::string message;  // Ceres' brief report when it ran; why it failed otherwise
  Eigen::Isometry3d X_flange_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_base_pattern = Eigen::Isometry3d::Identity();
  double rms_reprojection_px = 0.0;  // of the corners' 2D errors over the used views, at the solution
  // The paper's consistency figure (Sec. 3): per used view, X_base_flange_i * X_flange_camera *
  // X_camera_pattern_i (its own PnP) against X_base_pattern; the mean translation (m) and rotation (rad) error.
  // The paper reports 0.00167 m and 0.00387 rad on its robot.
  double mean_pattern_translation_error_m = 0.0;
  double mean_pattern_rotation_error_rad = 0.0;
  int num_views_used = 0;
  std::vector<int> used_views;  // indices into the input views
  int iterations = 0;

  bool ok() const { return status == HandEyeStatus::kOk; }
};

// Calibrates from the acquired views. Views with an empty corner list are skipped; one with a corner count other
// than the board's, a non-finite flange pose, or intrinsics without positive focal lengths throws
// std::invalid_argument (a caller's mistake, not bad data).
HandEyeCalibrationResult CalibrateHandEye(const std::vector<HandEyeView>& views, const CameraIntrinsics& intrinsics,
                                          const HandEyeConfig& config,
                                          const Eigen::Isometry3d& X_flange_camera_guess = Eigen::Isometry3d::Identity(),
                                          const Eigen::Isometry3d& X_base_pattern_guess = Eigen::Isometry3d::Identity());

}  // namespace perception
