// Specular depth model (sim/specular_depth_model.h): on synthetic planes of known incidence, the saturated hole near
// normal incidence, weak-return dropouts rising with incidence and reflectance, the noise and multipath bias of the
// kept pixels, non-reflective pixels bit-identical, determinism; the per-geom table read from MuJoCo materials; and a
// rendered polished box beside a matte one under a camera 0.45 m above (depth before/after written as a PNG).
#include "sim/specular_depth_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "model_test_support.h"
#include "sim_test_support.h"
#include "sim/depth_sensor_model.h"
#include "sim/offscreen_renderer.h"
#include "sim/world.h"

namespace sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kRows = 480, kCols = 640;
constexpr int kMatte = 0, kSteel = 1;  // geom ids of the synthetic images

perception::CameraIntrinsics Wrist() {  // the wrist ToF: f = 452 px
  perception::CameraIntrinsics k;
  k.width = kCols;
  k.height = kRows;
  k.fx = k.fy = 452.0;
  k.cx = (kCols - 1) / 2.0;
  k.cy = (kRows - 1) / 2.0;
  return k;
}

// Geom 0 matte, geom 1 like part_4_steel.
SpecularSurfaceTable Table(double reflectance = 0.6, double specular = 1.0, double shininess = 1.0) {
  SpecularSurfaceTable t;
  t.per_geom.resize(2);
  t.per_geom[kSteel] = {reflectance, specular, shininess};
  return t;
}

struct Synthetic {
  cv::Mat depth, seg;
};

// A plane through (0, 0, z0) on the optical axis, its normal tilted by `tilt` from the axis about the camera x axis
// (so the incidence on the axis is `tilt`); a centred square patch of `patch_px` is geom kSteel, the rest kMatte.
Synthetic TiltedPlane(double tilt, int patch_px, double z0 = 0.45) {
  const perception::CameraIntrinsics k = Wrist();
  const double ny = std::sin(tilt), nz = -std::cos(tilt);  // facing the camera
  Synthetic s{cv::Mat(kRows, kCols, CV_32FC1), cv::Mat(kRows, kCols, CV_32SC1, cv::Scalar(kMatte))};
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      const double dy = (r - k.cy) / k.fy;
      s.depth.at<float>(r, c) = static_cast<float>(nz * z0 / (ny * dy + nz));  // n . (t d - p0) = 0, d_z = 1
    }
  }
  s.seg(cv::Rect((kCols - patch_px) / 2, (kRows - patch_px) / 2, patch_px, patch_px)).setTo(kSteel);
  return s;
}

// The ordinary ToF noise with the near limit of an Azure Kinect (0.25 m in its wide mode) rather than the Kinect v2's
// 0.5 m default, so that a part 0.45 m away has depth.
DepthNoiseConfig WristTof() {
  DepthNoiseConfig c;
  c.tof.min_range_m = 0.25;
  return c;
}

bool BitIdentical(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  for (int r = 0; r < a.rows; ++r) {
    for (int c = 0; c < a.cols; ++c) {
      if (mask.at<uchar>(r, c) && std::memcmp(&a.at<float>(r, c), &b.at<float>(r, c), sizeof(float)) != 0) return false;
    }
  }
  return true;
}

TEST(SpecularDepth, NormalIncidenceSaturatesTheMirrorAndLeavesMattePixelsBitIdentical) {
  const Synthetic s = TiltedPlane(0.0, 60);
  cv::Mat noisy = ApplyDepthNoise(s.depth, WristTof(), 452.0, 5);  // the input may already carry noise
  SpecularDepthStats st;
  const cv::Mat out = ApplySpecularDepth(noisy, s.depth, s.seg, Table(), Wrist(), SpecularDepthConfig{}, 9, &st);
  ASSERT_EQ(out.type(), CV_32FC1);
  ASSERT_EQ(out.size(), noisy.size());
  // A 60 px patch at 0.45 m spans +-3.8 deg (+-5.4 at its corners): all inside part_4's 6.6 deg saturation cone.
  EXPECT_GT(st.reflective_pixels, 0.99 * 60 * 60);  // all but the base model's random dropouts
  EXPECT_GT(st.dropped_share, 0.95);
  EXPECT_GT(st.saturated_pixels, 0.95 * st.reflective_pixels);
  EXPECT_TRUE(BitIdentical(out, noisy, s.seg == kMatte));
  EXPECT_EQ(cv::countNonZero(out(cv::Rect(300, 220, 40, 40))), 0);
}

