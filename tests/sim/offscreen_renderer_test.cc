// Off-screen rendering (sim/offscreen_renderer.h) on OSMesa: metric depth along the optical axis,
// segmentation ids, and a calibration (intrinsics + X_world_camera in the optical convention) that
// projects and backprojects consistently with what was rendered.
#include "sim/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/world.h"
#include "sim_test_support.h"

namespace sim {
namespace {

// One GL context per process (offscreen_renderer.h), created on first use and shared by every test.
GlContext& Gl() {
  static GlContext gl(GlBackend::kOsmesa, 640, 480);
  return gl;
}

constexpr int kWidth = 320;
constexpr int kHeight = 240;

// Camera `front` at (0, 0, 1) looking along world +x (image right = world -y, image up = world +z),
// a large plane at x = 3 facing it, a box whose front face is at x = 1.8 on the right of the image, a
// ball up and to the left, and a ball on the optical axis in front of camera `axis`. Camera `edge`
// looks past the plane's +y edge, so the left part of its image sees nothing.
constexpr char kScene[] = R"(
<mujoco model="renderer_test">
  <statistic extent="1" center="0 0 1"/>
  <visual>
    <global offwidth="320" offheight="240"/>
    <map znear="0.01" zfar="50"/>
  </visual>
  <worldbody>
    <light directional="true" pos="0 0 5" dir="0.3 0.2 -1"/>
    <camera name="front" pos="0 0 1" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    <camera name="edge" pos="0 4 1" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    <camera name="axis" pos="0 -20 1" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    <geom name="wall" type="plane" pos="3 0 1" zaxis="-1 0 0" size="5 5 0.1" rgba="0.8 0.8 0.8 1"/>
    <geom name="wall_far" type="plane" pos="3 -20 1" zaxis="-1 0 0" size="5 5 0.1" rgba="0.8 0.8 0.8 1"/>
    <geom name="box" type="box" pos="2 -0.6 1" size="0.2 0.2 0.2" rgba="0.2 0.4 0.8 1"/>
    <geom name="ball" type="sphere" pos="2 0.5 1.3" size="0.08" rgba="0.9 0.2 0.2 1"/>
    <geom name="axis_ball" type="sphere" pos="2 -20 1" size="0.25" rgba="0.2 0.9 0.2 1"/>
  </worldbody>
</mujoco>)";

class OffscreenRendererTest : public ::testing::Test {
 protected:
  OffscreenRendererTest() : model_(CompileMjcf(kScene, "renderer_test")), data_(mj_makeData(model_.get())) {
    mj_forward(model_.get(), data_.get());
  }
  int Camera(const char* name) const { return mj_name2id(model_.get(), mjOBJ_CAMERA, name); }
  int Geom(const char* name) const { return mj_name2id(model_.get(), mjOBJ_GEOM, name); }
  RenderedImages Render(const char* camera) {
    OffscreenRenderer renderer(Gl(), model_.get(), kWidth, kHeight);
    RenderedImages img;
    renderer.RenderRgbd(data_.get(), Camera(camera), &img);
    renderer.RenderSegmentation(data_.get(), Camera(camera), &img);
    return img;
  }
  perception::CameraCalibration Calibration(const char* camera) const {
    return CameraCalibrationOf(model_.get(), data_.get(), Camera(camera), kWidth, kHeight);
  }

