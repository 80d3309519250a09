#include "perception/box_depth.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace perception {
namespace {

void Require(bool ok, const char* field, const std::string& expected, double got) {
  if (!ok) {
    throw std::invalid_argument(std::string("BoxDepthConfig.") + field + ": expected " + expected + ", got " +
                                std::to_string(got));
  }
}

// Half-open pixel index range [begin, end) of the pixels whose centres lie in [lo, hi), clipped to [0, size).
struct PixelRange {
  int begin = 0, end = 0;
  int count() const { return std::max(0, end - begin); }
};

PixelRange CentresIn(double lo, double hi, int size) {
  // ceil of a huge value would overflow int: clamp in double first.
  const double b = std::clamp(std::ceil(lo), 0.0, static_cast<double>(size));
  const double e = std::clamp(std::ceil(hi), 0.0, static_cast<double>(size));
  return {static_cast<int>(b), static_cast<int>(e)};
}

double Median(std::vector<float>& values) {
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (lower + upper);
}

}  // namespace

void BoxDepthConfig::Validate() const {
  Require(method == BoxDepthMethod::kMedian || method == BoxDepthMethod::kCentrePixel, "method",
          "kMedian or kCentrePixel", static_cast<double>(method));
  Require(shrink >= 0.0 && shrink < 0.5, "shrink", "in [0, 0.5)", shrink);
  Require(std::isfinite(min_depth_m) && min_depth_m >= 0.0, "min_depth_m", ">= 0 and finite", min_depth_m);
  Require(std::isfinite(max_depth_m) && max_depth_m > min_depth_m, "max_depth_m", "> min_depth_m and finite",
          max_depth_m);
  Require(min_valid_px >= 1, "min_valid_px", ">= 1", min_valid_px);
  Require(centre_window_px >= 0, "centre_window_px", ">= 0", centre_window_px);
}

BoxDepth MeasureBoxDepth(const cv::Mat& depth, const BoxDetection& box, const BoxDepthConfig& config) {
  config.Validate();
  if (depth.type() != CV_32FC1) throw std::invalid_argument("MeasureBoxDepth: depth must be CV_32FC1 metres");
  if (!(std::isfinite(box.x) && std::isfinite(box.y) && std::isfinite(box.width) && std::isfinite(box.height)) ||
      box.width < 0.0 || box.height < 0.0) {
    throw std::invalid_argument("MeasureBoxDepth: box must be finite with non-negative size");
  }
  const double x0 = box.x + config.shrink * box.width, x1 = box.x + (1.0 - config.shrink) * box.width;
  const double y0 = box.y + config.shrink * box.height, y1 = box.y + (1.0 - config.shrink) * box.height;
  PixelRange cols = CentresIn(x0, x1, depth.cols);
  PixelRange rows = CentresIn(y0, y1, depth.rows);
  int required = config.min_valid_px;
  if (config.method == BoxDepthMethod::kCentrePixel && cols.count() > 0 && rows.count() > 0) {
    // The pixel nearest the centre, kept inside the (clipped) box so a box that reaches past the image
    // edge still measures one of its own pixels.
    const int k = config.centre_window_px;
    const int uc = std::clamp(static_cast<int>(std::floor(0.5 * (x0 + x1) + 0.5)), cols.begin, cols.end - 1);
    const int vc = std::clamp(static_cast<int>(std::floor(0.5 * (y0 + y1) + 0.5)), rows.begin, rows.end - 1);
    cols = {std::max(cols.begin, uc - k), std::min(cols.end, uc + k + 1)};
    rows = {std::max(rows.begin, vc - k), std::min(rows.end, vc + k + 1)};
    required = std::min(required, (2 * k + 1) * (2 * k + 1));
  }
  BoxDepth out;
  const int examined = cols.count() * rows.count();
  if (examined == 0) return out;
  std::vector<float> valid;
  valid.reserve(examined);
  for (int r = rows.begin; r < rows.end; ++r) {
    const float* row = depth.ptr<float>(r);
    for (int c = cols.begin; c < cols.end; ++c) {
      const float d = row[c];
      // NaN fails both comparisons; 0 fails the lower bound unless min_depth_m is 0, so test it explicitly.
      if (d > 0.0f && d >= config.min_depth_m && d <= config.max_depth_m) valid.push_back(d);
    }
  }
  out.valid_px = static_cast<int>(valid.size());
  out.valid_fraction = static_cast<double>(out.valid_px) / examined;
  if (out.valid_px < required) return out;
  out.depth_m = Median(valid);
  out.ok = true;
  return out;
}

