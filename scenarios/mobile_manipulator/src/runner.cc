#include "scenarios/mobile_manipulator/runner.h"
#include "runner_impl.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <limits>
#include <random>

#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include "control/dijkstra_planner.h"
#include "control/marker_docking_controller.h"
#include "control/occupancy_grid_io.h"
#include "control/path_follower.h"
#include "control/swerve_kinematics.h"
#include "control/swerve_odometry.h"
#include "perception/laser_localization.h"
#include "perception/aruco_marker_pose.h"
#include "perception/stage_timer.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/stated_calibration.h"
#include "scenarios/core/stream_seed.h"
#include "sim/occupancy_map_recorder.h"
#include "sim/offscreen_renderer.h"
#include "sim/simulated_laser.h"
#include "sim/simulated_swerve_drive.h"
#include "sim/world.h"

namespace scenarios {
namespace fs = std::filesystem;

MobileManipulatorRunner::MobileManipulatorRunner(const MobileManipulatorScenarioConfig& config, sim::GlContext& gl)
    : impl_(std::make_unique<Impl>()), config_(config) {
  const auto& c = config_;
  auto& I = *impl_;
  I.robot = c.robot;
  sim::SceneSpec spec;
  spec.scene_file = c.scene_file;
  sim::ArticulatedSpec robot;
  robot.name = c.robot;
  robot.model_file = (fs::path(c.models_dir) / "robots" / (c.robot_model + ".xml")).string();
  spec.articulated.push_back(robot);
  for (const auto& part : c.fetch.parts) spec.static_objects.push_back({part.model, part.model_file});
  for (const auto& m : c.navigation.obstacles.models) spec.static_objects.push_back({"obstacle_" + m.model, m.model_file});
  I.world = std::make_unique<sim::World>(spec);
  sim::World& world = *I.world;
  world.FreeJointOf(c.robot);
  auto need = [&](int id, const std::string& what, const std::string& field) {
    if (id < 0) throw ScenarioError(c.file, field, "no " + what + " in the composed scene");
    return id;
  };
  const std::string prefix = c.robot + "/";
  I.camera = need(world.FindCamera(prefix + c.docking.camera), "camera '" + prefix + c.docking.camera + "'", "docking.camera");
  I.base_site = need(world.FindSite(prefix + "base"), "site '" + prefix + "base'", "robot");
  I.marker_site = need(world.FindSite(c.docking.station_marker_site), "site '" + c.docking.station_marker_site + "'",
                       "docking.station_marker_site");
  I.dock_site = need(world.FindSite(c.docking.docked_pose_site), "site '" + c.docking.docked_pose_site + "'",
                     "docking.docked_pose_site");
  try {
    I.drive = std::make_unique<sim::SimulatedSwerveDrive>(world, c.robot);
  } catch (const sim::SceneError& e) {
    throw ScenarioError(c.file, "robot", e.what());
  }
  if (c.docking.width > world.offscreen_width() || c.docking.height > world.offscreen_height()) {
    throw ScenarioError(c.file, "docking.width/height",
                        std::to_string(c.docking.width) + " x " + std::to_string(c.docking.height) +
                            " exceeds the scene's offscreen buffer " + std::to_string(world.offscreen_width()) + " x " +
                            std::to_string(world.offscreen_height()));
  }
  perception::ArucoMarkerConfig aruco;
  aruco.dictionary = c.docking.dictionary;
  aruco.marker_side_m = c.docking.marker_side_m;
  try {
    I.aruco = std::make_unique<perception::ArucoMarkerPoseEstimator>(aruco);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(c.file, "docking.dictionary", e.what());
  }
  // The swerve kinematics from the robot's drawings: module positions and the steering range of the model (a module
  // commanded past its end stop drags its wheel sideways).
  world.Forward();
  control::SwerveGeometry geometry = c.swerve;
  geometry.module_positions_m = I.drive->ModulePositions(world, I.base_site);
  // A little inside the end stop, so the servo never presses against it.
  geometry.max_steer_angle_rad = I.drive->SteeringLimit(world) - 0.05;
  try {
    I.kinematics = std::make_unique<control::SwerveKinematics>(geometry);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(c.file, "robot", std::string("swerve geometry of the model: ") + e.what());
  }
  I.renderer = std::make_unique<sim::OffscreenRenderer>(gl, world.model(), c.docking.width, c.docking.height,
                                                      sim::RendererOptions{c.docking.multisamples});
  I.robot_geoms = world.GeomsOf(c.robot);
  I.floor = world.GroundPlanes();

  world.Forward();
  I.X_world_marker = world.SitePose(I.marker_site);
  I.docked = PlanarOf(world.SitePose(I.dock_site));
  // The nominal mounting, from the model at rest.
  if (auto bad = I.Place(I.docked)) throw ScenarioError(c.file, "robot", *bad);
  const perception::CameraCalibration cal =
      sim::CameraCalibrationOf(world, I.camera, c.docking.width, c.docking.height);
  I.X_base_camera_nominal = world.SitePose(I.base_site).inverse() * cal.X_world_camera;
  // The marker must be in view from the docked pose, or no reference can be recorded.
  sim::RenderedImages img;
  I.renderer->RenderRgbd(world, I.camera, &img);
  const auto seen = I.aruco->Estimate(img.rgb, cal.intrinsics, c.docking.marker_id);
  if (!seen.found()) {
    throw ScenarioError(c.file, "docking.marker_id",
                        "marker " + std::to_string(c.docking.marker_id) + " (" + c.docking.dictionary +
                            ") not seen by " + c.docking.camera + " from the docked pose: " + seen.message);
  }
  if (c.task == MobileManipulatorScenarioConfig::Task::kNavDock ||
      c.task == MobileManipulatorScenarioConfig::Task::kFetchPart) {
    PrepareNavigation(gl);
  }
  if (c.task == MobileManipulatorScenarioConfig::Task::kHandEyeCalibration ||
      c.task == MobileManipulatorScenarioConfig::Task::kFetchPart) {
    const auto& h = c.hand_eye;
    need(world.FindCamera(prefix + h.camera), "camera '" + prefix + h.camera + "'", "hand_eye.camera");
    need(world.FindSite(h.pattern_site), "site '" + h.pattern_site + "'", "hand_eye.pattern_site");
    if (h.width > world.offscreen_width() || h.height > world.offscreen_height()) {
      throw ScenarioError(c.file, "hand_eye.width/height", "exceeds the scene's offscreen buffer");
    }
    I.wrist_renderer = std::make_unique<sim::OffscreenRenderer>(gl, world.model(), h.width, h.height);
  }
  if (c.task == MobileManipulatorScenarioConfig::Task::kFetchPart) PrepareFetch(gl);
}

void MobileManipulatorRunner::PrepareNavigation(sim::GlContext& gl) {
  const auto& c = config_;
  const auto& n = c.navigation;
  auto& I = *impl_;
  sim::World& world = *I.world;
  // Unmapped obstacles: parked while the map is recorded, so they are not in it.
  for (const auto& m : n.obstacles.models) {
    Impl::ObstacleInstance o;
    o.model = m.model;
    o.instance = "obstacle_" + m.model;
    try {
      const sim::InstanceGeometry geometry(world, o.instance);
      o.footprint = Eigen::AlignedBox2d(geometry.bounds().min().head<2>(), geometry.bounds().max().head<2>());
    } catch (const sim::SceneError& e) {
      throw ScenarioError(c.file, "navigation.obstacles.models", e.what());
    }
    I.obstacle_instances.push_back(o);
  }
  ParkObstacles();
  // The base's footprint from its geoms at rest (it stands docked after the constructor's check): the clearance to
  // unmapped obstacles is scored against it, and the torso camera ignores points inside it.
  try {
    I.robot_footprint = BaseFootprint(world, c.robot, I.base_site);
  } catch (const sim::SceneError& e) {
    throw ScenarioError(c.file, "robot", std::string("footprint: ") + e.what());
  }
  spdlog::debug("robot footprint in the base frame: x {:.3f}..{:.3f}, y {:.3f}..{:.3f}", I.robot_footprint.min().x(),
                I.robot_footprint.max().x(), I.robot_footprint.min().y(), I.robot_footprint.max().y());
  if (n.obstacle_camera.enabled) {
    const auto& oc = n.obstacle_camera;
    const std::string name = c.robot + "/" + oc.camera;
    I.obstacle_camera = world.FindCamera(name);
    if (I.obstacle_camera < 0) throw ScenarioError(c.file, "navigation.obstacle_camera.camera", "no camera '" + name + "' in the robot model");
    if (oc.width > world.offscreen_width() || oc.height > world.offscreen_height()) {
      throw ScenarioError(c.file, "navigation.obstacle_camera.width/height", "exceeds the scene's offscreen buffer");
    }
    const perception::CameraCalibration cal = sim::CameraCalibrationOf(world, I.obstacle_camera, oc.width, oc.height);
    I.obstacle_intrinsics = cal.intrinsics;
    const Eigen::Isometry3d X_world_base = world.SitePose(I.base_site);
    I.X_base_obstacle_camera = X_world_base.inverse() * cal.X_world_camera;  // the drawings: the model at rest
    I.obstacle_detection = oc.detection;
    I.obstacle_detection.base_height_above_floor_m = X_world_base.translation().z();  // the workshop floor is z = 0
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(oc.footprint_margin_m);
    I.obstacle_detection.footprint_center_m = I.robot_footprint.center();
    I.obstacle_detection.footprint_half_extents_m = 0.5 * I.robot_footprint.sizes() + margin;
    I.obstacle_renderer = std::make_unique<sim::OffscreenRenderer>(gl, world.model(), oc.width, oc.height);
  }
  // The recorded map: a laser survey without the robot (the mapping run's robot is not in its own map).
  try {
    sim::MapSurveyConfig laser_survey = n.survey;
    I.recorded_map = sim::SurveyOccupancyMap(world, laser_survey, I.robot_geoms);
    sim::MapSurveyConfig planning_survey = n.survey;
    planning_survey.heights_m = n.planning_heights_m;
    I.planning_map = sim::SurveyOccupancyMap(world, planning_survey, I.robot_geoms);
  } catch (const sim::SceneError& e) {
    throw ScenarioError(c.file, "navigation.survey_start", e.what());
  }
  I.costmap = control::InflateObstacles(I.planning_map, n.inflation);
  for (const char* name : {"laser_front", "laser_rear"}) {
    const std::string site = c.robot + "/" + name;
    if (world.FindSite(site) < 0) throw ScenarioError(c.file, "robot", "no laser site '" + site + "' in the robot model");
    I.lasers.push_back(std::make_unique<sim::SimulatedLaser>(world, site, I.robot_geoms, n.laser));
  }
  // Mountings from the model at rest (the robot stands docked after the constructor's check).
  const Eigen::Isometry3d X_world_base = world.SitePose(I.base_site);
  for (const auto& laser : I.lasers) I.X_base_laser.push_back(PlanarOf(X_world_base.inverse() * laser->Pose(world)));
  // Start cells: known free, clear of mapped obstacles, away from the station.
  const Eigen::Vector2d marker = I.X_world_marker.translation().head<2>();
  for (int iy = 0; iy < I.costmap.height; iy += 4) {
    for (int ix = 0; ix < I.costmap.width; ix += 4) {
      if (I.recorded_map.At(ix, iy) != common::OccupancyGrid::kFree) continue;
      if (I.costmap.DistanceAt(ix, iy) < n.start_clearance_m) continue;
      const Eigen::Vector2d p(I.costmap.CenterX(ix), I.costmap.CenterY(iy));
      if ((p - marker).norm() < n.start_min_distance_m) continue;
      I.start_cells.push_back(iy * I.costmap.width + ix);
    }
  }
  if (I.start_cells.empty()) {
    throw ScenarioError(c.file, "navigation.start_clearance_m", "no free cell of the map is that clear of obstacles");
  }
}

const common::OccupancyGrid& MobileManipulatorRunner::recorded_map() const { return impl_->recorded_map; }
const common::OccupancyGrid& MobileManipulatorRunner::planning_map() const { return impl_->planning_map; }

MobileManipulatorRunner::~MobileManipulatorRunner() = default;

nlohmann::json MobileManipulatorRunner::SceneOutline() const {
  const auto& I = *impl_;
  const Eigen::Vector3d m = I.X_world_marker.translation();
  return {{"marker", {m.x(), m.y()}}, {"docked", {I.docked.x, I.docked.y, I.docked.yaw}}};
}

MobileManipulatorSeedResult MobileManipulatorRunner::RunSeed(int seed, const DockingFrameHook& hook) {
  impl_->frames = sim::FrameHash();
  MobileManipulatorSeedResult res = RunTask(seed, hook);
  res.record.frames_hash = impl_->frames.Hex();
  return res;
}

MobileManipulatorSeedResult MobileManipulatorRunner::RunTask(int seed, const DockingFrameHook& hook) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto& c = config_;
  auto& I = *impl_;
  sim::World& world = *I.world;
  MobileManipulatorSeedResult res;
  res.record.seed = seed;
  if (c.task == MobileManipulatorScenarioConfig::Task::kDockEnvelope) res.cell = c.CellOfSeed(seed);
  res.docked_pose = I.docked;
  perception::StageTimer timer;
  auto fail = [&](const std::string& why) {
    res.record.failure_reason = why;
    res.report["failure_reason"] = why;
    return res;
  };

