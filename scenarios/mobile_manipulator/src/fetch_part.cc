// The whole operation of paper 002 (Sec. 4, Table 2) as skills the behaviour sequences (Sec. 2.4): navigate from the
// charging spot to the workstation, dock on its marker, calibrate the wrist camera on the chessboard, estimate the
// part's pose from the wrist camera's RGB-D, touch its centroid, undock. Each skill works from what the robot senses
// (marker images, laser scans, wheel odometry, depth images, its encoders and its own calibration); ground truth is
// read only to place things and to score, in the blocks marked "scoring".
#include <chrono>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include "control/joint_move.h"
#include "control/skill_state_machine.h"
#include "control/touch_centroid_skill.h"
#include "control/ur5_kinematics.h"
#include "perception/part_pose_estimator.h"
#include "perception/pose_error.h"
#include "perception/stage_timer.h"
#include "runner_impl.h"
#include "scenarios/core/scenario_error.h"
#include "sim/depth_sensor_model.h"
#include "sim/instance_geometry.h"
#include "sim/simulated_arm.h"
#include "sim/specular_depth_model.h"

namespace scenarios {
namespace {

// Independent random streams of a fetch_part run (StreamSeed's `stream` argument; the docking and navigation tasks
// use 7 and 11-13, the hand-eye task its own seed).
enum FetchStream : int {
  kPlacementStream = 31, kPredockStream = 32, kCalibrationStream = 33, kDepthStream = 34, kSpecularStream = 35,
  kPoseStream = 36
};

double AngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  const Eigen::Matrix3d R = A.transpose() * B;
  const Eigen::Vector3d skew(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * skew.norm(), 0.5 * (R.trace() - 1.0));
}

// The optical frame (z forward, x right, y down) at `eye` looking at `target`, image up along `up_hint` as far as the
// view allows.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up_hint) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d y = -(up_hint - up_hint.dot(z) * z);
  if (y.norm() < 1e-6) y = z.unitOrthogonal();
  y.normalize();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x, y, z;
  X.translation() = eye;
  return X;
}

}  // namespace

// Everything one fetch_part run carries from skill to skill: what the robot knows.
struct MobileManipulatorRunner::FetchRun {
  int seed = 0;
  int part = 0;  // index into config.fetch.parts
  DockingReference reference;
  NavigationState nav;
  common::PlanarPose predock_goal;
  // From the calibrate skill: the wrist camera on the flange, and the arm (with the robot's kinematic error).
  bool calibrated = false;
  Eigen::Isometry3d X_flange_camera = Eigen::Isometry3d::Identity();
  std::unique_ptr<sim::SimulatedArm> arm;
  control::JointVector q = control::JointVector::Zero();  // commanded (= encoder) joints
  control::JointVector q_stow = control::JointVector::Zero();
  // From the estimate skill.
  bool estimated = false;
  Eigen::Isometry3d X_armbase_part = Eigen::Isometry3d::Identity();
  Eigen::Vector4d table_plane_armbase = Eigen::Vector4d::Zero();
  int estimate_attempts = 0, grasp_attempts = 0;
  control::BehaviourTrace trace;
  perception::StageTimer* timer = nullptr;
  const DockingFrameHook* hook = nullptr;
};

