// The simulated keypoint detector (sim/simulated_keypoint_detector.h) on rendered frames of the living
// room from the `kinect` camera: with every error rate at zero it reports exactly the keypoints that
// can be seen, at their projections; occlusion, the image border and the error rates act as named.
#include "sim/simulated_keypoint_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sim/offscreen_renderer.h"
#include "sim/world.h"
#include "sim_test_support.h"

namespace sim {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

GlContext& Gl() {
  static GlContext gl(GlBackend::kOsmesa, kWidth, kHeight);
  return gl;
}

// The detector with every error switched off.
SimulatedKeypointDetectorConfig Exact() {
  SimulatedKeypointDetectorConfig c;
  c.pixel_noise_px = 0.0;
  c.keypoint_miss_rate = 0.0;
  c.keypoint_miss_rate_per_m = 0.0;
  c.far_pixel_noise_per_m = 0.0;
  c.instance_miss_rate = 0.0;
  c.class_confusion_rate = 0.0;
  c.false_instances_per_frame = 0.0;
  return c;
}

// Camera position and look-at point (scenes/living_room.xml); the chair stands near the look-at
// point, turned to face the camera, and the bookshelf can stand between them on the line of sight.
const Eigen::Vector2d kCamera(-2.85, -2.35);
const Eigen::Vector2d kLookAt(0.6, 0.5);
const common::PlanarPose kParked{-100.0, -100.0, 0.0};  // outside the room's walls

Eigen::Vector2d TowardCamera() { return (kCamera - kLookAt).normalized(); }
double FacingCamera() { return std::atan2(TowardCamera().y(), TowardCamera().x()); }

class SimulatedKeypointDetectorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    SceneSpec spec;
    spec.scene_file = sim_test::LivingRoom();
    spec.static_objects.push_back({"chair", sim_test::Chair()});
    spec.static_objects.push_back({"bookshelf", sim_test::Bookshelf()});
    world_ = std::make_unique<World>(spec);
    renderer_ = std::make_unique<OffscreenRenderer>(Gl(), world_->model(), kWidth, kHeight);
  }
  static void TearDownTestSuite() {
    renderer_.reset();  // before the GL context goes away at exit
    world_.reset();
  }

  void Place(const common::PlanarPose& chair, const common::PlanarPose& bookshelf) {
    world_->Reset();
    world_->SetStaticPose("chair", chair);
    world_->SetStaticPose("bookshelf", bookshelf);
    world_->Forward();
    camera_ = mj_name2id(world_->model(), mjOBJ_CAMERA, "kinect");
    ASSERT_GE(camera_, 0);
    calibration_ = CameraCalibrationOf(world_->model(), world_->data(), camera_, kWidth, kHeight);
    renderer_->RenderRgbd(world_->data(), camera_, &images_);
    renderer_->RenderSegmentation(world_->data(), camera_, &images_);
  }

  SimulatedKeypointDetector Detector(const SimulatedKeypointDetectorConfig& config) const {
    const DetectableObject chair{"chair", "chair", world_->BodyId("chair"), world_->KeypointSites("chair")};
    return SimulatedKeypointDetector({chair}, {world_->KeypointModelOf("chair", "chair")}, config);
  }

  // Where keypoint k of the chair projects.
  Eigen::Vector2d Projection(int k) const {
    const int site = world_->KeypointSites("chair")[k];
    return calibration_.intrinsics.Project(calibration_.X_world_camera.inverse() * world_->SitePosition(site));
  }
  static bool InFrame(const Eigen::Vector2d& uv) {
    return std::lround(uv.x()) >= 0 && std::lround(uv.y()) >= 0 && std::lround(uv.x()) < kWidth &&
           std::lround(uv.y()) < kHeight;
  }
  // The ground point under the ray through pixel (u, v), at height z.
  Eigen::Vector2d GroundUnderPixel(double u, double v, double z) const {
    const Eigen::Vector3d ray = calibration_.X_world_camera.linear() * calibration_.intrinsics.Backproject(u, v, 1.0);
    const Eigen::Vector3d origin = calibration_.X_world_camera.translation();
    const double t = (z - origin.z()) / ray.z();
    return (origin + t * ray).head<2>();
  }

  static std::unique_ptr<World> world_;
  static std::unique_ptr<OffscreenRenderer> renderer_;
  int camera_ = -1;
  perception::CameraCalibration calibration_;
  RenderedImages images_;
};

std::unique_ptr<World> SimulatedKeypointDetectorTest::world_;
std::unique_ptr<OffscreenRenderer> SimulatedKeypointDetectorTest::renderer_;

