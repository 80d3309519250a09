// Off-screen RGB, metric depth and instance segmentation of a MuJoCo camera. OSMesa (CPU, llvmpipe)
// by default; EGL where a GPU exists. One GL context per process (GlContext), created once by the
// caller and reused across frames, scenarios and seeds; one OffscreenRenderer per compiled model.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "perception/types.h"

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

class OffscreenRenderer {
 public:
  OffscreenRenderer(GlContext& gl, const mjModel* model, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Colour and depth from one pass.
  void RenderRgbd(const mjData* data, int camera_id, RenderedImages* out);
  // A second pass with MuJoCo's segmentation colouring (segid + 1 encoded in RGB).
  void RenderSegmentation(const mjData* data, int camera_id, RenderedImages* out);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void Render(const mjData* data, int camera_id, bool segmentation);

  const mjModel* model_;
  int width_, height_;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;
  cv::Mat rgb_buffer_;    // bottom-up, as GL returns it
  cv::Mat depth_buffer_;  // window-space z in [0, 1]
};

// Intrinsics of a MuJoCo camera at a resolution (square pixels; fovy from the MJCF) and its pose in
// the OpenCV optical convention. The only place where MuJoCo's camera frame (-z forward, y up) is
// converted to the optical frame (z forward, y down).
perception::CameraCalibration CameraCalibrationOf(const mjModel* model, const mjData* data, int camera_id,
                                                  int width, int height);

}  // namespace sim
