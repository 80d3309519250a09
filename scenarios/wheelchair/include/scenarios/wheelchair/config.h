// A wheelchair scenario (kind: wheelchair): the smart wheelchair of ref 001 (Lecrosnier et al. 2021) driving
// through a scene of doors while its perception layer (simulated detector -> median box depth -> SORT -> 3D
// placement with T265 odometry -> semantic map) runs on the rendered D435 frames. Either a scripted operator drives
// a path (mode scripted: the reference's experiment, the corridor) or the door-approach controller drives the chair
// to a door found in the map (mode approach). Plain structs with defaults and a strict loader: every error names the
// file and the field. Schema: scenarios/README.md ("Wheelchair scenarios").
#pragma once

#include <map>
#include <string>
#include <vector>

#include "control/door_approach_controller.h"
#include "perception/box_depth.h"
#include "perception/semantic_map.h"
#include "perception/sort_tracker.h"
#include "scenarios/core/camera_faults.h"
#include "scenarios/core/criteria.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/stated_calibration.h"
#include "scenarios/core/yaml_fields.h"
#include "sim/depth_sensor_model.h"
#include "sim/simulated_box_detector.h"
#include "sim/simulated_tracking_odometry.h"

namespace scenarios {

// One step of the scripted operator (a person with the joystick, steering with ground truth as the furniture
// scenarios' operator does): drive to a point, turn on the spot to a heading, or wait.
struct DriveStep {
  enum class Kind { kGoto, kTurnTo, kWait };
  Kind kind = Kind::kGoto;
  double x = 0.0, y = 0.0;  // kGoto: world metres
  double yaw = 0.0;         // kTurnTo: world heading, rad (the file says deg)
  double wait_s = 0.0;      // kWait
};

struct WheelchairApproachConfig {
  std::string target;  // the door the user picks (scene instance name, e.g. "door_2"); for scoring
  control::DoorApproachConfig controller;
  double timeout_s = 40.0;         // the run fails the approach if not arrived by then
  double handle_search_s = 2.0;    // after arrival, perceive this long before reporting the handle
  double handle_max_distance_m = 0.8;  // control::SelectHandle
};

struct WheelchairScenarioConfig : yaml_detail::ScenarioHead {
  std::string robot_model = "wheelchair";  // models/robots/<model>.xml
  std::string camera = "d435_color";       // camera of the robot model
  std::string camera_site = "d435";        // its optical frame (mounting calibration)
  std::string base_site = "base";          // the odometry frame's origin on the robot
  int seeds = 1, ci_seeds = 1;
  double duration_s = 60.0;  // longest run; a scripted path that ends earlier ends the run

  int width = 640, height = 480;
  int multisamples = 0;  // offscreen antialiasing (sim::RendererOptions); the simulated detector reads no colour
  double camera_rate_hz = 10.0;
  double control_rate_hz = 20.0;
  sim::DepthNoiseConfig depth_noise;
  CalibrationErrorConfig calibration_error;  // what perception is told about the camera (scenarios/core/stated_calibration.h)
  CameraFaultConfig faults;                  // dropped frames, latency jitter, depth holes, detector outages

  std::map<std::string, std::string> objects = {{"door_", "door"}, {"handle_", "handle"}};  // geom prefix -> class
  sim::SimulatedBoxDetectorConfig detector;
  perception::BoxDepthConfig box_depth;
  perception::SortConfig sort;
  perception::SemanticMapConfig map;
  sim::TrackingOdometryConfig odometry;
  sim::WheelEncoderConfig encoders;

  // Start: a site of the scene (its position) or a position, heading and per-seed jitter.
  std::string start_site = "wheelchair_start";
  bool start_at_position = false;
  double start_x = 0.0, start_y = 0.0;  // when start_at_position
  double start_yaw = 0.0;          // rad
  double start_jitter_m = 0.0;     // uniform in a disc of this radius
  double start_jitter_yaw = 0.0;   // uniform in +-, rad

  enum class Mode { kScripted, kApproach };
  Mode mode = Mode::kScripted;
  double drive_speed_mps = 0.5;        // scripted operator's cruise speed
  double drive_turn_rate_radps = 0.6;  // and turn rate on the spot
  std::vector<DriveStep> path;         // mode scripted
  WheelchairApproachConfig approach;   // mode approach

  // Scoring.
  std::vector<double> depth_bands_m = {0.0, 2.0, 3.0, 4.0, 5.0, 1e9};
  double map_gate_door_m = 1.0, map_gate_handle_m = 0.3;
  std::vector<CriterionConfig> criteria;
};

// Loads and validates; throws ScenarioError naming the file and the field.
WheelchairScenarioConfig LoadWheelchairScenario(const std::string& path);

}  // namespace scenarios
