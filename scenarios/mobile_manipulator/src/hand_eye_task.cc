#include "scenarios/mobile_manipulator/hand_eye_task.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "control/ur5_kinematics.h"
#include "scenarios/core/stream_seed.h"
#include "sim/simulated_arm.h"

namespace scenarios {
namespace {

using detail::StreamSeed;

// Independent random streams of one task run (StreamSeed's `stream` argument).
enum Stream : int { kGuessStream = 1, kJointOffsetStream = 2, kViewpointStream = 3, kPixelNoiseStream = 4 };

// Rotation angle of A^T B, accurate near 0.
double AngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  const Eigen::Matrix3d R = A.transpose() * B;
  const Eigen::Vector3d skew(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * skew.norm(), 0.5 * (R.trace() - 1.0));
}

Eigen::Vector3d RandomUnitVector(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (;;) {
    const Eigen::Vector3d v(n(rng), n(rng), n(rng));
    if (v.norm() > 1e-6) return v.normalized();
  }
}

// `X` moved by `translation_m` along a random direction and turned by `rotation_rad` about a random axis, in its own
// frame: a rough guess of a known pose.
Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& X, double translation_m, double rotation_rad, std::mt19937_64& rng) {
  const Eigen::Vector3d t = translation_m * RandomUnitVector(rng);
  const Eigen::Vector3d axis = RandomUnitVector(rng);
  Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
  d.translation() = t;
  d.linear() = Eigen::AngleAxisd(rotation_rad, axis).toRotationMatrix();
  return X * d;
}

void Require(bool ok, const std::string& field, const std::string& expected) {
  if (!ok) throw std::invalid_argument("HandEyeTaskConfig." + field + ": expected " + expected);
}

// Grey image of an RGB frame with Gaussian noise of `sigma` grey levels (0: none), saturated to 8 bits.
cv::Mat NoisyGrey(const cv::Mat& rgb, double sigma, uint64_t seed) {
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  if (sigma <= 0.0) return grey;
  cv::Mat noise(grey.size(), CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat f;
  grey.convertTo(f, CV_32F);
  f += noise;
  f.convertTo(grey, CV_8U);  // rounds and saturates
  return grey;
}

}  // namespace

control::MotionLimits Ur10MotionLimits() {
  control::MotionLimits m;
  const double deg = common::kPi / 180.0;
  m.joint_speed_radps << 120 * deg, 120 * deg, 180 * deg, 180 * deg, 180 * deg, 180 * deg;
  return m;
}

void HandEyeTaskConfig::Validate() const {
  Require(!camera.empty(), "camera", "a camera name");
  Require(!camera_site.empty(), "camera_site", "a site name");
  Require(width > 0 && height > 0, "width/height", "positive sizes");
  Require(!arm.empty(), "arm", "an arm prefix (left or right)");
  Require(std::isfinite(torso_lift_m), "torso_lift_m", "a finite lift");
  Require(std::isfinite(torso_rotate_rad), "torso_rotate_rad", "a finite angle");
  Require(!pattern_site.empty(), "pattern_site", "a site name");
  board.Validate();
  viewpoints.Validate();
  for (double v : {guess_camera_translation_m, guess_camera_rotation_rad, guess_pattern_translation_m,
                   guess_pattern_rotation_rad}) {
    Require(std::isfinite(v) && v >= 0.0, "guess_*", "finite guess errors >= 0");
  }
  Require(std::isfinite(joint_offset_sigma_rad) && joint_offset_sigma_rad >= 0.0, "joint_offset_sigma_rad",
          "a finite sigma >= 0");
  Require(std::isfinite(pixel_noise_sigma) && pixel_noise_sigma >= 0.0, "pixel_noise_sigma", "a finite sigma >= 0");
  Require(std::isfinite(settle_before_image_s) && settle_before_image_s >= 0.0, "settle_before_image_s",
          "a finite time >= 0");
  motion.Validate();
  perception::HandEyeConfig s = solver;
  s.board = board;
  s.Validate();
}

