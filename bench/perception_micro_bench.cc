// Micro-benchmarks of the deployable perception stages on synthetic data: robust registration at several
// outlier ratios, depth lifting and a tracker update with several objects. A benchmark, not a test.
#include <benchmark/benchmark.h>

#include <random>

#include "perception/constant_velocity_tracker.h"
#include "perception/depth_lifting.h"
#include "perception/robust_keypoint_registration.h"

namespace {

void BM_Registration(benchmark::State& state) {
  const int n = 10;
  const double outlier_share = state.range(0) / 100.0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Eigen::Vector3d> source, target;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() << 1.0, -0.5, 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng) + 0.5);
    source.push_back(p);
    target.push_back(i < n * outlier_share ? Eigen::Vector3d(3 * u(rng), 3 * u(rng), u(rng))
                                           : Eigen::Vector3d(X * p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))));
  }
  perception::RegistrationConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(perception::RegisterWithCorrespondences(source, target, config));
}
BENCHMARK(BM_Registration)->Arg(0)->Arg(30)->Arg(50)->Arg(60)->Unit(benchmark::kMicrosecond);

void BM_LiftKeypoint(benchmark::State& state) {
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(2.5f));
  const perception::CameraIntrinsics K{640, 480, 433.0, 433.0, 319.5, 239.5};
  perception::DepthLiftingConfig config;
  config.window_radius_px = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(perception::LiftKeypoint(depth, K, 320.3, 240.7, config));
}
BENCHMARK(BM_LiftKeypoint)->Arg(1)->Arg(2)->Arg(4);

void BM_TrackerUpdate(benchmark::State& state) {
  const int objects = static_cast<int>(state.range(0));
  perception::ConstantVelocityTracker tracker;
  std::vector<perception::PoseMeasurement> m;
  for (int i = 0; i < objects; ++i) m.push_back({"chair", 0.9, {0.8 * i, 0.0, 0.1 * i}});
  double t = 0.0;
  for (auto _ : state) {
    t += 1.0 / 15.0;
    for (auto& x : m) x.pose.x += 0.01;
    benchmark::DoNotOptimize(tracker.Update(t, m));
  }
}
BENCHMARK(BM_TrackerUpdate)->Arg(2)->Arg(6)->Arg(12);

}  // namespace

BENCHMARK_MAIN();
