#include "scenarios/keypoint_dataset/runner.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "scenarios/core/scenario_error.h"
#include "scenarios/core/stream_seed.h"
#include "sim/appearance_randomiser.h"
#include "sim/keypoint_labels.h"
#include "sim/offscreen_renderer.h"
#include "sim/world.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;
using detail::StreamSeed;

std::string ModelFile(const KeypointDatasetConfig& c, const std::string& model) {
  for (const char* sub : {"furniture", "robots"}) {
    const fs::path p = fs::path(c.models_dir) / sub / (model + ".xml");
    if (fs::is_regular_file(p)) return p.string();
  }
  return (fs::path(c.models_dir) / "furniture" / (model + ".xml")).string();  // checked on loading
}

bool IsRobot(const KeypointDatasetConfig& c, const std::string& model) {
  return fs::is_regular_file(fs::path(c.models_dir) / "robots" / (model + ".xml"));
}

}  // namespace

struct KeypointDatasetRunner::Impl {
  const KeypointDatasetConfig config;
  sim::World world;
  sim::OffscreenRenderer colour;  // the camera's image (multisampled as the file says)
  sim::OffscreenRenderer labels;  // single-sampled depth and ids: exact labels
  int camera = -1;
  std::vector<perception::KeypointModel> classes;
  std::vector<sim::DetectableObject> detectable;
  std::unique_ptr<sim::AppearanceRandomiser> appearance;

  static sim::SceneSpec Spec(const KeypointDatasetConfig& c) {
    sim::SceneSpec s;
    s.scene_file = c.scene_file;
    for (const auto& o : c.objects) {
      if (IsRobot(c, o.model)) {
        sim::RobotSpec r;
        r.name = o.name;
        r.model_file = ModelFile(c, o.model);
        r.carried_name = o.carried_name;
        if (!o.carried_name.empty()) r.carried_model_file = ModelFile(c, o.carried_model);
        s.robots.push_back(r);
      } else {
        s.static_objects.push_back({o.name, ModelFile(c, o.model)});
      }
    }
    return s;
  }

  static int CheckedWidth(const KeypointDatasetConfig& c, const sim::World& w) {
    if (c.width > w.offscreen_width() || c.height > w.offscreen_height()) {
      throw ScenarioError(c.file, "camera.width/height",
                          std::to_string(c.width) + "x" + std::to_string(c.height) +
                              " exceeds the scene's offscreen buffer (" + std::to_string(w.offscreen_width()) + "x" +
                              std::to_string(w.offscreen_height()) + " in " + c.scene_file + ")");
    }
    return c.width;
  }

  Impl(const KeypointDatasetConfig& c, sim::GlContext& gl)
      : config(c),
        world(Spec(c)),
        colour(gl, world, CheckedWidth(c, world), c.height, sim::RendererOptions{c.multisamples}),
        labels(gl, world, c.width, c.height, sim::RendererOptions{0}) {
    camera = world.FindCamera(c.camera);
    if (camera < 0) throw ScenarioError(c.file, "camera.name", "scene has no camera '" + c.camera + "'");
    if (world.model()->cam_bodyid[camera] != 0) {
      throw ScenarioError(c.file, "camera.name", "camera '" + c.camera + "' must be fixed to the room");
    }
    std::vector<std::string> recolourable;
    auto add = [&](const std::string& instance, const std::string& model) {
      recolourable.push_back(instance);
      const auto sites = world.KeypointSites(instance);
      if (sites.empty()) return;  // clutter
      bool known = false;
      for (const auto& m : classes) known = known || m.class_name == model;
      if (!known) classes.push_back(world.KeypointModelOf(instance, model));
      detectable.push_back({instance, model, world.BodyId(instance), sites});
    };
    for (const auto& o : c.objects) {
      if (!IsRobot(c, o.model)) add(o.name, o.model);
      if (!o.carried_name.empty()) add(o.carried_name, o.carried_model);
    }
    if (classes.empty()) {
      throw ScenarioError(c.file, "objects", "no object of the pool has a keypoint set (sites named kp_*)");
    }
    appearance = std::make_unique<sim::AppearanceRandomiser>(&world, camera, recolourable, c.appearance);
  }

  // Where an object may stand in this image (before the overlap check).
  common::PlanarPose DrawPose(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const double yaw = common::WrapAngle(2.0 * common::kPi * uni(rng));
    const KeypointDatasetConfig& c = config;
    if (c.layout == DatasetLayout::kScatter) {
      return {c.area_x_min + (c.area_x_max - c.area_x_min) * uni(rng),
              c.area_y_min + (c.area_y_max - c.area_y_min) * uni(rng), yaw};
    }
    // Along the camera's central line of sight on the floor, 1.5-6 m out, within 0.3 m of it.
    const Eigen::Vector3d cam = world.CameraPosition(camera);
    const mjtNum* R = world.data()->cam_xmat + 9 * camera;
    Eigen::Vector2d ahead(-R[2], -R[5]);  // MuJoCo cameras look along their -z
    ahead.normalize();
    const Eigen::Vector2d side(-ahead.y(), ahead.x());
    const double d = 1.5 + 4.5 * uni(rng), lateral = 0.3 * (2.0 * uni(rng) - 1.0);
    const Eigen::Vector2d p = cam.head<2>() + d * ahead + lateral * side;
    return {std::clamp(p.x(), c.area_x_min, c.area_x_max), std::clamp(p.y(), c.area_y_min, c.area_y_max), yaw};
  }

