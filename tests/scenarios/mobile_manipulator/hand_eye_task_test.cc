// The hand-eye calibration task (scenarios/mobile_manipulator/hand_eye_task.h) in the workshop with the AIMM docked at
// dock_pose, as the runner places it: the scene's chessboard site is the solver's pattern frame (corner 0 projects onto
// the first detected corner), the calibration on rendered wrist-camera frames recovers the camera mount and the
// pattern pose within a few mm and mrad, and the consistency figure comes from the kinematic error model (a perfect
// robot gives a much smaller one). A few frames are written to /tmp for inspection.
#include "scenarios/mobile_manipulator/hand_eye_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/offscreen_renderer.h"
#include "sim/simulated_swerve_drive.h"
#include "sim/world.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;

std::string SourcePath(const std::string& relative) { return std::string(TESTBED_SOURCE_DIR) + "/" + relative; }

sim::GlContext& Gl() {
  static sim::GlContext gl(sim::GlBackend::kOsmesa, 640, 480);
  return gl;
}

// The workshop with the AIMM standing docked and settled on its wheels (as scenarios/mobile_manipulator/src/runner.cc
// places it).
class HandEyeTaskTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::SceneSpec spec;
    spec.scene_file = SourcePath("scenes/workshop.xml");
    sim::ArticulatedSpec robot;
    robot.name = "aimm";
    robot.model_file = SourcePath("models/robots/aimm.xml");
    spec.articulated.push_back(robot);
    world_ = new sim::World(spec);
    renderer_ = new sim::OffscreenRenderer(Gl(), *world_, 640, 480);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete world_;
  }

  static void PlaceDocked() {
    sim::World& w = *world_;
    w.Reset();
    w.Forward();
    const Eigen::Isometry3d dock = w.SitePose(w.FindSite("dock_pose"));
    const Eigen::Vector3d x = dock.linear().col(0);
    w.SetFreeBodyPose("aimm", {dock.translation().x(), dock.translation().y(), std::atan2(x.y(), x.x())});
    w.Forward();
    sim::SimulatedSwerveDrive drive(w, "aimm");
    drive.Command(w, control::SwerveCommand{});
    for (int i = 0; i < 150; ++i) ASSERT_FALSE(w.Step().has_value());
  }


  static sim::World* world_;
  static sim::OffscreenRenderer* renderer_;
};

sim::World* HandEyeTaskTest::world_ = nullptr;
sim::OffscreenRenderer* HandEyeTaskTest::renderer_ = nullptr;

double AngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle();
}

TEST_F(HandEyeTaskTest, CalibratesTheWristCameraAndTheErrorModelMakesTheConsistencyFigure) {
  PlaceDocked();
  const fs::path dir = fs::temp_directory_path() / "hand_eye_task_test";
  fs::create_directories(dir);
  int written = 0;
  const HandEyeFrameHook write_frames = [&](int view, const cv::Mat& rgb, bool detected) {
    if (written >= 3) return;
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    cv::imwrite((dir / ("view_" + std::to_string(view) + (detected ? "" : "_not_detected") + ".png")).string(), bgr);
    ++written;
  };
  const HandEyeTaskResult with_error = RunHandEyeCalibrationTask(*world_, *renderer_, "aimm", HandEyeTaskConfig{}, 7, write_frames);
  ASSERT_TRUE(with_error.completed) << with_error.failure_reason << "\n" << with_error.report.dump(1);
  const auto& M = with_error.metrics;
  for (const auto& [k, v] : M) std::cout << "  default error model: " << k << " = " << v << "\n";
  EXPECT_GE(M.at("views_used"), 12);
  EXPECT_EQ(M.at("views_used") + M.at("views_unreachable") + M.at("views_not_settled") + M.at("views_not_detected"),
            M.at("views_planned"));
  // Against the true mount, the estimate carries the joint offsets it absorbs (wrist_3's, as a mount rotation): a few
  // mrad with 0.05 deg offsets, where a perfect robot (below) gives well under one.
  EXPECT_LT(M.at("hand_eye_translation_error_mm"), 3.0);
  EXPECT_LT(M.at("hand_eye_rotation_error_mrad"), 8.0);
  EXPECT_LT(M.at("pattern_translation_error_mm"), 3.0);
  EXPECT_LT(M.at("pattern_rotation_error_mrad"), 8.0);
  EXPECT_LT(M.at("reprojection_rms_px"), 1.0);
  // The calibration improved on the rough guesses (30 mm, 87 mrad) by an order of magnitude.
  EXPECT_LT(M.at("hand_eye_translation_error_mm"), 0.1 * M.at("guess_hand_eye_translation_error_mm"));
  EXPECT_LT(M.at("hand_eye_rotation_error_mrad"), 0.1 * M.at("guess_hand_eye_rotation_error_mrad"));
  ASSERT_EQ(with_error.report["views"].size(), 15u);
  for (const auto& v : with_error.report["views"]) {
    if (v.value("used", false)) {
      EXPECT_LT(v["reprojection_rms_px"].get<double>(), 2.0) << v.dump();
    }
  }

  PlaceDocked();
  HandEyeTaskConfig perfect;
  perfect.joint_offset_sigma_rad = 0.0;
  const HandEyeTaskResult without_error = RunHandEyeCalibrationTask(*world_, *renderer_, "aimm", perfect, 7);
  ASSERT_TRUE(without_error.completed) << without_error.failure_reason;
  const auto& P = without_error.metrics;
  for (const auto& [k, v] : P) std::cout << "  perfect robot: " << k << " = " << v << "\n";
  // The robot's error is what makes the consistency figure: without it only the corners' noise is left.
  EXPECT_LT(P.at("consistency_translation_mm"), 0.5 * M.at("consistency_translation_mm"));
  EXPECT_LT(P.at("consistency_rotation_mrad"), 0.5 * M.at("consistency_rotation_mrad"));
  EXPECT_LT(P.at("hand_eye_translation_error_mm"), 1.0);
  EXPECT_LT(P.at("hand_eye_rotation_error_mrad"), 1.5);
  EXPECT_LT(P.at("pattern_translation_error_mm"), 1.0);
  EXPECT_LT(P.at("pattern_rotation_error_mrad"), 1.5);
}

