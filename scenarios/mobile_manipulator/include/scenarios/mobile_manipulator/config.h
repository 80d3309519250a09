// A mobile-manipulator scenario (kind: mobile_manipulator): the AIMM of paper 002 in the workshop. This step has
// the accurate-docking task (paper Sec. 2.1.1 "Accurate Docking", Sec. 4: the docking envelope): the robot starts at
// an attack angle and distance from the docking station, its docking camera's frames go through the ArUco marker
// pose (perception/aruco_marker_pose.h) into the marker docking law (control/marker_docking_controller.h) at 20 Hz,
// the swerve kinematics turn the twist into module setpoints, and the base drives on its wheels. Plain structs with
// defaults and a strict loader: every error names the file and the field. Schema: scenarios/README.md.
#pragma once

#include <string>
#include <vector>

#include "control/dijkstra_planner.h"
#include "control/skill_state_machine.h"
#include "control/touch_centroid_skill.h"
#include "perception/depth_obstacle_points.h"
#include "perception/part_pose_estimator.h"
#include "sim/depth_sensor_model.h"
#include "sim/specular_depth_model.h"
#include "control/marker_docking_controller.h"
#include "control/occupancy_grid_io.h"
#include "control/path_follower.h"
#include "control/swerve_kinematics.h"
#include "scenarios/core/criteria.h"
#include "scenarios/core/stated_calibration.h"
#include "scenarios/core/yaml_fields.h"
#include "scenarios/mobile_manipulator/hand_eye_task.h"
#include "perception/laser_localization.h"
#include "sim/occupancy_map_recorder.h"
#include "sim/simulated_laser.h"