Eigen::Vector3d BoxCentreInCamera(const BoxDetection& box, double depth_m, const CameraIntrinsics& intrinsics) {
  return intrinsics.Backproject(box.x + 0.5 * box.width, box.y + 0.5 * box.height, depth_m);
}

bool BoxCutBySideBorder(const BoxDetection& box, int image_width, double margin_px) {
  if (image_width < 1 || !(margin_px >= 0.0)) {
    throw std::invalid_argument("BoxCutBySideBorder: image_width must be >= 1 and margin_px >= 0");
  }
  // Pixel centres 0..W-1: the image spans [-0.5, W - 0.5).
  return box.x <= -0.5 + margin_px || box.x + box.width >= image_width - 0.5 - margin_px;
}

void BoxPlaneConfig::Validate() const {
  if (!(shrink >= 0.0 && shrink < 0.5)) throw std::invalid_argument("BoxPlaneConfig.shrink: must be in [0, 0.5)");
  if (stride < 1) throw std::invalid_argument("BoxPlaneConfig.stride: must be >= 1");
  if (!(band_m > 0.0)) throw std::invalid_argument("BoxPlaneConfig.band_m: must be > 0");
  if (min_points < 3) throw std::invalid_argument("BoxPlaneConfig.min_points: must be >= 3");
  if (!(min_depth_m >= 0.0 && max_depth_m > min_depth_m)) {
    throw std::invalid_argument("BoxPlaneConfig.min_depth_m/max_depth_m: need 0 <= min < max");
  }
}

BoxPlane FitBoxPlane(const cv::Mat& depth, const BoxDetection& box, const CameraIntrinsics& intrinsics,
                     const BoxPlaneConfig& config) {
  config.Validate();
  if (depth.type() != CV_32FC1) throw std::invalid_argument("FitBoxPlane: depth must be CV_32FC1");
  BoxPlane out;
  const double dx = box.width * config.shrink, dy = box.height * config.shrink;
  // Pixel centres inside [x, x + w) after shrinking, clipped to the image.
  const int c0 = std::max(0, static_cast<int>(std::ceil(box.x + dx - 0.5)));
  const int c1 = std::min(depth.cols - 1, static_cast<int>(std::ceil(box.x + box.width - dx - 0.5)) - 1);
  const int r0 = std::max(0, static_cast<int>(std::ceil(box.y + dy - 0.5)));
  const int r1 = std::min(depth.rows - 1, static_cast<int>(std::ceil(box.y + box.height - dy - 0.5)) - 1);
  std::vector<float> z;
  for (int r = r0; r <= r1; r += config.stride) {
    const float* row = depth.ptr<float>(r);
    for (int c = c0; c <= c1; c += config.stride) {
      if (std::isfinite(row[c]) && row[c] >= config.min_depth_m && row[c] <= config.max_depth_m) z.push_back(row[c]);
    }
  }
  if (static_cast<int>(z.size()) < config.min_points) return out;
  std::vector<float> sorted = z;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::vector<Eigen::Vector3d> p;
  for (int r = r0; r <= r1; r += config.stride) {
    const float* row = depth.ptr<float>(r);
    for (int c = c0; c <= c1; c += config.stride) {
      const double v = row[c];
      if (!std::isfinite(v) || v < config.min_depth_m || v > config.max_depth_m) continue;
      if (std::abs(v - median) > config.band_m) continue;
      p.push_back(intrinsics.Backproject(c, r, v));
    }
  }
  out.points = static_cast<int>(p.size());
  if (out.points < config.min_points) return out;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& q : p) mean += q;
  mean /= p.size();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& q : p) cov += (q - mean) * (q - mean).transpose();
  cov /= p.size();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // ascending eigenvalues
  if (!(std::sqrt(std::max(0.0, eig.eigenvalues()[1])) > 0.05)) return out;  // a line or a blob, not a plane
  Eigen::Vector3d n = eig.eigenvectors().col(0).normalized();
  if (n.dot(mean) > 0) n = -n;  // toward the camera
  out.ok = true;
  out.normal_camera = n;
  out.rms_m = std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
  return out;
}

}  // namespace perception