TEST(SpecularDepth, TheHoleFollowsTheLobeAndAWeakMirrorHasNone) {
  const Synthetic s = TiltedPlane(0.0, 160);  // +-10 deg across
  SpecularDepthStats polished, brushed, weak;
  ApplySpecularDepth(s.depth, s.depth, s.seg, Table(0.6, 1.0, 1.0), Wrist(), SpecularDepthConfig{}, 1, &polished);
  ApplySpecularDepth(s.depth, s.depth, s.seg, Table(0.6, 1.0, 0.3), Wrist(), SpecularDepthConfig{}, 1, &brushed);
  ApplySpecularDepth(s.depth, s.depth, s.seg, Table(0.05, 0.6, 0.6), Wrist(), SpecularDepthConfig{}, 1, &weak);
  // Polished (n = 128): theta < 6.6 deg, a disc of r = 452 tan(6.6 deg) = 52 px inside the 160 px square.
  EXPECT_NEAR(static_cast<double>(polished.saturated_pixels) / polished.reflective_pixels,
              M_PI * 52.3 * 52.3 / (160.0 * 160), 0.02);
  // Brushed (n = 38): a lower but wider lobe, still far above the level over a wider cone: theta < 9.7 deg, r = 77 px.
  EXPECT_NEAR(static_cast<double>(brushed.saturated_pixels) / brushed.reflective_pixels,
              M_PI * 77.3 * 77.3 / (160.0 * 160), 0.02);
  EXPECT_EQ(weak.saturated_pixels, 0);  // its lobe's peak, 0.018, stays under the saturation level
}

TEST(SpecularDepth, WeakReturnDropoutsRiseWithIncidenceAndReflectance) {
  const SpecularDepthConfig c;
  double previous = -1.0;
  for (double tilt_deg : {20.0, 45.0, 60.0, 70.0}) {
    const Synthetic s = TiltedPlane(tilt_deg * kDeg, 60);
    SpecularDepthStats st;
    ApplySpecularDepth(s.depth, s.depth, s.seg, Table(), Wrist(), c, 3, &st);
    EXPECT_EQ(st.saturated_pixels, 0) << tilt_deg;  // the mirror direction misses the lens by 2 theta
    // The documented dropout share at the patch's centre (the incidence varies by +-3.8 deg over the patch).
    const double a = (1.0 - 0.6) * std::cos(tilt_deg * kDeg);
    const double expected = 1.0 / (1.0 + std::pow(a / c.weak_return_a50, c.weak_return_steepness));
    EXPECT_NEAR(st.dropped_share, expected, 0.02 + 0.15 * expected) << tilt_deg;
    EXPECT_GT(st.dropped_share, previous) << tilt_deg;
    previous = st.dropped_share;
  }
  const Synthetic s = TiltedPlane(60.0 * kDeg, 60);
  SpecularDepthStats low, high;
  ApplySpecularDepth(s.depth, s.depth, s.seg, Table(0.2), Wrist(), c, 3, &low);
  ApplySpecularDepth(s.depth, s.depth, s.seg, Table(0.8), Wrist(), c, 3, &high);
  EXPECT_LT(low.dropped_share, 0.05);
  EXPECT_GT(high.dropped_share, 0.8);
}

TEST(SpecularDepth, KeptPixelsAreBiasedLongByTheConfiguredMultipath) {
  SpecularDepthConfig c;
  c.multipath_bias_m = 0.03;
  const Synthetic s = TiltedPlane(30.0 * kDeg, 240);
  double sum = 0.0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SpecularDepthStats st;
    const cv::Mat out = ApplySpecularDepth(s.depth, s.depth, s.seg, Table(), Wrist(), c, seed, &st);
    EXPECT_GT(st.kept_pixels, 0.9 * st.reflective_pixels);
    EXPECT_NEAR(st.mean_bias_m, 0.6 * 0.03, 0.004) << seed;  // reflectance * multipath_bias_m
    sum += st.mean_bias_m;
    double lo, hi;
    const cv::Mat err = out - s.depth;
    cv::minMaxLoc(err, &lo, &hi, nullptr, nullptr, out > 0.0f);
    EXPECT_GT(lo, -0.03);  // never far short (5 sigma of the 6 mm noise): the bias is positive
    EXPECT_LT(hi, 0.6 * 0.03 * 2 + 0.03);  // nor beyond the field's maximum
  }
  EXPECT_NEAR(sum / 5, 0.018, 0.002);
  c.multipath_bias_m = 0.0;
  SpecularDepthStats none;
  ApplySpecularDepth(s.depth, s.depth, s.seg, Table(), Wrist(), c, 1, &none);
  EXPECT_NEAR(none.mean_bias_m, 0.0, 0.0005);
}

