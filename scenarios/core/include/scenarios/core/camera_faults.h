// Camera faults of a closed loop (issue 13 item 3, first part), declared under `faults:` in a furniture or wheelchair
// scenario and drawn from the seed: what real robots' cameras do that a clean simulation does not.
//
//   faults:
//     frame_drop_rate: 0.1                            # each camera frame is lost with this probability
//     latency_jitter_s: 0.05                          # each frame's estimate arrives up to this much later (uniform)
//     depth_holes: {fraction: 0.05, blob_px: 12}      # zero-depth blobs over about this share of every depth frame
//     detector_outage: {rate_per_min: 2, duration_s: 1.5}   # windows in which the detector sees nothing
//
// The schedule is drawn from streams of its own (core/stream_seed.h), so a scenario without faults draws nothing and
// keeps its numbers, and one fault's draws never shift another's. A dropped frame reaches no part of perception (the
// tracker predicts through it, as through an occlusion); an outage leaves the frame but empties the detector's output;
// jitter keeps frames in order (a frame is never delivered before the one before it). What was injected is reported
// per seed in metrics named fault_* (CameraFaultMetricSpecs), only in scenarios that declare faults.
#pragma once

#include <cstdint>
#include <vector>

#include "scenarios/core/metric_catalogue.h"
#include "scenarios/core/yaml_fields.h"

namespace scenarios {

struct CameraFaultConfig {
  double frame_drop_rate = 0.0;        // [0, 1)
  double latency_jitter_s = 0.0;       // >= 0
  double depth_hole_fraction = 0.0;    // [0, 1): the share of pixels the blobs cover (before they overlap)
  int depth_hole_blob_px = 12;         // blob diameter
  double outage_rate_per_min = 0.0;    // >= 0: outage starts, a Poisson process
  double outage_duration_s = 1.0;      // > 0
  bool Any() const {
    return frame_drop_rate > 0.0 || latency_jitter_s > 0.0 || depth_hole_fraction > 0.0 || outage_rate_per_min > 0.0;
  }
};

// Reads `faults` (the keys above) from `f` when present; ScenarioError naming the field for a value out of range.
CameraFaultConfig ReadCameraFaults(yaml_detail::Fields& f, const std::string& key = "faults");

// The metrics of what was injected: fault_frames_dropped, fault_dropped_fraction, fault_detector_outage_s,
// fault_latency_jitter_mean_s, fault_depth_hole_fraction (all pooled as a mean over seeds).
std::vector<MetricSpec> CameraFaultMetricSpecs();

// One seed's faults, frame by frame.
class CameraFaultSchedule {
 public:
  CameraFaultSchedule(const CameraFaultConfig& config, int seed, double duration_s);

  struct Frame {
    bool dropped = false;
    bool detector_out = false;
    double delivery_s = 0.0;      // when its estimate reaches control (latency, jitter, in order)
    uint64_t depth_hole_seed = 0;  // for sim::ApplyDepthHoles; 0: no holes
  };
  // Camera frame `index` (0, 1, ...) taken at time t with the scenario's fixed latency; call in frame order.
  Frame Next(int index, double t, double latency_s);

  // Records the share of a frame's depth pixels the holes cleared (for the metric).
  void AddHoleFraction(double fraction);
  // The fault_* metrics of the frames so far (empty when the config has no fault).
  void AddMetrics(std::map<std::string, double>* metrics) const;
  const CameraFaultConfig& config() const { return config_; }

 private:
  bool InOutage(double t) const;
  CameraFaultConfig config_;
  int seed_;
  std::vector<std::pair<double, double>> outages_;  // [start, end) in s
  double last_delivery_s_ = -1.0;
  int frames_ = 0, dropped_ = 0, out_frames_ = 0;
  double jitter_sum_s_ = 0.0, hole_fraction_sum_ = 0.0;
  int hole_frames_ = 0;
  double frame_period_s_ = 0.0, last_t_ = 0.0;
};

}  // namespace scenarios
