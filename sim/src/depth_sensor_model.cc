#include "sim/depth_sensor_model.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace sim {

DepthNoiseKind ParseDepthNoiseKind(const std::string& name) {
  if (name == "none") return DepthNoiseKind::kNone;
  if (name == "tof") return DepthNoiseKind::kTimeOfFlight;
  if (name == "active_stereo") return DepthNoiseKind::kActiveStereo;
  throw std::invalid_argument("unknown depth noise model '" + name + "' (expected none, tof or active_stereo)");
}

namespace {

// Largest depth jump to a 4-neighbour, signed: > 0 when a neighbour is farther (this pixel is the
// near side of an edge), < 0 when a neighbour is nearer (far side).
float EdgeJump(const cv::Mat& d, int r, int c) {
  const float z = d.at<float>(r, c);
  float far_jump = 0.0f, near_jump = 0.0f;
  const int dr[4] = {-1, 1, 0, 0}, dc[4] = {0, 0, -1, 1};
  for (int k = 0; k < 4; ++k) {
    const int rr = r + dr[k], cc = c + dc[k];
    if (rr < 0 || cc < 0 || rr >= d.rows || cc >= d.cols) continue;
    const float zn = d.at<float>(rr, cc);
    if (zn <= 0.0f) continue;
    far_jump = std::max(far_jump, zn - z);
    near_jump = std::max(near_jump, z - zn);
  }
  return near_jump > far_jump ? -near_jump : far_jump;
}

void TimeOfFlight(const cv::Mat& in, const TimeOfFlightDepthConfig& c, std::mt19937_64& rng, cv::Mat* out) {
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int r = 0; r < in.rows; ++r) {
    for (int col = 0; col < in.cols; ++col) {
      float z = in.at<float>(r, col);
      float& o = out->at<float>(r, col);
      if (z <= 0.0f || z < c.min_range_m || z > c.max_range_m || uni(rng) < c.dropout_rate) {
        o = 0.0f;
        continue;
      }
      const float jump = EdgeJump(in, r, col);
      if (std::abs(jump) > c.edge_jump_m && uni(rng) < c.flying_pixel_rate) {
        z += uni(rng) * jump;  // mixed pixel: somewhere between the two surfaces
      }
      o = z + static_cast<float>(c.sigma_base_m + c.sigma_per_m * z) * gauss(rng);
    }
  }
}

void ActiveStereo(const cv::Mat& in, const ActiveStereoDepthConfig& c, double focal_px, std::mt19937_64& rng,
                  cv::Mat* out) {
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  const float k = static_cast<float>(c.sigma_disparity_px / (focal_px * c.baseline_m));
  cv::Mat invalid = cv::Mat::zeros(in.size(), CV_8U);
  for (int r = 0; r < in.rows; ++r) {
    for (int col = 0; col < in.cols; ++col) {
      // The far side of an edge is seen by one imager only: no match there.
      if (EdgeJump(in, r, col) < -c.edge_jump_m) {
        for (int dc = -c.edge_invalid_px; dc <= c.edge_invalid_px; ++dc) {
          const int cc = col + dc;
          if (cc >= 0 && cc < in.cols && in.at<float>(r, cc) > in.at<float>(r, col) - c.edge_jump_m) {
            invalid.at<uint8_t>(r, cc) = 1;
          }
        }
      }
    }
  }
  for (int r = 0; r < in.rows; ++r) {
    for (int col = 0; col < in.cols; ++col) {
      const float z = in.at<float>(r, col);
      float& o = out->at<float>(r, col);
      if (z <= 0.0f || z < c.min_range_m || z > c.max_range_m || invalid.at<uint8_t>(r, col) ||
          uni(rng) < c.dropout_rate) {
        o = 0.0f;
      } else {
        o = z + k * z * z * gauss(rng);
      }
    }
  }
}

}  // namespace

cv::Mat ApplyDepthNoise(const cv::Mat& depth_exact, const DepthNoiseConfig& config, double focal_px,
                        uint64_t seed) {
  CV_Assert(depth_exact.type() == CV_32FC1);
  if (config.kind == DepthNoiseKind::kNone) return depth_exact.clone();
  cv::Mat out(depth_exact.size(), CV_32FC1);
  std::mt19937_64 rng(seed);
  if (config.kind == DepthNoiseKind::kTimeOfFlight) {
    TimeOfFlight(depth_exact, config.tof, rng, &out);
  } else {
    ActiveStereo(depth_exact, config.stereo, focal_px, rng, &out);
  }
  return out;
}

}  // namespace sim