  ModelPtr model_;
  DataPtr data_;
};

TEST_F(OffscreenRendererTest, ImagesHaveTheDocumentedTypesAndSize) {
  const RenderedImages img = Render("front");
  EXPECT_EQ(img.rgb.type(), CV_8UC3);
  EXPECT_EQ(img.depth.type(), CV_32FC1);
  EXPECT_EQ(img.segmentation.type(), CV_32SC1);
  for (const cv::Mat* m : {&img.rgb, &img.depth, &img.segmentation}) {
    EXPECT_EQ(m->cols, kWidth);
    EXPECT_EQ(m->rows, kHeight);
  }
}

TEST_F(OffscreenRendererTest, DepthIsMetricAlongTheOpticalAxis) {
  const RenderedImages img = Render("front");
  // The plane at the image centre is 3 m away.
  EXPECT_NEAR(img.depth.at<float>(kHeight / 2, kWidth / 2), 3.0, 1e-3);
  // The box's front face (x = 1.8) at the pixel of its centre.
  const auto cal = Calibration("front");
  const Eigen::Vector2d uv =
      cal.intrinsics.Project(cal.X_world_camera.inverse() * Eigen::Vector3d(1.8, -0.6, 1.0));
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  ASSERT_GT(u, kWidth / 2);  // right half: world -y is image right
  EXPECT_EQ(img.segmentation.at<int>(v, u), Geom("box"));
  EXPECT_NEAR(img.depth.at<float>(v, u), 1.8, 1e-3);
  // Off-axis pixels of the plane have the same depth: z along the axis, not the length of the ray.
  for (const auto& [r, c] : {std::pair{3, 3}, std::pair{kHeight - 4, 5}, std::pair{200, 300}}) {
    ASSERT_EQ(img.segmentation.at<int>(r, c), Geom("wall")) << r << "," << c;
    EXPECT_NEAR(img.depth.at<float>(r, c), 3.0, 1e-3) << r << "," << c;
  }
}

TEST_F(OffscreenRendererTest, CalibrationFollowsTheOpticalConvention) {
  const auto cal = Calibration("front");
  const Eigen::Matrix3d R = cal.X_world_camera.linear();
  // Optical z forward (toward the plane, world +x), x right (world -y), y down (world -z).
  EXPECT_LT((R.col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-6);
  EXPECT_LT((R.col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-6);
  EXPECT_LT((R.col(1) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-6);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-9);
  EXPECT_LT((cal.X_world_camera.translation() - Eigen::Vector3d(0, 0, 1)).norm(), 1e-9);
  // Square pixels from the vertical field of view.
  const double f = 0.5 * kHeight / std::tan(30.0 * M_PI / 180.0);
  EXPECT_NEAR(cal.intrinsics.fx, f, 1e-6);
  EXPECT_NEAR(cal.intrinsics.fy, f, 1e-6);
  EXPECT_EQ(cal.intrinsics.width, kWidth);
  EXPECT_EQ(cal.intrinsics.height, kHeight);
}

TEST_F(OffscreenRendererTest, PrincipalPointIsWhereTheOpticalAxisIsRendered) {
  // A ball centred on the optical axis renders as a disc centred on the principal point.
  const RenderedImages img = Render("axis");
  const auto cal = Calibration("axis");
  double su = 0, sv = 0;
  int n = 0;
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      if (img.segmentation.at<int>(r, c) == Geom("axis_ball")) {
        su += c;
        sv += r;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 100);
  EXPECT_NEAR(su / n, cal.intrinsics.cx, 0.1);
  EXPECT_NEAR(sv / n, cal.intrinsics.cy, 0.1);
}

TEST_F(OffscreenRendererTest, ProjectedPointLandsOnItsRenderedGeom) {
  const RenderedImages img = Render("front");
  const auto cal = Calibration("front");
  const Eigen::Vector3d ball_world(2.0, 0.5, 1.3);
  const Eigen::Vector2d uv = cal.intrinsics.Project(cal.X_world_camera.inverse() * ball_world);
  // Up and to the left of the centre.
  ASSERT_LT(uv.x(), cal.intrinsics.cx - 20);
  ASSERT_LT(uv.y(), cal.intrinsics.cy - 20);
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  ASSERT_GE(u, 0);
  ASSERT_GE(v, 0);
  EXPECT_EQ(img.segmentation.at<int>(v, u), Geom("ball"));
  // The ball's rendered centroid is its projected centre (the perspective shift of a sphere's outline
  // is about 0.2 px here).
  double su = 0, sv = 0;
  int n = 0;
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      if (img.segmentation.at<int>(r, c) == Geom("ball")) {
        su += c;
        sv += r;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 50);
  EXPECT_NEAR(su / n, uv.x(), 0.5);
  EXPECT_NEAR(sv / n, uv.y(), 0.5);
  // Its front surface is nearer than its centre by about the radius.
  EXPECT_NEAR(img.depth.at<float>(v, u), 2.0 - 0.08, 0.01);
}

TEST_F(OffscreenRendererTest, BackprojectedPixelsLieOnThePlane) {
  const RenderedImages img = Render("front");
  const auto cal = Calibration("front");
  for (const auto& [r, c] : {std::pair{kHeight / 2, kWidth / 2}, std::pair{10, 15}, std::pair{230, 20}}) {
    ASSERT_EQ(img.segmentation.at<int>(r, c), Geom("wall"));
    const double z = img.depth.at<float>(r, c);
    const Eigen::Vector3d p_world = cal.X_world_camera * cal.intrinsics.Backproject(c, r, z);
    EXPECT_NEAR(p_world.x(), 3.0, 1e-3) << "pixel " << c << "," << r;
    // And the point is where that pixel looks: projecting it back gives the pixel.
    const Eigen::Vector2d uv = cal.intrinsics.Project(cal.X_world_camera.inverse() * p_world);
    EXPECT_NEAR(uv.x(), c, 1e-6);
    EXPECT_NEAR(uv.y(), r, 1e-6);
  }
  // The centre pixel sees the plane near the optical axis (within a pixel's footprint at 3 m).
  const double z = img.depth.at<float>(kHeight / 2, kWidth / 2);
  const Eigen::Vector3d centre = cal.X_world_camera * cal.intrinsics.Backproject(kWidth / 2, kHeight / 2, z);
  const double pixel_at_3m = 3.0 / cal.intrinsics.fx;
  EXPECT_LT((centre - Eigen::Vector3d(3.0, 0.0, 1.0)).norm(), pixel_at_3m);
}

TEST_F(OffscreenRendererTest, BackgroundIsMinusOneWithZeroDepth) {
  const RenderedImages img = Render("edge");
  // The plane ends at world y = 5, which camera `edge` (at y = 4) sees at u = cx - f / 3.
  const auto cal = Calibration("edge");
  const int edge_u = static_cast<int>(cal.intrinsics.cx - cal.intrinsics.fx / 3.0);
  ASSERT_GT(edge_u, 20);
  int background = 0, wall = 0;
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < edge_u - 3; ++c) {
      EXPECT_EQ(img.segmentation.at<int>(r, c), -1) << r << "," << c;
      EXPECT_EQ(img.depth.at<float>(r, c), 0.0f) << r << "," << c;
      ++background;
    }
    for (int c = edge_u + 3; c < kWidth; ++c) {
      wall += img.segmentation.at<int>(r, c) == Geom("wall");
    }
  }
  EXPECT_GT(background, 1000);
  EXPECT_EQ(wall, kHeight * (kWidth - edge_u - 3));
}

TEST_F(OffscreenRendererTest, SegmentationOfChosenGeomsIsTheirUnoccludedSilhouette) {
  // The box stands in front of the wall: rendered alone, the wall disappears and the box keeps its pixels.
  OffscreenRenderer renderer(Gl(), model_.get(), kWidth, kHeight);
  RenderedImages all, only_box;
  renderer.RenderSegmentation(data_.get(), Camera("front"), &all);
  std::vector<bool> keep(model_->ngeom, false);
  keep[Geom("box")] = true;
  renderer.RenderSegmentation(data_.get(), Camera("front"), &only_box, &keep);
  int box_all = 0, box_only = 0, other_only = 0;
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      box_all += all.segmentation.at<int>(r, c) == Geom("box");
      const int g = only_box.segmentation.at<int>(r, c);
      box_only += g == Geom("box");
      other_only += g != Geom("box") && g != -1;
    }
  }
  EXPECT_GT(box_all, 500);
  EXPECT_EQ(box_only, box_all);
  EXPECT_EQ(other_only, 0);
}