TEST_F(SimulatedKeypointDetectorTest, VisibleChairYieldsExactKeypoints) {
  Place({kLookAt.x(), kLookAt.y(), FacingCamera()}, kParked);
  DetectorGroundTruth truth;
  const auto detections = Detector(Exact()).Detect(*world_, images_, calibration_, 1, &truth);
  ASSERT_EQ(detections.size(), 1u);
  const auto& d = detections[0];
  EXPECT_EQ(d.class_name, "chair");
  EXPECT_GT(d.score, 0.0);
  ASSERT_EQ(d.keypoints.size(), 10u);
  int reported = 0;
  for (int k = 0; k < 10; ++k) {
    if (d.keypoints[k].score <= 0.0) continue;
    ++reported;
    const Eigen::Vector2d uv = Projection(k);
    EXPECT_LT((Eigen::Vector2d(d.keypoints[k].u, d.keypoints[k].v) - uv).norm(), 0.5) << "keypoint " << k;
    EXPECT_LE(d.keypoints[k].score, 1.0);
  }
  // A chair facing the camera in the open shows most of its keypoints; the front ones for sure.
  EXPECT_GE(reported, 8);
  EXPECT_EQ(truth.visible_keypoints.at("chair"), reported);
  for (int k : {0, 1, 4, 5, 8, 9}) EXPECT_GT(d.keypoints[k].score, 0.0) << "keypoint " << k;

  // Facing the camera squarely, the back feet (ids 2, 3) are behind the front legs: in the frame, on
  // the chair's own segmentation, but the rendered depth there is the front leg's, 0.45 m nearer.
  const Eigen::Isometry3d X_camera_world = calibration_.X_world_camera.inverse();
  for (int k : {2, 3}) {
    const Eigen::Vector2d uv = Projection(k);
    ASSERT_TRUE(InFrame(uv));
    const double site_z = (X_camera_world * world_->SitePosition(world_->KeypointSites("chair")[k])).z();
    const float rendered = images_.depth.at<float>(std::lround(uv.y()), std::lround(uv.x()));
    ASSERT_LT(rendered, site_z - 0.3) << "test setup: keypoint " << k << " is not self-occluded";
    EXPECT_EQ(d.keypoints[k].score, 0.0) << "self-occluded keypoint " << k << " reported";
  }
}

TEST_F(SimulatedKeypointDetectorTest, ChairBehindTheBookshelfIsNotDetected) {
  const Eigen::Vector2d shelf = kLookAt + 1.0 * TowardCamera();  // 1 m in front of the chair
  Place({kLookAt.x(), kLookAt.y(), FacingCamera()}, {shelf.x(), shelf.y(), FacingCamera()});
  // The bookshelf covers the chair's centre in the image.
  const int shelf_body = world_->BodyId("bookshelf");
  const Eigen::Vector2d centre = calibration_.intrinsics.Project(
      calibration_.X_world_camera.inverse() * Eigen::Vector3d(kLookAt.x(), kLookAt.y(), 0.45));
  const int geom = images_.segmentation.at<int>(std::lround(centre.y()), std::lround(centre.x()));
  ASSERT_GE(geom, 0);
  EXPECT_EQ(world_->InstanceOfBody(world_->model()->geom_bodyid[geom]), shelf_body);

  DetectorGroundTruth truth;
  const auto detections = Detector(Exact()).Detect(*world_, images_, calibration_, 1, &truth);
  EXPECT_TRUE(detections.empty());
  EXPECT_EQ(truth.visible_keypoints.at("chair"), 0);
  // Every keypoint is in the frame: hidden by the shelf, not outside the view.
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(InFrame(Projection(k))) << "keypoint " << k;
}

