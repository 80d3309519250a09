#include "scenarios/dataset_cell/runner.h"

#include "scenarios/reporting/format.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "control/hemisphere_viewpoints.h"
#include "control/viewpoint_acquisition_planner.h"
#include "perception/dataset_annotator.h"
#include "scenarios/dataset_cell/export.h"
#include "scenarios/core/criteria.h"
#include "scenarios/core/stated_calibration.h"
#include "scenarios/core/stream_seed.h"
#include "scenarios/core/text_format.h"
#include "sim/depth_sensor_model.h"
#include "sim/frame_hash.h"
#include "sim/instance_geometry.h"
#include "sim/simulated_arm.h"
#include "sim/world.h"

namespace scenarios {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

std::array<int, 4> ToBop(const perception::PixelBox& b) {
  if (b.empty()) return {-1, -1, -1, -1};
  return {b.x, b.y, b.width - 1, b.height - 1};  // bop_toolkit's convention (dataset_export.h)
}

cv::Mat MaskOfGeoms(const cv::Mat& segmentation, const std::vector<bool>& is_part) {
  cv::Mat mask(segmentation.size(), CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < segmentation.rows; ++r) {
    const int* s = segmentation.ptr<int>(r);
    unsigned char* m = mask.ptr<unsigned char>(r);
    for (int c = 0; c < segmentation.cols; ++c) {
      if (s[c] >= 0 && is_part[s[c]]) m[c] = 255;
    }
  }
  return mask;
}

int ValidDepthCount(const cv::Mat& mask, const cv::Mat& depth) {
  int n = 0;
  for (int r = 0; r < mask.rows; ++r) {
    const unsigned char* m = mask.ptr<unsigned char>(r);
    const float* d = depth.ptr<float>(r);
    for (int c = 0; c < mask.cols; ++c) n += m[c] && d[c] > 0 && std::isfinite(d[c]);
  }
  return n;
}


// What a user looks at first: the image with the automatic mask outline and box (green) over the
// exact ones (magenta), and the refined 3D box (yellow).
std::string Thumbnail(const cv::Mat& rgb, const cv::Mat& auto_mask, const cv::Mat& gt_mask,
                      const perception::CameraIntrinsics& K, const Eigen::Isometry3d& X_camera_box,
                      const Eigen::Vector3d& size) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  auto outline = [&](const cv::Mat& mask, const cv::Scalar& colour) {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::drawContours(bgr, contours, -1, colour, 1);
    const cv::Rect r = cv::boundingRect(mask);
    if (r.area() > 0) cv::rectangle(bgr, r, colour, 1);
  };
  outline(gt_mask, cv::Scalar(255, 0, 255));
  outline(auto_mask, cv::Scalar(0, 200, 0));
  if (size.prod() > 0) {
    std::vector<cv::Point> px;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d c = X_camera_box * Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * size.x(),
                                                               (i & 2 ? 0.5 : -0.5) * size.y(),
                                                               (i & 4 ? 0.5 : -0.5) * size.z());
      const Eigen::Vector2d p = K.Project(c);
      px.emplace_back(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
    }
    for (int i = 0; i < 8; ++i) {
      for (int b = 1; b < 8; b <<= 1) {
        if (!(i & b)) cv::line(bgr, px[i], px[i | b], cv::Scalar(0, 220, 255), 1, cv::LINE_AA);
      }
    }
  }
  // Crop around the part (it fills a small share of the frame), then scale for the page.
  cv::Rect roi = cv::boundingRect(gt_mask) | cv::boundingRect(auto_mask);
  if (roi.area() == 0) roi = cv::Rect(0, 0, bgr.cols, bgr.rows);
  const int pad = std::max(roi.width, roi.height);
  roi = cv::Rect(roi.x - pad, roi.y - pad, roi.width + 2 * pad, roi.height + 2 * pad) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  cv::Mat crop;
  cv::resize(bgr(roi), crop, cv::Size(), 240.0 / std::max(roi.width, roi.height), 240.0 / std::max(roi.width, roi.height),
             cv::INTER_AREA);
  std::vector<unsigned char> png;
  cv::imencode(".png", crop, png);
  return report_format::Base64(png);
}

}  // namespace

