// A furniture scenario (kind: furniture): omni-directional robots carrying furniture in the living room, tracked
// by the fixed Kinect (ref 000, Sec. V). Plain structs with defaults and the strict loader: every key is checked
// (a typo is an error, never a silent default), every error names the file and the field.
// Schema and an example: scenarios/README.md ("Furniture scenarios").
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/planar_pose.h"
#include "control/planar_controller.h"
#include "perception/constant_velocity_tracker.h"
#include "perception/keypoint_pose_estimator.h"
#include "perception/learned_keypoint_detector.h"
#include "scenarios/core/camera_faults.h"
#include "scenarios/core/criteria.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/stated_calibration.h"
#include "scenarios/core/yaml_fields.h"
#include "sim/depth_sensor_model.h"
#include "sim/simulated_keypoint_detector.h"
#include "sim/simulated_omni_drive.h"

namespace scenarios {

// A scalar or a [min, max] range, sampled uniformly per seed.
struct Range {
  double min = 0.0, max = 0.0;
};

struct PoseRange {
  Range x, y, yaw;  // m, m, rad (the file says yaw_deg)
  common::PlanarPose Centre() const { return {(x.min + x.max) / 2, (y.min + y.max) / 2, (yaw.min + yaw.max) / 2}; }
};

struct StaticObjectConfig {
  std::string name;
  std::string model;  // model name; class name for keypoint classes
  PoseRange pose;
};

struct Waypoint {
  common::PlanarPose pose;
};

struct RobotConfig {
  std::string name;
  std::string model;
  std::string carried_name;   // furniture carried through the Tripous attachment
  std::string carried_model;
  PoseRange start;
  std::optional<PoseRange> goal;           // closed loop on the visual estimate; sampled per seed
  std::vector<Waypoint> path;              // or: a scripted operator drives this path (open loop)
  double path_speed_mps = 0.25;
  double path_yaw_rate_radps = 0.5;
  sim::OmniMotorConfig motor;
};

struct CameraConfig {
  std::string name = "kinect";
  int width = 640;
  int height = 480;
  double rate_hz = 15.0;
  double latency_s = 0.0;  // perception latency: estimates reach control this much later
  sim::DepthNoiseConfig depth_noise;
  int multisamples = 0;  // offscreen antialiasing (sim::RendererOptions); the simulated detector reads no colour
};

struct ControlConfig {
  double rate_hz = 15.0;
  std::string controller = "translate_then_rotate";
  control::ControllerParams params;
};

struct ScoringConfig {
  double success_position_tolerance_m = 0.10;
  double success_yaw_tolerance_rad = common::DegToRad(9.4);
  double settle_s = 3.0;
};

// Which keypoint detector the loop runs (`detector.kind`): the simulated one (sim/simulated_keypoint_detector.h, from
// depth and segmentation) or the learned network on the rendered colour image (perception/learned_keypoint_detector.h).
enum class DetectorKind { kSimulated, kLearned };
DetectorKind ParseDetectorKind(const std::string& name);  // throws std::invalid_argument

struct LearnedDetectorConfig {
  std::string model_card;  // resolved path; required for kLearned
  perception::LearnedKeypointDetectorConfig decoder;
};

struct FurnitureScenarioConfig : yaml_detail::ScenarioHead {
  double duration_s = 30.0;
  int seeds = 1;
  int ci_seeds = 1;
  CameraConfig camera;
  CalibrationErrorConfig calibration_error;  // what perception is told about the camera (scenarios/core/stated_calibration.h)
  CameraFaultConfig faults;                  // dropped frames, latency jitter, depth holes, detector outages
  DetectorKind detector_kind = DetectorKind::kSimulated;
  sim::SimulatedKeypointDetectorConfig detector;  // kSimulated
  LearnedDetectorConfig learned_detector;         // kLearned
  perception::KeypointPoseEstimatorConfig estimator;
  perception::TrackerConfig tracker;
  ControlConfig control;
  ScoringConfig scoring;
  std::vector<StaticObjectConfig> static_objects;
  std::vector<RobotConfig> robots;
  std::vector<CriterionConfig> criteria;
};

// Loads and validates; throws ScenarioError naming the file and the field.
FurnitureScenarioConfig LoadFurnitureScenario(const std::string& path);

// models_dir/furniture/NAME.xml or models_dir/robots/NAME.xml; throws ScenarioError when neither exists.
std::string ResolveModelFile(const FurnitureScenarioConfig& config, const std::string& model, const std::string& field);

}  // namespace scenarios
