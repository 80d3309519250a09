#include "scenarios/mobile_manipulator/runner.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <random>

#include <opencv2/imgproc.hpp>

#include "control/marker_docking_controller.h"
#include "control/swerve_kinematics.h"
#include "perception/aruco_marker_pose.h"
#include "perception/stage_timer.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/stated_calibration.h"
#include "scenarios/core/stream_seed.h"
#include "sim/offscreen_renderer.h"
#include "sim/simulated_swerve_drive.h"
#include "sim/world.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;
using common::PlanarPose;
using detail::StreamSeed;

PlanarPose PlanarOf(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d x = X.linear().col(0);
  return {X.translation().x(), X.translation().y(), std::atan2(x.y(), x.x())};
}

// `p` expressed in the frame of `frame` (both planar, world).
PlanarPose Relative(const PlanarPose& frame, const PlanarPose& p) {
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  const double dx = p.x - frame.x, dy = p.y - frame.y;
  return {c * dx + s * dy, -s * dx + c * dy, common::AngleDiff(p.yaw, frame.yaw)};
}

}  // namespace

struct MobileManipulatorRunner::Impl {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::OffscreenRenderer> renderer;
  std::unique_ptr<sim::SimulatedSwerveDrive> drive;
  std::unique_ptr<perception::ArucoMarkerPoseEstimator> aruco;
  std::unique_ptr<control::SwerveKinematics> kinematics;
  std::string robot;
  int camera = -1, base_site = -1, marker_site = -1, dock_site = -1;
  Eigen::Isometry3d X_world_marker = Eigen::Isometry3d::Identity();
  PlanarPose docked;
  // The docking camera's optical frame in the base frame as the model mounts it (the robot's drawings).
  Eigen::Isometry3d X_base_camera_nominal = Eigen::Isometry3d::Identity();
  std::vector<int> robot_geoms;
  std::vector<int> floor;  // the geoms the wheels may touch

  // Contacts of the robot with anything but the floor: a collision.
  int Collisions() const { return world->ContactsAgainst(robot_geoms, floor); }

  PlanarPose TrueBase() const { return PlanarOf(world->SitePose(base_site)); }

  // Places the robot at rest at `pose`, wheels straight, and lets it settle on its wheels.
  std::optional<std::string> Place(const PlanarPose& pose) {
    world->Reset();
    world->SetFreeBodyPose(robot, pose);
    world->Forward();
    drive->Command(*world, control::SwerveCommand{});
    for (int i = 0; i < 150; ++i) {
      if (auto bad = world->Step()) return "settling on the wheels: " + *bad;
    }
    return std::nullopt;
  }
};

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
  I.kinematics = std::make_unique<control::SwerveKinematics>(c.swerve);
  I.renderer = std::make_unique<sim::OffscreenRenderer>(gl, world.model(), c.docking.width, c.docking.height);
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
}

MobileManipulatorRunner::~MobileManipulatorRunner() = default;

nlohmann::json MobileManipulatorRunner::SceneOutline() const {
  const auto& I = *impl_;
  const Eigen::Vector3d m = I.X_world_marker.translation();
  return {{"marker", {m.x(), m.y()}}, {"docked", {I.docked.x, I.docked.y, I.docked.yaw}}};
}