  ParkObstacles();  // the last seed's obstacles leave with it
  if (c.task == MobileManipulatorScenarioConfig::Task::kFetchPart) return RunFetchPart(seed, hook);
  if (c.task == MobileManipulatorScenarioConfig::Task::kHandEyeCalibration) {
    // Docked at the workstation, the wrist camera is calibrated on the chessboard (paper 002, Eq. 2-5).
    if (auto bad = I.Place(I.docked)) return fail(*bad);
    // Every view passes through here for the frames hash; on to the hook when there is one.
    HandEyeFrameHook frames = [&](int view, const cv::Mat& rgb, bool detected) {
      I.HashFrame(rgb);
      if (hook) {
        DockingFrameView v;
        v.t = view;
        v.rgb = &rgb;
        v.docking_camera = false;
        v.state = "view " + std::to_string(view) + (detected ? ": chessboard found" : ": chessboard NOT found");
        hook(v);
      }
    };
    HandEyeTaskResult r;
    {
      perception::StageTimer::ScopedStage s(&timer, "hand_eye_task");
      r = RunHandEyeCalibrationTask(world, *I.wrist_renderer, c.robot, c.hand_eye, StreamSeed(seed, 0, 21), frames);
    }
    res.record.metrics = r.metrics;
    res.record.metrics["hand_eye_success"] = r.completed ? 1.0 : 0.0;
    res.outcome = r.completed ? "calibrated" : r.failure_reason;
    res.success = r.completed;
    res.report = r.report;
    res.report["seed"] = seed;
    res.report["completed"] = true;
    res.report["outcome"] = res.outcome;
    res.report["metrics"] = r.metrics;
    for (const auto& [stage, st] : timer.Stats()) res.record.timings.push_back({stage, st.count, st.mean_ms, st.p95_ms, st.max_ms});
    res.record.completed = true;
    res.record.sim_duration_s = world.time();
    res.record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return res;
  }