TEST_F(OffscreenRendererTest, LightScaleDimsTheColourPass) {
  OffscreenRenderer renderer(Gl(), model_.get(), kWidth, kHeight);
  RenderedImages bright, dim;
  renderer.RenderRgbd(data_.get(), Camera("front"), &bright);
  renderer.set_light_scale(0.5);
  renderer.RenderRgbd(data_.get(), Camera("front"), &dim);
  const double b = cv::mean(bright.rgb)[0], d = cv::mean(dim.rgb)[0];
  EXPECT_GT(b, 60.0);
  EXPECT_NEAR(d / b, 0.5, 0.1);
  EXPECT_EQ(cv::countNonZero(cv::abs(bright.depth - dim.depth) > 1e-6), 0);  // geometry is unchanged
}

// The passes that leave out colour must not change what they do read: a simulated detector's visibility test and
// a depth camera's points are the same whichever pass made them.
void ExpectSamePassesAt(OffscreenRenderer& renderer, const mjData* data, int camera) {
  RenderedImages rgbd, seg, depth_only, depth_seg;
  renderer.RenderRgbd(data, camera, &rgbd);
  renderer.RenderSegmentation(data, camera, &seg);
  renderer.RenderDepth(data, camera, &depth_only);
  renderer.RenderDepthSegmentation(data, camera, &depth_seg);
  ASSERT_GT(cv::countNonZero(rgbd.depth > 0.0f), rgbd.depth.total() / 4);
  EXPECT_EQ(cv::countNonZero(rgbd.depth != depth_only.depth), 0);
  EXPECT_EQ(cv::countNonZero(rgbd.depth != depth_seg.depth), 0);
  EXPECT_EQ(cv::countNonZero(seg.segmentation != depth_seg.segmentation), 0);
  EXPECT_TRUE(depth_seg.rgb.empty());  // not read, not written
}

