#include "perception/hand_eye_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include "synthetic_camera_images.h"

namespace perception {
namespace {

using testing::RotationAngle;

const CameraIntrinsics kCamera{640, 480, 600.0, 600.0, 319.5, 239.5};

Eigen::Isometry3d Pose(const Eigen::Vector3d& t, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = t;
  return X;
}
Eigen::Matrix3d Rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// A board lying face up on a table in front of the robot (pattern z, into the board, points down), and a wrist
// camera mounted off the flange axis, turned 90 deg about it and tilted.
const Eigen::Isometry3d kTrueBasePattern =
    Pose({0.80, 0.10, 0.30}, Rot(0.3, Eigen::Vector3d::UnitZ()) * Rot(M_PI, Eigen::Vector3d::UnitX()) *
                                 Rot(0.05, Eigen::Vector3d(1, 1, 0)));
const Eigen::Isometry3d kTrueFlangeCamera =
    Pose({0.03, -0.07, 0.05}, Rot(M_PI / 2, Eigen::Vector3d::UnitZ()) * Rot(0.1, Eigen::Vector3d::UnitX()));

// The guesses a user would give: 3 cm and 5 deg off.
Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& X, const Eigen::Vector3d& dir_t, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d Y = X;
  Y.translation() += 0.03 * dir_t.normalized();
  Y.linear() = X.linear() * Rot(5.0 * M_PI / 180.0, axis);
  return Y;
}
const Eigen::Isometry3d kGuessFlangeCamera = Perturbed(kTrueFlangeCamera, {1, -1, 0.5}, {0.3, 1, -0.2});
const Eigen::Isometry3d kGuessBasePattern = Perturbed(kTrueBasePattern, {-0.5, 1, 1}, {1, 0.2, 0.4});

HandEyeConfig Config() {
  HandEyeConfig c;
  c.board = {9, 6, 0.025};
  return c;
}

// Views at the flange poses generated from the guesses, projected through the TRUE chain with pixel noise.
std::vector<HandEyeView> SyntheticViews(double noise_px, uint64_t seed, int num_views = 15) {
  HandEyeViewpointConfig vc;
  vc.num_views = num_views;
  vc.seed = seed;
  const ChessboardConfig board = Config().board;
  std::mt19937 rng(seed + 100);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<HandEyeView> views;
  for (const Eigen::Isometry3d& X_bf : GenerateHandEyeViewpoints(kGuessBasePattern, kGuessFlangeCamera, board, vc)) {
    const Eigen::Isometry3d X_cp = (X_bf * kTrueFlangeCamera).inverse() * kTrueBasePattern;
    HandEyeView v{X_bf, {}};
    for (int k = 0; k < board.num_corners(); ++k) {
      const Eigen::Vector3d p = X_cp * board.Corner(k);
      EXPECT_GT(p.z(), 0.1);
      const Eigen::Vector2d px = kCamera.Project(p) + Eigen::Vector2d(noise(rng), noise(rng));
      EXPECT_TRUE(px.x() > 0 && px.y() > 0 && px.x() < kCamera.width && px.y() < kCamera.height) << px.transpose();
      v.corners_px.push_back(px);
    }
    views.push_back(v);
  }
  return views;
}

double TranslationErrorMm(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return 1000.0 * (a.translation() - b.translation()).norm();
}
double RotationErrorMrad(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return 1000.0 * RotationAngle(a.linear().transpose() * b.linear());
}

void ExpectRecovered(const HandEyeCalibrationResult& r, double max_mm, double max_mrad) {
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message;
  EXPECT_LT(TranslationErrorMm(r.X_flange_camera, kTrueFlangeCamera), max_mm);
  EXPECT_LT(RotationErrorMrad(r.X_flange_camera, kTrueFlangeCamera), max_mrad);
  EXPECT_LT(TranslationErrorMm(r.X_base_pattern, kTrueBasePattern), max_mm);
  EXPECT_LT(RotationErrorMrad(r.X_base_pattern, kTrueBasePattern), max_mrad);
  std::printf("flange_camera error %.3f mm %.3f mrad, base_pattern error %.3f mm %.3f mrad, rms %.3f px, "
              "consistency %.3f mm %.3f mrad, %d views, %d iterations\n",
              TranslationErrorMm(r.X_flange_camera, kTrueFlangeCamera),
              RotationErrorMrad(r.X_flange_camera, kTrueFlangeCamera),
              TranslationErrorMm(r.X_base_pattern, kTrueBasePattern),
              RotationErrorMrad(r.X_base_pattern, kTrueBasePattern), r.rms_reprojection_px,
              1000 * r.mean_pattern_translation_error_m, 1000 * r.mean_pattern_rotation_error_rad, r.num_views_used,
              r.iterations);
}

TEST(HandEyeViewpoints, CamerasLookAtThePatternCentreFromItsPrintedSide) {
  HandEyeViewpointConfig vc;
  vc.num_views = 12;
  const ChessboardConfig board = Config().board;
  const auto poses = GenerateHandEyeViewpoints(kGuessBasePattern, kGuessFlangeCamera, board, vc);
  ASSERT_EQ(poses.size(), 12u);
  double max_tilt = 0.0;
  for (const Eigen::Isometry3d& X_bf : poses) {
    // Through the guessed chain (Eq. 3 inverted), the camera in the guessed pattern frame.
    const Eigen::Isometry3d X_pc = kGuessBasePattern.inverse() * X_bf * kGuessFlangeCamera;
    const Eigen::Vector3d to_centre = board.Centre() - X_pc.translation();
    EXPECT_NEAR(to_centre.norm(), vc.distance_m, std::sqrt(3.0) * vc.jitter_m + 1e-9);
    EXPECT_LT(X_pc.translation().z(), 0.0);  // printed side
    const double off_axis = std::acos(std::min(1.0, X_pc.linear().col(2).dot(to_centre.normalized())));
    EXPECT_LT(off_axis, vc.jitter_rad + std::atan(std::sqrt(3.0) * vc.jitter_m / (vc.distance_m - 0.02)) + 1e-9);
    max_tilt = std::max(max_tilt, std::acos(-X_pc.linear().col(2).z()));
  }
  EXPECT_GT(max_tilt, 0.8 * vc.max_tilt_rad);  // the cap is used, not just its pole
  // Deterministic for a seed, different for another.
  EXPECT_TRUE(poses[5].isApprox(GenerateHandEyeViewpoints(kGuessBasePattern, kGuessFlangeCamera, board, vc)[5]));
  vc.seed = 1;
  EXPECT_FALSE(poses[5].isApprox(GenerateHandEyeViewpoints(kGuessBasePattern, kGuessFlangeCamera, board, vc)[5]));
  vc.num_views = 2;
  EXPECT_THROW(GenerateHandEyeViewpoints(kGuessBasePattern, kGuessFlangeCamera, board, vc), std::invalid_argument);
}

TEST(HandEyeViewpoints, ApproximatePatternPoseIsEquationTwo) {
  const Eigen::Isometry3d X_bf = Pose({0.4, -0.2, 0.9}, Rot(2.0, {1, 2, 3}));
  const Eigen::Isometry3d X_cp = (X_bf * kTrueFlangeCamera).inverse() * kTrueBasePattern;
  EXPECT_TRUE(ApproximatePatternPose(X_bf, kTrueFlangeCamera, X_cp).isApprox(kTrueBasePattern, 1e-12));
}

TEST(HandEyeCalibration, RecoversMountAndPatternFromRoughGuess) {
  HandEyeConfig c = Config();
  c.initialisation = HandEyeInitialisation::kFromGuess;
  const HandEyeCalibrationResult r = CalibrateHandEye(SyntheticViews(0.2, 0), kCamera, c, kGuessFlangeCamera,
                                                      kGuessBasePattern);
  ExpectRecovered(r, 1.0, 2.0);
  EXPECT_EQ(r.num_views_used, 15);
  EXPECT_NEAR(r.rms_reprojection_px, 0.2 * std::sqrt(2.0), 0.05);  // the noise (0.2 px per axis), nothing more
  EXPECT_FALSE(r.message.empty());                 // Ceres' brief report
}

TEST(HandEyeCalibration, ClosedFormInitialisationNeedsNoGuess) {
  const HandEyeCalibrationResult r = CalibrateHandEye(SyntheticViews(0.2, 3), kCamera, Config());
  ExpectRecovered(r, 1.0, 2.0);
}

TEST(HandEyeCalibration, RobustLossAndOutlierView) {
  std::vector<HandEyeView> views = SyntheticViews(0.2, 4);
  for (int k = 0; k < 6; ++k) views[7].corners_px[k] += Eigen::Vector2d(15.0, -10.0);  // mis-detected corners
  HandEyeConfig c = Config();
  c.huber_px = 1.0;
  ExpectRecovered(CalibrateHandEye(views, kCamera, c), 1.0, 2.0);
}

TEST(HandEyeCalibration, PoseChainCostOfEquationFive) {
  HandEyeConfig c = Config();
  c.cost = HandEyeCost::kPoseChain;
  c.initialisation = HandEyeInitialisation::kFromGuess;
  ExpectRecovered(CalibrateHandEye(SyntheticViews(0.2, 5), kCamera, c, kGuessFlangeCamera, kGuessBasePattern), 1.5,
                  3.0);
}

TEST(HandEyeCalibration, ConsistencyFigureGrowsWithKinematicErrors) {
  const HandEyeCalibrationResult clean = CalibrateHandEye(SyntheticViews(0.2, 6), kCamera, Config());
  ASSERT_TRUE(clean.ok()) << clean.message;
  EXPECT_GT(clean.mean_pattern_translation_error_m, 0.0);
  EXPECT_LT(clean.mean_pattern_translation_error_m, 0.001);
  EXPECT_LT(clean.mean_pattern_rotation_error_rad, 0.003);
  // A robot whose forward kinematics is off by ~2 mm and ~3 mrad per pose, as a real arm's is.
  std::vector<HandEyeView> views = SyntheticViews(0.2, 6);
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  for (HandEyeView& v : views) {
    v.X_base_flange.translation() += 0.002 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    v.X_base_flange.linear() = v.X_base_flange.linear() * Rot(0.003 * std::abs(n(rng)), {n(rng), n(rng), n(rng)});
  }
  const HandEyeCalibrationResult noisy = CalibrateHandEye(views, kCamera, Config());
  ASSERT_TRUE(noisy.ok()) << noisy.message;
  EXPECT_GT(noisy.mean_pattern_translation_error_m, 3.0 * clean.mean_pattern_translation_error_m);
  EXPECT_GT(noisy.mean_pattern_rotation_error_rad, 1.5 * clean.mean_pattern_rotation_error_rad);
  std::printf("consistency clean %.3f mm %.3f mrad; with FK errors %.3f mm %.3f mrad (paper: 1.67 mm, 3.87 mrad)\n",
              1000 * clean.mean_pattern_translation_error_m, 1000 * clean.mean_pattern_rotation_error_rad,
              1000 * noisy.mean_pattern_translation_error_m, 1000 * noisy.mean_pattern_rotation_error_rad);
}

TEST(HandEyeCalibration, ReportsTooFewViewsAndRejectsBadInput) {
  std::vector<HandEyeView> views = SyntheticViews(0.2, 7, 4);
  views[0].corners_px.clear();
  views[1].corners_px.clear();  // pattern not found in two of four
  const HandEyeCalibrationResult r = CalibrateHandEye(views, kCamera, Config());
  EXPECT_EQ(r.status, HandEyeStatus::kTooFewViews);
  EXPECT_EQ(r.num_views_used, 2);
  EXPECT_NE(r.message.find("got 2"), std::string::npos) << r.message;
  views = SyntheticViews(0.2, 7, 4);
  views[2].corners_px.pop_back();
  EXPECT_THROW(CalibrateHandEye(views, kCamera, Config()), std::invalid_argument);
  HandEyeConfig c = Config();
  c.board.square_m = -1.0;
  try {
    CalibrateHandEye(SyntheticViews(0.2, 7, 4), kCamera, c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("square_m"), std::string::npos) << e.what();
  }
}

// ---- corner detection on rendered images ----

cv::Mat BoardImage(const Eigen::Isometry3d& X_camera_pattern, const ChessboardConfig& board) {
  cv::Matx33d texture_to_pattern;
  const cv::Mat tex =
      testing::ChessboardTexture(board.inner_corners_x, board.inner_corners_y, 40, 40, board.square_m, &texture_to_pattern);
  return testing::RenderPlane(tex, texture_to_pattern, kCamera, X_camera_pattern);
}

Eigen::Isometry3d CameraLookingAtBoard(const ChessboardConfig& board, double tilt, double azimuth, double roll) {
  const Eigen::Vector3d c = board.Centre();
  const Eigen::Vector3d eye = c + 0.45 * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                                         std::sin(tilt) * std::sin(azimuth), -std::cos(tilt));
  Eigen::Isometry3d X_pc = testing::LookAt(eye, c, Eigen::Vector3d::UnitX());
  X_pc.rotate(Rot(roll, Eigen::Vector3d::UnitZ()));
  return X_pc.inverse();
}

