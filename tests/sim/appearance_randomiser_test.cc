// The appearance randomiser (sim/appearance_randomiser.h): a draw depends on its seed alone (the same seed gives the
// same image whatever was drawn before), Restore gives back the scene as it was, the camera moves no further than its
// jitter, and nothing the physics reads changes.
#include "sim/appearance_randomiser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <opencv2/core.hpp>

#include "sim/offscreen_renderer.h"
#include "sim/world.h"
#include "sim_test_support.h"

namespace sim {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;

GlContext& Gl() {
  static GlContext gl(GlBackend::kOsmesa, 640, 480);
  return gl;
}

class AppearanceRandomiserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SceneSpec spec;
    spec.scene_file = sim_test::LivingRoom();
    spec.static_objects.push_back({"chair", sim_test::Chair()});
    world_ = std::make_unique<World>(spec);
    world_->SetStaticPose("chair", common::PlanarPose{0.6, 0.5, 0.3});
    world_->Forward();
    camera_ = world_->CameraId("kinect");
    renderer_ = std::make_unique<OffscreenRenderer>(Gl(), *world_, kWidth, kHeight);
  }
  cv::Mat Render() {
    world_->Forward();
    RenderedImages img;
    renderer_->RenderRgbd(*world_, camera_, &img);
    return img.rgb.clone();
  }
  static double Diff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1); }

  AppearanceRandomisationConfig Config() const {
    AppearanceRandomisationConfig c;
    c.recolour_rate = 1.0;
    c.camera_position_jitter_m = 0.1;
    c.camera_angle_jitter_rad = 0.05;
    return c;
  }
  std::unique_ptr<World> world_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  int camera_ = -1;
};

TEST_F(AppearanceRandomiserTest, SameSeedSameImageWhateverCameBefore) {
  AppearanceRandomiser r(world_.get(), camera_, {"chair"}, Config());
  r.Draw(7);
  const cv::Mat first = Render();
  r.Draw(8);
  const cv::Mat other = Render();
  r.Draw(7);
  const cv::Mat again = Render();
  EXPECT_EQ(Diff(first, again), 0.0);
  EXPECT_GT(Diff(first, other), 0.0);
}

TEST_F(AppearanceRandomiserTest, RestoreGivesBackTheScene) {
  const cv::Mat before = Render();
  const Eigen::Vector3d camera_before = world_->CameraPosition(camera_);
  AppearanceRandomiser r(world_.get(), camera_, {"chair"}, Config());
  r.Draw(3);
  EXPECT_GT(Diff(before, Render()), 0.0);
  r.Restore();
  EXPECT_EQ(Diff(before, Render()), 0.0);
  EXPECT_EQ((world_->CameraPosition(camera_) - camera_before).norm(), 0.0);
}

TEST_F(AppearanceRandomiserTest, CameraStaysWithinItsJitter) {
  world_->Forward();
  const Eigen::Vector3d p0 = world_->CameraPosition(camera_);
  AppearanceRandomiser r(world_.get(), camera_, {}, Config());
  double moved_max = 0.0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    r.Draw(seed);
    world_->Forward();
    const Eigen::Vector3d d = world_->CameraPosition(camera_) - p0;
    EXPECT_LE(d.cwiseAbs().maxCoeff(), 0.1 + 1e-12);
    moved_max = std::max(moved_max, d.norm());
  }
  EXPECT_GT(moved_max, 0.01);  // it does move
}

TEST_F(AppearanceRandomiserTest, PhysicsUntouched) {
  const mjModel* m = world_->model();
  std::vector<double> friction(m->geom_friction, m->geom_friction + 3 * m->ngeom);
  std::vector<double> size(m->geom_size, m->geom_size + 3 * m->ngeom);
  AppearanceRandomiser r(world_.get(), camera_, {"chair"}, Config());
  r.Draw(11);
  EXPECT_EQ(friction, std::vector<double>(m->geom_friction, m->geom_friction + 3 * m->ngeom));
  EXPECT_EQ(size, std::vector<double>(m->geom_size, m->geom_size + 3 * m->ngeom));
}

}  // namespace
}  // namespace sim