TEST(SpecularDepth, WeakReturnsAreNoisierByTheDocumentedFactor) {
  SpecularDepthConfig c;
  c.multipath_bias_m = 0.0;
  c.weak_return_a50 = 0.0;  // keep every pixel, so that the spread is not cut by the dropouts
  for (double tilt_deg : {20.0, 60.0}) {
    const Synthetic s = TiltedPlane(tilt_deg * kDeg, 100);
    SpecularDepthStats st;
    ApplySpecularDepth(s.depth, s.depth, s.seg, Table(), Wrist(), c, 4, &st);
    const double a = 0.4 * std::cos(tilt_deg * kDeg);
    const double sigma_ref = c.sigma_base_m + c.sigma_per_m * 0.45;
    const double expected = sigma_ref * std::sqrt(1.0 / (a * a) - 1.0);  // exact input: only the added noise
    EXPECT_EQ(st.kept_pixels, st.reflective_pixels);
    EXPECT_NEAR(st.rms_error_m, expected, 0.12 * expected) << tilt_deg;
  }
}

TEST(SpecularDepth, ZeroReflectanceAndAbsentGeomsLeaveTheImageUntouched) {
  const Synthetic s = TiltedPlane(10.0 * kDeg, 100);
  cv::Mat in = s.depth.clone();
  in.at<float>(0, 0) = std::nanf("");
  const cv::Mat all = cv::Mat(kRows, kCols, CV_8UC1, cv::Scalar(255));
  SpecularDepthStats st;
  cv::Mat out = ApplySpecularDepth(in, s.depth, s.seg, Table(0.0), Wrist(), SpecularDepthConfig{}, 1, &st);
  EXPECT_TRUE(BitIdentical(out, in, all));
  EXPECT_EQ(st.reflective_pixels, 0);
  // Reflective geom 1 but no pixel of it in view.
  const cv::Mat matte_only(kRows, kCols, CV_32SC1, cv::Scalar(kMatte));
  out = ApplySpecularDepth(in, s.depth, matte_only, Table(), Wrist(), SpecularDepthConfig{}, 1, &st);
  EXPECT_TRUE(BitIdentical(out, in, all));
  EXPECT_EQ(st.reflective_pixels, 0);
  EXPECT_EQ(st.dropped_share, 0.0);
}

TEST(SpecularDepth, InvalidInputPixelsStayInvalid) {
  const Synthetic s = TiltedPlane(30.0 * kDeg, 100);
  cv::Mat in = s.depth.clone();
  in(cv::Rect(300, 220, 10, 10)).setTo(0.0f);
  in.at<float>(250, 330) = std::nanf("");
  SpecularDepthStats st;
  const cv::Mat out = ApplySpecularDepth(in, s.depth, s.seg, Table(), Wrist(), SpecularDepthConfig{}, 1, &st);
  EXPECT_EQ(cv::countNonZero(out(cv::Rect(300, 220, 10, 10))), 0);
  EXPECT_TRUE(std::isnan(out.at<float>(250, 330)));
  EXPECT_EQ(st.reflective_pixels, 100 * 100 - 100 - 1);
}

TEST(SpecularDepth, DeterministicForASeedAndDifferentAcrossSeeds) {
  const Synthetic s = TiltedPlane(50.0 * kDeg, 120);
  const SpecularDepthConfig c;
  const cv::Mat a = ApplySpecularDepth(s.depth, s.depth, s.seg, Table(), Wrist(), c, 42);
  const cv::Mat b = ApplySpecularDepth(s.depth, s.depth, s.seg, Table(), Wrist(), c, 42);
  const cv::Mat d = ApplySpecularDepth(s.depth, s.depth, s.seg, Table(), Wrist(), c, 43);
  const cv::Mat all = cv::Mat(kRows, kCols, CV_8UC1, cv::Scalar(255));
  EXPECT_TRUE(BitIdentical(a, b, all));
  EXPECT_GT(cv::countNonZero(a != d), 0.5 * 120 * 120);
  EXPECT_EQ(cv::countNonZero((a != d) & (s.seg == kMatte)), 0);
}