void MobileManipulatorRunner::PrepareFetch(sim::GlContext& gl) {
  const auto& c = config_;
  const auto& f = c.fetch;
  auto& I = *impl_;
  sim::World& world = *I.world;
  const std::string p = c.robot + "/";
  auto need = [&](int id, const std::string& what, const std::string& field) {
    if (id < 0) throw ScenarioError(c.file, field, "no " + what + " in the composed scene");
    return id;
  };
  I.wrist_camera = need(world.FindCamera(p + f.camera), "camera '" + p + f.camera + "'", "fetch.camera");
  need(world.FindSite(p + f.camera_site), "site '" + p + f.camera_site + "'", "fetch.camera_site");
  const int start_site = need(world.FindSite(f.start_site), "site '" + f.start_site + "'", "fetch.start_site");
  const int table_site = need(world.FindSite(f.table_site), "site '" + f.table_site + "'", "fetch.table_site");
  I.tcp_site = need(world.FindSite(p + c.hand_eye.arm + "_tcp"), "site '" + p + c.hand_eye.arm + "_tcp'", "hand_eye.arm");
  I.start_pose = PlanarOf(world.SitePose(start_site));
  I.X_world_table = world.SitePose(table_site);
  for (const char* finger : {"_finger_a", "_finger_b"}) {
    const std::string name = p + c.hand_eye.arm + finger;
    const int j = world.FindJoint(name), a = world.FindActuator(name);
    if (j < 0 || a < 0) throw ScenarioError(c.file, "hand_eye.arm", "no gripper finger joint and servo '" + name + "'");
    I.finger_joints.push_back(j);
    I.finger_actuators.push_back(a);
  }
  for (int g : I.robot_geoms) {
    const int body = world.model()->geom_bodyid[g];
    const std::string bname = mj_id2name(world.model(), mjOBJ_BODY, body) ? mj_id2name(world.model(), mjOBJ_BODY, body) : "";
    if (bname.find(c.hand_eye.arm + "_finger_") != std::string::npos) I.finger_geoms.push_back(g);
  }
  if (I.finger_geoms.empty()) throw ScenarioError(c.file, "hand_eye.arm", "the gripper's fingers have no geoms");
  if (f.width > world.offscreen_width() || f.height > world.offscreen_height()) {
    throw ScenarioError(c.file, "fetch.width/height", "exceeds the scene's offscreen buffer");
  }
  if (!I.wrist_renderer || I.wrist_renderer->width() != f.width || I.wrist_renderer->height() != f.height) {
    I.fetch_renderer = std::make_unique<sim::OffscreenRenderer>(gl, world.model(), f.width, f.height);
  }

  // The parts: what the robot's software knows of each (its CAD model: surface samples, centre of mass, primitives),
  // read from the model files as composed.
  world.Forward();
  for (size_t i = 0; i < f.parts.size(); ++i) {
    const auto& part = f.parts[i];
    Impl::PartInstance inst;
    inst.instance = part.model;
    inst.body = world.BodyId(part.model);
    inst.geoms = world.GeomsOf(part.model);
    const Eigen::Isometry3d X_world_part = world.BodyPose(inst.body);
    const Eigen::Vector3d com_world(world.data()->subtree_com + 3 * inst.body);
    inst.com_part = X_world_part.inverse() * com_world;
    try {
      const sim::InstanceGeometry geometry(world, part.model);
      inst.geometry = std::make_shared<sim::InstanceGeometry>(geometry);
    } catch (const sim::SceneError& e) {
      throw ScenarioError(c.file, "fetch.parts[" + std::to_string(i) + "].model", e.what());
    }
    // What the estimate skill matches against: surface samples about 2.5 mm apart, the centre of mass, the diameter.
    inst.model.name = part.model;
    for (const sim::SurfaceSample& sample : inst.geometry->SampleSurface(0.0025)) {
      inst.model.points.push_back(sample.point);
      inst.model.normals.push_back(sample.normal);
    }
    inst.model.centroid = inst.com_part;
    inst.model.symmetric = part.symmetric;
    inst.model.diameter_m = perception::ModelDiameter(inst.geometry->Mesh().vertices);
    try {
      inst.model.Validate();
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(c.file, "fetch.parts[" + std::to_string(i) + "].model", e.what());
    }
    // Model features once per part (about 0.2 s), not per estimate.
    inst.prepared = std::make_shared<perception::PreparedPartModel>(inst.model, f.pose);
    I.parts.push_back(std::move(inst));
  }

  // Reflective materials, as the model sets them (sim/specular_depth_model.h).
  if (f.specular_enabled) I.specular = sim::SpecularSurfacesFromModel(world.model());

  // The arm's base in the docked base frame at the task's torso pose (the robot's drawings).
  if (auto bad = I.Place(I.docked)) throw ScenarioError(c.file, "robot", *bad);
  I.SetTorso(c.hand_eye.torso_lift_m, c.hand_eye.torso_rotate_rad);
  world.Forward();
  I.X_base_armbase = world.SitePose(I.base_site).inverse() * world.BodyPose(world.BodyId(p + c.hand_eye.arm + "_ur10"));
  I.X_world_armbase_docked = world.BodyPose(world.BodyId(p + c.hand_eye.arm + "_ur10"));
  if (!f.look_at_given) {
    // The taught part area: the placement rectangle's centre as seen from the docked pose.
    const Eigen::Vector3d centre = I.X_world_table * Eigen::Vector3d(f.placement_x_m, f.placement_y_m, 0.0);
    I.look_at_base = world.SitePose(I.base_site).inverse() * centre;
  } else {
    I.look_at_base = f.look_at_base;
  }
  // Every viewpoint must be reachable with the mount as drawn (a rough check; the run uses its own calibration).
  const control::Ur5Kinematics kin(control::DhParameters::Ur10());
  const Eigen::Isometry3d X_flange_camera =
      world.BodyPose(world.BodyId(p + c.hand_eye.arm + "_tool0")).inverse() * world.SitePose(world.FindSite(p + f.camera_site));
  for (size_t v = 0; v < f.views.size(); ++v) {
    const Eigen::Isometry3d X_armbase_flange = ViewFlangePose(v, X_flange_camera);
    if (kin.InverseAll(X_armbase_flange).empty()) {
      throw ScenarioError(c.file, "fetch.views[" + std::to_string(v) + "]",
                          "the wrist camera cannot reach this viewpoint of the part area (no inverse-kinematics solution)");
    }
  }
}