  // What perception is told about the docking camera this seed (the reference is recorded through it too).
  const CalibrationError calibration_error = DrawCalibrationError(c.calibration_error, StreamSeed(seed, 0, 7));
  // 1. The reference: the marker pose seen from the docked position, recorded once per seed.
  DockingReference ref;
  if (auto bad = RecordReference(calibration_error, &ref)) return fail(*bad);
  const PlanarPose docked_truth = I.TrueBase();  // where the robot stood when the reference was recorded

  if (c.task == MobileManipulatorScenarioConfig::Task::kDockEnvelope) {
    // 2. The start of this seed's cell: the docking camera at `distance` from the marker, on the ray at the attack
    // angle from the marker's normal, the robot turned so that the camera looks at the marker.
    res.start = I.FacingMarker(res.cell.attack_angle_rad, res.cell.distance_m);
    if (auto bad = I.Place(res.start)) return fail(*bad);
    // A start inside the scene's furniture would explode rather than dock: the cell is not a valid start here.
    if (I.Collisions() > 0) {
      return fail("the start pose collides with the scene (" + std::to_string(I.Collisions()) + " contacts)");
    }
  } else {
    // 2. Navigate from a start anywhere in the workshop to the pre-docking pose.
    if (auto bad = Navigate(seed, &res, &timer)) return fail(*bad);
    if (!res.nav_success) {
      FinishNavigationMetrics(&res);
      res.outcome = res.report.value("nav_outcome", std::string("navigation failed"));
      res.record.metrics["dock_success"] = 0.0;
      res.record.metrics["nav_dock_success"] = 0.0;
      for (const auto& [stage, st] : timer.Stats()) res.record.timings.push_back({stage, st.count, st.mean_ms, st.p95_ms, st.max_ms});
      res.record.completed = true;
      res.record.sim_duration_s = world.time();
      res.record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      return res;
    }
  }