TEST(SpecularDepth, RejectsMismatchedInputsAndBadConfigs) {
  const Synthetic s = TiltedPlane(0.0, 60);
  const SpecularDepthConfig c;
  EXPECT_THROW(ApplySpecularDepth(s.depth, s.depth(cv::Rect(0, 0, 10, 10)), s.seg, Table(), Wrist(), c, 1),
               std::invalid_argument);
  cv::Mat seg = s.seg.clone();
  seg.at<int>(240, 320) = 7;  // beyond the table's 2 geoms
  EXPECT_THROW(ApplySpecularDepth(s.depth, s.depth, seg, Table(), Wrist(), c, 1), std::invalid_argument);
  SpecularDepthConfig bad;
  bad.max_sigma_factor = 0.5;
  try {
    ValidateSpecularDepthConfig(bad);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_sigma_factor"), std::string::npos) << e.what();
  }
  bad = SpecularDepthConfig{};
  bad.multipath_cell_px = 0;
  EXPECT_THROW(ApplySpecularDepth(s.depth, s.depth, s.seg, Table(), Wrist(), bad, 1), std::invalid_argument);
}

constexpr char kMaterials[] = R"(
<mujoco model="specular_materials">
  <asset>
    <material name="steel" specular="1" shininess="1" reflectance="0.6"/>
    <material name="paint" specular="0.3" shininess="0.5"/>
  </asset>
  <worldbody>
    <geom name="plain" type="box" size="0.1 0.1 0.1"/>
    <geom name="painted" type="box" size="0.1 0.1 0.1" pos="1 0 0" material="paint"/>
    <geom name="polished" type="box" size="0.1 0.1 0.1" pos="2 0 0" material="steel"/>
  </worldbody>
</mujoco>)";

TEST(SpecularSurfaces, ReadFromTheMaterialsWithOverridesByName) {
  const ModelPtr m = CompileMjcf(kMaterials, "specular_materials");
  const int plain = mj_name2id(m.get(), mjOBJ_GEOM, "plain");
  const int painted = mj_name2id(m.get(), mjOBJ_GEOM, "painted");
  const int polished = mj_name2id(m.get(), mjOBJ_GEOM, "polished");
  SpecularSurfaceTable t = SpecularSurfacesFromModel(m.get());
  ASSERT_EQ(static_cast<int>(t.per_geom.size()), m->ngeom);
  EXPECT_FALSE(t.IsReflective(plain));
  EXPECT_FALSE(t.IsReflective(painted));  // specular but no reflectance: matte for the depth camera
  EXPECT_EQ(t.per_geom[painted].specular, 0.0);
  ASSERT_TRUE(t.IsReflective(polished));
  EXPECT_NEAR(t.per_geom[polished].reflectance, 0.6, 1e-6);
  EXPECT_NEAR(t.per_geom[polished].specular, 1.0, 1e-6);
  EXPECT_NEAR(t.per_geom[polished].shininess, 1.0, 1e-6);
  EXPECT_EQ(t.CountReflective(), 1);

  t = SpecularSurfacesFromModel(m.get(), {{"paint", {0.3, 0.5, 0.4}}, {"steel", {0.0, 1.0, 1.0}}});
  EXPECT_TRUE(t.IsReflective(painted));
  EXPECT_NEAR(t.per_geom[painted].reflectance, 0.3, 1e-12);
  EXPECT_FALSE(t.IsReflective(polished));
  EXPECT_THROW(SpecularSurfacesFromModel(m.get(), {{"stee1", {0.5, 1, 1}}}), std::invalid_argument);
  EXPECT_THROW(SpecularSurfacesFromModel(m.get(), {{"steel", {1.5, 1, 1}}}), std::invalid_argument);
}