Eigen::Isometry3d MobileManipulatorRunner::ViewFlangePose(size_t view, const Eigen::Isometry3d& X_flange_camera) const {
  const auto& I = *impl_;
  const ObservationView& v = config_.fetch.views[view];
  const Eigen::Vector3d heading(std::cos(v.azimuth_rad), std::sin(v.azimuth_rad), 0.0);
  const Eigen::Vector3d dir = std::cos(v.elevation_rad) * heading - std::sin(v.elevation_rad) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d eye = I.look_at_base - v.distance_m * dir;
  // Image up along the heading (away from the robot for a view looking away), so the fingers above the image's top
  // edge stay clear of the view.
  const Eigen::Isometry3d X_base_camera = LookAt(eye, I.look_at_base, heading);
  return I.X_base_armbase.inverse() * X_base_camera * X_flange_camera.inverse();
}

void MobileManipulatorRunner::Impl::SetTorso(double lift_m, double rotate_rad) {
  const std::string p = robot + "/";
  for (const auto& [joint, value] : {std::pair<std::string, double>{p + "torso_lift", lift_m},
                                     std::pair<std::string, double>{p + "torso_rotate", rotate_rad}}) {
    const int j = world->FindJoint(joint), a = world->FindActuator(joint);
    if (j < 0 || a < 0) throw sim::SceneError(world->label(), "joint", "no joint and actuator named '" + joint + "'");
    world->data()->qpos[world->model()->jnt_qposadr[j]] = value;
    world->data()->qvel[world->model()->jnt_dofadr[j]] = 0.0;
    world->SetControl(a, value);
  }
}

void MobileManipulatorRunner::Impl::PlaceParts(int active, const Eigen::Isometry3d& X_table_part) {
  for (size_t i = 0; i < parts.size(); ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    if (static_cast<int>(i) == active) {
      X = X_world_table * X_table_part;
    } else {
      X.translation() = Eigen::Vector3d(0.0, 0.0, -3.0 - static_cast<double>(i));  // parked under the floor, unseen
    }
    world->SetStaticPose(parts[i].instance, X);
  }
  world->Forward();
}

std::string MobileManipulatorRunner::SkillNavigate(FetchRun* run, MobileManipulatorSeedResult* res) {
  if (!run->nav.amcl) {
    std::mt19937_64 rng(StreamSeed(run->seed, 0, kPredockStream));
    run->nav = StartLocalisation(run->seed, &rng);
  }
  if (auto bad = DriveTo(run->predock_goal, &run->nav, res, run->timer)) throw SkillAbort(*bad);
  const std::string outcome = res->report.value("nav_outcome", std::string());
  if (res->nav_success) return "succeeded";
  if (outcome.rfind("blocked", 0) == 0 || outcome.rfind("no path", 0) == 0) return "blocked";
  return "timeout";
}

std::string MobileManipulatorRunner::SkillDock(FetchRun* run, MobileManipulatorSeedResult* res) {
  res->t.clear();
  res->truth.clear();
  res->marker_seen.clear();
  if (auto bad = Dock(run->reference, *run->hook, res, run->timer)) throw SkillAbort(*bad);
  // The robot's own verdict (the law's end state); success against the true docked pose is scored separately.
  if (res->outcome == "docked") return "succeeded";
  if (res->outcome == "marker_lost") return "marker_lost";
  return "timeout";
}

std::string MobileManipulatorRunner::SkillUndock(FetchRun* run, const std::map<std::string, double>& params,
                                                 MobileManipulatorSeedResult* res) {
  const auto& f = config_.fetch;
  auto& I = *impl_;
  sim::World& world = *I.world;
  // The inverse of docking, with less accuracy: straight back along the base's -x on wheel odometry.
  const double distance = params.count("distance_m") ? params.at("distance_m") : f.undock_distance_m;
  const double dt = 1.0 / config_.navigation.control_rate_hz;
  const int steps = std::max(1, static_cast<int>(std::lround(dt / world.timestep())));
  control::SwerveOdometry odometry(*I.kinematics);
  odometry.Reset();
  std::array<double, control::kSwerveModuleCount>& commanded = run->nav.commanded;
  for (int k = 0; k < control::kSwerveModuleCount; ++k) commanded[k] = I.drive->Measured(world)[k].steer_angle_rad;
  const double timeout = 3.0 * distance / f.undock_speed_mps + 5.0;
  const double t0 = world.time();
  bool collided = false;
  for (int k = 0;; ++k) {
    odometry.Update(I.drive->Measured(world), k == 0 ? 0.0 : dt);
    if (run->nav.odometry) run->nav.odometry->Update(I.drive->Measured(world), k == 0 ? 0.0 : dt);
    const double travelled = std::hypot(odometry.pose().x, odometry.pose().y);
    if (travelled >= distance || world.time() - t0 > timeout) break;
    if (I.Collisions() > 0) collided = true;
    common::BodyTwist twist;
    twist.vx = -std::min(f.undock_speed_mps, std::max(0.05, 1.5 * (distance - travelled)));
    const control::SwerveInverseResult cmd = I.kinematics->InverseRateLimited(twist, commanded, dt);
    for (int m = 0; m < control::kSwerveModuleCount; ++m) commanded[m] = cmd.command.modules[m].steer_angle_rad;
    I.drive->Command(world, cmd.command);
    for (int i = 0; i < steps; ++i) {
      if (auto bad = world.Step()) throw SkillAbort("physics: " + *bad);
    }
  }
  control::SwerveCommand stop;
  for (int m = 0; m < control::kSwerveModuleCount; ++m) stop.modules[m].steer_angle_rad = commanded[m];
  I.drive->Command(world, stop);
  for (int i = 0; i < 100; ++i) {
    if (auto bad = world.Step()) throw SkillAbort("physics: " + *bad);
  }
  const double travelled = std::hypot(odometry.pose().x, odometry.pose().y);
  res->record.metrics["undock_distance_m"] = travelled;
  return !collided && travelled >= 0.9 * distance ? "succeeded" : "failed";
}