  // 3. The closed loop at the camera's rate.
  if (auto bad = Dock(ref, hook, &res, &timer)) return fail(*bad);
  auto& M = res.record.metrics;
  const PlanarPose e = Relative(I.docked, res.final_pose);
  if (c.task == MobileManipulatorScenarioConfig::Task::kDockEnvelope) {
    M["attack_angle_deg"] = common::RadToDeg(res.cell.attack_angle_rad);
    M["start_distance_m"] = res.cell.distance_m;
    M["in_reference_failure_region"] = res.cell.in_reference_failure_region ? 1.0 : 0.0;
    M["failure_outside_reference_region"] = (!res.success && !res.cell.in_reference_failure_region) ? 1.0 : 0.0;
  } else {
    FinishNavigationMetrics(&res);
    M["nav_dock_success"] = res.nav_success && res.success ? 1.0 : 0.0;
  }
  const PlanarPose reference_offset = Relative(I.docked, docked_truth);
  M["reference_pose_offset_m"] = std::hypot(reference_offset.x, reference_offset.y);

  for (const auto& [stage, s] : timer.Stats()) res.record.timings.push_back({stage, s.count, s.mean_ms, s.p95_ms, s.max_ms});
  res.record.completed = true;
  res.record.sim_duration_s = world.time();
  res.record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json path_json = nlohmann::json::array();
  for (size_t i = 0; i < res.truth.size(); i += 2) path_json.push_back({res.truth[i].x, res.truth[i].y, res.truth[i].yaw});
  res.report.update(nlohmann::json{{"seed", seed},
                {"completed", true},
                {"attack_angle_deg", common::RadToDeg(res.cell.attack_angle_rad)},
                {"distance_m", res.cell.distance_m},
                {"repeat", res.cell.repeat},
                {"in_reference_failure_region", res.cell.in_reference_failure_region},
                {"outcome", res.outcome},
                {"success", res.success},
                {"position_error_mm", 1000.0 * M["dock_position_error_m"]},
                {"yaw_error_deg", common::RadToDeg(std::abs(e.yaw))},
                {"time_s", M["dock_time_s"]},
                {"start", {res.start.x, res.start.y, res.start.yaw}},
                {"final", {res.final_pose.x, res.final_pose.y, res.final_pose.yaw}},
                {"path", path_json}});
  if (c.task != MobileManipulatorScenarioConfig::Task::kDockEnvelope) {
    for (const char* k : {"attack_angle_deg", "distance_m", "repeat", "in_reference_failure_region"}) res.report.erase(k);
  }
  return res;
}

std::optional<std::string> MobileManipulatorRunner::RecordReference(const CalibrationError& calibration_error,
                                                                    DockingReference* ref) {
  const auto& c = config_;
  auto& I = *impl_;
  sim::World& world = *I.world;
  ref->X_base_camera_stated = StatedPose(I.X_base_camera_nominal, calibration_error);
  if (auto bad = I.Place(I.docked)) return bad;
  sim::RenderedImages img;
  const perception::CameraCalibration cal =
      sim::CameraCalibrationOf(world, I.camera, c.docking.width, c.docking.height);
  ref->stated_intrinsics = StatedIntrinsics(cal.intrinsics, calibration_error);
  I.renderer->RenderRgbd(world, I.camera, &img);
  I.HashFrame(img.rgb);
  const auto reference = I.aruco->Estimate(img.rgb, ref->stated_intrinsics, c.docking.marker_id);
  if (!reference.found()) return "reference: marker not seen from the docked pose: " + reference.message;
  ref->X_base_marker_ref = ref->X_base_camera_stated * reference.X_camera_marker;
  return std::nullopt;
}

