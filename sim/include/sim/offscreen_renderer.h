// Off-screen RGB, metric depth and instance segmentation of a MuJoCo camera. OSMesa (CPU, llvmpipe)
// by default; EGL where a GPU exists. One GL context per process (GlContext), created once by the
// caller and reused across frames, scenarios and seeds; one OffscreenRenderer per compiled model.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/types.h"
#include "sim/world.h"

namespace sim {

enum class GlBackend { kOsmesa, kEgl };
GlBackend ParseGlBackend(const std::string& name);  // "osmesa" | "egl"; throws std::invalid_argument

// Owns the process's GL context and makes it current. Not copyable; create exactly one.
class GlContext {
 public:
  GlContext(GlBackend backend, int max_width, int max_height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  GlBackend backend() const { return backend_; }
  int max_width() const { return max_width_; }
  int max_height() const { return max_height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  GlBackend backend_;
  int max_width_, max_height_;
};

struct RenderedImages {
  cv::Mat rgb;           // CV_8UC3, RGB, row 0 at the top
  cv::Mat depth;         // CV_32FC1, metres along the optical axis; 0 where nothing was hit
  cv::Mat segmentation;  // CV_32SC1, MuJoCo geom id per pixel, -1 for background
};

// How a renderer's framebuffer is made. MuJoCo's default offscreen buffer has 4 samples of multisampling: on
// llvmpipe that is most of a frame's cost, and a resolved segmentation buffer blends the id colours of
// neighbouring geoms at their edges into ids of neither. Renderers are single-sampled unless asked.
struct RendererOptions {
  int multisamples = 0;  // 0: none; 2, 4, 8...: the colour pass is antialiased (a scenario's `camera.multisamples`)
};

class OffscreenRenderer {
 public:
  OffscreenRenderer(GlContext& gl, const mjModel* model, int width, int height, RendererOptions options = {});
  OffscreenRenderer(GlContext& gl, const World& world, int width, int height, RendererOptions options = {})
      : OffscreenRenderer(gl, world.model(), width, height, options) {}
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Colour and depth from one pass.
  void RenderRgbd(const mjData* data, int camera_id, RenderedImages* out);
  // Depth alone, for consumers that read no colour (a depth camera's obstacle points, a simulated keypoint
  // detector's visibility test): one pass with lighting, textures and the colour read-back left out. The same
  // depth as RenderRgbd's (the same geometry and projection; tests/sim/offscreen_renderer_test.cc compares them).
  void RenderDepth(const mjData* data, int camera_id, RenderedImages* out);
  // Depth and segmentation from one pass: what a simulated detector reads, at the cost of the segmentation
  // pass alone. `out->rgb` is left as it was.
  void RenderDepthSegmentation(const mjData* data, int camera_id, RenderedImages* out);
  // A second pass with MuJoCo's segmentation colouring (segid + 1 encoded in RGB). With `only_geoms`
  // (a flag per model geom), every other geom is left out of the pass: the amodal (unoccluded)
  // silhouette of an object, as BOP's mask/ needs.
  void RenderSegmentation(const mjData* data, int camera_id, RenderedImages* out,
                          const std::vector<bool>* only_geoms = nullptr);
  // The same, of the world at its current state.
  void RenderRgbd(const World& world, int camera_id, RenderedImages* out) { RenderRgbd(world.data(), camera_id, out); }
  void RenderSegmentation(const World& world, int camera_id, RenderedImages* out,
                          const std::vector<bool>* only_geoms = nullptr) {
    RenderSegmentation(world.data(), camera_id, out, only_geoms);
  }
  void RenderDepth(const World& world, int camera_id, RenderedImages* out) { RenderDepth(world.data(), camera_id, out); }
  void RenderDepthSegmentation(const World& world, int camera_id, RenderedImages* out) {
    RenderDepthSegmentation(world.data(), camera_id, out);
  }
  // Scales the ambient, diffuse and specular light of every light (headlight included) and the emission
  // of every material in the colour pass: 1 renders the model as written; below 1 dims the scene, e.g. a
  // cell whose white fabric drops under a chroma key's threshold.
  void set_light_scale(double scale) { light_scale_ = scale; }
  double light_scale() const { return light_scale_; }

  int width() const { return width_; }
  int height() const { return height_; }
  int multisamples() const { return context_.offSamples; }

 private:
  enum class Read { kColour, kDepth, kColourAndDepth };
  void Render(const mjData* data, int camera_id, bool segmentation, Read read,
              const std::vector<bool>* only_geoms = nullptr);
  void ConvertDepth(RenderedImages* out) const;        // depth_buffer_ -> out->depth (metres, top row first)
  void ConvertSegmentation(RenderedImages* out) const;  // rgb_buffer_ ids -> out->segmentation

  const mjModel* model_;
  int width_, height_;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;
  cv::Mat rgb_buffer_;    // bottom-up, as GL returns it
  cv::Mat depth_buffer_;  // window-space z in [0, 1]
  double light_scale_ = 1.0;
};

// Intrinsics of a MuJoCo camera at a resolution (square pixels; fovy from the MJCF) and its pose in
// the OpenCV optical convention. The only place where MuJoCo's camera frame (-z forward, y up) is
// converted to the optical frame (z forward, y down).
perception::CameraCalibration CameraCalibrationOf(const mjModel* model, const mjData* data, int camera_id,
                                                  int width, int height);
// The same for a camera of the world at its current state.
inline perception::CameraCalibration CameraCalibrationOf(const World& world, int camera_id, int width, int height) {
  return CameraCalibrationOf(world.model(), world.data(), camera_id, width, height);
}

}  // namespace sim
