// Wires one furniture scenario together, tick by tick: sim renders a frame -> the simulated detector and depth
// model -> perception (lift, register, track) -> control (controller -> omni kinematics -> wheel
// speeds) -> sim. Lockstep multi-rate scheduling (physics, camera, control rates from the scenario),
// so results do not depend on host speed; an optional perception latency delays estimates.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/furniture/config.h"
#include "scenarios/furniture/scoring.h"
#include "sim/offscreen_renderer.h"
#include "sim/world.h"

namespace scenarios {

// Per-frame hook for tools (bench, debug image dumps): called after perception with the frame's
// exact render and the detections.
struct FurnitureFrameView {
  double t = 0.0;
  const sim::RenderedImages* images = nullptr;
  const std::vector<perception::KeypointDetection>* detections = nullptr;
  const perception::CameraCalibration* calibration = nullptr;
};
using FurnitureFrameHook = std::function<void(const FurnitureFrameView&)>;

class FurnitureRunner {
 public:
  // Composes and compiles the scene, creates the renderer; throws sim::SceneError / ScenarioError.
  FurnitureRunner(const FurnitureScenarioConfig& config, sim::GlContext& gl);
  ~FurnitureRunner();

  // Runs one seed to the end (or to a physics instability, which is recorded as the failure).
  FurnitureRun RunSeed(int seed, const FurnitureFrameHook& hook = nullptr);

  const sim::World& world() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scenarios