std::optional<std::string> MobileManipulatorRunner::Dock(const DockingReference& ref, const DockingFrameHook& hook,
                                                         MobileManipulatorSeedResult* res, perception::StageTimer* timer) {
  const auto& c = config_;
  auto& I = *impl_;
  sim::World& world = *I.world;
  sim::RenderedImages img;
  perception::CameraCalibration cal;
  control::MarkerDockingController law(c.docking.controller, ref.X_base_marker_ref);
  const double frame_dt = 1.0 / c.docking.rate_hz;
  const int steps_per_frame = std::max(1, static_cast<int>(std::lround(frame_dt / world.timestep())));
  std::array<double, control::kSwerveModuleCount> commanded{};
  for (int k = 0; k < control::kSwerveModuleCount; ++k) commanded[k] = I.drive->Measured(world)[k].steer_angle_rad;
  const double t0 = world.time();
  std::vector<double> marker_errors_mm;
  int collision_frames = 0;
  control::MarkerDockingController::Output out;
  const int max_frames = static_cast<int>(std::ceil(c.docking.controller.timeout_s * c.docking.rate_hz)) + 2;
  for (int frame = 0; frame < max_frames; ++frame) {
    const double t = world.time() - t0;
    res->t.push_back(t);
    res->truth.push_back(I.TrueBase());
    std::optional<Eigen::Isometry3d> X_camera_marker;
    perception::MarkerPoseEstimate est;
    {
      perception::StageTimer::ScopedStage s(timer, "render_rgb");
      I.renderer->RenderRgbd(world, I.camera, &img);
    }
    I.HashFrame(img.rgb);
    {
      perception::StageTimer::ScopedStage s(timer, "marker_pose");
      est = I.aruco->Estimate(img.rgb, ref.stated_intrinsics, c.docking.marker_id);
    }
    if (est.found()) {
      X_camera_marker = est.X_camera_marker;
      cal = sim::CameraCalibrationOf(world, I.camera, c.docking.width, c.docking.height);
      const Eigen::Isometry3d truth = cal.X_world_camera.inverse() * I.X_world_marker;
      marker_errors_mm.push_back(1000.0 * (truth.translation() - est.X_camera_marker.translation()).norm());
    }
    res->marker_seen.push_back(est.found());
    if (I.Collisions() > 0) ++collision_frames;
    {
      perception::StageTimer::ScopedStage s(timer, "control");
      out = law.Update(t, X_camera_marker, ref.X_base_camera_stated);
    }
    spdlog::debug("docking t {:.2f} error ({:.4f}, {:.4f}, {:.3f} deg) bearing {:.2f} deg twist ({:.4f}, {:.4f}, {:.4f})", t,
                  out.error.x, out.error.y, common::RadToDeg(out.error.yaw), common::RadToDeg(out.bearing_error_rad),
                  out.twist.vx, out.twist.vy, out.twist.wz);
    if (hook) {
      DockingFrameView v;
      v.t = t;
      v.rgb = &img.rgb;
      v.marker_found = est.found();
      for (const auto& p : est.corners_px) v.corners_px.emplace_back(p.x(), p.y());
      v.state = control::ToString(out.state);
      hook(v);
    }
    if (out.state != control::MarkerDockingController::State::kDocking) break;
    const control::SwerveInverseResult cmd = I.kinematics->InverseRateLimited(out.twist, commanded, frame_dt);
    for (int k = 0; k < control::kSwerveModuleCount; ++k) commanded[k] = cmd.command.modules[k].steer_angle_rad;
    if (spdlog::should_log(spdlog::level::debug)) {
      const auto measured = I.drive->Measured(world);
      spdlog::debug("docking t {:.2f} alignment {:.2f} steer cmd/meas {:.1f}/{:.1f} {:.1f}/{:.1f} {:.1f}/{:.1f} {:.1f}/{:.1f} deg",
                    t, cmd.alignment_scale, common::RadToDeg(commanded[0]), common::RadToDeg(measured[0].steer_angle_rad),
                    common::RadToDeg(commanded[1]), common::RadToDeg(measured[1].steer_angle_rad),
                    common::RadToDeg(commanded[2]), common::RadToDeg(measured[2].steer_angle_rad),
                    common::RadToDeg(commanded[3]), common::RadToDeg(measured[3].steer_angle_rad));
    }
    I.drive->Command(world, cmd.command);
    perception::StageTimer::ScopedStage s(timer, "physics");
    for (int i = 0; i < steps_per_frame; ++i) {
      if (auto bad = world.Step()) return std::string("physics: " + *bad);
    }
  }
  // Stop, let the base come to rest, then score where it stands.
  control::SwerveCommand stop;
  for (int k = 0; k < control::kSwerveModuleCount; ++k) stop.modules[k].steer_angle_rad = commanded[k];
  I.drive->Command(world, stop);
  for (int i = 0; i < 250; ++i) {
    if (auto bad = world.Step()) return std::string("physics: " + *bad);
  }
  res->final_pose = I.TrueBase();
  res->outcome = control::ToString(out.state);
  const PlanarPose e = Relative(I.docked, res->final_pose);
  const double position_error = std::hypot(e.x, e.y);
  const bool docked = out.state == control::MarkerDockingController::State::kDocked;
  res->success = docked && position_error <= c.docking.success_position_m && std::abs(e.yaw) <= c.docking.success_yaw_rad;

  auto& M = res->record.metrics;
  M["dock_success"] = res->success ? 1.0 : 0.0;
  M["docked_reported"] = docked ? 1.0 : 0.0;
  M["marker_lost"] = out.state == control::MarkerDockingController::State::kMarkerLost ? 1.0 : 0.0;
  M["dock_timeout"] = out.state == control::MarkerDockingController::State::kTimeout ? 1.0 : 0.0;
  M["dock_position_error_m"] = position_error;
  M["dock_longitudinal_error_m"] = e.x;
  M["dock_lateral_error_m"] = e.y;
  M["dock_yaw_error_deg"] = common::RadToDeg(std::abs(e.yaw));
  M["dock_time_s"] = res->t.empty() ? 0.0 : res->t.back();
  double path = 0.0;
  for (size_t i = 1; i < res->truth.size(); ++i) {
    path += std::hypot(res->truth[i].x - res->truth[i - 1].x, res->truth[i].y - res->truth[i - 1].y);
  }
  M["dock_path_length_m"] = path;
  M["collision_frames"] = collision_frames;
  double sum = 0.0;
  for (double v : marker_errors_mm) sum += v;
  M["marker_position_error_mean_mm"] = marker_errors_mm.empty() ? NAN : sum / marker_errors_mm.size();
  int seen = 0;
  for (bool b : res->marker_seen) seen += b;
  M["marker_seen_share"] = res->marker_seen.empty() ? 0.0 : static_cast<double>(seen) / res->marker_seen.size();
  return std::nullopt;
}