namespace scenarios {

struct DockingTaskConfig {
  std::string station_marker_site = "dock_marker";  // scene site at the marker's centre (ground truth, scoring)
  std::string docked_pose_site = "dock_pose";       // scene site where the base stands when docked
  int marker_id = 7;
  std::string dictionary = "DICT_4X4_50";
  double marker_side_m = 0.15;
  std::string camera = "docking_cam";  // camera of the robot model
  std::string camera_site = "docking_cam_optical";  // its optical frame (the nominal mounting, stated to perception)
  int width = 640, height = 480;
  int multisamples = 0;  // offscreen antialiasing of the marker images (sim::RendererOptions)
  double rate_hz = 20.0;  // paper: 20 Hz IDS uEye
  control::MarkerDockingConfig controller;
  // Scoring: a run docked when the controller reports docked and the base stands within these of the true pose.
  double success_position_m = 0.02;
  double success_yaw_rad = 1.0 * 3.14159265358979323846 / 180.0;
};

// The docking envelope (paper Sec. 4): starts on rays at attack angles from the station's normal, at distances of
// the docking camera from the marker, the robot facing the marker. Seed k runs cell k of an ordering that lists
// the coarse grid (ci_*) first, so that the first ci_seeds seeds are the coarse grid and every seed number always
// names the same cell.
struct EnvelopeConfig {
  std::vector<double> attack_angles_rad;
  std::vector<double> distances_m;
  std::vector<double> ci_attack_angles_rad;  // subsets of the above
  std::vector<double> ci_distances_m;
  // Where the reference fails: beyond this angle closer than this distance (paper: > 45 deg, < 60 cm).
  double reference_failure_angle_rad = 45.0 * 3.14159265358979323846 / 180.0;
  double reference_failure_distance_m = 0.60;
  int repeats = 1;  // runs per cell (different noise seeds)
};

struct EnvelopeCell {
  double attack_angle_rad = 0.0;
  double distance_m = 0.0;
  int repeat = 0;
  bool in_reference_failure_region = false;
};

// Navigation and docking (paper 002, Sec. 2.1.1 and 4: "forty tests of navigation and accurate docking ... from
// different starting positions and with target positions in different orientation configurations"): the recorded
// map from a laser survey, AMCL on the two safety lasers with swerve wheel odometry, Dijkstra on the inflated map, the
// path follower to a pre-docking pose in front of the station, then the docking law. Per seed: a start anywhere in
// the free workshop, and the pre-docking pose on a ray at an angle from the station's normal.
// Obstacles absent from the recorded map (paper 002, Sec. 2.1.1: the navigation avoids what its sensors see beyond the
// map): models under models/obstacles/, one instance each in the scene, parked out of sight while the map is
// recorded. Each seed places `per_seed` of them on its first planned route (between min_from_start and min_from_goal
// along it, and the footprint that far from the start and goal in a straight line too; up to max_lateral_offset off
// it, any yaw, min_separation apart), each placement checked to leave a route to the goal, so a seed tests avoidance
// and never asks for the impossible.
struct UnmappedObstaclesConfig {
  struct Model {
    std::string model;       // models/obstacles/<model>.xml; its instance is "obstacle_<model>"
    std::string model_file;  // resolved path
  };
  std::vector<Model> models;
  int per_seed = 0;  // 0: none placed
  double min_from_start_m = 2.0;
  double min_from_goal_m = 2.5;
  double max_lateral_offset_m = 0.3;
  double min_separation_m = 3.0;
};

// The torso D435 as the navigation's obstacle sensor: depth frames at rate_hz through the active-stereo noise model,
// lifted to obstacle points in the base frame (perception/depth_obstacle_points.h), those the map does not explain
// marked on the navigation's copy of the map, which is inflated again; the route is replanned when they block it (or
// when the path follower reports its corridor blocked), at most max_replans times a run.
struct ObstacleCameraConfig {
  bool enabled = false;
  std::string camera = "torso_d435";
  int width = 320, height = 240;
  double rate_hz = 5.0;
  sim::DepthNoiseConfig noise;  // kind active_stereo by default (set by the loader)
  perception::DepthObstacleConfig detection;
  double footprint_margin_m = 0.05;  // around the robot's own footprint: its own body, not an obstacle
  double map_match_radius_m = 0.15;  // points this close to a mapped obstacle are that obstacle
  // Mark every frame's unmapped points (costmap_2d's obstacle layer) and replan when they block the rest of the route,
  // beyond replan_skip_m ahead; false: mark only when the follower reports its corridor blocked (stop, then replan).
  bool mark_every_frame = true;
  // Marks reach this far around each point: the camera sees an obstacle's near faces only, through z^2 stereo noise.
  double mark_padding_m = 0.15;
  // The safety lasers as a second obstacle source (the 2D costmap's own): their returns within this range that the
  // map does not explain within laser_map_match_radius_m. They see what crosses their plane (0.20 m) all round, also
  // the last metre in front of the base, which the torso camera's view of the floor does not reach. 0: camera only.
  double laser_max_range_m = 3.0;
  double laser_map_match_radius_m = 0.25;
  double replan_skip_m = 0.3;
  int max_replans = 12;
};

struct NavigationConfig {
  UnmappedObstaclesConfig obstacles;
  ObstacleCameraConfig obstacle_camera;
  sim::MapSurveyConfig survey;  // the recorded map (heights: what the lasers see)
  std::vector<double> planning_heights_m = {0.05, 0.2, 0.5, 1.0, 1.5};  // the planning map adds what 3D sensors see
  control::InflationConfig inflation;
  control::DijkstraPlannerConfig planner;
  control::PathFollowerConfig follower;
  perception::LaserLocalizationConfig localization;
  sim::LaserConfig laser;
  double laser_rate_hz = 10.0;
  double control_rate_hz = 20.0;
  // Start: uniformly over cells at least this far from mapped obstacles and this far from the station.
  double start_clearance_m = 0.9;
  double start_min_distance_m = 5.0;
  // What the operator tells AMCL at the start (the true pose plus this much error, drawn per seed).
  double initial_error_m = 0.2;
  double initial_error_rad = 5.0 * 3.14159265358979323846 / 180.0;
  // Pre-docking pose: the docking camera at this distance from the marker, on a ray at an angle from the station's
  // normal drawn in [min, max] (counter-clockwise positive), facing the marker.
  double predock_distance_m = 1.2;
  double predock_min_angle_rad = -30.0 * 3.14159265358979323846 / 180.0;
  double predock_max_angle_rad = 30.0 * 3.14159265358979323846 / 180.0;
  double timeout_s = 120.0;
};

// One part of the fetch_part task: a model under models/parts/ and how many runs use it (paper 002, Table 2).
struct FetchPart {
  std::string model;       // models/parts/<model>.xml; its instance in the scene has the same name
  std::string model_file;  // resolved path
  int runs = 1;
  bool symmetric = false;  // rotationally symmetric about the model's z: scored with ADD-S (paper: bold in Table 1)
};

// A viewpoint of the estimate skill: the wrist camera's optical axis points at the taught part area from this
// distance, `elevation` below the horizontal, its horizontal part heading `azimuth` in the docked base frame
// (counter-clockwise about the vertical; 0: looking along the base's +x). Image up points along the heading.
struct ObservationView {
  double distance_m = 0.45;
  double elevation_rad = 70.0 * 3.14159265358979323846 / 180.0;
  double azimuth_rad = 0.0;
};

// The whole operation (paper 002, Sec. 4, Table 2): from the charging spot, navigate to the workstation, dock,
// calibrate the wrist camera, estimate the part's pose from the wrist camera's RGB-D, touch its centroid, retract and
// undock; sequenced by the behaviour. Seeds run the parts in a round-robin order (each part's runs as in Table 2),
// so the first seeds are one of each part.
struct FetchPartConfig {
  std::vector<FetchPart> parts;
  std::string start_site = "charging_pose";  // where the robot stands at the start (docked at its charging spot)
  std::string table_site = "part_table_top";  // the table top's centre (ground truth: placing the part, scoring)
  // The part's origin is placed uniformly in this rectangle of the table-top frame, at a uniform yaw.
  double placement_x_m = -0.25, placement_y_m = -0.05;
  double placement_half_x_m = 0.08, placement_half_y_m = 0.06;
  // The taught part area, in the docked base frame (the operator's teach-in: where parts lie when docked).
  Eigen::Vector3d look_at_base = Eigen::Vector3d::Zero();
  bool look_at_given = false;  // otherwise the placement rectangle's centre seen from the true docked pose
  // The estimate considers only points within this of the taught part area (per axis of the arm base frame): the
  // placement rectangle's half-diagonal plus the largest part, with room for a docking error.
  double part_area_radius_m = 0.25;
  std::vector<ObservationView> views = {ObservationView{}};
  std::string camera = "wrist_tof";
  std::string camera_site = "wrist_tof_optical";
  int width = 640, height = 480;  // the calibration's size: the intrinsics it measured hold
  double contact_tolerance_m = 0.010;  // grasp-centroid contact: fingertip midpoint within this of the true centroid
  double undock_distance_m = 0.8;      // the undock skill backs off this far (odometry)
  double undock_speed_mps = 0.2;
  double arm_settle_s = 0.3;  // after the arm reaches an observation pose, before the image
  sim::DepthNoiseConfig depth_noise;        // the wrist ToF camera's (kind tof)
  sim::SpecularDepthConfig specular;        // and on reflective materials (read from the model's materials)
  bool specular_enabled = true;             // false: reflective materials get the plain ToF model (an ablation)
  perception::PartPoseConfig pose;          // the estimate skill
  control::TouchCentroidConfig touch;       // the grasp skill
  control::Behaviour behaviour;             // the state machine over the skills (AimmSkillCatalogue)