  void Hide(const DatasetObjectConfig& o, int index) {
    // Behind the camera's wall, out of every view.
    const common::PlanarPose away{-40.0 - 3.0 * index, -40.0, 0.0};
    if (IsRobot(config, o.model)) {
      world.SetRobotPose(o.name, away);
    } else {
      world.SetStaticPose(o.name, away);
    }
  }

  void Place(const DatasetObjectConfig& o, const common::PlanarPose& p) {
    if (IsRobot(config, o.model)) {
      world.SetRobotPose(o.name, p);
    } else {
      world.SetStaticPose(o.name, p);
    }
  }

  RenderedSample Render(int seed) {
    const int stream = seed + config.seed_offset;
    RenderedSample out;
    out.seed = seed;
    world.Reset();
    appearance->Draw(StreamSeed(stream, 0, 2));
    world.Forward();  // the drawn camera pose, for the line-of-sight layout
    std::mt19937_64 rng(StreamSeed(stream, 0, 1));
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::vector<size_t> order(config.objects.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t i = 0; i < config.objects.size(); ++i) Hide(config.objects[i], static_cast<int>(i));
    for (size_t i : order) {
      const auto& o = config.objects[i];
      if (uni(rng) >= o.probability) continue;
      bool placed = false;
      for (int attempt = 0; attempt < 30 && !placed; ++attempt) {
        Place(o, DrawPose(rng));
        world.Forward();
        placed = world.DeepestPenetration() >= -0.005;
      }
      if (placed) {
        ++out.objects_placed;
      } else {
        Hide(o, static_cast<int>(i));
        world.Forward();
      }
    }

    sim::RenderedImages image, exact;
    colour.RenderRgbd(world.data(), camera, &image);
    labels.RenderDepthSegmentation(world.data(), camera, &exact);
    out.rgb = image.rgb;
    out.depth = exact.depth;
    const perception::CameraCalibration cal = sim::CameraCalibrationOf(world, camera, config.width, config.height);
    const mjModel* m = world.model();
    const Eigen::Vector3d camera_position = world.CameraPosition(camera);
    for (const auto& obj : detectable) {
      auto kp = sim::LabelKeypoints(world, exact, cal, obj, config.visibility);
      for (const auto& m : classes) {
        if (m.class_name == obj.class_name) {
          sim::CanonicaliseSymmetricLabels(sim::HalfTurnSymmetry(m), world.BodyPose(obj.body), camera_position, &kp);
        }
      }
      KeypointAnnotation a;
      a.instance = obj.instance;
      a.class_name = obj.class_name;
      double range_sum = 0.0;
      int in_frame = 0;
      for (const auto& l : kp) {
        const int v = l.visible ? 2 : (l.in_frame ? 1 : 0);
        a.keypoints.push_back(v ? l.uv.x() + 0.5 : 0.0);
        a.keypoints.push_back(v ? l.uv.y() + 0.5 : 0.0);
        a.keypoints.push_back(v);
        a.num_keypoints += v > 0;
        a.visible_keypoints += v == 2;
        if (l.in_frame) {
          range_sum += l.depth_m;
          ++in_frame;
        }
      }
      a.range_m = in_frame ? range_sum / in_frame : 0.0;
      // The visible mask's box and area, from the exact ids.
      int x0 = config.width, y0 = config.height, x1 = -1, y1 = -1, pixels = 0;
      for (int r = 0; r < exact.segmentation.rows; ++r) {
        const int* row = exact.segmentation.ptr<int>(r);
        for (int col = 0; col < exact.segmentation.cols; ++col) {
          const int g = row[col];
          if (g < 0 || world.InstanceOfBody(m->geom_bodyid[g]) != obj.body) continue;
          x0 = std::min(x0, col), x1 = std::max(x1, col), y0 = std::min(y0, r), y1 = std::max(y1, r);
          ++pixels;
        }
      }
      if (pixels) a.bbox = {double(x0), double(y0), double(x1 - x0 + 1), double(y1 - y0 + 1)};
      a.area = pixels;
      a.detectable = a.visible_keypoints >= config.min_visible_keypoints;
      if (a.num_keypoints > 0 || pixels > 0) out.annotations.push_back(std::move(a));
    }
    appearance->Restore();
    return out;
  }
};

KeypointDatasetRunner::KeypointDatasetRunner(const KeypointDatasetConfig& config, sim::GlContext& gl)
    : impl_(std::make_unique<Impl>(config, gl)) {}
KeypointDatasetRunner::~KeypointDatasetRunner() = default;
RenderedSample KeypointDatasetRunner::Render(int seed) { return impl_->Render(seed); }
const std::vector<perception::KeypointModel>& KeypointDatasetRunner::classes() const { return impl_->classes; }

}  // namespace scenarios