struct DatasetRunner::Impl {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::OffscreenRenderer> renderer;
  std::unique_ptr<sim::SimulatedArm> arm;
  int camera_id = -1;
  Eigen::Isometry3d X_world_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_ee_camera_true = Eigen::Isometry3d::Identity();
  control::Ur5Kinematics kinematics;
  struct Part {
    std::string instance, label;
    int obj_id = 0;
    std::unique_ptr<sim::InstanceGeometry> geometry;
    std::vector<bool> is_part_geom;
    Eigen::Isometry3d X_world_parked = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d X_objref_body = Eigen::Isometry3d::Identity();  // body relative to the bottom-centre reference
  };
  std::vector<Part> parts;
  struct CasePlan {
    std::vector<control::Viewpoint> viewpoints;
    std::vector<bool> exported;  // false: a reference view added only for the three-view refinement
    int front = -1, top = -1, left = -1;  // indices into viewpoints
    Eigen::Isometry3d X_ee_camera_believed = Eigen::Isometry3d::Identity();
    control::JointVector joint_offset = control::JointVector::Zero();
    control::JointVector q_start = control::JointVector::Zero();
    control::AcquisitionPlan plan;
    std::vector<Eigen::Isometry3d> X_base_objref_true;  // per part, with its placement error
  };
  std::vector<CasePlan> plans;
};

DatasetRunner::DatasetRunner(const DatasetScenarioConfig& config, sim::GlContext& gl, bool ci)
    : impl_(std::make_unique<Impl>()), config_(config), parts_(ci ? config.ci_parts : config.parts) {
  sim::SceneSpec spec;
  spec.scene_file = config_.scene_file;
  for (const auto& p : parts_) {
    spec.static_objects.push_back({"part_" + p, (fs::path(config_.models_dir) / "connectors" / (p + ".xml")).string()});
  }
  sim::ArticulatedSpec arm;
  arm.name = config_.arm_model;
  arm.model_file = (fs::path(config_.models_dir) / "robots" / (config_.arm_model + ".xml")).string();
  arm.base_position = {config_.arm_base_world.x(), config_.arm_base_world.y(), config_.arm_base_world.z()};
  arm.tool_name = config_.tool_model;
  arm.tool_model_file = (fs::path(config_.models_dir) / "sensors" / (config_.tool_model + ".xml")).string();
  spec.articulated.push_back(arm);
  impl_->world = std::make_unique<sim::World>(spec);
  sim::World& w = *impl_->world;
  impl_->camera_id = w.CameraId(config_.tool_model + "/" + config_.camera_name);
  if (config_.width > gl.max_width() || config_.height > gl.max_height()) {
    throw ScenarioError(config_.file, "camera.width/height", "larger than the GL context");
  }
  impl_->renderer = std::make_unique<sim::OffscreenRenderer>(gl, w.model(), config_.width, config_.height,
                                                                   sim::RendererOptions{config_.multisamples});
  impl_->arm = std::make_unique<sim::SimulatedArm>(&w, config_.arm_model);
  impl_->X_world_base.translation() = config_.arm_base_world;
  // The true hand-eye transform is whatever the model's geometry says; the pipeline only ever sees a
  // calibrated estimate of it (with the scenario's hand-eye error).
  w.Forward();
  const Eigen::Isometry3d X_world_tool0 = w.BodyPose(w.Arm(config_.arm_model).flange_body);
  const auto cal = sim::CameraCalibrationOf(w.model(), w.data(), impl_->camera_id, config_.width, config_.height);
  impl_->X_ee_camera_true = X_world_tool0.inverse() * cal.X_world_camera;

  const std::vector<std::string>& all = config_.parts;
  for (const auto& p : parts_) {
    Impl::Part part;
    part.instance = "part_" + p;
    part.label = Upper(p);
    part.obj_id = 1 + static_cast<int>(std::find(all.begin(), all.end(), p) - all.begin());
    part.geometry = std::make_unique<sim::InstanceGeometry>(w, part.instance);
    part.is_part_geom.assign(w.model()->ngeom, false);
    for (int g : w.GeomsOf(part.instance)) part.is_part_geom[g] = true;
    part.X_world_parked = w.BodyPose(w.BodyId(part.instance));
    // The operator aligns the centre of the part's bottom face (+y is down in the object frame).
    const Eigen::AlignedBox3d& b = part.geometry->bounds();
    const Eigen::Vector3d bottom_centre(b.center().x(), b.max().y(), b.center().z());
    part.X_objref_body.translation() = -bottom_centre;
    impl_->parts.push_back(std::move(part));
  }
}