TEST_F(SimulatedKeypointDetectorTest, ChairCutByTheImageBorderLosesTheKeypointsOutside) {
  // Stand the chair where the bottom image row sees the height of its apron: its feet fall below
  // the image, its seat and back are inside.
  Place(kParked, kParked);
  const Eigen::Vector2d at = GroundUnderPixel(0.5 * kWidth, kHeight - 1.0, 0.3);
  Place({at.x(), at.y(), FacingCamera()}, kParked);
  int outside = 0, inside = 0;
  for (int k = 0; k < 10; ++k) (InFrame(Projection(k)) ? inside : outside)++;
  ASSERT_GE(outside, 2);
  ASSERT_GE(inside, 4);

  DetectorGroundTruth truth;
  const auto detections = Detector(Exact()).Detect(*world_, images_, calibration_, 1, &truth);
  ASSERT_EQ(detections.size(), 1u);
  const auto& d = detections[0];
  int reported = 0;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector2d uv = Projection(k);
    if (!InFrame(uv)) {
      EXPECT_EQ(d.keypoints[k].score, 0.0) << "keypoint " << k << " outside the frame at " << uv.transpose();
      continue;
    }
    if (d.keypoints[k].score > 0.0) {
      ++reported;
      EXPECT_LT((Eigen::Vector2d(d.keypoints[k].u, d.keypoints[k].v) - uv).norm(), 0.5) << "keypoint " << k;
    }
  }
  EXPECT_GE(reported, 3);
  EXPECT_LE(reported, inside);
  EXPECT_EQ(truth.visible_keypoints.at("chair"), reported);
}

TEST_F(SimulatedKeypointDetectorTest, InstanceMissRateOneDetectsNothing) {
  Place({kLookAt.x(), kLookAt.y(), FacingCamera()}, kParked);
  SimulatedKeypointDetectorConfig c = Exact();
  c.instance_miss_rate = 1.0;
  const auto detector = Detector(c);
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    DetectorGroundTruth truth;
    EXPECT_TRUE(detector.Detect(*world_, images_, calibration_, seed, &truth).empty()) << "seed " << seed;
    EXPECT_GE(truth.visible_keypoints.at("chair"), 8);  // it could have been seen
  }
}

TEST_F(SimulatedKeypointDetectorTest, FalseInstancesAppearAtTheConfiguredRate) {
  // Chair hidden: every detection is spurious.
  const Eigen::Vector2d shelf = kLookAt + 1.0 * TowardCamera();
  Place({kLookAt.x(), kLookAt.y(), FacingCamera()}, {shelf.x(), shelf.y(), FacingCamera()});
  SimulatedKeypointDetectorConfig c = Exact();
  c.false_instances_per_frame = 20.0;
  const auto detector = Detector(c);
  int total = 0;
  const int frames = 30;
  for (int seed = 1; seed <= frames; ++seed) {
    const auto detections = detector.Detect(*world_, images_, calibration_, seed);
    total += static_cast<int>(detections.size());
    for (const auto& d : detections) {
      EXPECT_EQ(d.class_name, "chair");
      ASSERT_EQ(d.keypoints.size(), 10u);
      for (const auto& kp : d.keypoints) {
        if (kp.score <= 0.0) continue;
        EXPECT_GE(kp.u, 0.0);
        EXPECT_LE(kp.u, kWidth - 1.0);
        EXPECT_GE(kp.v, 0.0);
        EXPECT_LE(kp.v, kHeight - 1.0);
      }
    }
  }
  // Poisson(20) per frame: the mean over 30 frames is 20 +- 0.8 (one sigma).
  EXPECT_NEAR(static_cast<double>(total) / frames, 20.0, 4.0);
  // And none at the default rate's zero.
  EXPECT_TRUE(Detector(Exact()).Detect(*world_, images_, calibration_, 1).empty());
}

TEST_F(SimulatedKeypointDetectorTest, SameSeedSameDetectionsOtherSeedOtherNoise) {
  Place({kLookAt.x(), kLookAt.y(), FacingCamera()}, kParked);
  const auto detector = Detector(SimulatedKeypointDetectorConfig{});  // the default error model
  const auto a = detector.Detect(*world_, images_, calibration_, 99);
  const auto b = detector.Detect(*world_, images_, calibration_, 99);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].class_name, b[i].class_name);
    EXPECT_EQ(a[i].score, b[i].score);
    ASSERT_EQ(a[i].keypoints.size(), b[i].keypoints.size());
    for (size_t k = 0; k < a[i].keypoints.size(); ++k) {
      EXPECT_EQ(a[i].keypoints[k].u, b[i].keypoints[k].u);
      EXPECT_EQ(a[i].keypoints[k].v, b[i].keypoints[k].v);
      EXPECT_EQ(a[i].keypoints[k].score, b[i].keypoints[k].score);
    }
  }
  // Another seed draws other pixel noise.
  const auto other = detector.Detect(*world_, images_, calibration_, 100);
  bool differs = other.size() != a.size();
  for (size_t i = 0; !differs && i < a.size(); ++i) {
    for (size_t k = 0; k < a[i].keypoints.size() && k < other[i].keypoints.size(); ++k) {
      differs = differs || a[i].keypoints[k].u != other[i].keypoints[k].u;
    }
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace sim