TEST(SpecularSurfaces, Part4IsTheOnlyMirrorAmongTheWorkshopParts) {
  for (int k = 1; k <= 6; ++k) {
    const std::string name = "part_" + std::to_string(k);
    const std::string xml = sim_test::ReadText(sim_test::SourcePath("models/parts/" + name + ".xml"));
    const ModelPtr m = CompileMjcf(xml, name);
    EXPECT_EQ(SpecularSurfacesFromModel(m.get()).CountReflective() > 0, k == 4) << name;
  }
}

// A table top at z = 0, a polished box (part_4's material) flat under the camera's axis, a polished box tilted 40 deg
// about x, and a matte box; the camera 0.45 m above the table looking straight down.
constexpr char kRenderedScene[] = R"(
<mujoco model="specular_render">
  <visual>
    <global offwidth="640" offheight="480"/>
    <map znear="0.01" zfar="10"/>
  </visual>
  <asset>
    <material name="part_4_steel" rgba="0.80 0.81 0.83 1" specular="1" shininess="1" reflectance="0.6"/>
    <material name="matte_pom" rgba="0.16 0.17 0.19 1" specular="0.3" shininess="0.4"/>
    <material name="table_wood" rgba="0.6 0.5 0.4 1" specular="0.1" shininess="0.1"/>
  </asset>
  <worldbody>
    <light directional="true" pos="0 0 2" dir="0 0 -1"/>
    <camera name="above" pos="0 0 0.45" xyaxes="1 0 0 0 1 0" fovy="65"/>
    <geom name="table" type="box" size="0.5 0.5 0.01" pos="0 0 -0.01" material="table_wood"/>
    <geom name="steel_flat" type="box" size="0.05 0.04 0.01" pos="0 0 0.01" material="part_4_steel"/>
    <geom name="steel_tilted" type="box" size="0.05 0.04 0.005" pos="0.13 0 0.04" euler="0 40 0"
          material="part_4_steel"/>
    <geom name="matte" type="box" size="0.05 0.04 0.01" pos="-0.13 0 0.01" material="matte_pom"/>
  </worldbody>
</mujoco>)";

// Depth in [lo, hi] m as a JET colour image, invalid black.
cv::Mat ColourDepth(const cv::Mat& depth, double lo, double hi) {
  cv::Mat scaled, colour;
  depth.convertTo(scaled, CV_8UC1, 255.0 / (hi - lo), -255.0 * lo / (hi - lo));
  cv::applyColorMap(scaled, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar(0, 0, 0), ~(depth > 0.0f));
  return colour;
}

