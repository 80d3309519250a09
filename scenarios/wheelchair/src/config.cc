#include "scenarios/wheelchair/config.h"
#include "scenarios/wheelchair/scoring.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "control/planar_controller.h"
#include "scenarios/core/yaml_fields.h"

namespace scenarios {
namespace fs = std::filesystem;
using yaml_detail::Fields;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<double> NumberList(Fields& f, const std::string& key, size_t n_min, size_t n_max) {
  const YAML::Node node = f.Node(key);
  std::vector<double> v;
  try {
    if (node.IsSequence() && node.size() >= n_min && node.size() <= n_max) {
      for (size_t i = 0; i < node.size(); ++i) {
        const std::string s = node[i].as<std::string>();
        v.push_back(s == "inf" ? INFINITY : node[i].as<double>());
      }
      return v;
    }
  } catch (const YAML::Exception&) {
  }
  f.Fail(f.Path(key), n_min == n_max ? "expected a list of " + std::to_string(n_min) + " numbers"
                                     : "expected a list of " + std::to_string(n_min) + " to " + std::to_string(n_max) +
                                           " numbers");
}

// Runs a library Validate() and turns its std::invalid_argument (which names the member) into a ScenarioError.
template <typename Fn>
void Validated(Fields& f, const std::string& section, Fn&& validate) {
  try {
    validate();
  } catch (const control::ControllerConfigError& e) {
    // The library names its members; the file spells the angles in degrees.
    static const std::map<std::string, std::string> kFileKey = {{"heading_tolerance_rad", "heading_tolerance_deg"},
                                                                {"search_rotate_radps", "search_rotate_deg_s"}};
    const auto it = kFileKey.find(e.field);
    f.Fail(section + "." + (it == kFileKey.end() ? e.field : it->second), e.what());
  } catch (const std::invalid_argument& e) {
    f.Fail(section, e.what());
  }
}

void ReadDetectorClass(Fields f, sim::BoxDetectorClassConfig* k) {
  k->base_recall = f.Rate("base_recall", k->base_recall);
  k->min_box_px = f.NonNegative("min_box_px", k->min_box_px);
  k->far_start_m = f.NonNegative("far_start_m", k->far_start_m);
  k->recall_drop_per_m = f.NonNegative("recall_drop_per_m", k->recall_drop_per_m);
  k->jitter_frac = f.NonNegative("jitter_frac", k->jitter_frac);
  k->score_mean = f.Rate("score_mean", k->score_mean);
  k->score_std = f.NonNegative("score_std", k->score_std);
  k->false_positive_share = f.NonNegative("false_positive_share", k->false_positive_share);
  k->false_positive_width_px = f.Positive("false_positive_width_px", k->false_positive_width_px);
  k->false_positive_height_px = f.Positive("false_positive_height_px", k->false_positive_height_px);
}

}  // namespace

