// The AIMM's hand-eye calibration task (paper 002, Sec. 2.3, Eq. 2-5, and the consistency figure of Sec. 3) on
// rendered wrist-camera images: from the operator's rough guesses, viewpoints around the workshop's chessboard
// (Eq. 3), IK and joint moves of the right UR10, chessboard corners in each frame (Eq. 4), the joint optimisation
// (Eq. 5), scored against the simulator's true camera mount and pattern pose. A self-contained step the scenario
// runner calls with the robot docked; the kinematic error model is what gives the consistency figure its size.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <opencv2/core.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "control/joint_move.h"
#include "perception/hand_eye_calibration.h"
#include "sim/offscreen_renderer.h"
#include "sim/world.h"

namespace scenarios {

// UR10 CB3 joint speeds (120 deg/s base and shoulder, 180 deg/s elbow and wrists), control/'s tool limits.
control::MotionLimits Ur10MotionLimits();

struct HandEyeTaskConfig {
  // The wrist camera and its OpenCV optical site, local names of the robot model (prefixed with the instance).
  std::string camera = "wrist_tof";
  std::string camera_site = "wrist_tof_optical";
  int width = 640, height = 480;  // the renderer's size; the intrinsics follow from the model's fovy at this size
  // The arm: bodies <arm>_ur10 (DH frame 0, "base" of Eq. 2-5) and <arm>_tool0 (the flange), joints and servos
  // <arm>_shoulder_pan ... <arm>_wrist_3.
  std::string arm = "right";
  // Torso pose held during the task (torso_lift m, torso_rotate rad): where the arm sees the board at the table's
  // end with room to move round it.
  double torso_lift_m = 0.0;
  double torso_rotate_rad = 0.0;
  // Scene site of the printed target (models/README.md: 9 x 6 inner corners, 0.030 m squares; the site is at the
  // first inner corner, x along the row, y along the column, z = x cross y into the board: the solver's pattern
  // frame, ChessboardConfig).
  std::string pattern_site = "chessboard_origin";
  perception::ChessboardConfig board{9, 6, 0.030};
  // Eq. 3's viewpoints around the guessed pattern; seed is replaced by one drawn from the task's seed.
  perception::HandEyeViewpointConfig viewpoints;
  // The operator's rough initial guesses (paper: "an initial approximate camera pose provided by the user"; the
  // paper's first detection, Eq. 2, is replaced by a guess of the pattern pose too): the truths moved by these
  // amounts, each in a direction drawn from the seed (translation along a random unit vector, rotation about a
  // random axis, both applied in the guessed frame).
  double guess_camera_translation_m = 0.030;
  double guess_camera_rotation_rad = 5.0 * 3.14159265358979323846 / 180.0;
  double guess_pattern_translation_m = 0.030;
  double guess_pattern_rotation_rad = 5.0 * 3.14159265358979323846 / 180.0;
  // Robot kinematic error: an encoder offset per joint, Gaussian with this sigma, drawn from the seed. The arm stands
  // at commanded + offset (sim::SimulatedArm::SetJointOffsets) while the robot's forward kinematics, which the
  // calibration is given, uses the commanded angle: the intrinsic robot error the paper names as the source of its
  // consistency figure. 0.05 deg is about 1 mm at the UR10's reach per joint, the size of an arm's absolute error on
  // nominal DH parameters; with it the figure is set by the robot, not by the camera (0.01 deg would sink below the
  // corner-noise floor of ~0.5 mrad). Offsets that act as a constant change of the mount (wrist_3) or of the pattern
  // pose (shoulder_pan) are absorbed by the estimate: they show in the hand-eye error against the true mount, not in
  // the consistency figure. 0: a perfect robot.
  double joint_offset_sigma_rad = 0.05 * 3.14159265358979323846 / 180.0;
  // Camera noise: Gaussian noise (grey levels, sigma) added to the grey image before corner detection, drawn from
  // the seed. 0: none.
  double pixel_noise_sigma = 2.0;
  control::MotionLimits motion = Ur10MotionLimits();  // of the arm's joint moves
  double settle_before_image_s = 0.1;  // after each move, before the image: the base's rocking dies out
  perception::HandEyeConfig solver;  // its board is replaced by `board`

  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

struct HandEyeTaskResult {
  bool completed = false;      // the calibration ran and returned kOk
  std::string failure_reason;  // why not, when not completed
  // hand_eye_translation_error_mm, hand_eye_rotation_error_mrad (estimated X_flange_camera vs the model's mount),
  // pattern_translation_error_mm, pattern_rotation_error_mrad (X_base_pattern vs the true site in the arm base),
  // consistency_translation_mm, consistency_rotation_mrad (paper Sec. 3: 1.67 mm, 3.87 mrad), reprojection_rms_px,
  // views_planned, views_unreachable (no IK solution within limits), views_not_settled, views_not_detected, views_detected, views_used, the guesses' errors
  // (guess_*_error_*), arm_base_drift_mm (how far the arm base moved in the world during the task), acquisition_s
  // (simulated time of the moves).
  std::map<std::string, double> metrics;
  // Per view: planned flange pose reachable, its commanded joints (q_rad), detected, the corner order's source, the residual of its corners at
  // the solution (px); and the solver's message.
  nlohmann::json report;
  // For the skills that follow (fetch_part): the estimated flange-camera transform (valid when completed), the arm's
  // hidden encoder offsets this run drew (the robot's kinematic error, which stays with the robot) and the commanded
  // joints the arm stands at.
  Eigen::Isometry3d X_flange_camera = Eigen::Isometry3d::Identity();
  control::JointVector joint_offsets = control::JointVector::Zero();
  control::JointVector q_commanded = control::JointVector::Zero();
};

// Sees each wrist-camera frame as rendered (RGB, before the pixel noise), e.g. to write a few for inspection.
using HandEyeFrameHook = std::function<void(int view, const cv::Mat& rgb, bool detected)>;

// Runs the task on the robot instance standing (docked) in `world`: sets and settles the torso, calibrates, scores.
// Leaves the arm at the last view, held by its servos and that pose's gravity compensation (qfrc_applied).
// `renderer` renders the world at config.width x config.height. Deterministic for a seed. Throws
// std::invalid_argument on a bad config, sim::SceneError when the robot lacks a named camera, site, body or joint.
HandEyeTaskResult RunHandEyeCalibrationTask(sim::World& world, sim::OffscreenRenderer& renderer,
                                            const std::string& robot_instance, const HandEyeTaskConfig& config,
                                            uint64_t seed, const HandEyeFrameHook& hook = nullptr);

}  // namespace scenarios