DatasetRunner::~DatasetRunner() = default;

void DatasetRunner::Prepare() {
  Impl& I = *impl_;
  I.plans.clear();
  const bool has_cases = config_.cases.size() > 1 || config_.cases[0].name != "nominal";
  for (size_t ci = 0; ci < config_.cases.size(); ++ci) {
    const DatasetCase& dc = config_.cases[ci];
    const std::string where = has_cases ? "cases[" + std::to_string(ci) + "]." : "";
    Impl::CasePlan cp;
    std::mt19937_64 rng(static_cast<uint64_t>(config_.seed) * 1000003ULL + ci * 7919ULL);
    // Draw every random number whatever the knob values, so that turning one knob does not move the others.
    const Eigen::Vector3d he_dir = RandomUnit(rng), he_axis = RandomUnit(rng);
    Eigen::Isometry3d E_he = Eigen::Isometry3d::Identity();
    E_he.translation() = dc.faults.hand_eye_translation_m * he_dir;
    E_he.linear() = Eigen::AngleAxisd(dc.faults.hand_eye_rotation_rad, he_axis).toRotationMatrix();
    cp.X_ee_camera_believed = I.X_ee_camera_true * E_he;
    std::bernoulli_distribution sign(0.5);
    for (int j = 0; j < 6; ++j) cp.joint_offset[j] = (sign(rng) ? 1 : -1) * dc.faults.joint_offset_rad;
    std::uniform_real_distribution<double> angle(0, 2 * M_PI);
    for (size_t p = 0; p < I.parts.size(); ++p) {
      const double a = angle(rng);
      const double s = sign(rng) ? 1 : -1;
      Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
      // Off the nominal point in the rack's plane (object x-z) and turned about the vertical (object y).
      E.translation() = dc.faults.placement_translation_m * Eigen::Vector3d(std::cos(a), 0, std::sin(a));
      E.linear() = Eigen::AngleAxisd(s * dc.faults.placement_rotation_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
      cp.X_base_objref_true.push_back(config_.X_base_object * E);
    }

    cp.viewpoints = control::GenerateHemisphereViewpoints(dc.viewpoints);
    cp.exported.assign(cp.viewpoints.size(), true);
    // The three orthographic reference views of the refinement (paper Fig. 6); captured for annotation
    // only when the viewpoint set lacks them.
    auto find_or_add = [&](double polar, double azimuth) {
      for (size_t i = 0; i < cp.viewpoints.size(); ++i) {
        const auto& v = cp.viewpoints[i];
        if (std::abs(v.polar_rad - polar) < 1e-6 && std::abs(std::remainder(v.azimuth_rad - azimuth, 2 * M_PI)) < 1e-6) {
          return static_cast<int>(i);
        }
      }
      control::Viewpoint v;
      v.index = static_cast<int>(cp.viewpoints.size());
      v.polar_rad = polar;
      v.azimuth_rad = azimuth;
      v.X_object_camera = control::CameraPoseOnHemisphere(dc.viewpoints.radius_m, azimuth, polar);
      cp.viewpoints.push_back(v);
      cp.exported.push_back(false);
      return v.index;
    };
    cp.front = find_or_add(0.0, 0.0);
    cp.top = find_or_add(M_PI / 2, 0.0);
    cp.left = find_or_add(M_PI / 2, 3 * M_PI / 2);

    control::AcquisitionPlanConfig pc;
    pc.permissible = config_.permissible;
    pc.motion = config_.motion;
    pc.hemisphere_radius_m = dc.viewpoints.radius_m;
    pc.clearance_rule = config_.clearance_rule;
    {
      const auto K0 = sim::CameraCalibrationOf(I.world->model(), I.world->data(), I.camera_id, config_.width,
                                               config_.height).intrinsics;
      pc.camera_hfov_rad = 2 * std::atan(0.5 * config_.width / K0.fx);
      pc.camera_vfov_rad = 2 * std::atan(0.5 * config_.height / K0.fy);
    }
    try {
      cp.q_start = control::StartConfigurationForViewpoint(I.kinematics, config_.X_base_object,
                                                           cp.viewpoints[cp.front].X_object_camera,
                                                           cp.X_ee_camera_believed, config_.permissible);
      cp.plan = control::PlanAcquisition(cp.viewpoints, config_.X_base_object, cp.X_ee_camera_believed, cp.q_start, pc);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(config_.file, where + "viewpoints", std::string("no plan: ") + e.what());
    }
    if (!cp.plan.ok) throw ScenarioError(config_.file, where + "viewpoints", cp.plan.message);

    // Every part must stay inside the image at every viewpoint, or its labels are cut off. Checked with
    // the true camera (hand-eye, joint offsets) and the true placement: what the camera will really see.
    const int W = config_.width, H = config_.height;
    const sim::World& w = *I.world;
    const auto K = sim::CameraCalibrationOf(w.model(), w.data(), I.camera_id, W, H).intrinsics;
    for (size_t p = 0; p < I.parts.size(); ++p) {
      const auto& part = I.parts[p];
      const Eigen::AlignedBox3d& b = part.geometry->bounds();
      for (const auto& pv : cp.plan.views) {
        const control::JointVector q_true = pv.q + cp.joint_offset;
        const Eigen::Isometry3d X_camera_body = (I.kinematics.Forward(q_true) * I.X_ee_camera_true).inverse() *
                                                cp.X_base_objref_true[p] * part.X_objref_body;
        for (int i = 0; i < 8; ++i) {
          const Eigen::Vector3d c = X_camera_body * Eigen::Vector3d(i & 1 ? b.max().x() : b.min().x(),
                                                                    i & 2 ? b.max().y() : b.min().y(),
                                                                    i & 4 ? b.max().z() : b.min().z());
          const Eigen::Vector2d px = K.Project(c);
          if (c.z() < 0.05 || px.x() < 0 || px.y() < 0 || px.x() > W - 1 || px.y() > H - 1) {
            const auto& v = cp.viewpoints[pv.viewpoint_index];
            std::ostringstream s;
            s << "part " << part.label << " leaves the image at viewpoint " << v.index << " (polar "
              << v.polar_rad * 180 / M_PI << " deg, azimuth " << v.azimuth_rad * 180 / M_PI
              << " deg): check object_pose and the viewpoint radius";
            throw ScenarioError(config_.file, where + "viewpoints", s.str());
          }
        }
      }
    }
    I.plans.push_back(std::move(cp));
  }
}

DatasetCaseResult DatasetRunner::RunCase(size_t index, const std::string& case_dir,
                                         const std::function<void(const std::string&)>& progress) {
  Impl& I = *impl_;
  const auto t_case = Clock::now();
  DatasetCaseResult result;
  const DatasetCase& dc = config_.cases.at(index);
  const Impl::CasePlan& cp = I.plans.at(index);
  result.name = dc.name;
  sim::World& w = *I.world;
  const int W = config_.width, H = config_.height;
  perception::DatasetAnnotator annotator(dc.annotation);
  const CalibrationError intrinsics_error =
      DrawCalibrationError(config_.calibration_error, detail::StreamSeed(config_.seed, static_cast<int>(index) + 1, 9));
  I.renderer->set_light_scale(dc.faults.light_scale);

  const fs::path root(case_dir);
  const fs::path bop = root / "bop", gt = root / "ground_truth", yolo = root / "yolo", clouds = root / "point_clouds";
  double render_ms = 0, annotate_ms = 0, storage_ms = 0;
  sim::FrameHash frames_hash;
  int samples = 0;
  try {
    for (const auto& d : {bop, gt, yolo / "labels", yolo / "images", clouds, root / "coco"}) fs::create_directories(d);
    CocoWriter coco;
    std::vector<BopModel> models_auto, models_gt;
    std::vector<std::string> yolo_names;
    for (const auto& p : config_.parts) yolo_names.push_back(Upper(p));
    for (size_t k = 0; k < config_.parts.size(); ++k) coco.AddCategory(static_cast<int>(k) + 1, Upper(config_.parts[k]));
    std::ostringstream yolo_list;
    bool camera_written = false;

    for (size_t pi = 0; pi < I.parts.size(); ++pi) {
      const auto t_part = Clock::now();
      Impl::Part& part = I.parts[pi];
      const Eigen::Isometry3d X_world_body = I.X_world_base * cp.X_base_objref_true[pi] * part.X_objref_body;
      w.SetStaticPose(part.instance, X_world_body);
      I.arm->SetJointOffsets(cp.joint_offset);
      I.arm->TeleportTo(cp.q_start);
      const Eigen::AlignedBox3d& bounds = part.geometry->bounds();
      Eigen::Isometry3d X_body_gc = Eigen::Isometry3d::Identity();  // geometric centre of the part
      X_body_gc.translation() = bounds.center();

      struct View {
        int viewpoint;
        bool exported;
        perception::ViewCapture capture;
        perception::ViewAnnotation annotation;
        cv::Mat gt_visib, gt_all;
        Eigen::Isometry3d X_camera_gc_true, X_base_camera_true, X_base_camera_believed;
        perception::CameraIntrinsics intrinsics_true;
      };
      std::vector<View> views;
      PartLabelSummary summary;
      summary.part = part.label;
      for (const auto& pv : cp.plan.views) {
        const sim::ArmMoveResult moved = I.arm->Execute(pv.move_from_previous);
        if (moved.failure) throw std::runtime_error("part " + part.label + ", viewpoint " + std::to_string(pv.viewpoint_index) + ": " + *moved.failure);
        summary.acquisition_s += moved.motion_s + moved.settle_s;
        w.Forward();
        View v;
        v.viewpoint = pv.viewpoint_index;
        v.exported = cp.exported[pv.viewpoint_index];
        auto t0 = Clock::now();
        sim::RenderedImages img, amodal;
        I.renderer->RenderRgbd(w.data(), I.camera_id, &img);
        I.renderer->RenderSegmentation(w.data(), I.camera_id, &img);
        I.renderer->RenderSegmentation(w.data(), I.camera_id, &amodal, &part.is_part_geom);
        render_ms += MsSince(t0);
        if (frames_hash.Wants()) {
          for (const cv::Mat* m : {&img.rgb, &img.depth, &img.segmentation, &amodal.segmentation}) frames_hash.Add(*m);
          frames_hash.EndFrame();
        }
        const auto cal = sim::CameraCalibrationOf(w.model(), w.data(), I.camera_id, W, H);
        const uint64_t noise_seed = (static_cast<uint64_t>(config_.seed) << 40) ^ (index << 32) ^ (pi << 16) ^ pv.viewpoint_index;
        v.capture.frame.rgb = img.rgb;
        v.capture.frame.depth = sim::ApplyDepthNoise(img.depth, config_.depth_noise, cal.intrinsics.fx, noise_seed);
        v.capture.intrinsics = StatedIntrinsics(cal.intrinsics, intrinsics_error);  // what the annotation is told
        v.intrinsics_true = cal.intrinsics;
        v.X_base_camera_believed = I.kinematics.Forward(pv.q) * cp.X_ee_camera_believed;
        v.capture.X_camera_object_nominal = v.X_base_camera_believed.inverse() * config_.X_base_object;
        v.gt_visib = MaskOfGeoms(img.segmentation, part.is_part_geom);
        v.gt_all = MaskOfGeoms(amodal.segmentation, part.is_part_geom);
        v.X_camera_gc_true = cal.X_world_camera.inverse() * w.BodyPose(w.BodyId(part.instance)) * X_body_gc;
        v.X_base_camera_true = I.X_world_base.inverse() * cal.X_world_camera;
        t0 = Clock::now();
        v.annotation = annotator.AnnotateView(v.capture);
        annotate_ms += MsSince(t0);
        views.push_back(std::move(v));
      }

      // Three-view refinement (paper Sec. 5.3-5.4) and the fused cloud (Sec. 4.3 step 5).
      auto t0 = Clock::now();
      std::vector<perception::ViewBox> refs;
      for (int r : {cp.front, cp.top, cp.left}) {
        for (const auto& v : views) {
          if (v.viewpoint == r) refs.push_back({v.annotation.box, v.capture.intrinsics, v.capture.X_camera_object_nominal});
        }
      }
      const perception::ObjectBoxEstimate box = annotator.EstimateBox(refs);
      std::vector<perception::ViewAnnotation> annotations;
      for (const auto& v : views) annotations.push_back(v.annotation);
      annotator.Finalise(box, &annotations);
      for (size_t i = 0; i < views.size(); ++i) views[i].annotation = annotations[i];
      annotate_ms += MsSince(t0);
      std::vector<perception::ViewCapture> caps;
      std::vector<perception::ViewAnnotation> anns;
      for (const auto& v : views) {
        if (v.annotation.box.empty()) continue;
        caps.push_back(v.capture);
        anns.push_back(v.annotation);
      }
      const perception::ObjectPointCloud cloud = annotator.FuseCloud(caps, anns);

      // Score against ground truth.
      summary.box_ok = box.ok;
      const Eigen::Vector3d size_true = bounds.sizes();
      summary.box3d_size_err_mm = box.ok ? (box.size_m - size_true).cwiseAbs().maxCoeff() * 1e3 : std::nan("");
      std::vector<double> dist;
      std::vector<Eigen::Vector3d> cloud_gc;
      for (const auto& p : cloud.points) {
        const Eigen::Vector3d q = p.cast<double>();
        cloud_gc.push_back(q);
        dist.push_back(std::abs(part.geometry->SignedDistance(X_body_gc * q)) * 1e3);
      }
      double s = 0;
      for (double d : dist) s += d;
      summary.cloud_points = static_cast<int>(dist.size());
      summary.cloud_to_model_mm_mean = dist.empty() ? std::nan("") : s / dist.size();
      summary.cloud_to_model_mm_p95 = Percentile(dist, 0.95);
      std::vector<Eigen::Vector3d> viewable;  // every face but the back one, which no viewpoint sees
      for (const auto& sample : part.geometry->SampleSurface(0.001)) {
        if (sample.normal.z() <= 0.01) viewable.push_back(X_body_gc.inverse() * sample.point);
      }
      summary.cloud_coverage = SurfaceCoverage(viewable, cloud_gc, 0.0015);

      const fs::path scene = fs::path("train") / cv::format("%06d", part.obj_id);
      BopSceneWriterOptions auto_opt, gt_opt;
      auto_opt.scene_dir = (bop / scene).string();
      gt_opt.scene_dir = (gt / scene).string();
      gt_opt.write_rgb = gt_opt.write_depth = false;  // the images are the dataset's; only labels differ
      BopSceneWriter auto_writer(auto_opt), gt_writer(gt_opt);
      int worst_view = -1;
      double worst_iou = 2;
      for (const auto& v : views) {
        const auto& vp = cp.viewpoints[v.viewpoint];
        ImageLabelError e;
        e.part = part.label;
        e.view = v.viewpoint;
        e.polar_deg = vp.polar_rad * 180 / M_PI;
        e.azimuth_deg = vp.azimuth_rad * 180 / M_PI;
        e.labelled = !v.annotation.box.empty();
        e.visible_px = cv::countNonZero(v.gt_visib);
        e.mask_iou = perception::MaskIoU(v.annotation.mask, v.gt_visib);
        e.bbox_iou = perception::BoxIoU(v.annotation.box, perception::MaskBoundingBox(v.gt_visib));
        e.trans_err_nominal_mm = TranslationErrorM(v.annotation.X_camera_object_nominal, v.X_camera_gc_true) * 1e3;
        e.trans_err_refined_mm = TranslationErrorM(v.annotation.X_camera_object_refined, v.X_camera_gc_true) * 1e3;
        e.rot_err_deg = RotationErrorRad(v.annotation.X_camera_object_refined, v.X_camera_gc_true) * 180 / M_PI;
        e.box3d_iou = box.ok ? OrientedBoxIoU({v.X_camera_gc_true, size_true}, {v.annotation.X_camera_object_refined, box.size_m}) : 0.0;
        if (!v.exported) continue;  // reference-only views are not samples
        if (e.mask_iou < worst_iou) {
          worst_iou = e.mask_iou;
          worst_view = v.viewpoint;
        }
        result.images.push_back(e);
        ++summary.samples;

        t0 = Clock::now();
        const int im_id = v.viewpoint;
        DatasetImage di;
        di.im_id = im_id;
        di.rgb = v.capture.frame.rgb;
        di.depth = v.capture.frame.depth;
        di.intrinsics = v.capture.intrinsics;
        di.X_camera_world = v.X_base_camera_believed.inverse();  // "world" = robot base, as the robot knows it
        ObjectLabel la;
        la.obj_id = part.obj_id;
        la.X_camera_object = v.annotation.X_camera_object_refined;
        la.bbox_obj = la.bbox_visib = ToBop(v.annotation.box);
        la.px_count_all = la.px_count_visib = cv::countNonZero(v.annotation.mask);
        la.px_count_valid = ValidDepthCount(v.annotation.mask, di.depth);
        la.visib_fract = la.px_count_all > 0 ? 1.0 : 0.0;
        la.mask = la.mask_visib = v.annotation.mask;
        la.box3d_size = box.ok ? box.size_m : Eigen::Vector3d::Zero();
        di.objects.push_back(la);
        auto_writer.Add(di);

        DatasetImage dg = di;
        dg.intrinsics = v.intrinsics_true;
        dg.X_camera_world = v.X_base_camera_true.inverse();
        ObjectLabel lg;
        lg.obj_id = part.obj_id;
        lg.X_camera_object = v.X_camera_gc_true;
        lg.bbox_obj = ToBop(perception::MaskBoundingBox(v.gt_all));
        lg.bbox_visib = ToBop(perception::MaskBoundingBox(v.gt_visib));
        lg.px_count_all = cv::countNonZero(v.gt_all);
        lg.px_count_visib = e.visible_px;
        lg.px_count_valid = ValidDepthCount(v.gt_all, di.depth);
        lg.visib_fract = lg.px_count_all > 0 ? static_cast<double>(lg.px_count_visib) / lg.px_count_all : 0.0;
        lg.mask = v.gt_all;
        lg.mask_visib = v.gt_visib;
        lg.box3d_size = size_true;
        dg.objects = {lg};
        gt_writer.Add(dg);

        const std::string rgb_rel = (scene / "rgb" / cv::format("%06d.png", im_id)).string();
        if (e.labelled) {
          const int image_id = coco.AddImage(rgb_rel, W, H);
          coco.AddAnnotation(image_id, part.obj_id, v.annotation.mask);
        } else {
          coco.AddImage(rgb_rel, W, H);
        }
        const std::string stem = cv::format("%06d_%06d", part.obj_id, im_id);
        std::vector<YoloBox> yb;
        if (e.labelled) {
          const auto& b = v.annotation.box;
          yb.push_back({part.obj_id - 1, static_cast<double>(b.x), static_cast<double>(b.y),
                        static_cast<double>(b.width), static_cast<double>(b.height)});
        }
        WriteYoloLabels((yolo / "labels" / (stem + ".txt")).string(), W, H, yb);
        const fs::path link = yolo / "images" / (stem + ".png");
        fs::remove(link);
        fs::create_symlink(fs::path("../../bop") / rgb_rel, link);
        yolo_list << "./images/" << stem << ".png\n";  // "./": relative to train.txt (dataset_export.h)
        storage_ms += MsSince(t0);
        ++samples;
      }
      t0 = Clock::now();
      auto_writer.Finish();
      gt_writer.Finish();
      perception::WritePly((clouds / (part.label + ".ply")).string(), cloud);
      storage_ms += MsSince(t0);
      if (!camera_written && !views.empty()) {
        WriteBopCameraJson((bop / "camera.json").string(), views.front().capture.intrinsics, 0.1);
        WriteBopCameraJson((gt / "camera.json").string(), views.front().intrinsics_true, 0.1);
        camera_written = true;
      }
      // Object models in the labels' object frame: what the automatic pipeline knows (its refined 3D box,
      // centred) and the part's exact shape, moved from the body frame to its geometric centre.
      if (box.ok) models_auto.push_back({part.obj_id, BoxModelMesh(box.size_m)});
      {
        const sim::TriangleMesh exact = part.geometry->Mesh();
        const Eigen::Isometry3d X_gc_body = X_body_gc.inverse();
        BopModel m{part.obj_id, {}};
        for (const auto& p : exact.vertices) m.mesh.vertices.push_back(X_gc_body * p);
        for (const auto& n : exact.normals) m.mesh.normals.push_back(X_gc_body.linear() * n);
        m.mesh.triangles = exact.triangles;
        models_gt.push_back(std::move(m));
      }

      // Thumbnails: the front view of the first parts and this part's worst image.
      for (const auto& v : views) {
        const bool first_parts_front = pi < 4 && v.viewpoint == cp.front;
        if (!(first_parts_front || (v.viewpoint == worst_view && worst_iou < 0.9))) continue;
        const auto& vp = cp.viewpoints[v.viewpoint];
        std::ostringstream cap;
        cap.precision(3);
        cap << part.label << " view " << v.viewpoint << " (polar " << vp.polar_rad * 180 / M_PI << ", azimuth "
            << vp.azimuth_rad * 180 / M_PI << "): mask IoU " << perception::MaskIoU(v.annotation.mask, v.gt_visib)
            << "; green automatic, magenta exact, yellow refined 3D box";
        result.thumbnails.push_back({{"part", part.label}, {"view", v.viewpoint}, {"caption", cap.str()},
                                     {"png_base64", Thumbnail(v.capture.frame.rgb, v.annotation.mask, v.gt_visib,
                                                              v.capture.intrinsics, v.annotation.X_camera_object_refined,
                                                              box.ok ? box.size_m : Eigen::Vector3d::Zero())}});
      }

      std::vector<ImageLabelError> mine;
      for (const auto& e : result.images) {
        if (e.part == part.label) mine.push_back(e);
      }
      result.per_class[part.label] = AggregateLabelErrors(mine, {summary});
      result.parts.push_back(summary);
      w.SetStaticPose(part.instance, part.X_world_parked);
      if (progress) {
        std::ostringstream s;
        s.precision(3);
        s << "[" << dc.name << "] part " << pi + 1 << "/" << I.parts.size() << " " << part.label << ": "
          << summary.samples << " images, mask IoU " << result.per_class[part.label]["mask_iou_mean"]
          << ", refined pose error " << result.per_class[part.label]["trans_err_refined_mm_mean"] << " mm, "
          << std::chrono::duration<double>(Clock::now() - t_part).count() << " s";
        progress(s.str());
      }
    }
    WriteBopModels(bop.string(), models_auto);
    WriteBopModels(gt.string(), models_gt);
    coco.Write((root / "coco" / "annotations.json").string());
    WriteFileAtomically((yolo / "train.txt").string(), yolo_list.str());
    // No `path`: Ultralytics then roots the dataset at data.yaml's folder, wherever the dataset is moved
    // (an absolute path written now would name the staging folder DIR.partial).
    WriteYoloDataYaml((yolo / "data.yaml").string(), "", "train.txt", "train.txt", yolo_names);
    result.completed = true;
  } catch (const std::exception& e) {
    result.completed = false;
    result.failure_reason = e.what();
  }
  result.overall = AggregateLabelErrors(result.images, result.parts);
  const double n = std::max(samples, 1);
  result.overall["render_ms_per_sample"] = render_ms / n;
  result.overall["annotation_ms_per_sample"] = annotate_ms / n;
  result.overall["storage_ms_per_sample"] = storage_ms / n;
  result.criteria = EvaluateCriteria(dc.criteria, result.overall);
  result.passed = result.completed && std::all_of(result.criteria.begin(), result.criteria.end(),
                                                  [](const Criterion& c) { return c.passed; });
  result.wall_s = std::chrono::duration<double>(Clock::now() - t_case).count();
  result.frames_hash = frames_hash.Hex();
  return result;
}

}  // namespace scenarios