// The scene's chessboard_origin site is the solver's pattern frame: seen from a wrist-camera view, the board's corner
// k at ChessboardConfig::Corner(k) in the site frame projects onto the k-th detected corner (order from the colours).
TEST_F(HandEyeTaskTest, PatternSiteIsTheSolversPatternFrame) {
  PlaceDocked();
  const sim::World& w = *world_;
  const int cam = w.CameraId("aimm/wrist_tof");
  HandEyeTaskConfig c;
  c.viewpoints.num_views = 3;
  c.joint_offset_sigma_rad = 0.0;
  c.pixel_noise_sigma = 0.0;
  int checked = 0;
  double worst_px = 0.0;
  const HandEyeFrameHook check = [&](int, const cv::Mat& rgb, bool detected) {
    if (!detected) return;
    const perception::CameraCalibration cal = sim::CameraCalibrationOf(w, cam, 640, 480);
    // The optical site and CameraCalibrationOf's camera frame are the same frame.
    const Eigen::Isometry3d site = w.SitePose(w.FindSite("aimm/wrist_tof_optical"));
    EXPECT_LT((site.translation() - cal.X_world_camera.translation()).norm(), 1e-9);
    EXPECT_LT(AngleBetween(site.linear(), cal.X_world_camera.linear()), 1e-9);
    const perception::ChessboardDetection det = perception::DetectChessboard(rgb, c.board);
    ASSERT_TRUE(det.found);
    EXPECT_TRUE(det.order_from_colour);
    const Eigen::Isometry3d X_camera_pattern =
        cal.X_world_camera.inverse() * w.SitePose(w.FindSite("chessboard_origin"));
    EXPECT_GT((X_camera_pattern.linear().col(2)).dot(X_camera_pattern.translation()), 0.0)
        << "pattern z points away from the camera (into the board)";
    for (int k = 0; k < c.board.num_corners(); ++k) {
      const Eigen::Vector2d px = cal.intrinsics.Project(X_camera_pattern * c.board.Corner(k));
      worst_px = std::max(worst_px, (px - det.corners_px[k]).norm());
    }
    ++checked;
  };
  const HandEyeTaskResult r = RunHandEyeCalibrationTask(*world_, *renderer_, "aimm", c, 3, check);
  std::cout << "  " << checked << " views checked, worst corner " << worst_px << " px from the site's grid\n";
  EXPECT_GE(checked, 2);
  EXPECT_LT(worst_px, 0.5);
  EXPECT_TRUE(r.completed) << r.failure_reason;
}

TEST(HandEyeTaskConfig, ValidateNamesTheField) {
  HandEyeTaskConfig c;
  c.joint_offset_sigma_rad = -1.0;
  try {
    c.Validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint_offset_sigma_rad"), std::string::npos);
  }
  c = HandEyeTaskConfig{};
  c.viewpoints.num_views = 1;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace scenarios
