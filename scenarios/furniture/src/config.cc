#include "scenarios/furniture/config.h"
#include "scenarios/furniture/scoring.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "scenarios/core/yaml_fields.h"

namespace scenarios {
namespace fs = std::filesystem;

namespace {

using yaml_detail::Fields;

Range ReadRange(Fields& f, const std::string& key, double scale, bool required, double def = 0.0) {
  if (!f.Has(key)) {
    if (required) f.Fail(f.Path(key), "required field missing");
    return {def, def};
  }
  const YAML::Node n = f.Node(key);
  try {
    if (n.IsScalar()) {
      const double v = n.as<double>() * scale;
      return {v, v};
    }
    if (n.IsSequence() && n.size() == 2) {
      Range r{n[0].as<double>() * scale, n[1].as<double>() * scale};
      if (r.min > r.max) f.Fail(f.Path(key), "range [min, max] has min > max");
      return r;
    }
  } catch (const YAML::Exception&) {
  }
  f.Fail(f.Path(key), "expected a number or a [min, max] range");
}

PoseRange ReadPoseRange(const std::string& file, const std::string& path, const YAML::Node& n) {
  Fields f(file, path, n, {"x", "y", "yaw_deg"});
  PoseRange p;
  p.x = ReadRange(f, "x", 1.0, true);
  p.y = ReadRange(f, "y", 1.0, true);
  p.yaw = ReadRange(f, "yaw_deg", common::kPi / 180.0, false);
  return p;
}

common::PlanarPose ReadPose(const std::string& file, const std::string& path, const YAML::Node& n) {
  const PoseRange r = ReadPoseRange(file, path, n);
  if (r.x.min != r.x.max || r.y.min != r.y.max || r.yaw.min != r.yaw.max) {
    throw ScenarioError(file, path, "a waypoint is a fixed pose, not a range");
  }
  return {r.x.min, r.y.min, common::WrapAngle(r.yaw.min)};
}

void ReadDetector(Fields f, FurnitureScenarioConfig* c) {
  c->detector_kind = yaml_detail::ReadParsed(f, "kind", "simulated", ParseDetectorKind);
  sim::SimulatedKeypointDetectorConfig* d = &c->detector;
  const bool learned = c->detector_kind == DetectorKind::kLearned;
  // Each kind's own keys only: a simulated error rate on a learned detector would silently do nothing.
  for (const char* key : {"pixel_noise_px", "keypoint_miss_rate", "far_range_start_m", "keypoint_miss_rate_per_m",
                          "far_pixel_noise_per_m", "instance_miss_rate", "class_confusion_rate",
                          "false_instances_per_frame"}) {
    if (learned && f.Has(key)) f.Fail(f.Path(key), "is a simulated detector's setting (detector.kind is learned)");
  }
  for (const char* key : {"model", "centre_threshold", "keypoint_threshold", "snap_radius_cells"}) {
    if (!learned && f.Has(key)) f.Fail(f.Path(key), "is a learned detector's setting (set detector.kind: learned)");
  }
  if (learned) {
    auto& l = c->learned_detector;
    l.model_card = (fs::path(f.file()).parent_path() / f.Required<std::string>("model")).lexically_normal().string();
    if (!yaml_detail::IsRegularFile(l.model_card)) f.Fail(f.Path("model"), "no such file: " + l.model_card);
    l.decoder.centre_threshold = f.Rate("centre_threshold", l.decoder.centre_threshold);
    l.decoder.keypoint_threshold = f.Rate("keypoint_threshold", l.decoder.keypoint_threshold);
    l.decoder.snap_radius_cells = f.Positive("snap_radius_cells", l.decoder.snap_radius_cells);
  }
  d->pixel_noise_px = f.NonNegative("pixel_noise_px", d->pixel_noise_px);
  d->keypoint_miss_rate = f.Rate("keypoint_miss_rate", d->keypoint_miss_rate);
  d->far_range_start_m = f.NonNegative("far_range_start_m", d->far_range_start_m);
  d->keypoint_miss_rate_per_m = f.NonNegative("keypoint_miss_rate_per_m", d->keypoint_miss_rate_per_m);
  d->far_pixel_noise_per_m = f.NonNegative("far_pixel_noise_per_m", d->far_pixel_noise_per_m);
  d->instance_miss_rate = f.Rate("instance_miss_rate", d->instance_miss_rate);
  d->class_confusion_rate = f.Rate("class_confusion_rate", d->class_confusion_rate);
  d->false_instances_per_frame = f.NonNegative("false_instances_per_frame", d->false_instances_per_frame);
  d->visibility_depth_tolerance_m = f.Positive("visibility_depth_tolerance_m", d->visibility_depth_tolerance_m);
  f.Optional("min_visible_keypoints", &d->min_visible_keypoints);
  if (d->min_visible_keypoints < 3) f.Fail(f.Path("min_visible_keypoints"), "must be >= 3 (a pose needs 3 points)");
}

void ReadPerception(Fields f, perception::KeypointPoseEstimatorConfig* e, perception::TrackerConfig* t) {
  if (f.Has("registration")) {
    Fields r(f.file(), f.Path("registration"), f.Node("registration"), {"noise_bound_m", "min_inliers"});
    e->registration.noise_bound_m = r.Positive("noise_bound_m", e->registration.noise_bound_m);
    r.Optional("min_inliers", &e->registration.min_inliers);
    if (e->registration.min_inliers < 3) r.Fail(r.Path("min_inliers"), "must be >= 3");
  }
  if (f.Has("lifting")) {
    Fields l(f.file(), f.Path("lifting"), f.Node("lifting"), {"window_radius_px", "min_depth_m", "max_depth_m", "front_surface_m"});
    l.Optional("window_radius_px", &e->lifting.window_radius_px);
    if (e->lifting.window_radius_px < 0) l.Fail(l.Path("window_radius_px"), "must be >= 0");
    e->lifting.min_depth_m = l.NonNegative("min_depth_m", e->lifting.min_depth_m);
    e->lifting.max_depth_m = l.Positive("max_depth_m", e->lifting.max_depth_m);
    e->lifting.front_surface_m = l.NonNegative("front_surface_m", e->lifting.front_surface_m);
  }
  e->min_keypoint_score = f.Rate("min_keypoint_score", e->min_keypoint_score);
  e->max_tilt_rad = common::DegToRad(f.Positive("max_tilt_deg", common::RadToDeg(e->max_tilt_rad)));
  if (f.Has("tracker")) {
    Fields k(f.file(), f.Path("tracker"), f.Node("tracker"),
             {"max_speed_mps", "gate_base_m", "gate_max_m", "yaw_gate_base_rad", "max_yaw_rate_radps",
              "birth_min_score", "confirm_hits", "max_missed_frames", "accel_noise_mps2", "yaw_accel_noise_radps2",
              "meas_sigma_xy_m", "meas_sigma_yaw_rad"});
    t->max_speed_mps = k.Positive("max_speed_mps", t->max_speed_mps);
    t->gate_base_m = k.Positive("gate_base_m", t->gate_base_m);
    t->gate_max_m = k.Positive("gate_max_m", t->gate_max_m);
    if (t->gate_max_m < t->gate_base_m) k.Fail(k.Path("gate_max_m"), "must be >= gate_base_m");
    t->yaw_gate_base_rad = k.Positive("yaw_gate_base_rad", t->yaw_gate_base_rad);
    t->max_yaw_rate_radps = k.NonNegative("max_yaw_rate_radps", t->max_yaw_rate_radps);
    t->birth_min_score = k.Rate("birth_min_score", t->birth_min_score);
    k.Optional("confirm_hits", &t->confirm_hits);
    k.Optional("max_missed_frames", &t->max_missed_frames);
    if (t->confirm_hits < 1) k.Fail(k.Path("confirm_hits"), "must be >= 1");
    if (t->max_missed_frames < 0) k.Fail(k.Path("max_missed_frames"), "must be >= 0");
    t->accel_noise_mps2 = k.Positive("accel_noise_mps2", t->accel_noise_mps2);
    t->yaw_accel_noise_radps2 = k.Positive("yaw_accel_noise_radps2", t->yaw_accel_noise_radps2);
    t->meas_sigma_xy_m = k.Positive("meas_sigma_xy_m", t->meas_sigma_xy_m);
    t->meas_sigma_yaw_rad = k.Positive("meas_sigma_yaw_rad", t->meas_sigma_yaw_rad);
  }
}

void ReadCamera(Fields f, CameraConfig* c) {
  f.Optional("name", &c->name);
  f.Optional("width", &c->width);
  f.Optional("height", &c->height);
  if (c->width < 16 || c->height < 16 || c->width > 4096 || c->height > 4096) {
    f.Fail(f.Path("width/height"), "must be within 16..4096 pixels");
  }
  c->rate_hz = f.Positive("rate_hz", c->rate_hz);
  c->latency_s = f.NonNegative("latency_s", c->latency_s);
  c->depth_noise.kind = yaml_detail::ReadParsed(f, "depth_noise", "tof", sim::ParseDepthNoiseKind);
  c->multisamples = f.Multisamples("multisamples", c->multisamples);
}

}  // namespace

DetectorKind ParseDetectorKind(const std::string& name) {
  if (name == "simulated") return DetectorKind::kSimulated;
  if (name == "learned") return DetectorKind::kLearned;
  throw std::invalid_argument("unknown detector kind '" + name + "' (expected simulated or learned)");
}

FurnitureScenarioConfig LoadFurnitureScenario(const std::string& path) {
  FurnitureScenarioConfig c;
  yaml_detail::ScenarioFile file(path, "furniture",
                                 {"duration_s", "seeds", "ci_seeds", "camera", "calibration", "faults", "detector",
                                  "perception", "control", "scoring", "static_objects", "robots"});
  Fields& f = file.fields();
  static_cast<yaml_detail::ScenarioHead&>(c) = file.head();
  c.duration_s = f.Positive("duration_s", c.duration_s);
  file.ReadSeeds(&c.seeds, &c.ci_seeds);

  if (f.Has("camera")) ReadCamera(Fields(path, "camera", f.Node("camera"), {"name", "width", "height", "rate_hz", "latency_s", "depth_noise", "multisamples"}), &c.camera);
  c.calibration_error = ReadCalibrationError(f, "calibration");
  c.faults = ReadCameraFaults(f);
  if (f.Has("detector")) ReadDetector(Fields(path, "detector", f.Node("detector"),
                        {"kind", "model", "centre_threshold", "keypoint_threshold", "snap_radius_cells", "pixel_noise_px", "keypoint_miss_rate", "far_range_start_m", "keypoint_miss_rate_per_m",
                         "far_pixel_noise_per_m", "instance_miss_rate", "class_confusion_rate",
                         "false_instances_per_frame", "visibility_depth_tolerance_m", "min_visible_keypoints"}),
                 &c);
  if (f.Has("perception")) ReadPerception(Fields(path, "perception", f.Node("perception"), {"registration", "lifting", "min_keypoint_score", "max_tilt_deg", "tracker"}),
                   &c.estimator, &c.tracker);

  if (f.Has("control")) {
    Fields k(path, "control", f.Node("control"), {"rate_hz", "controller", "params"});
    c.control.rate_hz = k.Positive("rate_hz", c.control.rate_hz);
    k.Optional("controller", &c.control.controller);
    if (k.Has("params")) {
      const YAML::Node p = k.Node("params");
      if (!p.IsMap()) k.Fail("control.params", "expected a mapping of parameter -> number");
      for (const auto& kv : p) {
        const std::string key = yaml_detail::KeyName(path, "control.params", kv.first);
        try {
          c.control.params[key] = kv.second.as<double>();
        } catch (const YAML::Exception&) {
          k.Fail("control.params." + key, "expected a number");
        }
      }
    }
    try {  // the controller validates its own name and parameters
      control::MakePlanarController(c.control.controller, c.control.params);
    } catch (const control::ControllerConfigError& e) {
      k.Fail(e.field == "name" ? "control.controller" : "control.params." + e.field, e.what());
    }
  }

  if (f.Has("scoring")) {
    Fields s(path, "scoring", f.Node("scoring"), {"success_position_tolerance_m", "success_yaw_tolerance_deg", "settle_s"});
    c.scoring.success_position_tolerance_m = s.Positive("success_position_tolerance_m", c.scoring.success_position_tolerance_m);
    double yaw_deg = common::RadToDeg(c.scoring.success_yaw_tolerance_rad);
    c.scoring.success_yaw_tolerance_rad = common::DegToRad(s.Positive("success_yaw_tolerance_deg", yaw_deg));
    c.scoring.settle_s = s.Positive("settle_s", c.scoring.settle_s);
  }

  std::set<std::string> names;
  auto claim = [&](const std::string& field, const std::string& n) {
    if (n.empty() || n.find('/') != std::string::npos) f.Fail(field, "name must be non-empty without '/'");
    if (!names.insert(n).second) f.Fail(field, "duplicate name '" + n + "'");
  };
  if (f.Has("static_objects")) {
    const YAML::Node list = f.Node("static_objects");
    if (!list.IsSequence()) f.Fail("static_objects", "expected a list");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string p = "static_objects[" + std::to_string(i) + "]";
      Fields o(path, p, list[i], {"name", "model", "pose"});
      StaticObjectConfig s;
      s.name = o.Required<std::string>("name");
      claim(p + ".name", s.name);
      s.model = o.Required<std::string>("model");
      ResolveModelFile(c, s.model, p + ".model");
      if (!o.Has("pose")) o.Fail(p + ".pose", "required field missing");
      s.pose = ReadPoseRange(path, p + ".pose", o.Node("pose"));
      c.static_objects.push_back(s);
    }
  }
  if (!f.Has("robots")) f.Fail("robots", "required field missing");
  const YAML::Node robots = f.Node("robots");
  if (!robots.IsSequence() || robots.size() == 0) f.Fail("robots", "expected a non-empty list");
  for (size_t i = 0; i < robots.size(); ++i) {
    const std::string p = "robots[" + std::to_string(i) + "]";
    Fields o(path, p, robots[i],
             {"name", "model", "carries", "start", "goal", "path", "path_speed_mps", "path_yaw_rate_radps", "motor"});
    RobotConfig r;
    r.name = o.Required<std::string>("name");
    claim(p + ".name", r.name);
    r.model = o.Required<std::string>("model");
    ResolveModelFile(c, r.model, p + ".model");
    if (o.Has("carries")) {
      Fields k(path, p + ".carries", o.Node("carries"), {"name", "model"});
      r.carried_name = k.Required<std::string>("name");
      claim(p + ".carries.name", r.carried_name);
      r.carried_model = k.Required<std::string>("model");
      ResolveModelFile(c, r.carried_model, p + ".carries.model");
    }
    if (!o.Has("start")) o.Fail(p + ".start", "required field missing");
    r.start = ReadPoseRange(path, p + ".start", o.Node("start"));
    if (o.Has("goal")) r.goal = ReadPoseRange(path, p + ".goal", o.Node("goal"));
    if (o.Has("path")) {
      const YAML::Node wps = o.Node("path");
      if (!wps.IsSequence() || wps.size() == 0) o.Fail(p + ".path", "expected a non-empty list of poses");
      for (size_t w = 0; w < wps.size(); ++w) {
        r.path.push_back({ReadPose(path, p + ".path[" + std::to_string(w) + "]", wps[w])});
      }
    }
    if (r.goal.has_value() == !r.path.empty()) o.Fail(p, "needs exactly one of `goal` (closed loop) or `path` (scripted)");
    r.path_speed_mps = o.Positive("path_speed_mps", r.path_speed_mps);
    r.path_yaw_rate_radps = o.Positive("path_yaw_rate_radps", r.path_yaw_rate_radps);
    if (o.Has("motor")) {
      Fields m(path, p + ".motor", o.Node("motor"), {"time_constant_s", "max_wheel_speed_radps"});
      r.motor.time_constant_s = m.Positive("time_constant_s", r.motor.time_constant_s);
      r.motor.max_wheel_speed_radps = m.Positive("max_wheel_speed_radps", r.motor.max_wheel_speed_radps);
    }
    c.robots.push_back(r);
  }

  c.criteria = yaml_detail::ReadCriteria(f, "criteria");
  CheckCriteriaMetrics(path, "criteria", c.criteria, FurnitureMetrics());
  return c;
}

std::string ResolveModelFile(const FurnitureScenarioConfig& c, const std::string& model, const std::string& field) {
  for (const char* sub : {"furniture", "robots"}) {
    const fs::path p = fs::path(c.models_dir) / sub / (model + ".xml");
    if (yaml_detail::IsRegularFile(p)) return p.string();
  }
  throw ScenarioError(c.file, field, "unknown model '" + model + "' (neither " + c.models_dir + "/furniture/" + model +
                                         ".xml nor " + c.models_dir + "/robots/" + model + ".xml exists)");
}

}  // namespace scenarios
