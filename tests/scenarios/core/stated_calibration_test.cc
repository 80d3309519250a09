// The calibration a scenario states (scenarios/core/stated_calibration.h): zero error states the nominal values
// bit for bit; a focal error scales fx and fy by one factor within the bound; a pose error has exactly the stated
// length and angle; draws are fixed per seed, differ across seeds, and one knob does not move another's draw; the
// YAML reader's units and errors. And the lockstep schedule (scenarios/core/lockstep.h).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>

#include "scenarios/core/lockstep.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/stated_calibration.h"
#include "scenarios/core/yaml_fields.h"

namespace scenarios {
namespace {

perception::CameraIntrinsics Nominal() {
  perception::CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 615.6;
  k.fy = 615.9;
  k.cx = 319.7;
  k.cy = 241.3;
  return k;
}

// A camera on a mast, turned and tilted: not the identity in any part.
Eigen::Isometry3d NominalPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-1.4, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.58, -0.013, 1.1);
  return X;
}

CalibrationErrorConfig Config(double scale, double translation_m, double rotation_rad) {
  CalibrationErrorConfig c;
  c.intrinsics_scale = scale;
  c.translation_m = translation_m;
  c.rotation_rad = rotation_rad;
  return c;
}

// Angle of the rotation taking a to b.
double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

void ExpectSameIntrinsics(const perception::CameraIntrinsics& a, const perception::CameraIntrinsics& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.fx, b.fx);
  EXPECT_EQ(a.fy, b.fy);
  EXPECT_EQ(a.cx, b.cx);
  EXPECT_EQ(a.cy, b.cy);
}

TEST(StatedCalibration, ZeroErrorStatesTheNominalValuesBitForBit) {
  for (uint64_t seed : {0ull, 1ull, 77ull, 123456789ull}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CalibrationError e = DrawCalibrationError(CalibrationErrorConfig{}, seed);
    EXPECT_EQ(e.focal_scale, 1.0);
    EXPECT_FALSE(e.moves_pose);
    ExpectSameIntrinsics(StatedIntrinsics(Nominal(), e), Nominal());
    const Eigen::Isometry3d stated = StatedPose(NominalPose(), e);
    EXPECT_TRUE(stated.matrix() == NominalPose().matrix()) << stated.matrix();
  }
  // An intrinsics-only error leaves the pose exactly as it is.
  const CalibrationError focal_only = DrawCalibrationError(Config(0.02, 0.0, 0.0), 5);
  EXPECT_FALSE(focal_only.moves_pose);
  EXPECT_TRUE(StatedPose(NominalPose(), focal_only).matrix() == NominalPose().matrix());
}

TEST(StatedCalibration, IntrinsicsScaleScalesBothFocalLengthsByOneFactorWithinTheBound) {
  const double bound = 0.02;
  double lowest = 1.0, highest = 1.0;
  for (uint64_t seed = 0; seed < 64; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CalibrationError e = DrawCalibrationError(Config(bound, 0.0, 0.0), seed);
    const perception::CameraIntrinsics k = StatedIntrinsics(Nominal(), e);
    const double sx = k.fx / Nominal().fx, sy = k.fy / Nominal().fy;
    EXPECT_NEAR(sx, e.focal_scale, 1e-15);
    EXPECT_NEAR(sy, e.focal_scale, 1e-15);
    EXPECT_LE(std::abs(e.focal_scale - 1.0), bound);
    EXPECT_NE(e.focal_scale, 1.0);
    EXPECT_EQ(k.cx, Nominal().cx);
    EXPECT_EQ(k.cy, Nominal().cy);
    EXPECT_EQ(k.width, Nominal().width);
    EXPECT_EQ(k.height, Nominal().height);
    lowest = std::min(lowest, e.focal_scale);
    highest = std::max(highest, e.focal_scale);
  }
  // Uniform over [1 - bound, 1 + bound]: 64 draws reach well into both halves.
  EXPECT_LT(lowest, 1.0 - 0.5 * bound);
  EXPECT_GT(highest, 1.0 + 0.5 * bound);
}

