// What each off-screen pass costs (sim/offscreen_renderer.h), with and without MuJoCo's default 4-sample
// multisampling, in the two rooms the closed loops render most: the furnished living room from the Kinect
// (640 x 480) and the wheelchair lab from the wheelchair's D435 (640 x 480); and the depth noise models. The
// choices in the runners (single-sampled buffers, colour read only where read, depth and segmentation from one
// pass) follow from this table. A benchmark, not a test: it prints and asserts nothing.
//   render_passes_bench [--frames N] [--gl osmesa|egl]
#include "common/allocator_policy.h"
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "sim/depth_sensor_model.h"
#include "sim/offscreen_renderer.h"
#include "sim/scene_composer.h"
#include "sim/world.h"

namespace {

std::string Source(const std::string& relative) { return std::string(TESTBED_SOURCE_DIR) + "/" + relative; }

double MeanMs(int frames, const std::function<void()>& f) {
  f();  // warm-up: first-use allocations and GL state
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / frames;
}

void Row(const char* room, const char* pass, double ms0, double ms4) {
  std::printf("%-26s %-34s %9.1f %9.1f %8.2fx\n", room, pass, ms0, ms4, ms4 / ms0);
}

struct Placed {
  const char* name;
  const char* model;
  common::PlanarPose pose;
};

void MeasureRoom(sim::GlContext& gl, const char* room, const sim::SceneSpec& spec, const std::vector<Placed>& placed,
                 const char* camera, int frames) {
  sim::World world(spec);
  for (const Placed& p : placed) world.SetStaticPose(p.name, p.pose);
  for (const auto& r : spec.robots) world.SetRobotPose(r.name, {-1.0, 1.0, 0.0});
  world.Forward();
  const int cam = world.CameraId(camera);
  sim::RendererOptions msaa;
  msaa.multisamples = 4;
  sim::OffscreenRenderer single(gl, world, 640, 480), multi(gl, world, 640, 480, msaa);
  sim::RenderedImages img;
  using R = sim::OffscreenRenderer;
  const auto both = [&](const char* name, void (R::*pass)(const mjData*, int, sim::RenderedImages*)) {
    const double a = MeanMs(frames, [&] { (single.*pass)(world.data(), cam, &img); });
    const double b = MeanMs(frames, [&] { (multi.*pass)(world.data(), cam, &img); });
    Row(room, name, a, b);
  };
  both("RenderRgbd (colour + depth)", &R::RenderRgbd);
  const double seg0 = MeanMs(frames, [&] { single.RenderSegmentation(world.data(), cam, &img); });
  const double seg4 = MeanMs(frames, [&] { multi.RenderSegmentation(world.data(), cam, &img); });
  Row(room, "RenderSegmentation", seg0, seg4);
  both("RenderDepth (no colour)", &R::RenderDepth);
  both("RenderDepthSegmentation (one pass)", &R::RenderDepthSegmentation);
  single.RenderRgbd(world.data(), cam, &img);
  const double focal = sim::CameraCalibrationOf(world, cam, 640, 480).intrinsics.fy;
  for (const char* kind : {"tof", "active_stereo"}) {
    sim::DepthNoiseConfig noise;
    noise.kind = sim::ParseDepthNoiseKind(kind);
    uint64_t seed = 1;
    const double ms = MeanMs(frames, [&] { (void)sim::ApplyDepthNoise(img.depth, noise, focal, ++seed); });
    std::printf("%-26s %-34s %9.1f\n", room, (std::string("ApplyDepthNoise ") + kind).c_str(), ms);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();  // as the testbed binary does (common/allocator_policy.h)
  int frames = 40;
  std::string gl_name = "osmesa";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--gl")) gl_name = argv[i + 1];
  }
  sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);
  std::printf("ms per frame, mean of %d, 640 x 480, GL backend %s\n\n", frames, gl_name.c_str());
  std::printf("%-26s %-34s %9s %9s %9s\n", "room (camera)", "pass", "1 sample", "4 samples", "ratio");

  // furniture/two_chairs_swap's room, at the middle of its sampled poses, with one omnibot carrying a chair.
  const std::vector<Placed> furniture = {{"static_chair_near", "chair", {-0.69, -0.57, -0.785}},
                                         {"static_chair_far", "chair", {1.31, 1.09, 3.75}},
                                         {"sofa", "sofa", {-1.8, 1.95, -1.571}},
                                         {"dining_table", "table", {2.2, -1.6, 1.571}},
                                         {"bookshelf", "bookshelf", {2.78, 0.3, 3.1416}},
                                         {"plant", "plant", {-2.5, -0.15, 0.0}}};
  sim::SceneSpec living;
  living.scene_file = Source("scenes/living_room.xml");
  for (const Placed& p : furniture) {
    living.static_objects.push_back({p.name, Source(std::string("models/furniture/") + p.model + ".xml")});
  }
  living.robots.push_back({"omnibot", Source("models/robots/omnibot.xml"), "carried_chair",
                           Source("models/furniture/chair.xml")});
  MeasureRoom(gl, "living room (kinect)", living, furniture, "kinect", frames);

  sim::SceneSpec lab;
  lab.scene_file = Source("scenes/wheelchair_lab.xml");
  sim::ArticulatedSpec chair;
  chair.name = "wheelchair";
  chair.model_file = Source("models/robots/wheelchair.xml");
  chair.base_position = {-2.0, 0.0, 0.0};
  lab.articulated.push_back(chair);
  MeasureRoom(gl, "wheelchair lab (d435)", lab, {}, "wheelchair/d435_color", frames);
  return 0;
}
