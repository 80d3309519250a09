#include "sim/depth_sensor_model.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace sim {

DepthNoiseKind ParseDepthNoiseKind(const std::string& name) {
  if (name == "none") return DepthNoiseKind::kNone;
  if (name == "tof") return DepthNoiseKind::kTimeOfFlight;
  if (name == "active_stereo") return DepthNoiseKind::kActiveStereo;
  throw std::invalid_argument("unknown depth noise model '" + name + "' (expected none, tof or active_stereo)");
}

namespace {

// Whole-image operations (OpenCV), so a 640x480 frame costs a few milliseconds rather than a per-pixel
// loop with std:: distributions.

struct Edges {
  cv::Mat far_jump;   // how much farther the farthest 4-neighbour is (> 0: this is the near side of an edge)
  cv::Mat near_jump;  // how much nearer the nearest 4-neighbour is (> 0: this is the far side)
};

Edges FindEdges(const cv::Mat& z) {
  const cv::Mat cross = cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3));
  cv::Mat zmax, zmin, z_no_holes = z.clone();
  z_no_holes.setTo(1e6f, z <= 0.0f);  // holes are not a nearer neighbour
  cv::dilate(z, zmax, cross);
  cv::erode(z_no_holes, zmin, cross);
  Edges e;
  e.far_jump = zmax - z;
  e.near_jump = z - zmin;
  e.far_jump.setTo(0.0f, z <= 0.0f);
  e.near_jump.setTo(0.0f, z <= 0.0f);
  return e;
}

cv::Mat Uniform(cv::RNG& rng, cv::Size size) {
  cv::Mat u(size, CV_32FC1);
  rng.fill(u, cv::RNG::UNIFORM, 0.0f, 1.0f);
  return u;
}

cv::Mat Gaussian(cv::RNG& rng, cv::Size size) {
  cv::Mat n(size, CV_32FC1);
  rng.fill(n, cv::RNG::NORMAL, 0.0f, 1.0f);
  return n;
}

cv::Mat InRange(const cv::Mat& z, double lo, double hi) { return (z > 0.0f) & (z >= lo) & (z <= hi); }

cv::Mat TimeOfFlight(const cv::Mat& z_exact, const TimeOfFlightDepthConfig& c, cv::RNG& rng) {
  const cv::Size size = z_exact.size();
  cv::Mat z = z_exact.clone();
  const cv::Mat valid = InRange(z_exact, c.min_range_m, c.max_range_m) & (Uniform(rng, size) >= c.dropout_rate);
  // Mixed ("flying") pixels: at a depth edge, part of the return comes from the other surface.
  const Edges e = FindEdges(z_exact);
  cv::Mat jump = e.far_jump.clone();
  cv::Mat nearer = e.near_jump > e.far_jump;
  cv::Mat neg_near = -e.near_jump;
  neg_near.copyTo(jump, nearer);
  const cv::Mat mixed = (cv::abs(jump) > c.edge_jump_m) & (Uniform(rng, size) < c.flying_pixel_rate);
  cv::Mat shift = Uniform(rng, size).mul(jump);
  cv::add(z, shift, z, mixed);
  const cv::Mat sigma = c.sigma_base_m + c.sigma_per_m * z;
  z += sigma.mul(Gaussian(rng, size));
  z.setTo(0.0f, ~valid);
  return z;
}

cv::Mat ActiveStereo(const cv::Mat& z_exact, const ActiveStereoDepthConfig& c, double focal_px, cv::RNG& rng) {
  const cv::Size size = z_exact.size();
  // The far side of an edge is seen by one imager only: no match within edge_invalid_px of a nearer
  // surface along the baseline (image rows).
  cv::Mat z_no_holes = z_exact.clone(), row_min;
  z_no_holes.setTo(1e6f, z_exact <= 0.0f);
  const cv::Mat row = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * c.edge_invalid_px + 1, 1));
  cv::erode(z_no_holes, row_min, row);
  const cv::Mat shadow = (z_exact - row_min) > c.edge_jump_m;
  const cv::Mat valid = InRange(z_exact, c.min_range_m, c.max_range_m) & ~shadow &
                        (Uniform(rng, size) >= c.dropout_rate);
  const double k = c.sigma_disparity_px / (focal_px * c.baseline_m);
  cv::Mat z = z_exact + (k * z_exact.mul(z_exact)).mul(Gaussian(rng, size));
  if (c.sigma_disparity_offset_px > 0.0) {
    // One disparity offset for the whole frame: z' = f b / (f b / z + delta) = z / (1 + z delta / (f b)). Drawn only
    // when enabled, so that scenes without it keep their noise sequence.
    const double delta = rng.gaussian(c.sigma_disparity_offset_px);
    cv::Mat denom = 1.0 + z * (delta / (focal_px * c.baseline_m));
    z = z / denom;
  }
  z.setTo(0.0f, ~valid);
  return z;
}

}  // namespace

cv::Mat ApplyDepthNoise(const cv::Mat& depth_exact, const DepthNoiseConfig& config, double focal_px,
                        uint64_t seed) {
  CV_Assert(depth_exact.type() == CV_32FC1);
  if (config.kind == DepthNoiseKind::kNone) return depth_exact.clone();
  cv::RNG rng(seed);
  return config.kind == DepthNoiseKind::kTimeOfFlight ? TimeOfFlight(depth_exact, config.tof, rng)
                                                       : ActiveStereo(depth_exact, config.stereo, focal_px, rng);
}

double ApplyDepthHoles(cv::Mat* depth, double fraction, int blob_px, uint64_t seed) {
  CV_Assert(depth->type() == CV_32FC1);
  if (fraction <= 0.0 || depth->empty()) return 0.0;
  const double r = std::max(0.5, blob_px / 2.0);
  const double blob_area = CV_PI * r * r;
  const int blobs = std::max(1, static_cast<int>(std::lround(fraction * depth->total() / blob_area)));
  const int valid_before = cv::countNonZero(*depth > 0.0f);
  cv::RNG rng(seed);
  for (int i = 0; i < blobs; ++i) {
    const cv::Point c(rng.uniform(0, depth->cols), rng.uniform(0, depth->rows));
    cv::circle(*depth, c, static_cast<int>(std::lround(r)), cv::Scalar(0.0), cv::FILLED, cv::LINE_8);
  }
  if (valid_before == 0) return 0.0;
  return static_cast<double>(valid_before - cv::countNonZero(*depth > 0.0f)) / valid_before;
}

}  // namespace sim