std::string MobileManipulatorRunner::SkillCalibrate(FetchRun* run, MobileManipulatorSeedResult* res) {
  const auto& c = config_;
  auto& I = *impl_;
  sim::World& world = *I.world;
  HandEyeTaskResult r;
  {
    perception::StageTimer::ScopedStage s(run->timer, "calibrate");
    r = RunHandEyeCalibrationTask(world, *I.wrist_renderer, c.robot, c.hand_eye,
                                  StreamSeed(run->seed, 0, kCalibrationStream));
  }
  for (const auto& [k, v] : r.metrics) res->record.metrics[k] = v;
  res->record.metrics["hand_eye_success"] = r.completed ? 1.0 : 0.0;
  if (!r.completed) {
    res->report["calibration_failure"] = r.failure_reason;
    return "failed";
  }
  // The arm carries on with the same robot: the same hidden encoder offsets, standing where the task left it.
  const std::string p = c.robot + "/" + c.hand_eye.arm;
  run->arm = std::make_unique<sim::SimulatedArm>(&world, world.ArmChain(p + "_ur10", p + "_tool0"));
  run->arm->SetJointOffsets(r.joint_offsets);
  run->q = r.q_commanded;
  run->X_flange_camera = r.X_flange_camera;
  run->calibrated = true;
  return "succeeded";
}

std::optional<std::string> MobileManipulatorRunner::MoveArm(FetchRun* run, const control::JointVector& q_goal,
                                                            double* motion_s) {
  const control::Ur5Kinematics kin(control::DhParameters::Ur10());
  const control::JointMove move = control::PlanJointMove(kin, run->q, q_goal, config_.hand_eye.motion);
  const sim::ArmMoveResult moved = run->arm->Execute(move);
  if (motion_s) *motion_s += moved.motion_s + moved.settle_s;
  run->q = q_goal;
  if (moved.failure && moved.failure->rfind("physics", 0) == 0) throw SkillAbort("arm: " + *moved.failure);
  return moved.failure;
}

