// Camera faults (scenarios/core/camera_faults.h): the schedule drawn from the seed, and the `faults:` reader.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/core/camera_faults.h"

namespace scenarios {
namespace {

constexpr double kPeriod = 1.0 / 15.0;

TEST(CameraFaults, NoneDrawsNothingAndReportsNothing) {
  CameraFaultSchedule s(CameraFaultConfig{}, 3, 60.0);
  for (int k = 0; k < 900; ++k) {
    const auto f = s.Next(k, k * kPeriod, 0.1);
    EXPECT_FALSE(f.dropped);
    EXPECT_FALSE(f.detector_out);
    EXPECT_EQ(f.depth_hole_seed, 0u);
    EXPECT_DOUBLE_EQ(f.delivery_s, k * kPeriod + 0.1);
  }
  std::map<std::string, double> m;
  s.AddMetrics(&m);
  EXPECT_TRUE(m.empty());
}

TEST(CameraFaults, DropsAtTheRateSameSeedSameFrames) {
  CameraFaultConfig c;
  c.frame_drop_rate = 0.3;
  CameraFaultSchedule a(c, 5, 1000.0), b(c, 5, 1000.0), other(c, 6, 1000.0);
  int dropped = 0, same = 0, differ = 0;
  for (int k = 0; k < 10000; ++k) {
    const bool d = a.Next(k, k * kPeriod, 0.0).dropped;
    dropped += d;
    same += d == b.Next(k, k * kPeriod, 0.0).dropped;
    differ += d != other.Next(k, k * kPeriod, 0.0).dropped;
  }
  EXPECT_NEAR(dropped / 10000.0, 0.3, 0.02);
  EXPECT_EQ(same, 10000);
  EXPECT_GT(differ, 2000);  // another seed, another pattern
  std::map<std::string, double> m;
  a.AddMetrics(&m);
  EXPECT_EQ(m.at("fault_frames_dropped"), dropped);
  EXPECT_NEAR(m.at("fault_dropped_fraction"), dropped / 10000.0, 1e-12);
}

TEST(CameraFaults, JitterIsBoundedAndKeepsFramesInOrder) {
  CameraFaultConfig c;
  c.latency_jitter_s = 0.2;  // three frame periods: later frames would overtake without the ordering
  CameraFaultSchedule s(c, 1, 100.0);
  double last = -1.0, sum = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const double t = k * kPeriod;
    const auto f = s.Next(k, t, 0.05);
    EXPECT_GE(f.delivery_s, t + 0.05);
    EXPECT_GE(f.delivery_s, last);
    // Never later than its own draw would put it, or the previous frame's delivery.
    EXPECT_LE(f.delivery_s, std::max(t + 0.05 + 0.2, last) + 1e-12);
    last = f.delivery_s;
    sum += f.delivery_s - t - 0.05;
  }
  std::map<std::string, double> m;
  s.AddMetrics(&m);
  EXPECT_NEAR(m.at("fault_latency_jitter_mean_s"), 0.1, 0.01);  // the uniform draw's mean
  EXPECT_GE(sum / 1500, m.at("fault_latency_jitter_mean_s"));   // ordering only ever delays
}

TEST(CameraFaults, OutagesCoverTheExpectedShareOfTime) {
  CameraFaultConfig c;
  c.outage_rate_per_min = 6.0;
  c.outage_duration_s = 2.0;
  CameraFaultSchedule s(c, 9, 600.0);
  int out = 0;
  const int frames = static_cast<int>(600.0 / kPeriod);
  for (int k = 0; k < frames; ++k) out += s.Next(k, k * kPeriod, 0.0).detector_out;
  // A point is inside some window with probability 1 - exp(-rate * duration) = 0.18.
  EXPECT_NEAR(static_cast<double>(out) / frames, 1.0 - std::exp(-0.1 * 2.0), 0.06);
  std::map<std::string, double> m;
  s.AddMetrics(&m);
  EXPECT_NEAR(m.at("fault_detector_outage_s"), out * kPeriod, 1e-9);
}

TEST(CameraFaults, DepthHolesGiveEachFrameItsOwnSeed) {
  CameraFaultConfig c;
  c.depth_hole_fraction = 0.05;
  CameraFaultSchedule s(c, 2, 10.0);
  const auto f0 = s.Next(0, 0.0, 0.0), f1 = s.Next(1, kPeriod, 0.0);
  EXPECT_NE(f0.depth_hole_seed, 0u);
  EXPECT_NE(f1.depth_hole_seed, 0u);
  EXPECT_NE(f0.depth_hole_seed, f1.depth_hole_seed);
}

TEST(CameraFaults, ReaderChecksEveryField) {
  const auto read = [](const std::string& yaml) {
    yaml_detail::Fields f("s.yaml", "", YAML::Load(yaml), {"faults"});
    return ReadCameraFaults(f);
  };
  const CameraFaultConfig c = read(
      "faults: {frame_drop_rate: 0.1, latency_jitter_s: 0.05, depth_holes: {fraction: 0.02, blob_px: 9},"
      " detector_outage: {rate_per_min: 2, duration_s: 1.5}}");
  EXPECT_DOUBLE_EQ(c.frame_drop_rate, 0.1);
  EXPECT_DOUBLE_EQ(c.latency_jitter_s, 0.05);
  EXPECT_DOUBLE_EQ(c.depth_hole_fraction, 0.02);
  EXPECT_EQ(c.depth_hole_blob_px, 9);
  EXPECT_DOUBLE_EQ(c.outage_rate_per_min, 2.0);
  EXPECT_DOUBLE_EQ(c.outage_duration_s, 1.5);
  EXPECT_FALSE(read("{}").Any());
  const auto field_of = [&](const std::string& yaml) {
    try {
      read(yaml);
    } catch (const ScenarioError& e) {
      return e.field();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(field_of("faults: {frame_drop_rate: 1}"), "faults.frame_drop_rate");
  EXPECT_EQ(field_of("faults: {latency_jitter_s: -0.1}"), "faults.latency_jitter_s");
  EXPECT_EQ(field_of("faults: {depth_holes: {fraction: 1.5}}"), "faults.depth_holes.fraction");
  EXPECT_EQ(field_of("faults: {depth_holes: {blob_px: 0}}"), "faults.depth_holes.blob_px");
  EXPECT_EQ(field_of("faults: {detector_outage: {duration_s: 0}}"), "faults.detector_outage.duration_s");
  EXPECT_EQ(field_of("faults: {frame_drops: 0.1}"), "faults.frame_drops");
}

}  // namespace
}  // namespace scenarios
