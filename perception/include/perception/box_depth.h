// Distance of a detection from the aligned depth image: the median of the valid depth inside the box,
// which ignores holes and outliers, or, for comparison, the depth at the box centre. Follows the
// reference paper (001), Sec. 4 (median of the ROI's depth vs. the centre pixel) and Sec. 5 (wall-behind).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "perception/box_detection.h"
#include "perception/types.h"

namespace perception {

enum class BoxDepthMethod {
  kMedian,       // median of the valid pixels of the (shrunk) box: the paper's method
  kCentrePixel,  // the pixel nearest the box centre (or the median of a small window around it)
};

// Known limitation of both methods (paper Sec. 5, the peaks of Fig. 11): the median lands on whatever
// covers most of the box. A small handle box whose handle covers less than half of its valid pixels
// measures the wall or door behind it; the centre pixel measures the background whenever the centre
// misses a thin handle, even when the handle dominates the box. shrink > 0 helps for loose boxes.
struct BoxDepthConfig {
  BoxDepthMethod method = BoxDepthMethod::kMedian;
  double shrink = 0.0;  // fraction of the box trimmed from each side before taking the median, 0 = whole box
                        // as the paper; [0, 0.5). Applies to both methods (the centre window is clipped)
  double min_depth_m = 0.1, max_depth_m = 20.0;  // D435 working range (paper Sec. 4); outside is invalid
  int min_valid_px = 5;                          // fewer valid pixels than this: no distance. The centre method needs
                                                 // min(min_valid_px, pixels of its window), so 1 for the single pixel
  int centre_window_px = 0;  // centre method: half-size k of the (2k + 1) x (2k + 1) window; 0 = the single pixel

  // Throws std::invalid_argument naming the first bad field: shrink in [0, 0.5), 0 <= min_depth_m <
  // max_depth_m (finite), min_valid_px >= 1, centre_window_px >= 0, method one of the enumerators.
  void Validate() const;
};

struct BoxDepth {
  bool ok = false;            // enough valid pixels; depth_m is meaningless otherwise
  double depth_m = 0;         // along the optical axis (the depth image's z), not the Euclidean range
  int valid_px = 0;           // valid pixels that the measurement used
  double valid_fraction = 0;  // valid_px / pixels examined (the shrunk box or centre window, clipped to the image)
};

// Distance of `box` in `depth` (CV_32FC1 metres; 0, NaN or outside [min_depth_m, max_depth_m] invalid).
// The box is clipped to the image; a box entirely outside it, or empty after shrinking, gives ok = false.
// Even counts take the mean of the two middle values. Throws std::invalid_argument on a depth image that is
// not CV_32FC1, a box with a non-finite coordinate or negative size, or an invalid config.
BoxDepth MeasureBoxDepth(const cv::Mat& depth, const BoxDetection& box, const BoxDepthConfig& config);

// The box centre (x + width / 2, y + height / 2) back-projected at depth_m, in the optical camera frame.
// By the paper's Sec. 4 argument (doors are planar, handles small) this is the object's 3D centre.
Eigen::Vector3d BoxCentreInCamera(const BoxDetection& box, double depth_m, const CameraIntrinsics& intrinsics);

// The plane of a planar object (a door) seen in its box: the depth pixels of the box shrunk by `shrink` on each
// side, on a grid of every `stride`-th pixel, within `band_m` of the box's median depth (the door, not the wall behind
// or the handle in front), back-projected and fitted by least squares (the smallest principal axis of the points).
// ok = false with fewer than min_points points or when the points do not span a plane (the two larger spreads must
// both exceed 5 cm). The normal is a unit vector in the optical camera frame pointing toward the camera (z < 0).
// The controller needs it to stop square to the door: a map entry holds only a position.
struct BoxPlane {
  bool ok = false;
  Eigen::Vector3d normal_camera = Eigen::Vector3d::Zero();
  int points = 0;
  double rms_m = 0.0;  // of the points' distances to the plane
};
struct BoxPlaneConfig {
  double shrink = 0.15;   // [0, 0.5)
  int stride = 4;         // >= 1
  double band_m = 0.15;   // > 0
  int min_points = 30;    // >= 3
  double min_depth_m = 0.1, max_depth_m = 20.0;
  void Validate() const;  // std::invalid_argument naming the field
};
BoxPlane FitBoxPlane(const cv::Mat& depth, const BoxDetection& box, const CameraIntrinsics& intrinsics,
                     const BoxPlaneConfig& config = {});

// True when the box reaches within margin_px of the image's left or right edge: the object is cut there, its box
// centre is not its centre (the Sec. 4 assumption fails sideways), so it should not be placed in a map. Top and
// bottom cuts are not counted: a tilted camera cuts near doors at the top, which moves the centre up but leaves its
// bearing and depth. Throws std::invalid_argument for image_width < 1 or a negative margin.
bool BoxCutBySideBorder(const BoxDetection& box, int image_width, double margin_px = 2.0);

}  // namespace perception
