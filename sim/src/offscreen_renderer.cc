#include "sim/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#ifdef TESTBED_WITH_EGL
#include <EGL/egl.h>
#endif

namespace sim {

GlBackend ParseGlBackend(const std::string& name) {
  if (name == "osmesa") return GlBackend::kOsmesa;
  if (name == "egl") return GlBackend::kEgl;
  throw std::invalid_argument("unknown GL backend '" + name + "' (expected osmesa or egl)");
}

struct GlContext::Impl {
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> osmesa_buffer;
#ifdef TESTBED_WITH_EGL
  EGLDisplay egl_display = EGL_NO_DISPLAY;
  EGLContext egl_context = EGL_NO_CONTEXT;
#endif
};

GlContext::GlContext(GlBackend backend, int max_width, int max_height)
    : impl_(std::make_unique<Impl>()), backend_(backend), max_width_(max_width), max_height_(max_height) {
  if (backend == GlBackend::kOsmesa) {
    impl_->osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (!impl_->osmesa) throw std::runtime_error("OSMesa: cannot create a context");
    // MuJoCo renders into its own offscreen framebuffer; this window buffer only has to exist.
    impl_->osmesa_buffer.resize(static_cast<size_t>(max_width) * max_height * 4);
    if (!OSMesaMakeCurrent(impl_->osmesa, impl_->osmesa_buffer.data(), GL_UNSIGNED_BYTE, max_width, max_height)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
    return;
  }
#ifdef TESTBED_WITH_EGL
  impl_->egl_display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (impl_->egl_display == EGL_NO_DISPLAY || !eglInitialize(impl_->egl_display, nullptr, nullptr)) {
    throw std::runtime_error("EGL: no display could be initialised");
  }
  const EGLint config_attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                   EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config;
  EGLint n = 0;
  if (!eglChooseConfig(impl_->egl_display, config_attribs, &config, 1, &n) || n < 1) {
    throw std::runtime_error("EGL: no suitable config");
  }
  eglBindAPI(EGL_OPENGL_API);
  impl_->egl_context = eglCreateContext(impl_->egl_display, config, EGL_NO_CONTEXT, nullptr);
  if (impl_->egl_context == EGL_NO_CONTEXT ||
      !eglMakeCurrent(impl_->egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->egl_context)) {
    throw std::runtime_error("EGL: cannot create or make current a context");
  }
#else
  throw std::runtime_error("EGL backend not built: configure with -DTESTBED_WITH_EGL=ON");
#endif
}

GlContext::~GlContext() {
  if (impl_->osmesa) OSMesaDestroyContext(impl_->osmesa);
#ifdef TESTBED_WITH_EGL
  if (impl_->egl_context != EGL_NO_CONTEXT) eglDestroyContext(impl_->egl_display, impl_->egl_context);
  if (impl_->egl_display != EGL_NO_DISPLAY) eglTerminate(impl_->egl_display);
#endif
}

OffscreenRenderer::OffscreenRenderer(GlContext& gl, const mjModel* model, int width, int height,
                                     RendererOptions options)
    : model_(model), width_(width), height_(height) {
  if (options.multisamples < 0) throw std::invalid_argument("multisamples must be >= 0");
  if (width > model->vis.global.offwidth || height > model->vis.global.offheight) {
    throw std::invalid_argument("render size " + std::to_string(width) + "x" + std::to_string(height) +
                                " exceeds the scene's <visual><global offwidth/offheight> (" +
                                std::to_string(model->vis.global.offwidth) + "x" +
                                std::to_string(model->vis.global.offheight) + ")");
  }
  if (width > gl.max_width() || height > gl.max_height()) {
    throw std::invalid_argument("render size exceeds the GL context's size");
  }
  mjv_defaultScene(&scene_);
  mjv_makeScene(model, &scene_, 2000);
  mjr_defaultContext(&context_);
  // mjr_makeContext reads the sample count from the model's <visual><quality offsamples>; a shallow copy of the
  // struct carries this renderer's count without touching the caller's model (its arrays are read, not owned).
  mjModel sampled = *model;
  sampled.vis.quality.offsamples = options.multisamples;
  mjr_makeContext(&sampled, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo: offscreen buffer unavailable");
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;
  // Shadows cost ~4x on llvmpipe (74 ms vs 17 ms a frame at 640x480); scenes render without them.
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  rgb_buffer_.create(height, width, CV_8UC3);
  depth_buffer_.create(height, width, CV_32FC1);
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::Render(const mjData* data, int camera_id, bool segmentation, Read read,
                               const std::vector<bool>* only_geoms) {
  // Several renderers may share the process's one GL context: bind this one's framebuffer each time.
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  camera_.fixedcamid = camera_id;
  scene_.flags[mjRND_SEGMENT] = segmentation;
  scene_.flags[mjRND_IDCOLOR] = segmentation;
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (only_geoms) {
    // Keep segids consistent with the kept geoms: RenderSegmentation maps segid -> scene_.geoms[segid].
    int kept = 0;
    for (int i = 0; i < scene_.ngeom; ++i) {
      const mjvGeom& g = scene_.geoms[i];
      const bool keep = g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < static_cast<int>(only_geoms->size()) &&
                        (*only_geoms)[g.objid];
      if (keep) {
        scene_.geoms[kept] = g;
        scene_.geoms[kept].segid = kept;
        ++kept;
      }
    }
    scene_.ngeom = kept;
  }
  if (!segmentation && light_scale_ != 1.0) {
    const float s = static_cast<float>(light_scale_);
    for (int i = 0; i < scene_.nlight; ++i) {
      for (int k = 0; k < 3; ++k) {
        scene_.lights[i].ambient[k] *= s;
        scene_.lights[i].diffuse[k] *= s;
        scene_.lights[i].specular[k] *= s;
      }
    }
    // Emissive materials stand in for light bounced around the scene (MuJoCo has no global illumination),
    // so they dim with the lights.
    for (int i = 0; i < scene_.ngeom; ++i) scene_.geoms[i].emission *= s;
  }
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  // Only what is read is copied back: on llvmpipe each read-back is a pass over the whole framebuffer.
  mjr_readPixels(read == Read::kDepth ? nullptr : rgb_buffer_.ptr<unsigned char>(),
                 read == Read::kColour ? nullptr : depth_buffer_.ptr<float>(), viewport, &context_);
}

void OffscreenRenderer::RenderRgbd(const mjData* data, int camera_id, RenderedImages* out) {
  Render(data, camera_id, false, Read::kColourAndDepth);
  cv::flip(rgb_buffer_, out->rgb, 0);
  ConvertDepth(out);
}

void OffscreenRenderer::RenderDepth(const mjData* data, int camera_id, RenderedImages* out) {
  // The segmentation colouring draws without lighting or textures: the cheapest pass that writes the same depth.
  Render(data, camera_id, true, Read::kDepth);
  ConvertDepth(out);
}

void OffscreenRenderer::RenderDepthSegmentation(const mjData* data, int camera_id, RenderedImages* out) {
  Render(data, camera_id, true, Read::kColourAndDepth);
  ConvertDepth(out);
  ConvertSegmentation(out);
}

void OffscreenRenderer::ConvertDepth(RenderedImages* out) const {
  // Window-space z -> metric depth along the optical axis, for MuJoCo's perspective projection
  // with near = znear * extent and far = zfar * extent.
  const double extent = model_->stat.extent;
  const float znear = static_cast<float>(model_->vis.map.znear * extent);
  const float zfar = static_cast<float>(model_->vis.map.zfar * extent);
  out->depth.create(height_, width_, CV_32FC1);
  for (int r = 0; r < height_; ++r) {
    const float* src = depth_buffer_.ptr<float>(height_ - 1 - r);
    float* dst = out->depth.ptr<float>(r);
    for (int c = 0; c < width_; ++c) {
      const float d = src[c];
      dst[c] = d >= 1.0f ? 0.0f : znear * zfar / (zfar - d * (zfar - znear));
    }
  }
}

void OffscreenRenderer::RenderSegmentation(const mjData* data, int camera_id, RenderedImages* out,
                                           const std::vector<bool>* only_geoms) {
  Render(data, camera_id, true, Read::kColour, only_geoms);
  ConvertSegmentation(out);
}

void OffscreenRenderer::ConvertSegmentation(RenderedImages* out) const {
  out->segmentation.create(height_, width_, CV_32SC1);
  for (int r = 0; r < height_; ++r) {
    const unsigned char* src = rgb_buffer_.ptr<unsigned char>(height_ - 1 - r);
    int* dst = out->segmentation.ptr<int>(r);
    for (int c = 0; c < width_; ++c) {
      const int segid = src[3 * c] + 256 * src[3 * c + 1] + 65536 * src[3 * c + 2] - 1;
      int geom = -1;
      if (segid >= 0 && segid < scene_.ngeom && scene_.geoms[segid].objtype == mjOBJ_GEOM) {
        geom = scene_.geoms[segid].objid;
      }
      dst[c] = geom;
    }
  }
}

perception::CameraCalibration CameraCalibrationOf(const mjModel* model, const mjData* data, int camera_id,
                                                  int width, int height) {
  perception::CameraCalibration cal;
  auto& K = cal.intrinsics;
  K.width = width;
  K.height = height;
  const double fovy = model->cam_fovy[camera_id] * M_PI / 180.0;
  K.fy = 0.5 * height / std::tan(0.5 * fovy);
  K.fx = K.fy;
  // GL maps the image edges to NDC -1 and +1, so the principal point lies between the two centre
  // pixels: (W/2 - 0.5, H/2 - 0.5) with OpenCV's pixel-centre convention.
  K.cx = 0.5 * width - 0.5;
  K.cy = 0.5 * height - 0.5;
  const mjtNum* p = data->cam_xpos + 3 * camera_id;
  const mjtNum* R = data->cam_xmat + 9 * camera_id;
  Eigen::Matrix3d R_world_mjcam;
  R_world_mjcam << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  const Eigen::Matrix3d R_mjcam_optical = Eigen::Vector3d(1, -1, -1).asDiagonal();
  cal.X_world_camera.linear() = R_world_mjcam * R_mjcam_optical;
  cal.X_world_camera.translation() << p[0], p[1], p[2];
  return cal;
}

}  // namespace sim