std::string MobileManipulatorRunner::SkillEstimate(FetchRun* run, const std::map<std::string, double>& params,
                                                   MobileManipulatorSeedResult* res) {
  const auto& c = config_;
  const auto& f = c.fetch;
  auto& I = *impl_;
  sim::World& world = *I.world;
  ++run->estimate_attempts;
  if (!run->calibrated) throw SkillAbort("estimate: the wrist camera is not calibrated (no calibrate skill ran)");
  const size_t view = params.count("view") ? static_cast<size_t>(params.at("view")) : 0;
  if (view >= f.views.size()) throw SkillAbort("estimate: no viewpoint " + std::to_string(view));
  // 1. The viewpoint, through the robot's own calibration, and the move there.
  const control::Ur5Kinematics kin(control::DhParameters::Ur10());
  const Eigen::Isometry3d X_armbase_flange = ViewFlangePose(view, run->X_flange_camera);
  const std::optional<control::JointVector> q_goal =
      control::ChooseIkSolution(kin.InverseAll(X_armbase_flange, run->q[5]), control::JointLimits{}, run->q);
  if (!q_goal) return "no_part";  // the view cannot be reached: nothing seen
  double motion_s = 0.0;
  {
    perception::StageTimer::ScopedStage s(run->timer, "arm_motion");
    if (auto failed = MoveArm(run, *q_goal, &motion_s)) spdlog::debug("estimate: arm not settled: {}", *failed);
  }
  // Stabilise the mobile elements before the image (paper Fig. 8).
  const int settle_steps = static_cast<int>(std::lround(f.arm_settle_s / world.timestep()));
  for (int k = 0; k < settle_steps; ++k) {
    if (auto bad = world.Step()) throw SkillAbort("physics: " + *bad);
  }
  world.Forward();
  // 2. The wrist camera's RGB-D: the ToF noise model and, on reflective materials, the specular one.
  sim::OffscreenRenderer& renderer = I.fetch_renderer ? *I.fetch_renderer : *I.wrist_renderer;
  sim::RenderedImages img;
  {
    // The pose estimator reads depth only; the colour is rendered for a frame hook (saved frames) alone.
    perception::StageTimer::ScopedStage s(run->timer, *run->hook ? "render_wrist_rgbd" : "render_wrist_depth");
    if (*run->hook) {
      renderer.RenderRgbd(world, I.wrist_camera, &img);
    } else {
      renderer.RenderDepth(world, I.wrist_camera, &img);
    }
  }
  I.HashFrame(img.depth);
  const perception::CameraCalibration cal = sim::CameraCalibrationOf(world, I.wrist_camera, f.width, f.height);
  const sim::DepthNoiseConfig& noise = f.depth_noise;
  cv::Mat depth;
  {
    perception::StageTimer::ScopedStage s(run->timer, "depth_noise");
    depth = sim::ApplyDepthNoise(img.depth, noise, cal.intrinsics.fy,
                                 StreamSeed(run->seed, run->estimate_attempts, kDepthStream));
  }
  if (I.specular.CountReflective() > 0) {
    // Polished metal: saturated and weak returns drop out, multipath lengthens what is kept (sim/specular_depth_model.h).
    {
      perception::StageTimer::ScopedStage s(run->timer, "render_segmentation");
      renderer.RenderSegmentation(world, I.wrist_camera, &img);
    }
    perception::StageTimer::ScopedStage s(run->timer, "specular_depth");
    sim::SpecularDepthStats stats;
    depth = sim::ApplySpecularDepth(depth, img.depth, img.segmentation, I.specular, cal.intrinsics, f.specular,
                                    StreamSeed(run->seed, run->estimate_attempts, kSpecularStream), &stats);
    if (stats.reflective_pixels > 0) {
      res->record.metrics["specular_dropped_share"] = stats.dropped_share;
      res->record.metrics["specular_mean_bias_mm"] = 1000.0 * stats.mean_bias_m;
    }
  }
  // 3. The pose, in the arm base frame: the camera through the encoders' forward kinematics and the estimated mount.
  const Impl::PartInstance& part = I.parts[run->part];
  const Eigen::Isometry3d X_armbase_camera = kin.Forward(run->q) * run->X_flange_camera;
  const Eigen::Vector3d up_armbase = I.X_base_armbase.linear().transpose() * Eigen::Vector3d::UnitZ();
  if (*run->hook) {
    auto rows = [](const Eigen::Isometry3d& X) {
      std::vector<double> v;
      for (int r = 0; r < 4; ++r) {
        for (int k = 0; k < 4; ++k) v.push_back(X.matrix()(r, k));
      }
      return v;
    };
    const std::string arm = config_.robot + "/" + c.hand_eye.arm;
    const Eigen::Isometry3d X_true = world.BodyPose(world.BodyId(arm + "_ur10")).inverse() * world.BodyPose(part.body);
    const nlohmann::json input = {
        {"part", part.instance}, {"symmetric", part.model.symmetric}, {"model_file", f.parts[run->part].model_file},
        {"intrinsics", {cal.intrinsics.width, cal.intrinsics.height, cal.intrinsics.fx, cal.intrinsics.fy,
                        cal.intrinsics.cx, cal.intrinsics.cy}},
        {"X_frame_camera", rows(X_armbase_camera)}, {"up_in_frame", {up_armbase.x(), up_armbase.y(), up_armbase.z()}},
        {"X_frame_part_true", rows(X_true)}};
    DockingFrameView v;
    v.t = 1000 + run->estimate_attempts;
    v.rgb = &img.rgb;
    v.docking_camera = false;
    v.state = "estimate view " + std::to_string(view);
    v.depth = &depth;
    v.estimate_input = &input;
    (*run->hook)(v);
  }
  perception::PartPoseResult est;
  {
    perception::StageTimer::ScopedStage s(run->timer, "part_pose");
    // Only what lies near the taught part area can be the part (a box in the arm base frame around it): a cluster
    // elsewhere in the view (the chessboard's stand, the table's far edge) is not a candidate.
    perception::PartPoseConfig pose = f.pose;
    const Eigen::Vector3d area = I.X_base_armbase.inverse() * I.look_at_base;
    pose.roi_min_m = area - Eigen::Vector3d::Constant(f.part_area_radius_m);
    pose.roi_max_m = area + Eigen::Vector3d::Constant(f.part_area_radius_m);
    est = perception::EstimatePartPose(depth, cal.intrinsics, X_armbase_camera, up_armbase, *part.prepared, pose,
                                       StreamSeed(run->seed, run->estimate_attempts, kPoseStream));
  }
  for (const auto& [stage, ms] : est.stage_ms) run->timer->Add("part_pose." + stage, ms);
  // Scoring: the truth in the arm base frame as it stands now.
  const std::string arm = config_.robot + "/" + c.hand_eye.arm;
  const Eigen::Isometry3d X_world_armbase = world.BodyPose(world.BodyId(arm + "_ur10"));
  const Eigen::Isometry3d X_armbase_part_true = X_world_armbase.inverse() * world.BodyPose(part.body);
  auto& M = res->record.metrics;
  nlohmann::json step = {{"view", view},        {"status", perception::ToString(est.status)},
                         {"message", est.message}, {"fitness", est.fitness},
                         {"rmse_mm", 1000 * est.rmse_m}, {"cluster_points", est.cluster_points}};
  if (est.ok() || est.status == perception::PartPoseStatus::kPoorFit) {
    const double add = perception::AddOrAddSError(part.model.points, part.model.symmetric, est.X_frame_part,
                                                  X_armbase_part_true);
    M["pose_add_s_mm"] = 1000.0 * add;
    M["pose_add_s_accepted"] = perception::AddSAccepted(add, part.model.diameter_m) ? 1.0 : 0.0;
    M["pose_centroid_error_mm"] = 1000.0 * (est.X_frame_part * part.model.centroid - X_armbase_part_true * part.com_part).norm();
    M["pose_rotation_error_deg"] = common::RadToDeg(AngleBetween(est.X_frame_part.linear(), X_armbase_part_true.linear()));
    step["add_s_mm"] = 1000.0 * add;
  }
  res->report["estimates"].push_back(step);
  if (est.status == perception::PartPoseStatus::kPoorFit) return "poor_fit";
  if (!est.ok()) return "no_part";
  run->estimated = true;
  run->X_armbase_part = est.X_frame_part;
  run->table_plane_armbase = est.table_plane;
  return "succeeded";
}