std::optional<std::string> MobileManipulatorRunner::Navigate(int seed, MobileManipulatorSeedResult* res,
                                                             perception::StageTimer* timer) {
  const auto& c = config_;
  const auto& n = c.navigation;
  auto& I = *impl_;
  std::mt19937_64 rng(StreamSeed(seed, 0, 11));
  std::uniform_real_distribution<double> u01(0.0, 1.0);

  // Start: a clear cell of the map, any heading. Goal: the pre-docking pose on a ray from the station.
  const int cell = I.start_cells[static_cast<size_t>(u01(rng) * I.start_cells.size()) % I.start_cells.size()];
  res->start = {I.costmap.CenterX(cell % I.costmap.width), I.costmap.CenterY(cell / I.costmap.width),
                common::WrapAngle(2.0 * M_PI * u01(rng))};
  const double angle = n.predock_min_angle_rad + (n.predock_max_angle_rad - n.predock_min_angle_rad) * u01(rng);
  res->predock_goal = I.FacingMarker(angle, n.predock_distance_m);
  if (auto bad = I.Place(res->start)) return bad;
  if (I.Collisions() > 0) return "the start pose collides with the scene";
  PlaceUnmappedObstacles(seed, res->start, res->predock_goal, res);
  NavigationState nav = StartLocalisation(seed, &rng);
  return DriveTo(res->predock_goal, &nav, res, timer);
}

MobileManipulatorRunner::NavigationState MobileManipulatorRunner::StartLocalisation(int seed, std::mt19937_64* rng) {
  const auto& n = config_.navigation;
  auto& I = *impl_;
  std::normal_distribution<double> normal(0.0, 1.0);
  // What the operator tells AMCL, and the wheel odometry that moves it.
  const PlanarPose truth0 = I.TrueBase();
  const PlanarPose told{truth0.x + n.initial_error_m * normal(*rng), truth0.y + n.initial_error_m * normal(*rng),
                        common::WrapAngle(truth0.yaw + n.initial_error_rad * normal(*rng))};
  perception::LaserLocalizationConfig lc = n.localization;
  lc.seed = StreamSeed(seed, 0, 12);
  NavigationState nav;
  nav.amcl = std::make_unique<perception::LaserLocalizer>(I.recorded_map, lc);
  nav.amcl->InitializeGaussian(told, Eigen::Vector3d(std::max(n.initial_error_m, 0.05), std::max(n.initial_error_m, 0.05),
                                                     std::max(n.initial_error_rad, 0.02)));
  nav.odometry = std::make_unique<control::SwerveOdometry>(*I.kinematics);
  nav.odometry->Reset();
  nav.laser_rng.seed(StreamSeed(seed, 0, 13));
  return nav;
}