TEST(StatedCalibration, TranslationAndRotationErrorsHaveExactlyTheStatedSize) {
  const double t = 0.005, angle = 0.5 * M_PI / 180.0;
  for (uint64_t seed = 0; seed < 32; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CalibrationError e = DrawCalibrationError(Config(0.0, t, angle), seed);
    EXPECT_TRUE(e.moves_pose);
    EXPECT_EQ(e.focal_scale, 1.0);
    EXPECT_NEAR(e.X_true_stated.translation().norm(), t, 1e-15);
    EXPECT_NEAR(Eigen::AngleAxisd(e.X_true_stated.linear()).angle(), angle, 1e-12);
    // The stated pose is the nominal one moved by exactly that much.
    const Eigen::Isometry3d stated = StatedPose(NominalPose(), e);
    EXPECT_NEAR((stated.translation() - NominalPose().translation()).norm(), t, 1e-14);
    EXPECT_NEAR(AngleBetween(NominalPose().linear(), stated.linear()), angle, 1e-9);
    // Offset in the camera's own frame: X_parent_stated = X_parent_nominal * X_true_stated.
    EXPECT_NEAR((stated.matrix() - (NominalPose() * e.X_true_stated).matrix()).norm(), 0.0, 1e-15);
  }
  // Each alone: a translation-only error does not turn the camera, a rotation-only one does not move it.
  const Eigen::Isometry3d moved = StatedPose(NominalPose(), DrawCalibrationError(Config(0.0, t, 0.0), 3));
  EXPECT_TRUE(moved.linear() == NominalPose().linear());
  EXPECT_NEAR((moved.translation() - NominalPose().translation()).norm(), t, 1e-14);
  const Eigen::Isometry3d turned = StatedPose(NominalPose(), DrawCalibrationError(Config(0.0, 0.0, angle), 3));
  EXPECT_TRUE(turned.translation() == NominalPose().translation());
  EXPECT_NEAR(AngleBetween(NominalPose().linear(), turned.linear()), angle, 1e-9);
}

TEST(StatedCalibration, DrawsAreFixedPerSeedAndDifferAcrossSeeds) {
  const CalibrationErrorConfig c = Config(0.01, 0.005, 0.01);
  const CalibrationError a = DrawCalibrationError(c, 42), again = DrawCalibrationError(c, 42);
  EXPECT_EQ(a.focal_scale, again.focal_scale);
  EXPECT_TRUE(a.X_true_stated.matrix() == again.X_true_stated.matrix());
  std::set<double> scales, directions_x, axes_x;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const CalibrationError e = DrawCalibrationError(c, seed);
    scales.insert(e.focal_scale);
    directions_x.insert(e.X_true_stated.translation().x());
    axes_x.insert(Eigen::AngleAxisd(e.X_true_stated.linear()).axis().x());
  }
  EXPECT_EQ(scales.size(), 10u);
  EXPECT_EQ(directions_x.size(), 10u);
  EXPECT_EQ(axes_x.size(), 10u);
}

TEST(StatedCalibration, TurningOneKnobLeavesTheOthersDrawsUnchanged) {
  const double s = 0.01, t = 0.005, r = 0.01;
  const uint64_t seed = 9;
  const CalibrationError all = DrawCalibrationError(Config(s, t, r), seed);
  // Without the rotation: the same focal scale and exactly the same translation.
  const CalibrationError no_rotation = DrawCalibrationError(Config(s, t, 0.0), seed);
  EXPECT_EQ(no_rotation.focal_scale, all.focal_scale);
  EXPECT_TRUE(no_rotation.X_true_stated.translation() == all.X_true_stated.translation());
  // Without the focal error: the same translation and rotation.
  const CalibrationError no_focal = DrawCalibrationError(Config(0.0, t, r), seed);
  EXPECT_TRUE(no_focal.X_true_stated.matrix() == all.X_true_stated.matrix());
  // Without the translation: the same focal scale and rotation.
  const CalibrationError no_translation = DrawCalibrationError(Config(s, 0.0, r), seed);
  EXPECT_EQ(no_translation.focal_scale, all.focal_scale);
  EXPECT_TRUE(no_translation.X_true_stated.linear() == all.X_true_stated.linear());
  // A larger translation points the same way.
  const CalibrationError longer = DrawCalibrationError(Config(s, 4.0 * t, r), seed);
  EXPECT_NEAR((longer.X_true_stated.translation() - 4.0 * all.X_true_stated.translation()).norm(), 0.0, 1e-15);
}

// Reads `text` (a top-level mapping with an optional `calibration`) as a scenario file "scenario.yaml" would.
CalibrationErrorConfig Read(const std::string& text, bool extrinsics = true) {
  const YAML::Node root = YAML::Load(text);
  yaml_detail::Fields f("scenario.yaml", "", root, {"calibration", "other"});
  return ReadCalibrationError(f, "calibration", extrinsics);
}

// The field a bad `calibration` mapping is reported under; empty if it was accepted.
std::string RejectedField(const std::string& text, bool extrinsics = true) {
  try {
    Read(text, extrinsics);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "scenario.yaml");
    EXPECT_NE(std::string(e.what()).find(e.field()), std::string::npos) << e.what();
    return e.field();
  }
  return "";
}

