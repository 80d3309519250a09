// Runs one seed of a mobile-manipulator scenario: the scene composed once (the workshop with the AIMM), then per
// seed the docking task from the seed's envelope cell: the reference marker pose recorded at the docked position,
// the start placed, and the closed loop (docking camera -> ArUco pose -> docking law -> swerve kinematics -> wheel
// servos -> physics) at the camera's rate until the law docks, loses the marker or times out. Ground truth is read
// only to place the robot and to score.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <stdexcept>
#include <random>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "common/occupancy_grid.h"
#include "common/planar_pose.h"
#include "perception/types.h"
#include "scenarios/core/scenario_system.h"
#include "control/joint_trajectory.h"
#include "control/skill_state_machine.h"
#include "control/swerve_odometry.h"
#include "perception/laser_localization.h"
#include "scenarios/mobile_manipulator/config.h"

namespace sim {
class GlContext;
}
namespace perception {
class StageTimer;
}

namespace scenarios {

// One docking camera frame, for the frame writer.
struct DockingFrameView {
  double t = 0.0;
  const cv::Mat* rgb = nullptr;
  bool marker_found = false;
  std::vector<cv::Point2d> corners_px;
  std::string state;
  bool docking_camera = true;  // false: another camera's frame (wrist, the scene's), no marker expected
  // fetch_part's estimate frames: the depth the estimator got (CV_32FC1 m) and what it was told (intrinsics, the
  // camera's pose in the arm base frame, up) with the true part pose: bench/part_pose_replay's input.
  const cv::Mat* depth = nullptr;
  const nlohmann::json* estimate_input = nullptr;
};
using DockingFrameHook = std::function<void(const DockingFrameView&)>;

class MobileManipulatorSeedResult : public SeedResult {
 public:
  EnvelopeCell cell;
  std::string outcome;  // the docking law's final state: docked, marker_lost, timeout
  bool success = false;
  std::vector<double> t;
  std::vector<common::PlanarPose> truth;  // base pose per camera frame
  std::vector<bool> marker_seen;
  common::PlanarPose start, final_pose, docked_pose;
  // Task nav_dock: the pre-docking goal, the planned path, and per control tick the truth and AMCL's estimate.
  common::PlanarPose predock_goal;
  std::vector<Eigen::Vector2d> planned_path;
  std::vector<common::PlanarPose> nav_truth, nav_estimate;
  bool nav_success = false;
  // Unmapped obstacles placed this seed (world pose of each, its model and footprint) and the routes replanned around
  // what the torso camera saw of them.
  struct PlacedObstacle {
    std::string model;
    common::PlanarPose pose;
    Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();
    Eigen::Vector2d center = Eigen::Vector2d::Zero();  // of the footprint, in the obstacle's frame
    std::array<Eigen::Vector2d, 4> corners_world;      // the footprint rectangle in the world
  };
  std::vector<PlacedObstacle> obstacles;
  std::vector<Eigen::Vector2d> obstacle_route;  // the route they were placed on (planned from the true start)
  std::vector<std::vector<Eigen::Vector2d>> replanned_paths;
  std::vector<Eigen::Vector2d> marked_obstacle_points;  // world: what the robot marked on its map
  nlohmann::json report;  // per-seed block of the report page
  std::string part;       // task fetch_part: the part this run fetches
  control::BehaviourTrace behaviour_trace;  // and the states it went through
};

class MobileManipulatorRunner {
 public:
  // Composes the scene and checks what only it can tell (sites, cameras, the robot's drive). Throws ScenarioError
  // naming the file and the field.
  MobileManipulatorRunner(const MobileManipulatorScenarioConfig& config, sim::GlContext& gl);
  ~MobileManipulatorRunner();
  MobileManipulatorSeedResult RunSeed(int seed, const DockingFrameHook& hook = {});
  // Where the station is (marker, docked pose), for the report; with task nav_dock also the recorded map.
  nlohmann::json SceneOutline() const;
  // Task nav_dock: the recorded map (what the lasers saw in the survey) and the planning map; empty otherwise.
  const common::OccupancyGrid& recorded_map() const;
  const common::OccupancyGrid& planning_map() const;