std::optional<std::string> MobileManipulatorRunner::DriveTo(const PlanarPose& goal, NavigationState* nav,
                                                            MobileManipulatorSeedResult* res,
                                                            perception::StageTimer* timer) {
  const auto& c = config_;
  const auto& n = c.navigation;
  auto& I = *impl_;
  sim::World& world = *I.world;
  perception::LaserLocalizer& amcl = *nav->amcl;
  control::SwerveOdometry& odometry = *nav->odometry;
  std::mt19937_64& laser_rng = nav->laser_rng;
  res->nav_success = false;

  control::DijkstraPlanner planner(n.planner);
  control::PathFollower follower(n.follower);
  // The navigation's own map: what it marked earlier this run stays marked.
  if (!nav->memory) {
    nav->memory = I.planning_map;
    nav->costmap = I.costmap;
  }
  const auto& oc = n.obstacle_camera;
  {
    const PlanarPose est = amcl.Estimate().pose;
    const control::PlanResult plan =
        planner.Plan(nav->costmap, Eigen::Vector2d(est.x, est.y), Eigen::Vector2d(goal.x, goal.y));
    if (!plan.ok()) {
      res->report["nav_outcome"] = "no path: " + control::StatusName(plan.status);
      return std::nullopt;
    }
    res->planned_path = plan.path;
    res->record.metrics["nav_planned_length_m"] = plan.length_m;
    follower.SetPath(plan.path, goal.yaw);
  }

  const double dt = 1.0 / n.control_rate_hz;
  const int steps = std::max(1, static_cast<int>(std::lround(dt / world.timestep())));
  const int laser_every = std::max(1, static_cast<int>(std::lround(n.control_rate_hz / n.laser_rate_hz)));
  std::array<double, control::kSwerveModuleCount>& commanded = nav->commanded;
  const double t0 = world.time();
  PlanarPose last_odom = odometry.pose();
  double closest = std::numeric_limits<double>::infinity();
  double clearance = std::numeric_limits<double>::infinity();  // to the unmapped obstacles (ground truth)
  int collisions = 0;
  const int camera_every = oc.enabled ? std::max(1, static_cast<int>(std::lround(n.control_rate_hz / oc.rate_hz))) : 0;
  std::vector<Eigen::Vector2d> unmapped_world;  // the last torso frame's unmapped obstacle points
  for (int k = 0;; ++k) {
    const double t = world.time() - t0;
    if (t > n.timeout_s) {
      res->report["nav_outcome"] = "navigation timeout";
      break;
    }
    // Localise: odometry every tick, the lasers at their rate.
    {
      perception::StageTimer::ScopedStage s(timer, "localisation");
      odometry.Update(I.drive->Measured(world), k == 0 ? 0.0 : dt);
      amcl.Predict(perception::RelativePlanar(last_odom, odometry.pose()));
      last_odom = odometry.pose();
    }
    std::vector<perception::LaserScan> scans;
    if (k % laser_every == 0) {
      {
        perception::StageTimer::ScopedStage s(timer, "laser_scan");
        for (const auto& laser : I.lasers) scans.push_back(laser->Scan(world, &laser_rng));
      }
      perception::StageTimer::ScopedStage s(timer, "localisation");
      std::vector<perception::MountedScan> mounted;
      for (size_t i = 0; i < scans.size(); ++i) mounted.push_back({&scans[i], I.X_base_laser[i]});
      amcl.Correct(mounted);
    }
    const PlanarPose est = amcl.Estimate().pose;
    const PlanarPose truth = I.TrueBase();
    res->nav_truth.push_back(truth);
    res->nav_estimate.push_back(est);
    {
      const int ix = I.costmap.CellX(truth.x), iy = I.costmap.CellY(truth.y);
      if (I.costmap.Contains(ix, iy)) closest = std::min(closest, static_cast<double>(I.costmap.DistanceAt(ix, iy)));
    }
    if (I.Collisions() > 0) ++collisions;
    clearance = std::min(clearance, UnmappedObstacleClearance());
    // Replans from here on the navigation's map; false (with the outcome set) when no route is left or too many.
    auto replan = [&]() {
      if (nav->replans >= oc.max_replans) {
        res->report["nav_outcome"] = "blocked";
        return false;
      }
      perception::StageTimer::ScopedStage s(timer, "replanning");
      ++nav->replans;
      const control::PlanResult plan =
          planner.Plan(nav->costmap, Eigen::Vector2d(est.x, est.y), Eigen::Vector2d(goal.x, goal.y));
      if (!plan.ok()) {
        res->report["nav_outcome"] = "blocked, no path: " + control::StatusName(plan.status);
        return false;
      }
      spdlog::debug("t {:.1f}: replan {} ({:.1f} m)", t, nav->replans, plan.length_m);
      res->replanned_paths.push_back(plan.path);
      follower.SetPath(plan.path, goal.yaw);
      return true;
    };
    // What the torso camera (at its rate) and the lasers (with each scan) see that the map does not explain is marked
    // on the navigation's map (costmap_2d's obstacle layer: marked and kept); when that blocks the rest of the route,
    // replan. False when the run cannot go on (the outcome set).
    auto mark = [&](std::vector<Eigen::Vector2d>* points_world) {
      if (!oc.mark_every_frame || points_world->empty()) return true;
      int added = 0;
      {
        perception::StageTimer::ScopedStage s(timer, "obstacle_marking");
        added = control::MarkObstacles(*nav->memory, *points_world, oc.mark_padding_m);
        points_world->clear();  // all of it is in the map now
        if (added > 0) nav->costmap = control::InflateObstacles(*nav->memory, n.inflation);
      }
      if (added == 0) return true;
      if (!control::FirstBlockedOnPath(nav->costmap, follower.path(), {est.x, est.y}, oc.replan_skip_m)) return true;
      return replan();
    };
    if (camera_every > 0 && k % camera_every == 0) {
      unmapped_world = SenseObstacles(est, *nav->memory, laser_rng(), timer);
      ++nav->obstacle_frames;
      if (!mark(&unmapped_world)) break;
    }
    if (oc.enabled && oc.laser_max_range_m > 0.0 && !scans.empty()) {
      std::vector<Eigen::Vector2d> seen;
      {
        perception::StageTimer::ScopedStage s(timer, "obstacle_points");
        for (size_t i = 0; i < scans.size(); ++i) {
          const auto base = control::FilterMappedObstacles(
              *nav->memory, est, perception::ObstaclePointsFromScan(scans[i], I.X_base_laser[i], oc.laser_max_range_m),
              oc.laser_map_match_radius_m);
          for (const auto& p : base) seen.push_back(control::BaseToWorld(est, p));
        }
      }
      unmapped_world.insert(unmapped_world.end(), seen.begin(), seen.end());
      if (!mark(&unmapped_world)) break;
    }
    control::PathFollowerOutput out;
    {
      perception::StageTimer::ScopedStage s(timer, "navigation");
      std::vector<Eigen::Vector2d> obstacles_base;
      obstacles_base.reserve(unmapped_world.size());
      for (const auto& p : unmapped_world) obstacles_base.push_back(control::WorldToBase(est, p));
      out = follower.Update(est, obstacles_base, dt);
    }
    if (out.status == control::PathFollowerOutput::Status::kArrived) {
      res->nav_success = true;
      res->report["nav_outcome"] = "arrived";
      break;
    }
    if (out.status == control::PathFollowerOutput::Status::kBlocked) {
      // Mark what blocks the corridor, inflate again and replan from here (the base stops this tick: the follower
      // commands zero when blocked).
      {
        perception::StageTimer::ScopedStage s(timer, "obstacle_marking");
        control::MarkObstacles(*nav->memory, unmapped_world, oc.mark_padding_m);
        unmapped_world.clear();
        nav->costmap = control::InflateObstacles(*nav->memory, n.inflation);
      }
      spdlog::debug("t {:.1f}: blocked {:.2f} m ahead", t, out.blocked_at_m);
      if (!replan()) break;
    }
    const control::SwerveInverseResult cmd = I.kinematics->InverseRateLimited(out.twist, commanded, dt);
    for (int m = 0; m < control::kSwerveModuleCount; ++m) commanded[m] = cmd.command.modules[m].steer_angle_rad;
    I.drive->Command(world, cmd.command);
    perception::StageTimer::ScopedStage s(timer, "physics");
    for (int i = 0; i < steps; ++i) {
      if (auto bad = world.Step()) return "physics: " + *bad;
    }
  }
  // Stop before docking takes over.
  control::SwerveCommand stop;
  for (int m = 0; m < control::kSwerveModuleCount; ++m) stop.modules[m].steer_angle_rad = commanded[m];
  I.drive->Command(world, stop);
  for (int i = 0; i < 100; ++i) {
    if (auto bad = world.Step()) return "physics: " + *bad;
  }
  auto& M = res->record.metrics;
  M["nav_time_s"] = world.time() - t0;
  M["closest_obstacle_distance_m"] = closest;
  M["nav_collision_frames"] = collisions;
  // What the robot marked: the cells of its map that the planning map does not hold (for the report).
  res->marked_obstacle_points.clear();
  for (int iy = 0; iy < nav->memory->height; ++iy) {
    for (int ix = 0; ix < nav->memory->width; ++ix) {
      if (nav->memory->At(ix, iy) == common::OccupancyGrid::kOccupied &&
          I.planning_map.At(ix, iy) != common::OccupancyGrid::kOccupied) {
        res->marked_obstacle_points.emplace_back(nav->memory->CenterX(ix), nav->memory->CenterY(iy));
      }
    }
  }
  M["nav_obstacles_placed"] = static_cast<double>(I.placed.size());
  M["nav_replans"] = nav->replans;
  M["obstacle_frames"] = nav->obstacle_frames;
  if (!I.placed.empty()) M["unmapped_obstacle_clearance_m"] = clearance;
  return std::nullopt;
}

