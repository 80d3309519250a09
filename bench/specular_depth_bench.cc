// Cost per 640 x 480 frame of the specular depth model (sim/specular_depth_model.h) beside the ordinary ToF noise model
// it follows in the wrist camera's chain (paper 002, Sec. 4: the reflective part 4). The model's cost grows with the
// reflective pixels in view, so three frames: none, a part-sized patch (100 x 100 px, 3 %), and the whole frame (the
// worst case). A benchmark, not a test: it prints and asserts nothing.
//   specular_depth_bench [--frames N]
#include "common/allocator_policy.h"
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "sim/depth_sensor_model.h"
#include "sim/specular_depth_model.h"

namespace {

constexpr int kRows = 480, kCols = 640;

template <typename F>
double MsPerCall(int n, F&& f) {
  f();  // warm up
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / n;
}

}  // namespace

int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();  // as the testbed binary does (common/allocator_policy.h)
  int frames = 200;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::stoi(argv[i + 1]);
  }
  perception::CameraIntrinsics k;
  k.width = kCols;
  k.height = kRows;
  k.fx = k.fy = 452.0;
  k.cx = (kCols - 1) / 2.0;
  k.cy = (kRows - 1) / 2.0;
  // A plane 0.45 m away tilted 45 deg about the camera x axis: every pixel valid, every branch of the model taken.
  cv::Mat exact(kRows, kCols, CV_32FC1);
  const double ny = std::sin(M_PI / 4), nz = -std::cos(M_PI / 4);
  for (int r = 0; r < kRows; ++r) {
    const float z = static_cast<float>(nz * 0.45 / (ny * (r - k.cy) / k.fy + nz));
    for (int c = 0; c < kCols; ++c) exact.at<float>(r, c) = z;
  }
  sim::SpecularSurfaceTable table;
  table.per_geom.resize(2);
  table.per_geom[1] = {0.6, 1.0, 1.0};  // part_4_steel
  const cv::Mat none(kRows, kCols, CV_32SC1, cv::Scalar(0));
  cv::Mat patch = none.clone();
  patch(cv::Rect(270, 190, 100, 100)).setTo(1);
  const cv::Mat whole(kRows, kCols, CV_32SC1, cv::Scalar(1));
  const sim::SpecularDepthConfig config;
  const cv::Mat noisy = sim::ApplyDepthNoise(exact, sim::DepthNoiseConfig{}, k.fx, 1);
  uint64_t seed = 0;

  std::printf("specular_depth_bench: %d x %d, %d frames each, ms per frame\n\n", kCols, kRows, frames);
  std::printf("%-52s %10s\n", "stage", "ms");
  std::printf("%-52s %10.3f\n", "ApplyDepthNoise (ToF), for scale",
              MsPerCall(frames, [&] { sim::ApplyDepthNoise(exact, sim::DepthNoiseConfig{}, k.fx, ++seed); }));
  const struct {
    const char* name;
    const cv::Mat* seg;
  } cases[] = {{"ApplySpecularDepth, no reflective pixel", &none},
               {"ApplySpecularDepth, 100 x 100 px reflective (3 %)", &patch},
               {"ApplySpecularDepth, whole frame reflective", &whole}};
  for (const auto& c : cases) {
    std::printf("%-52s %10.3f\n", c.name, MsPerCall(frames, [&] {
                  sim::ApplySpecularDepth(noisy, exact, *c.seg, table, k, config, ++seed);
                }));
  }
  return 0;
}