TEST_F(OffscreenRendererTest, DepthOnlyAndDepthSegmentationPassesMatchTheFullPasses) {
  OffscreenRenderer renderer(Gl(), model_.get(), kWidth, kHeight);
  for (const char* camera : {"front", "edge", "axis"}) {
    SCOPED_TRACE(camera);
    ExpectSamePassesAt(renderer, data_.get(), Camera(camera));
  }
}

TEST(LivingRoomCamera, DepthOnlyAndDepthSegmentationPassesMatchTheFullPasses) {
  // A real scene: textures, a skybox, the furniture's meshes.
  SceneSpec spec;
  spec.scene_file = sim_test::LivingRoom();
  World world(spec);
  OffscreenRenderer renderer(Gl(), world.model(), 640, 480);
  ExpectSamePassesAt(renderer, world.data(), mj_name2id(world.model(), mjOBJ_CAMERA, "kinect"));
}

TEST_F(OffscreenRendererTest, SingleSampledUnlessAsked) {
  OffscreenRenderer plain(Gl(), model_.get(), kWidth, kHeight);
  EXPECT_EQ(plain.multisamples(), 0);
  RendererOptions antialiased;
  antialiased.multisamples = 4;
  OffscreenRenderer smooth(Gl(), model_.get(), kWidth, kHeight, antialiased);
  EXPECT_EQ(smooth.multisamples(), 4);
  EXPECT_EQ(model_->vis.quality.offsamples, 4);  // the caller's model is untouched (MuJoCo's default)
  // Antialiasing blends colours at the ball's rim: more distinct colours than the single-sampled image has.
  RenderedImages a, b;
  plain.RenderRgbd(data_.get(), Camera("front"), &a);
  smooth.RenderRgbd(data_.get(), Camera("front"), &b);
  EXPECT_GT(cv::countNonZero(cv::abs(cv::Mat(a.rgb.reshape(1))) != cv::Mat(b.rgb.reshape(1))), 10);
}

TEST_F(OffscreenRendererTest, SizeBeyondTheScenesOffscreenBufferThrows) {
  EXPECT_THROW(OffscreenRenderer(Gl(), model_.get(), kWidth + 1, kHeight), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(Gl(), model_.get(), kWidth, kHeight + 1), std::invalid_argument);
  EXPECT_NO_THROW(OffscreenRenderer(Gl(), model_.get(), kWidth / 2, kHeight / 2));
}

TEST(GlBackend, ParsesNamesAndRejectsOthers) {
  EXPECT_EQ(ParseGlBackend("osmesa"), GlBackend::kOsmesa);
  EXPECT_EQ(ParseGlBackend("egl"), GlBackend::kEgl);
  EXPECT_THROW(ParseGlBackend("vulkan"), std::invalid_argument);
}

TEST(LivingRoomCamera, KinectCalibrationMatchesTheSceneDocumentation) {
  SceneSpec spec;
  spec.scene_file = sim_test::LivingRoom();
  World world(spec);
  const int cam = mj_name2id(world.model(), mjOBJ_CAMERA, "kinect");
  ASSERT_GE(cam, 0);
  const auto cal = CameraCalibrationOf(world.model(), world.data(), cam, 640, 480);
  EXPECT_NEAR(cal.intrinsics.fx, 432.97, 0.01);  // models/README.md: 240 / tan(29 deg)
  EXPECT_NEAR(cal.intrinsics.fy, 432.97, 0.01);
  const Eigen::Vector3d position(-2.85, -2.35, 2.3), look_at(0.6, 0.5, 0.3);
  EXPECT_LT((cal.X_world_camera.translation() - position).norm(), 1e-6);
  const Eigen::Matrix3d R = cal.X_world_camera.linear();
  // Optical z points at the scene, x is horizontal to the right, y points down.
  EXPECT_GT(R.col(2).dot((look_at - position).normalized()), 1.0 - 1e-6);
  EXPECT_NEAR(R.col(0).z(), 0.0, 1e-5);
  EXPECT_GT(R.col(0).dot(R.col(2).cross(Eigen::Vector3d::UnitZ()).normalized()), 1.0 - 1e-6);
  EXPECT_LT(R.col(1).z(), -0.9);
  // The look-at point projects to the principal point.
  const Eigen::Vector2d uv = cal.intrinsics.Project(cal.X_world_camera.inverse() * look_at);
  EXPECT_NEAR(uv.x(), cal.intrinsics.cx, 0.05);
  EXPECT_NEAR(uv.y(), cal.intrinsics.cy, 0.05);
}

}  // namespace
}  // namespace sim
