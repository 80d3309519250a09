// Pose of a fiducial (ArUco) marker in a camera image: the docking station's marker seen by the base camera
// (paper 002, Sec. 2.1.1, "Accurate Docking": the marker pose is transformed to the robot frame and compared with
// one recorded at the calibrated docking position). OpenCV 4.6 contrib aruco detection, pose by planar PnP.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/types.h"

namespace perception {

// Validate throws std::invalid_argument naming the field.
struct ArucoMarkerConfig {
  // One of OpenCV's predefined dictionaries by its enum name without the namespace ("DICT_4X4_50",
  // "DICT_5X5_100", "DICT_6X6_250", "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_36h11", ...).
  std::string dictionary = "DICT_4X4_50";
  double marker_side_m = 0.15;  // > 0: side of the black outer square (as OpenCV measures a marker)
  // After SOLVEPNP_IPPE_SQUARE, polish the pose with Levenberg-Marquardt on the four corners
  // (cv::solvePnPRefineLM). IPPE is already the maximum-likelihood pose for a square in the noise-free
  // limit; the polish costs little and helps when distortion is given.
  bool refine_iterative = true;
  // OpenCV distortion coefficients (k1, k2, p1, p2[, k3[, k4, k5, k6]]) of the camera; empty: none.
  // CameraIntrinsics carries no distortion, so a distorted camera states it here.
  std::vector<double> distortion;
  // After OpenCV's subpixel corners, re-place each corner at the intersection of lines fitted to the marker's
  // outer edges (Estimate only; Detect returns OpenCV's corners). The subpixel corners of these L-shaped corners
  // sit ~0.15 px inside the marker, ~2 mm of depth at 1 m for a 0.15 m marker; the edge lines remove that bias.
  bool refine_edges = true;
  int subpix_window_px = 5;  // >= 1: half window of the subpixel corner refinement (CORNER_REFINE_SUBPIX)

  void Validate() const;
};

// One detected marker: its id and its four corners in pixels, in OpenCV's order: the marker's top-left,
// top-right, bottom-right, bottom-left corner as printed (clockwise in an upright view).
struct DetectedMarker {
  int id = -1;
  std::array<Eigen::Vector2d, 4> corners_px;
};

enum class MarkerPoseStatus {
  kFound,        // the requested id was detected and its pose estimated
  kNotFound,     // no marker of the dictionary in the image
  kWrongId,      // markers were detected, none with the requested id (see detected_ids)
  kPoseFailed,   // detected, but PnP failed or put the marker behind the camera
};

const char* ToString(MarkerPoseStatus status);

struct MarkerPoseEstimate {
  MarkerPoseStatus status = MarkerPoseStatus::kNotFound;
  std::string message;  // why it is not kFound; empty when found
  int id = -1;          // the requested id
  // Pose of the marker frame in the OpenCV optical camera frame. Marker frame: OpenCV 4.6's
  // estimatePoseSingleMarkers convention (PatternPos::CCW_center): origin at the marker's centre, x to the
  // marker's right and y up as printed (seen facing it), z = x cross y out of the printed face, toward the
  // camera. Corners in this frame: (-s/2, s/2, 0), (s/2, s/2, 0), (s/2, -s/2, 0), (-s/2, -s/2, 0).
  Eigen::Isometry3d X_camera_marker = Eigen::Isometry3d::Identity();
  std::array<Eigen::Vector2d, 4> corners_px{};  // as used for the pose (distorted pixels), DetectedMarker order
  double reprojection_rms_px = 0.0;             // of the four corners under the estimated pose
  std::vector<int> detected_ids;                // every id seen in the image (any status)

  bool found() const { return status == MarkerPoseStatus::kFound; }
};

class ArucoMarkerPoseEstimator {
 public:
  // Throws std::invalid_argument from ArucoMarkerConfig::Validate (also for an unknown dictionary name).
  explicit ArucoMarkerPoseEstimator(ArucoMarkerConfig config = {});

  // Every marker of the dictionary in the image, with subpixel corners. image: CV_8UC1 grey, CV_8UC3 (RGB, as
  // RgbdFrame holds it; BGR works as well) or CV_8UC4. Throws std::invalid_argument on another type or an empty
  // image.
  std::vector<DetectedMarker> Detect(const cv::Mat& image) const;

  // Pose of marker `marker_id` (if it appears more than once, the largest in the image). Throws
  // std::invalid_argument as Detect, or when the intrinsics have no positive focal lengths.
  MarkerPoseEstimate Estimate(const cv::Mat& image, const CameraIntrinsics& intrinsics, int marker_id) const;

  const ArucoMarkerConfig& config() const { return config_; }

 private:
  struct Dictionary;  // OpenCV's aruco types stay out of this header
  ArucoMarkerConfig config_;
  std::shared_ptr<const Dictionary> dictionary_;
};

}  // namespace perception