MobileManipulatorSeedResult MobileManipulatorRunner::RunSeed(int seed, const DockingFrameHook& hook) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto& c = config_;
  auto& I = *impl_;
  sim::World& world = *I.world;
  MobileManipulatorSeedResult res;
  res.record.seed = seed;
  res.cell = c.CellOfSeed(seed);
  res.docked_pose = I.docked;
  perception::StageTimer timer;
  auto fail = [&](const std::string& why) {
    res.record.failure_reason = why;
    res.report["failure_reason"] = why;
    return res;
  };

  // What perception is told about the docking camera this seed (the reference is recorded through it too).
  const CalibrationError calibration_error = DrawCalibrationError(c.calibration_error, StreamSeed(seed, 0, 7));
  const Eigen::Isometry3d X_base_camera_stated = StatedPose(I.X_base_camera_nominal, calibration_error);

  // 1. The reference: the marker pose seen from the docked position, recorded once per seed.
  if (auto bad = I.Place(I.docked)) return fail(*bad);
  sim::RenderedImages img;
  perception::CameraCalibration cal = sim::CameraCalibrationOf(world, I.camera, c.docking.width, c.docking.height);
  const perception::CameraIntrinsics stated_intrinsics = StatedIntrinsics(cal.intrinsics, calibration_error);
  I.renderer->RenderRgbd(world, I.camera, &img);
  const auto reference = I.aruco->Estimate(img.rgb, stated_intrinsics, c.docking.marker_id);
  if (!reference.found()) return fail("reference: marker not seen from the docked pose: " + reference.message);
  const Eigen::Isometry3d X_base_marker_ref = X_base_camera_stated * reference.X_camera_marker;
  const PlanarPose docked_truth = I.TrueBase();  // where the robot stood when the reference was recorded

  // 2. The start of this seed's cell: the docking camera at `distance` from the marker, on the ray at the attack angle
  // from the marker's normal, the robot turned so that the camera looks at the marker.
  const Eigen::Vector3d m = I.X_world_marker.translation();
  Eigen::Vector2d normal = I.X_world_marker.linear().col(2).head<2>();
  normal.normalize();
  const double a = res.cell.attack_angle_rad;
  const Eigen::Vector2d ray(std::cos(a) * normal.x() - std::sin(a) * normal.y(),
                            std::sin(a) * normal.x() + std::cos(a) * normal.y());
  const Eigen::Vector2d cam = m.head<2>() + res.cell.distance_m * ray;
  const Eigen::Vector3d axis = I.X_base_camera_nominal.linear().col(2);  // optical axis in the base frame
  const double yaw = std::atan2(-ray.y(), -ray.x()) - std::atan2(axis.y(), axis.x());
  const Eigen::Vector2d offset = I.X_base_camera_nominal.translation().head<2>();
  const Eigen::Vector2d base = cam - Eigen::Rotation2Dd(yaw) * offset;
  res.start = {base.x(), base.y(), common::WrapAngle(yaw)};
  if (auto bad = I.Place(res.start)) return fail(*bad);
  // A start inside the scene's furniture would explode rather than dock: the cell is not a valid start here.
  if (I.Collisions() > 0) {
    return fail("the start pose collides with the scene (" + std::to_string(I.Collisions()) + " contacts)");
  }

  // 3. The closed loop at the camera's rate.
  control::MarkerDockingController law(c.docking.controller, X_base_marker_ref);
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
    res.t.push_back(t);
    res.truth.push_back(I.TrueBase());
    std::optional<Eigen::Isometry3d> X_camera_marker;
    perception::MarkerPoseEstimate est;
    {
      perception::StageTimer::ScopedStage s(&timer, "render_rgb");
      I.renderer->RenderRgbd(world, I.camera, &img);
    }
    {
      perception::StageTimer::ScopedStage s(&timer, "marker_pose");
      est = I.aruco->Estimate(img.rgb, stated_intrinsics, c.docking.marker_id);
    }
    if (est.found()) {
      X_camera_marker = est.X_camera_marker;
      cal = sim::CameraCalibrationOf(world, I.camera, c.docking.width, c.docking.height);
      const Eigen::Isometry3d truth = cal.X_world_camera.inverse() * I.X_world_marker;
      marker_errors_mm.push_back(1000.0 * (truth.translation() - est.X_camera_marker.translation()).norm());
    }
    res.marker_seen.push_back(est.found());
    if (I.Collisions() > 0) ++collision_frames;
    {
      perception::StageTimer::ScopedStage s(&timer, "control");
      out = law.Update(t, X_camera_marker, X_base_camera_stated);
    }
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
    I.drive->Command(world, cmd.command);
    perception::StageTimer::ScopedStage s(&timer, "physics");
    for (int i = 0; i < steps_per_frame; ++i) {
      if (auto bad = world.Step()) return fail("physics: " + *bad);
    }
  }
  // Stop, let the base come to rest, then score where it stands.
  control::SwerveCommand stop;
  for (int k = 0; k < control::kSwerveModuleCount; ++k) stop.modules[k].steer_angle_rad = commanded[k];
  I.drive->Command(world, stop);
  for (int i = 0; i < 250; ++i) {
    if (auto bad = world.Step()) return fail("physics: " + *bad);
  }
  res.final_pose = I.TrueBase();
  res.outcome = control::ToString(out.state);
  const PlanarPose e = Relative(I.docked, res.final_pose);
  const double position_error = std::hypot(e.x, e.y);
  const bool docked = out.state == control::MarkerDockingController::State::kDocked;
  res.success = docked && position_error <= c.docking.success_position_m && std::abs(e.yaw) <= c.docking.success_yaw_rad;

  auto& M = res.record.metrics;
  M["dock_success"] = res.success ? 1.0 : 0.0;
  M["docked_reported"] = docked ? 1.0 : 0.0;
  M["marker_lost"] = out.state == control::MarkerDockingController::State::kMarkerLost ? 1.0 : 0.0;
  M["dock_timeout"] = out.state == control::MarkerDockingController::State::kTimeout ? 1.0 : 0.0;
  M["dock_position_error_m"] = position_error;
  M["dock_longitudinal_error_m"] = e.x;
  M["dock_lateral_error_m"] = e.y;
  M["dock_yaw_error_deg"] = common::RadToDeg(std::abs(e.yaw));
  M["dock_time_s"] = res.t.empty() ? 0.0 : res.t.back();
  M["attack_angle_deg"] = common::RadToDeg(res.cell.attack_angle_rad);
  M["start_distance_m"] = res.cell.distance_m;
  M["in_reference_failure_region"] = res.cell.in_reference_failure_region ? 1.0 : 0.0;
  M["failure_outside_reference_region"] = (!res.success && !res.cell.in_reference_failure_region) ? 1.0 : 0.0;
  double path = 0.0;
  for (size_t i = 1; i < res.truth.size(); ++i) {
    path += std::hypot(res.truth[i].x - res.truth[i - 1].x, res.truth[i].y - res.truth[i - 1].y);
  }
  M["dock_path_length_m"] = path;
  M["collision_frames"] = collision_frames;
  double sum = 0.0;
  for (double v : marker_errors_mm) sum += v;
  M["marker_position_error_mean_mm"] = marker_errors_mm.empty() ? NAN : sum / marker_errors_mm.size();
  int seen = 0;
  for (bool b : res.marker_seen) seen += b;
  M["marker_seen_share"] = res.marker_seen.empty() ? 0.0 : static_cast<double>(seen) / res.marker_seen.size();
  const PlanarPose reference_offset = Relative(I.docked, docked_truth);
  M["reference_pose_offset_m"] = std::hypot(reference_offset.x, reference_offset.y);

  for (const auto& [stage, s] : timer.Stats()) res.record.timings.push_back({stage, s.count, s.mean_ms, s.p95_ms, s.max_ms});
  res.record.completed = true;
  res.record.sim_duration_s = world.time();
  res.record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json path_json = nlohmann::json::array();
  for (size_t i = 0; i < res.truth.size(); i += 2) path_json.push_back({res.truth[i].x, res.truth[i].y, res.truth[i].yaw});
  res.report = {{"seed", seed},
                {"completed", true},
                {"attack_angle_deg", common::RadToDeg(res.cell.attack_angle_rad)},
                {"distance_m", res.cell.distance_m},
                {"repeat", res.cell.repeat},
                {"in_reference_failure_region", res.cell.in_reference_failure_region},
                {"outcome", res.outcome},
                {"success", res.success},
                {"position_error_mm", 1000.0 * position_error},
                {"yaw_error_deg", common::RadToDeg(std::abs(e.yaw))},
                {"time_s", M["dock_time_s"]},
                {"start", {res.start.x, res.start.y, res.start.yaw}},
                {"final", {res.final_pose.x, res.final_pose.y, res.final_pose.yaw}},
                {"path", path_json}};
  return res;
}

}  // namespace scenarios