  // The part seed k (1-based) runs: round-robin over the parts, skipping those whose runs are used up.
  int PartOfSeed(int seed) const;
  int TotalRuns() const;
};

struct MobileManipulatorScenarioConfig : yaml_detail::ScenarioHead {
  enum class Task { kDockEnvelope, kNavDock, kHandEyeCalibration, kFetchPart };
  Task task = Task::kDockEnvelope;
  std::string robot_model = "aimm";  // models/robots/<model>.xml
  std::string robot = "aimm";        // its instance name in the scene
  int seeds = 1, ci_seeds = 1;
  double timestep_s = 0.002;  // the scene's; read back from the model
  control::SwerveGeometry swerve;
  DockingTaskConfig docking;
  EnvelopeConfig envelope;  // task dock_envelope
  NavigationConfig navigation;  // task nav_dock
  HandEyeTaskConfig hand_eye;   // task hand_eye_calibration (the robot docked at docking.docked_pose_site), and
                                // fetch_part's calibrate skill
  FetchPartConfig fetch;        // task fetch_part
  CalibrationErrorConfig calibration_error;  // of the docking camera (it cancels: the reference is recorded with it)
  std::vector<CriterionConfig> criteria;

  // The cell seed k (1-based) runs.
  EnvelopeCell CellOfSeed(int seed) const;
};

// Loads and validates; throws ScenarioError naming the file and the field.
MobileManipulatorScenarioConfig LoadMobileManipulatorScenario(const std::string& path);

}  // namespace scenarios