HandEyeTaskResult RunHandEyeCalibrationTask(sim::World& world, sim::OffscreenRenderer& renderer,
                                            const std::string& robot_instance, const HandEyeTaskConfig& config,
                                            uint64_t seed, const HandEyeFrameHook& hook) {
  config.Validate();
  if (renderer.width() != config.width || renderer.height() != config.height) {
    throw std::invalid_argument("HandEyeTaskConfig.width/height: expected the renderer's size " +
                                std::to_string(renderer.width()) + " x " + std::to_string(renderer.height()));
  }
  const int s = static_cast<int>(seed & 0x7fffffff);  // StreamSeed's seed argument
  HandEyeTaskResult result;
  auto& M = result.metrics;
  auto fail = [&](const std::string& why) {
    result.completed = false;
    result.failure_reason = why;
    result.report["failure_reason"] = why;
    return result;
  };
  const std::string p = robot_instance + "/";
  const std::string base_name = p + config.arm + "_ur10", flange_name = p + config.arm + "_tool0";
  const int camera = world.CameraId(p + config.camera);
  const int camera_site = world.FindSite(p + config.camera_site);
  if (camera_site < 0) throw sim::SceneError(world.label(), "site", "no site named '" + p + config.camera_site + "'");
  const int pattern_site = world.FindSite(config.pattern_site);
  if (pattern_site < 0) throw sim::SceneError(world.label(), "site", "no site named '" + config.pattern_site + "'");
  const int base_body = world.BodyId(base_name), flange_body = world.BodyId(flange_name);

  // The arm's encoders read commanded angles; the joints stand at commanded + offset (the kinematic error).
  sim::SimulatedArm arm(&world, world.ArmChain(base_name, flange_name));
  control::JointVector offset = control::JointVector::Zero();
  {
    std::mt19937_64 rng(StreamSeed(s, 0, kJointOffsetStream));
    std::normal_distribution<double> n(0.0, 1.0);
    for (int j = 0; j < 6; ++j) offset[j] = config.joint_offset_sigma_rad * n(rng);
  }
  arm.SetJointOffsets(offset);
  result.joint_offsets = offset;

  // 1. The torso at the task's pose (set at rest, then held by its servos), the arm where it stood.
  for (const auto& [joint, value] : {std::pair<std::string, double>{p + "torso_lift", config.torso_lift_m},
                                     std::pair<std::string, double>{p + "torso_rotate", config.torso_rotate_rad}}) {
    const int j = world.FindJoint(joint), a = world.FindActuator(joint);
    if (j < 0 || a < 0) throw sim::SceneError(world.label(), "joint", "no joint and actuator named '" + joint + "'");
    world.data()->qpos[world.model()->jnt_qposadr[j]] = value;
    world.data()->qvel[world.model()->jnt_dofadr[j]] = 0.0;
    world.SetControl(a, value);
  }
  control::JointVector q = arm.TrueJointPositions() - offset;  // what the encoders read
  arm.TeleportTo(q);
  double acquisition_s = 0.0;
  {
    const sim::ArmMoveResult settled = arm.Execute(control::JointMove{q, q, 0.0, 0.0, 0.0});
    if (settled.failure) return fail("settling the arm before the task: " + *settled.failure);
  }

  // 2. Ground truth (scoring only) and the operator's rough guesses, which is all the robot is told.
  const Eigen::Isometry3d X_world_base0 = world.BodyPose(base_body);
  const Eigen::Isometry3d X_flange_camera_true = world.BodyPose(flange_body).inverse() * world.SitePose(camera_site);
  const perception::CameraIntrinsics intrinsics =
      sim::CameraCalibrationOf(world, camera, config.width, config.height).intrinsics;
  std::mt19937_64 guess_rng(StreamSeed(s, 0, kGuessStream));
  const Eigen::Isometry3d X_flange_camera_guess = Perturbed(
      X_flange_camera_true, config.guess_camera_translation_m, config.guess_camera_rotation_rad, guess_rng);
  const Eigen::Isometry3d X_base_pattern_at_start = X_world_base0.inverse() * world.SitePose(pattern_site);
  const Eigen::Isometry3d X_base_pattern_guess = Perturbed(
      X_base_pattern_at_start, config.guess_pattern_translation_m, config.guess_pattern_rotation_rad, guess_rng);

  // 3. Eq. 3: the flange poses, then per view IK, the move, the image and its corners (Eq. 4).
  perception::HandEyeViewpointConfig vp = config.viewpoints;
  vp.seed = StreamSeed(s, 0, kViewpointStream);
  const std::vector<Eigen::Isometry3d> flange_poses =
      perception::GenerateHandEyeViewpoints(X_base_pattern_guess, X_flange_camera_guess, config.board, vp);
  const control::Ur5Kinematics kin(control::DhParameters::Ur10());
  const control::JointLimits limits;  // UR10 CB3: +-360 deg on every joint, as the model's ranges
  std::vector<perception::HandEyeView> views;
  nlohmann::json view_reports = nlohmann::json::array();
  int unreachable = 0, not_settled = 0, not_detected = 0, detected = 0;
  double base_drift = 0.0;
  sim::RenderedImages img;
  for (size_t i = 0; i < flange_poses.size(); ++i) {
    nlohmann::json vr = {{"view", i}};
    const std::optional<control::JointVector> q_goal =
        control::ChooseIkSolution(kin.InverseAll(flange_poses[i], q[5]), limits, q);
    if (!q_goal) {
      ++unreachable;
      vr["reachable"] = false;
      view_reports.push_back(vr);
      continue;
    }
    vr["reachable"] = true;
    vr["q_rad"] = std::vector<double>(q_goal->data(), q_goal->data() + 6);
    const control::JointMove move = control::PlanJointMove(kin, q, *q_goal, config.motion);
    const sim::ArmMoveResult moved = arm.Execute(move);
    acquisition_s += moved.motion_s + moved.settle_s;
    if (moved.failure) {
      if (moved.failure->rfind("physics", 0) == 0) return fail("view " + std::to_string(i) + ": " + *moved.failure);
      // Not settled within the servo's time: the image would be blurred by motion on a real robot; skip it.
      ++not_settled;
      vr["settled"] = false;
      vr["failure"] = *moved.failure;
      view_reports.push_back(vr);
      q = *q_goal;
      continue;
    }
    q = *q_goal;
    const int settle_steps = static_cast<int>(std::lround(config.settle_before_image_s / world.timestep()));
    for (int k = 0; k < settle_steps; ++k) {
      if (auto bad = world.Step()) return fail("view " + std::to_string(i) + ": " + *bad);
    }
    acquisition_s += settle_steps * world.timestep();
    world.Forward();
    base_drift = std::max(base_drift, (world.BodyPose(base_body).translation() - X_world_base0.translation()).norm());
    renderer.RenderRgbd(world, camera, &img);
    const cv::Mat grey = NoisyGrey(img.rgb, config.pixel_noise_sigma, StreamSeed(s, static_cast<int>(i) + 1,
                                                                                  kPixelNoiseStream));
    const perception::ChessboardDetection det = perception::DetectChessboard(grey, config.board);
    if (hook) hook(static_cast<int>(i), img.rgb, det.found);
    vr["detected"] = det.found;
    if (!det.found) {
      ++not_detected;
      view_reports.push_back(vr);
      continue;
    }
    ++detected;
    vr["order_from_colour"] = det.order_from_colour;
    perception::HandEyeView v;
    v.X_base_flange = kin.Forward(q);  // the robot's own (commanded, encoder) kinematics, not the truth
    v.corners_px = det.corners_px;
    vr["data_index"] = views.size();
    views.push_back(v);
    view_reports.push_back(vr);
  }

  result.q_commanded = q;
  // 4. Eq. 5: the joint optimisation.
  perception::HandEyeConfig solver = config.solver;
  solver.board = config.board;
  const perception::HandEyeCalibrationResult cal =
      perception::CalibrateHandEye(views, intrinsics, solver, X_flange_camera_guess, X_base_pattern_guess);

  // 5. Scoring against the truth, the pattern in the arm base frame as it stands at the end.
  world.Forward();
  const Eigen::Isometry3d X_base_pattern_true = world.BodyPose(base_body).inverse() * world.SitePose(pattern_site);
  M["views_planned"] = static_cast<double>(flange_poses.size());
  M["views_unreachable"] = unreachable;
  M["views_not_settled"] = not_settled;
  M["views_not_detected"] = not_detected;
  M["views_detected"] = detected;
  M["views_used"] = cal.num_views_used;
  M["arm_base_drift_mm"] = 1000.0 * base_drift;
  M["acquisition_s"] = acquisition_s;
  M["guess_hand_eye_translation_error_mm"] =
      1000.0 * (X_flange_camera_guess.translation() - X_flange_camera_true.translation()).norm();
  M["guess_hand_eye_rotation_error_mrad"] =
      1000.0 * AngleBetween(X_flange_camera_guess.linear(), X_flange_camera_true.linear());
  M["guess_pattern_translation_error_mm"] =
      1000.0 * (X_base_pattern_guess.translation() - X_base_pattern_true.translation()).norm();
  M["guess_pattern_rotation_error_mrad"] =
      1000.0 * AngleBetween(X_base_pattern_guess.linear(), X_base_pattern_true.linear());
  result.report["views"] = view_reports;
  result.report["solver_status"] = perception::ToString(cal.status);
  result.report["solver_message"] = cal.message;
  result.report["joint_offsets_rad"] = std::vector<double>(offset.data(), offset.data() + 6);
  if (!cal.ok()) return fail(std::string("calibration: ") + perception::ToString(cal.status) + ": " + cal.message);

  M["hand_eye_translation_error_mm"] =
      1000.0 * (cal.X_flange_camera.translation() - X_flange_camera_true.translation()).norm();
  M["hand_eye_rotation_error_mrad"] = 1000.0 * AngleBetween(cal.X_flange_camera.linear(), X_flange_camera_true.linear());
  M["pattern_translation_error_mm"] =
      1000.0 * (cal.X_base_pattern.translation() - X_base_pattern_true.translation()).norm();
  M["pattern_rotation_error_mrad"] = 1000.0 * AngleBetween(cal.X_base_pattern.linear(), X_base_pattern_true.linear());
  result.X_flange_camera = cal.X_flange_camera;
  M["consistency_translation_mm"] = 1000.0 * cal.mean_pattern_translation_error_m;
  M["consistency_rotation_mrad"] = 1000.0 * cal.mean_pattern_rotation_error_rad;
  M["reprojection_rms_px"] = cal.rms_reprojection_px;

  // Per view: the corners' residual at the solution.
  for (auto& vr : result.report["views"]) {
    if (!vr.contains("data_index")) continue;
    const perception::HandEyeView& v = views[vr["data_index"].get<size_t>()];
    const Eigen::Isometry3d X_camera_pattern = (v.X_base_flange * cal.X_flange_camera).inverse() * cal.X_base_pattern;
    double sum = 0.0;
    for (int k = 0; k < config.board.num_corners(); ++k) {
      sum += (intrinsics.Project(X_camera_pattern * config.board.Corner(k)) - v.corners_px[k]).squaredNorm();
    }
    vr["reprojection_rms_px"] = std::sqrt(sum / config.board.num_corners());
    vr["used"] = std::find(cal.used_views.begin(), cal.used_views.end(), vr["data_index"].get<int>()) !=
                 cal.used_views.end();
  }
  result.completed = true;
  return result;
}

}  // namespace scenarios