void MobileManipulatorRunner::FinishNavigationMetrics(MobileManipulatorSeedResult* res) const {
  auto& M = res->record.metrics;
  M["nav_success"] = res->nav_success ? 1.0 : 0.0;
  double path = 0.0, err_sum = 0.0, err_max = 0.0;
  for (size_t i = 0; i < res->nav_truth.size(); ++i) {
    if (i > 0) path += std::hypot(res->nav_truth[i].x - res->nav_truth[i - 1].x, res->nav_truth[i].y - res->nav_truth[i - 1].y);
    const double e = std::hypot(res->nav_truth[i].x - res->nav_estimate[i].x, res->nav_truth[i].y - res->nav_estimate[i].y);
    err_sum += e;
    err_max = std::max(err_max, e);
  }
  M["nav_path_length_m"] = path;
  M["localisation_error_mean_m"] = res->nav_truth.empty() ? NAN : err_sum / res->nav_truth.size();
  M["localisation_error_max_m"] = err_max;
  if (!res->nav_truth.empty()) {
    const PlanarPose& last = res->nav_truth.back();
    M["arrival_position_error_m"] = std::hypot(last.x - res->predock_goal.x, last.y - res->predock_goal.y);
    M["arrival_yaw_error_deg"] = common::RadToDeg(std::abs(common::AngleDiff(last.yaw, res->predock_goal.yaw)));
  }
  nlohmann::json truth = nlohmann::json::array(), planned = nlohmann::json::array();
  for (size_t i = 0; i < res->nav_truth.size(); i += 5) truth.push_back({res->nav_truth[i].x, res->nav_truth[i].y});
  for (const auto& p : res->planned_path) planned.push_back({p.x(), p.y()});
  res->report["nav_path"] = truth;
  res->report["planned_path"] = planned;
  res->report["nav_start"] = {res->start.x, res->start.y, res->start.yaw};
  res->report["predock_goal"] = {res->predock_goal.x, res->predock_goal.y, res->predock_goal.yaw};
  res->report["nav_success"] = res->nav_success;
  nlohmann::json obstacles = nlohmann::json::array(), replans = nlohmann::json::array(), marked = nlohmann::json::array();
  for (const auto& o : res->obstacles) {
    nlohmann::json corners = nlohmann::json::array();
    for (const auto& p : o.corners_world) corners.push_back({p.x(), p.y()});
    obstacles.push_back({{"model", o.model}, {"pose", {o.pose.x, o.pose.y, o.pose.yaw}}, {"corners", corners}});
  }
  for (const auto& path : res->replanned_paths) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : path) pts.push_back({p.x(), p.y()});
    replans.push_back(pts);
  }
  for (const auto& p : res->marked_obstacle_points) marked.push_back({p.x(), p.y()});
  res->report["obstacles"] = obstacles;
  nlohmann::json route = nlohmann::json::array();
  for (const auto& p : res->obstacle_route) route.push_back({p.x(), p.y()});
  res->report["obstacle_route"] = route;
  res->report["replanned_paths"] = replans;
  res->report["marked_obstacle_points"] = marked;
  for (const char* k : {"nav_time_s", "nav_path_length_m", "localisation_error_mean_m", "localisation_error_max_m",
                        "nav_replans", "unmapped_obstacle_clearance_m"}) {
    if (M.count(k)) res->report[k] = M.at(k);
  }
}

}  // namespace scenarios