WheelchairScenarioConfig LoadWheelchairScenario(const std::string& path) {
  WheelchairScenarioConfig c;
  yaml_detail::ScenarioFile file(path, "wheelchair",
                                 {"robot", "seeds", "ci_seeds", "duration_s", "camera", "calibration", "faults", "objects",
                                  "detector", "box_depth", "tracker", "map", "odometry", "encoders", "start", "drive",
                                  "approach", "scoring"});
  Fields& f = file.fields();
  static_cast<yaml_detail::ScenarioHead&>(c) = file.head();
  c.calibration_error = ReadCalibrationError(f, "calibration");
  c.faults = ReadCameraFaults(f);

  if (f.Has("robot")) {
    Fields r(path, "robot", f.Node("robot"), {"model", "camera", "camera_site", "base_site"});
    r.Optional("model", &c.robot_model);
    r.Optional("camera", &c.camera);
    r.Optional("camera_site", &c.camera_site);
    r.Optional("base_site", &c.base_site);
  }
  const fs::path robot_file = fs::path(c.models_dir) / "robots" / (c.robot_model + ".xml");
  if (!yaml_detail::IsRegularFile(robot_file)) {
    f.Fail("robot.model", "unknown model '" + c.robot_model + "' (no " + robot_file.string() + ")");
  }

  file.ReadSeeds(&c.seeds, &c.ci_seeds);
  c.duration_s = f.Positive("duration_s", c.duration_s);

  c.depth_noise.kind = sim::DepthNoiseKind::kActiveStereo;
  c.depth_noise.stereo.min_range_m = 0.3;
  if (f.Has("camera")) {
    Fields k(path, "camera", f.Node("camera"),
             {"width", "height", "rate_hz", "control_rate_hz", "depth_noise", "min_range_m", "max_range_m",
              "sigma_disparity_px", "sigma_disparity_offset_px", "multisamples"});
    k.Optional("width", &c.width);
    k.Optional("height", &c.height);
    c.multisamples = k.Multisamples("multisamples", c.multisamples);
    if (c.width < 16 || c.height < 16 || c.width > 1280 || c.height > 1024) {
      k.Fail("camera.width/height", "must be within 16..1280 x 16..1024 pixels");
    }
    c.camera_rate_hz = k.Positive("rate_hz", c.camera_rate_hz);
    c.control_rate_hz = k.Positive("control_rate_hz", c.control_rate_hz);
    c.depth_noise.kind = yaml_detail::ReadParsed(k, "depth_noise", "active_stereo", sim::ParseDepthNoiseKind);
    auto& s = c.depth_noise.stereo;
    s.min_range_m = k.Positive("min_range_m", s.min_range_m);
    s.max_range_m = k.Positive("max_range_m", s.max_range_m);
    if (s.max_range_m <= s.min_range_m) k.Fail("camera.max_range_m", "must be > min_range_m");
    s.sigma_disparity_px = k.NonNegative("sigma_disparity_px", s.sigma_disparity_px);
    s.sigma_disparity_offset_px = k.NonNegative("sigma_disparity_offset_px", s.sigma_disparity_offset_px);
  }

  if (f.Has("objects")) {
    const YAML::Node o = f.Node("objects");
    if (!o.IsMap() || o.size() == 0) f.Fail("objects", "expected a mapping of geom-name prefix -> class");
    c.objects.clear();
    for (const auto& kv : o) {
      const std::string prefix = yaml_detail::KeyName(path, "objects", kv.first);
      std::string cls;
      try {
        cls = kv.second.as<std::string>();
      } catch (const YAML::Exception&) {
        f.Fail("objects." + prefix, "expected a class name");
      }
      if (cls != "door" && cls != "handle") f.Fail("objects." + prefix, "class must be door or handle, got '" + cls + "'");
      c.objects[prefix] = cls;
    }
  }

  if (f.Has("detector")) {
    Fields d(path, "detector", f.Node("detector"),
             {"false_positives_per_frame", "class_confusion_rate", "min_pixels", "min_visible_fraction",
              "min_in_image_fraction", "classes"});
    auto& dc = c.detector;
    dc.false_positives_per_frame = d.NonNegative("false_positives_per_frame", dc.false_positives_per_frame);
    dc.class_confusion_rate = d.Rate("class_confusion_rate", dc.class_confusion_rate);
    d.Optional("min_pixels", &dc.min_pixels);
    dc.min_visible_fraction = d.Rate("min_visible_fraction", dc.min_visible_fraction);
    dc.min_in_image_fraction = d.Rate("min_in_image_fraction", dc.min_in_image_fraction);
    if (d.Has("classes")) {
      const YAML::Node cl = d.Node("classes");
      if (!cl.IsMap()) d.Fail("detector.classes", "expected a mapping class -> error model");
      for (const auto& kv : cl) {
        const std::string name = yaml_detail::KeyName(path, "detector.classes", kv.first);
        if (!dc.classes.count(name)) d.Fail("detector.classes." + name, "unknown class (door or handle)");
        ReadDetectorClass(Fields(path, "detector.classes." + name, kv.second,
                                 {"base_recall", "min_box_px", "far_start_m", "recall_drop_per_m", "jitter_frac",
                                  "score_mean", "score_std", "false_positive_share", "false_positive_width_px",
                                  "false_positive_height_px"}),
                          &dc.classes[name]);
      }
    }
    Validated(d, "detector", [&] { dc.Validate(); });
  }

  if (f.Has("box_depth")) {
    Fields b(path, "box_depth", f.Node("box_depth"), {"shrink", "min_valid_px", "centre_window_px"});
    b.Optional("shrink", &c.box_depth.shrink);
    b.Optional("min_valid_px", &c.box_depth.min_valid_px);
    b.Optional("centre_window_px", &c.box_depth.centre_window_px);
    Validated(b, "box_depth", [&] { c.box_depth.Validate(); });
  }
  c.box_depth.min_depth_m = c.depth_noise.stereo.min_range_m;
  c.box_depth.max_depth_m = c.depth_noise.stereo.max_range_m;

  if (f.Has("tracker")) {
    Fields t(path, "tracker", f.Node("tracker"), {"iou_threshold", "max_age", "min_hits", "class_aware"});
    t.Optional("iou_threshold", &c.sort.iou_threshold);
    t.Optional("max_age", &c.sort.max_age);
    t.Optional("min_hits", &c.sort.min_hits);
    t.Optional("class_aware", &c.sort.class_aware);
    Validated(t, "tracker", [&] { c.sort.Validate(); });
  }

  if (f.Has("map")) {
    Fields m(path, "map", f.Node("map"),
             {"cluster_radius_door_m", "cluster_radius_handle_m", "min_observations", "forget_after_s", "max_depth_m"});
    m.Optional("cluster_radius_door_m", &c.map.cluster_radius_door_m);
    m.Optional("cluster_radius_handle_m", &c.map.cluster_radius_handle_m);
    m.Optional("min_observations", &c.map.min_observations);
    m.Optional("forget_after_s", &c.map.forget_after_s);
    m.Optional("max_depth_m", &c.map.max_depth_m);
    Validated(m, "map", [&] { c.map.Validate(); });
  }

  if (f.Has("odometry")) {
    Fields o(path, "odometry", f.Node("odometry"),
             {"scale_error", "heading_bias_deg_per_m", "heading_random_walk_deg_per_sqrt_m",
              "position_random_walk_m_per_sqrt_m", "position_noise_m", "heading_noise_deg"});
    auto& t = c.odometry;
    o.Optional("scale_error", &t.scale_error);
    if (o.Has("heading_bias_deg_per_m")) t.heading_bias_rad_per_m = o.Required<double>("heading_bias_deg_per_m") * kDeg;
    if (o.Has("heading_random_walk_deg_per_sqrt_m")) {
      t.heading_random_walk_rad_per_sqrt_m = o.NonNegative("heading_random_walk_deg_per_sqrt_m", 0) * kDeg;
    }
    t.position_random_walk_m_per_sqrt_m = o.NonNegative("position_random_walk_m_per_sqrt_m", t.position_random_walk_m_per_sqrt_m);
    t.position_noise_m = o.NonNegative("position_noise_m", t.position_noise_m);
    if (o.Has("heading_noise_deg")) t.heading_noise_rad = o.NonNegative("heading_noise_deg", 0) * kDeg;
    Validated(o, "odometry", [&] { t.Validate(); });
  }

  if (f.Has("encoders")) {
    Fields e(path, "encoders", f.Node("encoders"), {"ticks_per_revolution", "left_scale_error", "right_scale_error"});
    e.Optional("ticks_per_revolution", &c.encoders.ticks_per_revolution);
    e.Optional("left_scale_error", &c.encoders.left_scale_error);
    e.Optional("right_scale_error", &c.encoders.right_scale_error);
    Validated(e, "encoders", [&] { c.encoders.Validate(); });
  }

  if (f.Has("start")) {
    Fields s(path, "start", f.Node("start"), {"site", "position_m", "yaw_deg", "jitter_m", "jitter_yaw_deg"});
    if (s.Has("site") && s.Has("position_m")) s.Fail("start", "give site or position_m, not both");
    s.Optional("site", &c.start_site);
    if (s.Has("position_m")) {
      const auto p = NumberList(s, "position_m", 2, 2);
      c.start_at_position = true;
      c.start_x = p[0];
      c.start_y = p[1];
    }
    if (s.Has("yaw_deg")) c.start_yaw = s.Required<double>("yaw_deg") * kDeg;
    c.start_jitter_m = s.NonNegative("jitter_m", c.start_jitter_m);
    if (s.Has("jitter_yaw_deg")) c.start_jitter_yaw = s.NonNegative("jitter_yaw_deg", 0) * kDeg;
  }

  const bool scripted = f.Has("drive"), approach = f.Has("approach");
  if (scripted == approach) f.Fail("drive/approach", "give exactly one: drive (scripted path) or approach (closed loop)");
  if (scripted) {
    c.mode = WheelchairScenarioConfig::Mode::kScripted;
    Fields d(path, "drive", f.Node("drive"), {"speed_mps", "turn_rate_deg_s", "path"});
    c.drive_speed_mps = d.Positive("speed_mps", c.drive_speed_mps);
    if (c.drive_speed_mps > 1.0) d.Fail("drive.speed_mps", "the chair's top speed is 1 m/s (ref 001 Sec. 5.1)");
    if (d.Has("turn_rate_deg_s")) c.drive_turn_rate_radps = d.Positive("turn_rate_deg_s", 0) * kDeg;
    const YAML::Node p = d.Node("path");
    if (!p.IsSequence() || p.size() == 0) d.Fail("drive.path", "expected a non-empty list of steps (goto, turn_to_deg, wait_s)");
    for (size_t i = 0; i < p.size(); ++i) {
      const std::string field = "drive.path[" + std::to_string(i) + "]";
      Fields st(path, field, p[i], {"goto", "turn_to_deg", "wait_s"});
      DriveStep step;
      const int given = st.Has("goto") + st.Has("turn_to_deg") + st.Has("wait_s");
      if (given != 1) st.Fail(field, "expected exactly one of goto: [x, y], turn_to_deg: A, wait_s: T");
      if (st.Has("goto")) {
        const auto xy = NumberList(st, "goto", 2, 2);
        step.kind = DriveStep::Kind::kGoto;
        step.x = xy[0];
        step.y = xy[1];
      } else if (st.Has("turn_to_deg")) {
        step.kind = DriveStep::Kind::kTurnTo;
        step.yaw = st.Required<double>("turn_to_deg") * kDeg;
      } else {
        step.kind = DriveStep::Kind::kWait;
        step.wait_s = st.Positive("wait_s", 0);
      }
      c.path.push_back(step);
    }
  } else {
    c.mode = WheelchairScenarioConfig::Mode::kApproach;
    Fields a(path, "approach", f.Node("approach"),
             {"target", "stop_distance_m", "position_tolerance_m", "heading_tolerance_deg", "cruise_speed_mps",
              "lateral_gain", "heading_gain", "slow_radius_m", "lost_timeout_s", "search_rotate_deg_s", "timeout_s",
              "handle_search_s", "handle_max_distance_m"});
    auto& ap = c.approach;
    ap.target = a.Required<std::string>("target");
    auto& k = ap.controller;
    a.Optional("stop_distance_m", &k.stop_distance_m);
    a.Optional("position_tolerance_m", &k.position_tolerance_m);
    if (a.Has("heading_tolerance_deg")) k.heading_tolerance_rad = a.Required<double>("heading_tolerance_deg") * kDeg;
    a.Optional("cruise_speed_mps", &k.cruise_speed_mps);
    a.Optional("lateral_gain", &k.lateral_gain);
    a.Optional("heading_gain", &k.heading_gain);
    a.Optional("slow_radius_m", &k.slow_radius_m);
    a.Optional("lost_timeout_s", &k.lost_timeout_s);
    if (a.Has("search_rotate_deg_s")) k.search_rotate_radps = a.Required<double>("search_rotate_deg_s") * kDeg;
    ap.timeout_s = a.Positive("timeout_s", ap.timeout_s);
    ap.handle_search_s = a.NonNegative("handle_search_s", ap.handle_search_s);
    ap.handle_max_distance_m = a.Positive("handle_max_distance_m", ap.handle_max_distance_m);
    Validated(a, "approach", [&] { control::DoorApproachController check(k); });
  }

  if (f.Has("scoring")) {
    Fields s(path, "scoring", f.Node("scoring"), {"depth_bands_m", "map_gate_door_m", "map_gate_handle_m"});
    if (s.Has("depth_bands_m")) {
      c.depth_bands_m = NumberList(s, "depth_bands_m", 2, 20);
      for (size_t i = 1; i < c.depth_bands_m.size(); ++i) {
        if (!(c.depth_bands_m[i] > c.depth_bands_m[i - 1])) s.Fail("scoring.depth_bands_m", "must be strictly increasing");
      }
    }
    c.map_gate_door_m = s.Positive("map_gate_door_m", c.map_gate_door_m);
    c.map_gate_handle_m = s.Positive("map_gate_handle_m", c.map_gate_handle_m);
  }

  c.criteria = yaml_detail::ReadCriteria(f, "criteria");
  CheckCriteriaMetrics(path, "criteria", c.criteria, WheelchairMetrics());
  return c;
}

}  // namespace scenarios