 private:
  // What the docking law works from: the marker pose recorded at the docked position through the stated camera.
  struct DockingReference {
    Eigen::Isometry3d X_base_marker_ref = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d X_base_camera_stated = Eigen::Isometry3d::Identity();
    perception::CameraIntrinsics stated_intrinsics;
  };
  // Localisation state carried across the navigation of one run (AMCL, odometry, the lasers' noise stream).
  struct NavigationState {
    std::unique_ptr<perception::LaserLocalizer> amcl;
    std::unique_ptr<control::SwerveOdometry> odometry;
    std::mt19937_64 laser_rng;
    std::array<double, control::kSwerveModuleCount> commanded{};  // the modules' last steering commands
    // The navigation's own map: the planning map plus the unmapped obstacles it marked when blocked this run, and
    // its inflation (what the planner plans on). Empty until the first leg starts.
    std::optional<common::OccupancyGrid> memory;
    control::CostMap costmap;
    int replans = 0;  // over the run
    int obstacle_frames = 0;  // torso camera frames taken
  };
  // RunSeed without the frames hash, which RunSeed adds to the record whichever way the task returned.
  MobileManipulatorSeedResult RunTask(int seed, const DockingFrameHook& hook);
  // Parks the unmapped obstacles out of sight (below the floor).
  void ParkObstacles();
  // Places this seed's unmapped obstacles on the route from `start` to `goal` planned on the recorded map, each
  // placement checked to leave a route (ground truth: this is the scenario generator, not the robot).
  void PlaceUnmappedObstacles(int seed, const common::PlanarPose& start, const common::PlanarPose& goal,
                              MobileManipulatorSeedResult* res);
  // One torso D435 frame: unmapped obstacle points, world frame (through the pose estimate `est`).
  std::vector<Eigen::Vector2d> SenseObstacles(const common::PlanarPose& est, const common::OccupancyGrid& memory,
                                              uint64_t noise_seed, perception::StageTimer* timer);
  // Clearance between the robot's footprint at the true pose and the nearest placed obstacle (inf: none placed).
  double UnmappedObstacleClearance() const;
  void PrepareNavigation(sim::GlContext& gl);
  // The docking reference: the robot placed at the docked pose, the marker seen through the stated camera.
  std::optional<std::string> RecordReference(const CalibrationError& calibration_error, DockingReference* ref);

  // Task fetch_part (fetch_part.cc): the skills the behaviour sequences, each returning its outcome. A run that cannot
  // go on (physics, a broken precondition) throws SkillAbort.
  struct SkillAbort : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  struct FetchRun;
  void PrepareFetch(sim::GlContext& gl);
  MobileManipulatorSeedResult RunFetchPart(int seed, const DockingFrameHook& hook);
  // The flange pose (arm base frame) that puts the wrist camera at viewpoint `view`, through `X_flange_camera`.
  Eigen::Isometry3d ViewFlangePose(size_t view, const Eigen::Isometry3d& X_flange_camera) const;
  std::optional<std::string> MoveArm(FetchRun* run, const control::JointVector& q_goal, double* motion_s);
  std::string SkillNavigate(FetchRun* run, MobileManipulatorSeedResult* res);
  std::string SkillDock(FetchRun* run, MobileManipulatorSeedResult* res);
  std::string SkillUndock(FetchRun* run, const std::map<std::string, double>& params, MobileManipulatorSeedResult* res);
  std::string SkillCalibrate(FetchRun* run, MobileManipulatorSeedResult* res);
  std::string SkillEstimate(FetchRun* run, const std::map<std::string, double>& params, MobileManipulatorSeedResult* res);
  void ScoreFetch(const FetchRun& run, MobileManipulatorSeedResult* res) const;
  std::string SkillGrasp(FetchRun* run, const std::map<std::string, double>& params, MobileManipulatorSeedResult* res);
  // AMCL told the true pose plus the operator's error (drawn from rng), odometry at zero.
  NavigationState StartLocalisation(int seed, std::mt19937_64* rng);
  // Plans on the costmap from AMCL's estimate and follows the path to `goal` (res->nav_success when it arrives); the
  // nav_* metrics of this leg. An error string for an aborted run.
  std::optional<std::string> DriveTo(const common::PlanarPose& goal, NavigationState* nav,
                                     MobileManipulatorSeedResult* res, perception::StageTimer* timer);
  // The docking loop from where the robot stands until the law ends; stops the base and lets it come to rest, then
  // sets res->final_pose, outcome, success and the dock_* metrics. An error string for an aborted run.
  std::optional<std::string> Dock(const DockingReference& ref, const DockingFrameHook& hook,
                                  MobileManipulatorSeedResult* res, perception::StageTimer* timer);
  // Drives from the seed's start to its pre-docking pose (res->nav_success); an error string for an aborted run.
  std::optional<std::string> Navigate(int seed, MobileManipulatorSeedResult* res, perception::StageTimer* timer);
  void FinishNavigationMetrics(MobileManipulatorSeedResult* res) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const MobileManipulatorScenarioConfig& config_;
};

}  // namespace scenarios