TEST(ChessboardDetection, FindsSubpixelCornersInThePatternOrder) {
  const ChessboardConfig board = Config().board;
  // Upright, tilted, and turned by 180 deg in the image (where OpenCV's own order may start at either end).
  for (const double roll : {0.0, 0.4, M_PI, -2.5}) {
    const Eigen::Isometry3d X_cp = CameraLookingAtBoard(board, 0.4, 1.0, roll);
    const ChessboardDetection d = DetectChessboard(BoardImage(X_cp, board), board);
    ASSERT_TRUE(d.found) << "roll " << roll;
    ASSERT_EQ(static_cast<int>(d.corners_px.size()), board.num_corners());
    EXPECT_TRUE(d.order_from_colour);
    double max_err = 0.0;
    for (int k = 0; k < board.num_corners(); ++k) {
      max_err = std::max(max_err, (d.corners_px[k] - kCamera.Project(X_cp * board.Corner(k))).norm());
    }
    EXPECT_LT(max_err, 0.15) << "roll " << roll;
    std::printf("roll %.2f: max corner error %.3f px\n", roll, max_err);
  }
}

TEST(ChessboardDetection, NotFoundOnBlankOrCutImage) {
  const ChessboardConfig board = Config().board;
  EXPECT_FALSE(DetectChessboard(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)), board).found);
  // Half the board outside the image.
  const Eigen::Isometry3d X_cp = Pose({0.12, -0.06, 0.45}, Eigen::Matrix3d::Identity());
  EXPECT_FALSE(DetectChessboard(BoardImage(X_cp, board), board).found);
  EXPECT_THROW(DetectChessboard(cv::Mat(480, 640, CV_16UC1), board), std::invalid_argument);
}

TEST(HandEyeCalibration, CalibratesFromRenderedChessboardImages) {
  // The whole chain on pixels: render the board at each generated flange pose, detect, calibrate.
  const HandEyeConfig c = Config();
  HandEyeViewpointConfig vc;
  vc.num_views = 12;
  std::vector<HandEyeView> views;
  for (const Eigen::Isometry3d& X_bf : GenerateHandEyeViewpoints(kGuessBasePattern, kGuessFlangeCamera, c.board, vc)) {
    const Eigen::Isometry3d X_cp = (X_bf * kTrueFlangeCamera).inverse() * kTrueBasePattern;
    const ChessboardDetection d = DetectChessboard(BoardImage(X_cp, c.board), c.board);
    views.push_back({X_bf, d.corners_px});
  }
  const HandEyeCalibrationResult r = CalibrateHandEye(views, kCamera, c);
  EXPECT_GE(r.num_views_used, 10);
  ExpectRecovered(r, 1.0, 2.0);
  EXPECT_LT(r.rms_reprojection_px, 0.1);
}

}  // namespace
}  // namespace perception