TEST(ReadCalibrationError, ReadsMillimetresAndDegreesIntoSiUnits) {
  const CalibrationErrorConfig c =
      Read("calibration: {intrinsics_scale_error: 0.01, translation_error_mm: 5, rotation_error_deg: 0.5}");
  EXPECT_DOUBLE_EQ(c.intrinsics_scale, 0.01);
  EXPECT_DOUBLE_EQ(c.translation_m, 0.005);
  EXPECT_DOUBLE_EQ(c.rotation_rad, 0.5 * M_PI / 180.0);
  // Absent, or with only some keys: the others are zero.
  EXPECT_TRUE(Read("other: 1").zero());
  const CalibrationErrorConfig t = Read("calibration: {translation_error_mm: 12}");
  EXPECT_DOUBLE_EQ(t.translation_m, 0.012);
  EXPECT_EQ(t.intrinsics_scale, 0.0);
  EXPECT_EQ(t.rotation_rad, 0.0);
  // Just under the focal bound is fine; intrinsics alone are fine without extrinsics.
  EXPECT_DOUBLE_EQ(Read("calibration: {intrinsics_scale_error: 0.49}").intrinsics_scale, 0.49);
  EXPECT_DOUBLE_EQ(Read("calibration: {intrinsics_scale_error: 0.02}", false).intrinsics_scale, 0.02);
}

TEST(ReadCalibrationError, RejectsBadValuesNamingTheField) {
  EXPECT_EQ(RejectedField("calibration: {translation_error_m: 5}"), "calibration.translation_error_m");
  EXPECT_EQ(RejectedField("calibration: {translation_error_mm: -1}"), "calibration.translation_error_mm");
  EXPECT_EQ(RejectedField("calibration: {rotation_error_deg: -0.1}"), "calibration.rotation_error_deg");
  EXPECT_EQ(RejectedField("calibration: {intrinsics_scale_error: -0.01}"), "calibration.intrinsics_scale_error");
  EXPECT_EQ(RejectedField("calibration: {intrinsics_scale_error: 0.5}"), "calibration.intrinsics_scale_error");
  EXPECT_EQ(RejectedField("calibration: {intrinsics_scale_error: 0.8}"), "calibration.intrinsics_scale_error");
  EXPECT_EQ(RejectedField("calibration: {translation_error_mm: five}"), "calibration.translation_error_mm");
  EXPECT_EQ(RejectedField("calibration: 0.01"), "calibration");
}

TEST(ReadCalibrationError, WithoutExtrinsicsRejectsTheExtrinsicKeys) {
  EXPECT_EQ(RejectedField("calibration: {translation_error_mm: 5}", false), "calibration.translation_error_mm");
  EXPECT_EQ(RejectedField("calibration: {rotation_error_deg: 0.5}", false), "calibration.rotation_error_deg");
  EXPECT_EQ(RejectedField("calibration: {intrinsics_scale_error: 0.01, rotation_error_deg: 0}", false),
            "calibration.rotation_error_deg");
  // The same keys are fine where extrinsics are stated.
  EXPECT_EQ(RejectedField("calibration: {translation_error_mm: 5, rotation_error_deg: 0.5}", true), "");
}

TEST(LockstepSchedule, TotalStepsIsTheRoundedDurationOverTheTimestep) {
  EXPECT_EQ(LockstepSchedule(0.002, 10.0).total_steps(), 5000);
  EXPECT_EQ(LockstepSchedule(0.002, 0.0031).total_steps(), 2);  // 1.55 rounds up
  EXPECT_EQ(LockstepSchedule(0.002, 0.0029).total_steps(), 1);  // 1.45 rounds down
  EXPECT_EQ(LockstepSchedule(0.002, 0.0).total_steps(), 0);
  EXPECT_DOUBLE_EQ(LockstepSchedule(0.002, 1.0).timestep_s(), 0.002);
}

TEST(LockstepSchedule, StepsPerRoundsAndIsAtLeastOne) {
  const LockstepSchedule schedule(0.002, 10.0);
  EXPECT_EQ(schedule.StepsPer(15.0), 33);    // 33.3
  EXPECT_EQ(schedule.StepsPer(30.0), 17);    // 16.7 rounds up, not down to 16
  EXPECT_EQ(schedule.StepsPer(20.0), 25);    // exact
  EXPECT_EQ(schedule.StepsPer(500.0), 1);    // one physics step per tick
  EXPECT_EQ(schedule.StepsPer(2000.0), 1);   // 0.25: faster than physics still ticks every step
  EXPECT_EQ(schedule.StepsPer(1.0e6), 1);
}

}  // namespace
}  // namespace scenarios