TEST(SpecularDepthRendered, PolishedBoxLosesAndBiasesItsDepthWhileTheMatteBoxKeepsIt) {
  const ModelPtr m = CompileMjcf(kRenderedScene, "specular_render");
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int cam = mj_name2id(m.get(), mjOBJ_CAMERA, "above");
  OffscreenRenderer renderer(sim_test::Gl(), m.get(), kCols, kRows);
  RenderedImages img;
  renderer.RenderRgbd(d.get(), cam, &img);
  renderer.RenderSegmentation(d.get(), cam, &img);
  const perception::CameraIntrinsics k = CameraCalibrationOf(m.get(), d.get(), cam, kCols, kRows).intrinsics;

  const cv::Mat noisy = ApplyDepthNoise(img.depth, WristTof(), k.fx, 11);
  const SpecularSurfaceTable table = SpecularSurfacesFromModel(m.get());
  SpecularDepthStats all;
  const cv::Mat out = ApplySpecularDepth(noisy, img.depth, img.segmentation, table, k, SpecularDepthConfig{}, 11, &all);

  // Per geom: pixels valid before, share dropped, mean error of the kept ones against the exact depth.
  auto per_geom = [&](const char* name, double* dropped, double* bias) {
    const int g = mj_name2id(m.get(), mjOBJ_GEOM, name);
    int before = 0, kept = 0;
    double sum = 0;
    for (int r = 0; r < kRows; ++r) {
      for (int c = 0; c < kCols; ++c) {
        if (img.segmentation.at<int>(r, c) != g || !(noisy.at<float>(r, c) > 0)) continue;
        ++before;
        if (out.at<float>(r, c) > 0) {
          ++kept;
          sum += out.at<float>(r, c) - img.depth.at<float>(r, c);
        }
      }
    }
    *dropped = before ? 1.0 - static_cast<double>(kept) / before : 0.0;
    *bias = kept ? sum / kept : 0.0;
    return before;
  };
  double flat_drop, flat_bias, tilt_drop, tilt_bias, matte_drop, matte_bias, table_drop, table_bias;
  const int n_flat = per_geom("steel_flat", &flat_drop, &flat_bias);
  const int n_tilt = per_geom("steel_tilted", &tilt_drop, &tilt_bias);
  const int n_matte = per_geom("matte", &matte_drop, &matte_bias);
  per_geom("table", &table_drop, &table_bias);
  std::printf("pixels: flat steel %d (dropped %.3f, bias %.1f mm), tilted steel %d (dropped %.3f, bias %.1f mm), "
              "matte %d (dropped %.3f, bias %.1f mm); frame: dropped share %.3f, mean bias %.1f mm, rms %.1f mm\n",
              n_flat, flat_drop, 1e3 * flat_bias, n_tilt, tilt_drop, 1e3 * tilt_bias, n_matte, matte_drop,
              1e3 * matte_bias, all.dropped_share, 1e3 * all.mean_bias_m, 1e3 * all.rms_error_m);
  // Both boxes are 100 x 80 mm seen from 0.43 m with f = 377 px: thousands of pixels each.
  ASSERT_GT(n_flat, 3000);
  ASSERT_GT(n_tilt, 2000);
  ASSERT_GT(n_matte, 3000);
  EXPECT_GT(flat_drop, 0.8);   // face-on under the camera: mostly inside the 6.6 deg saturation cone (corners 8.5)
  EXPECT_LT(tilt_drop, 0.4);      // 58 deg incidence: mostly kept (~19 % weak-return dropouts),
  EXPECT_GT(tilt_bias, 0.008);    // biased long by ~1.8 cm
  EXPECT_LT(tilt_bias, 0.035);
  EXPECT_LT(matte_drop, 0.01);  // only the ordinary ToF model's dropouts (already in `noisy`)
  EXPECT_LT(std::abs(matte_bias), 0.001);
  EXPECT_LT(std::abs(table_bias), 0.001);
  EXPECT_TRUE(BitIdentical(out, noisy, ~(img.segmentation == mj_name2id(m.get(), mjOBJ_GEOM, "steel_flat")) &
                                         ~(img.segmentation == mj_name2id(m.get(), mjOBJ_GEOM, "steel_tilted"))));

  // Before | after, 0.38 - 0.46 m, for looking at.
  cv::Mat side;
  cv::hconcat(ColourDepth(noisy, 0.38, 0.46), ColourDepth(out, 0.38, 0.46), side);
  const std::string path = ::testing::TempDir() + "specular_depth_before_after.png";
  EXPECT_TRUE(cv::imwrite(path, side)) << path;
  // Over seeds, the tilted box's kept pixels are biased by reflectance * multipath_bias_m = 18 mm on average (one
  // frame's bias is the mean of the ~20 field cells it covers: +-3 mm).
  double sum_bias = 0.0;
  const cv::Mat tilted = img.segmentation == mj_name2id(m.get(), mjOBJ_GEOM, "steel_tilted");
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    const cv::Mat o = ApplySpecularDepth(noisy, img.depth, img.segmentation, table, k, SpecularDepthConfig{}, seed);
    sum_bias += cv::mean(o - img.depth, tilted & (o > 0.0f))[0];
  }
  EXPECT_NEAR(sum_bias / 8, 0.6 * SpecularDepthConfig{}.multipath_bias_m, 0.003);

  // The parts' strip, before above after, 3x.
  cv::Mat zoom;
  cv::vconcat(ColourDepth(noisy, 0.38, 0.46)(cv::Rect(140, 190, 360, 100)),
              ColourDepth(out, 0.38, 0.46)(cv::Rect(140, 190, 360, 100)), zoom);
  cv::resize(zoom, zoom, cv::Size(), 3.0, 3.0, cv::INTER_NEAREST);
  const std::string zoom_path = ::testing::TempDir() + "specular_depth_before_after_zoom.png";
  EXPECT_TRUE(cv::imwrite(zoom_path, zoom)) << zoom_path;
  std::printf("wrote %s and %s\n", path.c_str(), zoom_path.c_str());
}

}  // namespace
}  // namespace sim