std::string MobileManipulatorRunner::SkillGrasp(FetchRun* run, const std::map<std::string, double>& params,
                                                MobileManipulatorSeedResult* res) {
  const auto& c = config_;
  const auto& f = c.fetch;
  auto& I = *impl_;
  sim::World& world = *I.world;
  (void)params;
  ++run->grasp_attempts;
  if (!run->estimated) throw SkillAbort("grasp: no part pose (no estimate skill succeeded)");
  const Impl::PartInstance& part = I.parts[run->part];
  // 1. The plan: approach, pre-contact, contact and retreat waypoints from the ESTIMATED pose, checked with Bullet.
  control::TouchCentroidInput in;
  in.X_armbase_part = run->X_armbase_part;
  in.centroid_part = part.model.centroid;
  in.part_shapes = part.geometry->Primitives();
  in.table_plane_armbase = run->table_plane_armbase;
  in.q_current = run->q;
  control::TouchPlan plan;
  {
    perception::StageTimer::ScopedStage s(run->timer, "grasp_plan");
    plan = control::PlanTouchCentroid(in, f.touch);
  }
  auto& M = res->record.metrics;
  nlohmann::json step = {{"status", control::ToString(plan.status)}, {"reason", plan.reason},
                         {"min_clearance_mm", 1000 * plan.min_clearance_m}, {"yaw_deg", common::RadToDeg(plan.yaw_rad)}};
  if (plan.status != control::TouchPlanStatus::kOk) {
    res->report["grasps"].push_back(step);
    return "unreachable";
  }
  // 2. Execute: fingers open, the moves, close at contact (the gripper's own signal: how far the fingers closed).
  auto fingers = [&](double opening, double seconds) {
    for (int a : I.finger_actuators) world.SetControl(a, opening);
    const int steps = static_cast<int>(std::lround(seconds / world.timestep()));
    for (int k = 0; k < steps; ++k) {
      if (auto bad = world.Step()) throw SkillAbort("physics: " + *bad);
    }
  };
  fingers(f.touch.finger_open_m, 0.5);
  double closed_opening = 0.0, tcp_error = NAN, tcp_arrival_error = NAN;
  int contacts = 0;
  double motion_s = 0.0;
  for (const auto& wp : plan.waypoints) {
    if (wp.name == "close") {
      fingers(0.0, 0.8);
      world.Forward();
      closed_opening = 0.0;
      for (int j : I.finger_joints) closed_opening += world.JointAngle(j);
      // Scoring: the fingertip midpoint against the true centroid, a finger touching the part (simulator contacts).
      const Eigen::Vector3d com_world = world.BodyPose(part.body) * part.com_part;
      tcp_error = (world.SitePose(I.tcp_site).translation() - com_world).norm();
      contacts = world.ContactsAgainst(I.finger_geoms, {});
      if (*run->hook && world.FindCamera("part_touch_view") >= 0) {
        // For the saved frames: the touch seen from the scene's camera over the table.
        sim::OffscreenRenderer& renderer = I.fetch_renderer ? *I.fetch_renderer : *I.wrist_renderer;
        sim::RenderedImages view;
        renderer.RenderRgbd(world, world.FindCamera("part_touch_view"), &view);
        DockingFrameView v;
        v.t = 2000 + run->grasp_attempts;
        v.rgb = &view.rgb;
        v.docking_camera = false;
        v.state = "touch: TCP " + std::to_string(static_cast<int>(std::lround(1000 * tcp_arrival_error))) + " mm from the centroid, " +
                  std::to_string(contacts) + " finger contacts";
        (*run->hook)(v);
      }
      fingers(f.touch.finger_open_m, 0.5);
      continue;
    }
    {
      perception::StageTimer::ScopedStage s(run->timer, "arm_motion");
      if (auto failed = MoveArm(run, wp.q, &motion_s)) spdlog::debug("grasp: {} not settled: {}", wp.name, *failed);
    }
    if (wp.name == "contact") {
      // Scoring: where the fingertip midpoint arrived, before the fingers close.
      world.Forward();
      tcp_arrival_error = (world.SitePose(I.tcp_site).translation() - world.BodyPose(part.body) * part.com_part).norm();
    }
  }
  // 3. Retract to the stowed pose for driving.
  {
    perception::StageTimer::ScopedStage s(run->timer, "arm_motion");
    MoveArm(run, run->q_stow, &motion_s);
  }
  fingers(0.0, 0.3);
  // The touch: the fingertip midpoint arrived within the tolerance of the centroid, and closing the fingers there
  // touched the part. (Closing on one side of a part pushes the arm's servos aside; that is reported, not scored.)
  const bool touched = contacts > 0 && tcp_arrival_error <= f.contact_tolerance_m;
  M["tcp_centroid_error_mm"] = 1000.0 * tcp_arrival_error;
  M["tcp_centroid_error_closed_mm"] = 1000.0 * tcp_error;
  M["finger_part_contacts"] = contacts;
  M["grasp_centroid_contact"] = touched ? 1.0 : 0.0;
  M["grasp_motion_s"] = motion_s;
  step["tcp_centroid_error_mm"] = 1000.0 * tcp_arrival_error;
  step["tcp_centroid_error_closed_mm"] = 1000.0 * tcp_error;
  step["finger_part_contacts"] = contacts;
  step["finger_closed_opening_mm"] = 1000.0 * closed_opening;
  step["touched"] = touched;
  res->report["grasps"].push_back(step);
  // Both fingers slid shut: nothing between them.
  return closed_opening < 0.002 ? "missed" : "succeeded";
}

