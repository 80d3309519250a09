// Depth sensor error models applied to the renderer's exact depth, seeded per frame.
// Time-of-flight (Kinect v2-like): noise growing linearly with range, a working range, random
// dropouts and mixed ("flying") pixels at depth edges. Active stereo (RealSense D435-like): error
// growing with distance squared (sigma_z = z^2 * sigma_disparity / (f * baseline)), optionally a
// frame-wide disparity offset, invalid pixels at depth edges (occlusion shadow) and outside the working range.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

namespace sim {

struct TimeOfFlightDepthConfig {
  // Kinect v2 is specified for 0.5 - 4.5 m but returns depth to about 8 m with the error growing, which
  // is what a room-scale setup uses.
  double min_range_m = 0.5;
  double max_range_m = 8.0;
  double sigma_base_m = 0.0015;  // sigma(z) = base + per_m * z
  double sigma_per_m = 0.0015;
  double dropout_rate = 0.002;   // random invalid pixels
  double edge_jump_m = 0.10;     // a neighbour this much farther marks a depth edge
  double flying_pixel_rate = 0.5;  // share of edge pixels that take a mix of both depths
};

struct ActiveStereoDepthConfig {
  double min_range_m = 0.3;  // D435: about 0.3 - 10 m
  double max_range_m = 10.0;
  double baseline_m = 0.050;
  double sigma_disparity_px = 0.08;
  double edge_jump_m = 0.10;
  int edge_invalid_px = 2;  // invalid band on the far side of each edge
  double dropout_rate = 0.005;
  // Frame-wide disparity offset (sigma, px), drawn per frame: the low-frequency part of a D435's depth error
  // (projector pattern, temperature, calibration) that no median over a box averages away. The error it gives grows
  // with z^2 in metres, with z in percent. Intel's D400 datasheet specifies an absolute depth accuracy of +-2 % at
  // 2 m: with f = 615 px and b = 50 mm that is a disparity offset of 0.31 px. 0 = off (the pixel noise alone).
  double sigma_disparity_offset_px = 0.0;
};

enum class DepthNoiseKind { kNone, kTimeOfFlight, kActiveStereo };
DepthNoiseKind ParseDepthNoiseKind(const std::string& name);  // "none" | "tof" | "active_stereo"

struct DepthNoiseConfig {
  DepthNoiseKind kind = DepthNoiseKind::kTimeOfFlight;
  TimeOfFlightDepthConfig tof;
  ActiveStereoDepthConfig stereo;
};

// Returns the noisy depth (CV_32FC1, 0 = invalid). `focal_px` is the depth camera's focal length.
// Deterministic for a given seed.
cv::Mat ApplyDepthNoise(const cv::Mat& depth_exact, const DepthNoiseConfig& config, double focal_px,
                        uint64_t seed);

// A depth fault (scenarios' `faults.depth_holes`): clears round blobs `blob_px` across at uniformly drawn centres,
// as many as cover `fraction` of the image before they overlap (IR-absorbing or specular patches, dust on the
// lens). Returns the share of the image's valid pixels it cleared. Deterministic for a given seed.
double ApplyDepthHoles(cv::Mat* depth, double fraction, int blob_px, uint64_t seed);

}  // namespace sim
