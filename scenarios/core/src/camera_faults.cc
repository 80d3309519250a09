#include "scenarios/core/camera_faults.h"

#include <algorithm>
#include <random>

#include "scenarios/core/stream_seed.h"

namespace scenarios {
namespace {

// Streams of the fault schedule, apart from every system's own (which use 1..29 and named k*Stream constants below
// 100): adding faults to a scenario never shifts its other draws.
constexpr int kDropStream = 101;
constexpr int kJitterStream = 102;
constexpr int kHoleStream = 103;
constexpr int kOutageStream = 104;

double Uniform01(uint64_t seed) {
  std::mt19937_64 rng(seed);
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

}  // namespace

CameraFaultConfig ReadCameraFaults(yaml_detail::Fields& f, const std::string& key) {
  CameraFaultConfig c;
  if (!f.Has(key)) return c;
  yaml_detail::Fields k(f.file(), f.Path(key), f.Node(key),
                        {"frame_drop_rate", "latency_jitter_s", "depth_holes", "detector_outage"});
  k.Optional("frame_drop_rate", &c.frame_drop_rate);
  if (!(c.frame_drop_rate >= 0.0 && c.frame_drop_rate < 1.0)) {
    k.Fail(k.Path("frame_drop_rate"), "must be in [0, 1), got " + std::to_string(c.frame_drop_rate));
  }
  c.latency_jitter_s = k.NonNegative("latency_jitter_s", 0.0);
  if (k.Has("depth_holes")) {
    yaml_detail::Fields h(f.file(), k.Path("depth_holes"), k.Node("depth_holes"), {"fraction", "blob_px"});
    h.Optional("fraction", &c.depth_hole_fraction);
    if (!(c.depth_hole_fraction >= 0.0 && c.depth_hole_fraction < 1.0)) {
      h.Fail(h.Path("fraction"), "must be in [0, 1), got " + std::to_string(c.depth_hole_fraction));
    }
    h.Optional("blob_px", &c.depth_hole_blob_px);
    if (c.depth_hole_blob_px < 1 || c.depth_hole_blob_px > 1000) {
      h.Fail(h.Path("blob_px"), "must be within 1..1000 px, got " + std::to_string(c.depth_hole_blob_px));
    }
  }
  if (k.Has("detector_outage")) {
    yaml_detail::Fields o(f.file(), k.Path("detector_outage"), k.Node("detector_outage"), {"rate_per_min", "duration_s"});
    c.outage_rate_per_min = o.NonNegative("rate_per_min", 0.0);
    c.outage_duration_s = o.Positive("duration_s", c.outage_duration_s);
  }
  return c;
}

std::vector<MetricSpec> CameraFaultMetricSpecs() {
  return {
      {"fault_frames_dropped", "count", Pooling::kMean, "camera frames lost (faults.frame_drop_rate)"},
      {"fault_dropped_fraction", "1", Pooling::kMean, "share of camera frames lost"},
      {"fault_detector_outage_s", "s", Pooling::kMean, "time inside detector outage windows (faults.detector_outage)"},
      {"fault_latency_jitter_mean_s", "s", Pooling::kMean, "mean extra latency drawn per frame (faults.latency_jitter_s)"},
      {"fault_depth_hole_fraction", "1", Pooling::kMean,
       "mean share of depth pixels the holes cleared per frame (faults.depth_holes)"},
  };
}

CameraFaultSchedule::CameraFaultSchedule(const CameraFaultConfig& config, int seed, double duration_s)
    : config_(config), seed_(seed) {
  if (config_.outage_rate_per_min > 0.0) {
    // Poisson starts over the run, each window outage_duration_s long.
    std::mt19937_64 rng(detail::StreamSeed(seed, 0, kOutageStream));
    std::exponential_distribution<double> gap(config_.outage_rate_per_min / 60.0);
    for (double t = gap(rng); t < duration_s; t += gap(rng)) outages_.emplace_back(t, t + config_.outage_duration_s);
  }
}

bool CameraFaultSchedule::InOutage(double t) const {
  return std::any_of(outages_.begin(), outages_.end(), [t](const auto& w) { return t >= w.first && t < w.second; });
}

CameraFaultSchedule::Frame CameraFaultSchedule::Next(int index, double t, double latency_s) {
  Frame f;
  f.dropped = config_.frame_drop_rate > 0.0 && Uniform01(detail::StreamSeed(seed_, index, kDropStream)) < config_.frame_drop_rate;
  f.detector_out = InOutage(t);
  const double jitter =
      config_.latency_jitter_s > 0.0 ? config_.latency_jitter_s * Uniform01(detail::StreamSeed(seed_, index, kJitterStream)) : 0.0;
  // In order: a pipeline hands frames on one after another.
  f.delivery_s = std::max(t + latency_s + jitter, last_delivery_s_);
  last_delivery_s_ = f.delivery_s;
  if (config_.depth_hole_fraction > 0.0) f.depth_hole_seed = detail::StreamSeed(seed_, index, kHoleStream) | 1u;
  if (frames_ > 0) frame_period_s_ = (t - last_t_) > 0.0 ? t - last_t_ : frame_period_s_;
  last_t_ = t;
  ++frames_;
  dropped_ += f.dropped;
  out_frames_ += f.detector_out;
  jitter_sum_s_ += jitter;
  return f;
}

void CameraFaultSchedule::AddHoleFraction(double fraction) {
  hole_fraction_sum_ += fraction;
  ++hole_frames_;
}

void CameraFaultSchedule::AddMetrics(std::map<std::string, double>* metrics) const {
  if (!config_.Any()) return;
  (*metrics)["fault_frames_dropped"] = dropped_;
  (*metrics)["fault_dropped_fraction"] = frames_ > 0 ? static_cast<double>(dropped_) / frames_ : 0.0;
  // The outage windows as the camera saw them: frames inside one, times the frame period.
  (*metrics)["fault_detector_outage_s"] = out_frames_ * frame_period_s_;
  (*metrics)["fault_latency_jitter_mean_s"] = frames_ > 0 ? jitter_sum_s_ / frames_ : 0.0;
  (*metrics)["fault_depth_hole_fraction"] = hole_frames_ > 0 ? hole_fraction_sum_ / hole_frames_ : 0.0;
}

}  // namespace scenarios
