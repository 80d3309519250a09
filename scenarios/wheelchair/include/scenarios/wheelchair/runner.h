// Runs a wheelchair scenario (scenarios/wheelchair_config.h): the chair drives physically on its wheels in the
// scene (sim/), its D435 renders colour, depth and segmentation at the camera rate, the simulated detector reports
// door and handle boxes, and the deployable perception chain of ref 001 runs on them (perception/: median box depth,
// SORT, placement with the T265-like odometry, semantic map). In approach mode control/'s door-approach controller
// drives the chair from the map. Every frame is scored against the simulator's ground truth
// (scenarios/wheelchair_scoring.h); results pool over seeds.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenarios/core/scenario_system.h"
#include "scenarios/wheelchair/config.h"
#include "scenarios/wheelchair/scoring.h"
#include "sim/offscreen_renderer.h"

namespace scenarios {

// One measured distance of a correctly detected object: both methods on the same box.
struct WheelchairDepthSample {
  std::string class_name;
  double true_m = 0.0;      // optical-axis depth of the object's centre (site <instance>_centre)
  double median_m = NAN;    // perception::BoxDepthMethod::kMedian; NaN when it had too few valid pixels
  double centre_m = NAN;    // kCentrePixel on the same box
  int seed = 0;
  double t = 0.0;  // s since the run started
};

// One seed: `record` (seed, completed, failure reason, durations, per-seed metrics, stage timings) and the raw
// frames and samples that pool over seeds.
struct WheelchairSeedResult : SeedResult {
  std::vector<DetectionFrame> detection_frames;
  std::vector<MotFrame> mot_frames;
  std::vector<std::string> mot_sequences;  // the MOTChallenge sequences written from mot_frames (mot_challenge.h)
  std::vector<WheelchairDepthSample> depth_samples;
  MapScore map;
  std::map<std::string, int> map_phantoms_by_class;  // of map.phantom_entry_ids
  nlohmann::json report = nlohmann::json::object();  // the seed's part of wheelchair.json (wheelchair_report.h)
  // Trajectories for TUM files, world frame (odometry mapped with the true start pose).
  std::vector<double> t;
  std::vector<common::PlanarPose> truth, t265, wheel;
};

// A frame as the runner saw it, for --save-frames.
struct WheelchairFrameView {
  double t = 0.0;
  const sim::RenderedImages* images = nullptr;
  const std::vector<perception::BoxDetection>* detections = nullptr;
  const std::vector<perception::SortTrack>* tracks = nullptr;
};
using WheelchairFrameHook = std::function<void(const WheelchairFrameView&)>;

class WheelchairRunner {
 public:
  // Composes and compiles the scene with the chair (throws sim::SceneError naming the file), checks that the
  // start site, the camera, the approach target and every object's <instance>_centre site exist (ScenarioError
  // naming the scenario field otherwise). Writes nothing.
  WheelchairRunner(const WheelchairScenarioConfig& config, sim::GlContext& gl);
  ~WheelchairRunner();

  // One seed. A failure inside the run (physics instability, a broken invariant) is reported as
  // record.completed = false with the reason; it never throws for that.
  WheelchairSeedResult RunSeed(int seed, const WheelchairFrameHook& hook = {});

  const WheelchairScenarioConfig& config() const { return config_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  WheelchairScenarioConfig config_;
};

// The metrics that pool from raw records (detections, depth, MOT, map: the kPooled ones of WheelchairMetrics())
// of one seed or of several.
std::map<std::string, double> PoolWheelchairMetrics(const std::vector<const WheelchairSeedResult*>& seeds);

// CLEAR MOT per seed (identities must not chain across seeds), counts added, MOTA and MOTP from the sums;
// `class_filter` empty: both classes.
MotStats PoolWheelchairMot(const std::vector<const WheelchairSeedResult*>& seeds, const std::string& class_filter);

}  // namespace scenarios