MobileManipulatorSeedResult MobileManipulatorRunner::RunFetchPart(int seed, const DockingFrameHook& hook) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto& c = config_;
  const auto& f = c.fetch;
  auto& I = *impl_;
  sim::World& world = *I.world;
  MobileManipulatorSeedResult res;
  res.record.seed = seed;
  res.docked_pose = I.docked;
  perception::StageTimer timer;
  FetchRun run;
  run.seed = seed;
  run.part = f.PartOfSeed(seed);
  run.timer = &timer;
  run.hook = &hook;
  res.part = f.parts[run.part].model;
  auto finish = [&](const std::string& failure) {
    if (!failure.empty()) {
      res.record.failure_reason = failure;
      res.report["failure_reason"] = failure;
      return res;
    }
    for (const auto& [stage, st] : timer.Stats()) res.record.timings.push_back({stage, st.count, st.mean_ms, st.p95_ms, st.max_ms});
    res.record.completed = true;
    res.record.sim_duration_s = world.time();
    res.record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return res;
  };

  // 1. The docking reference, recorded at the docked position (a set-up step, as in nav_dock).
  const CalibrationError calibration_error = DrawCalibrationError(c.calibration_error, StreamSeed(seed, 0, 7));
  if (auto bad = RecordReference(calibration_error, &run.reference)) return finish(*bad);
  // 2. The part on the table (scoring only knows where), the robot at its charging spot, the pre-docking goal.
  std::mt19937_64 rng(StreamSeed(seed, 0, kPlacementStream));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Eigen::Isometry3d X_table_part = Eigen::Isometry3d::Identity();
  X_table_part.translation() = Eigen::Vector3d(f.placement_x_m + f.placement_half_x_m * (2 * u01(rng) - 1),
                                               f.placement_y_m + f.placement_half_y_m * (2 * u01(rng) - 1), 0.0);
  X_table_part.linear() = Eigen::AngleAxisd(2.0 * M_PI * u01(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double angle = c.navigation.predock_min_angle_rad +
                       (c.navigation.predock_max_angle_rad - c.navigation.predock_min_angle_rad) * u01(rng);
  run.predock_goal = I.FacingMarker(angle, c.navigation.predock_distance_m);
  res.predock_goal = run.predock_goal;
  res.start = I.start_pose;
  if (auto bad = I.Place(I.start_pose)) return finish(*bad);
  I.PlaceParts(run.part, X_table_part);
  PlaceUnmappedObstacles(seed, I.start_pose, run.predock_goal, &res);  // navigation.obstacles: on the way there

  // 3. The behaviour: each skill's outcome picks the next state (retries, re-docking, another viewpoint, abort).
  try {
    run.trace = control::RunBehaviour(
        f.behaviour, control::AimmSkillCatalogue(),
        [&](const control::BehaviourState& state, int entry) {
          std::string outcome;
          perception::StageTimer::ScopedStage whole(&timer, "skill." + state.skill);
          if (state.skill == "navigate") outcome = SkillNavigate(&run, &res);
          else if (state.skill == "dock") outcome = SkillDock(&run, &res);
          else if (state.skill == "undock") outcome = SkillUndock(&run, state.params, &res);
          else if (state.skill == "calibrate") outcome = SkillCalibrate(&run, &res);
          else if (state.skill == "estimate") outcome = SkillEstimate(&run, state.params, &res);
          else if (state.skill == "grasp") outcome = SkillGrasp(&run, state.params, &res);
          else throw SkillAbort("no skill '" + state.skill + "'");
          spdlog::debug("seed {} state {} ({}, entry {}) -> {}", seed, state.name, state.skill, entry, outcome);
          return outcome;
        },
        [&] { return world.time(); });
  } catch (const SkillAbort& e) {
    return finish(e.what());
  }
  ScoreFetch(run, &res);
  return finish("");
}

void MobileManipulatorRunner::ScoreFetch(const FetchRun& run, MobileManipulatorSeedResult* res) const {
  const auto& f = config_.fetch;
  auto& M = res->record.metrics;
  FinishNavigationMetrics(res);
  auto metric = [&](const char* k) { return M.count(k) ? M.at(k) : 0.0; };
  const bool finished = run.trace.outcome == "finished";
  // Paper 002, Table 2: navigated to the goal, docked accurately, detected the part and touched its centroid.
  const bool success = finished && metric("nav_success") > 0.5 && metric("dock_success") > 0.5 &&
                       metric("grasp_centroid_contact") > 0.5;
  M["fetch_success"] = success ? 1.0 : 0.0;
  M["behaviour_finished"] = finished ? 1.0 : 0.0;
  M["part_number"] = run.part + 1;
  M["estimate_attempts"] = run.estimate_attempts;
  M["grasp_attempts"] = run.grasp_attempts;
  M["behaviour_steps"] = static_cast<double>(run.trace.steps.size());
  M["operation_time_s"] = run.trace.steps.empty() ? 0.0 : run.trace.steps.back().t_end_s - run.trace.steps.front().t_start_s;
  std::string why;
  if (!finished) {
    why = "behaviour " + run.trace.outcome + (run.trace.failed_state.empty() ? "" : " at " + run.trace.failed_state) +
          (run.trace.reason.empty() ? "" : ": " + run.trace.reason);
  } else if (metric("dock_success") < 0.5) {
    why = "docked outside the tolerance of the true docked pose";
  } else if (metric("grasp_centroid_contact") < 0.5) {
    why = metric("finger_part_contacts") > 0 ? "touched the part away from its centroid"
                                            : "no finger touched the part";
  }
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& st : run.trace.steps) {
    steps.push_back({{"state", st.state}, {"skill", st.skill}, {"outcome", st.outcome}, {"entry", st.entry},
                     {"t_start_s", st.t_start_s}, {"t_end_s", st.t_end_s}});
  }
  res->report.update(nlohmann::json{{"seed", res->record.seed},
                                    {"completed", true},
                                    {"part", f.parts[run.part].model},
                                    {"symmetric", f.parts[run.part].symmetric},
                                    {"success", success},
                                    {"outcome", success ? "touched the centroid" : why},
                                    {"behaviour_outcome", run.trace.outcome},
                                    {"behaviour_failed_state", run.trace.failed_state},
                                    {"behaviour_reason", run.trace.reason},
                                    {"steps", steps}});
  res->report["metrics"] = M;
  if (M.count("dock_position_error_m")) res->report["position_error_mm"] = 1000.0 * M.at("dock_position_error_m");
  res->success = success;
  res->outcome = success ? "touched the centroid" : why;
  res->behaviour_trace = run.trace;
}

}  // namespace scenarios
