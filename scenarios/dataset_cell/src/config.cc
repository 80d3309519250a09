#include "scenarios/dataset_cell/config.h"
#include "scenarios/dataset_cell/scoring.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "scenarios/core/yaml_fields.h"

namespace scenarios {
namespace fs = std::filesystem;
using yaml_detail::Fields;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<double> Numbers(Fields& f, const std::string& key, size_t n) {
  const YAML::Node node = f.Node(key);
  std::vector<double> v;
  try {
    if (node.IsSequence() && node.size() == n) {
      for (size_t i = 0; i < n; ++i) v.push_back(node[i].as<double>());
      return v;
    }
  } catch (const YAML::Exception&) {
  }
  f.Fail(f.Path(key), "expected a list of " + std::to_string(n) + " numbers");
}

void ReadViewpoints(Fields f, control::HemisphereViewpointConfig* v) {
  if (f.Has("radius_mm")) v->radius_m = f.Positive("radius_mm", v->radius_m * 1e3) * 1e-3;
  if (f.Has("azimuth_step_deg")) v->azimuth_step_rad = f.Positive("azimuth_step_deg", 0) * kDeg;
  if (f.Has("polar_step_deg")) v->polar_step_rad = f.Positive("polar_step_deg", 0) * kDeg;
  if (f.Has("azimuth_range_deg")) {
    const auto r = Numbers(f, "azimuth_range_deg", 2);
    v->azimuth_min_rad = r[0] * kDeg;
    v->azimuth_max_rad = r[1] * kDeg;
  }
  if (f.Has("polar_range_deg")) {
    const auto r = Numbers(f, "polar_range_deg", 2);
    v->polar_min_rad = r[0] * kDeg;
    v->polar_max_rad = r[1] * kDeg;
  }
  try {
    v->Validate();
  } catch (const std::invalid_argument& e) {
    f.Fail(f.Path("(viewpoints)"), e.what());
  }
}

void ReadAnnotation(Fields f, perception::AnnotationConfig* a) {
  auto& s = a->segmentation;
  if (f.Has("chroma_gray")) {
    const auto r = Numbers(f, "chroma_gray", 2);
    // Checked before the cast (a value beyond int is undefined behaviour there), and written so that NaN fails.
    if (!(r[0] >= 0 && r[1] <= 255 && r[0] <= r[1])) f.Fail(f.Path("chroma_gray"), "expected [min, max] within 0..255");
    s.chroma.gray_min = static_cast<int>(r[0]);
    s.chroma.gray_max = static_cast<int>(r[1]);
  }
  f.Optional("use_depth", &s.depth.enabled);
  if (f.Has("depth_threshold_mm")) s.depth.max_depth_m = f.Positive("depth_threshold_mm", 0) * 1e-3;
  f.Optional("invalid_depth_is_background", &s.depth.invalid_is_background);
  f.Optional("open_radius_px", &s.cleanup.open_radius_px);
  if (s.cleanup.open_radius_px < 0) f.Fail(f.Path("open_radius_px"), "must be >= 0");
  f.Optional("keep_largest_component", &s.cleanup.keep_largest_component);
  if (f.Has("voxel_mm")) a->fusion.voxel_size_m = f.Positive("voxel_mm", 0) * 1e-3;
  f.Optional("remove_outliers", &a->fusion.remove_outliers);
  try {
    s.Validate();
  } catch (const std::invalid_argument& e) {
    f.Fail(f.Path("(annotation)"), e.what());
  }
}

void ReadFaults(Fields f, DatasetFaults* d) {
  if (f.Has("hand_eye_translation_mm")) d->hand_eye_translation_m = f.NonNegative("hand_eye_translation_mm", 0) * 1e-3;
  if (f.Has("hand_eye_rotation_deg")) d->hand_eye_rotation_rad = f.NonNegative("hand_eye_rotation_deg", 0) * kDeg;
  if (f.Has("joint_offset_deg")) d->joint_offset_rad = f.NonNegative("joint_offset_deg", 0) * kDeg;
  if (f.Has("placement_translation_mm")) d->placement_translation_m = f.NonNegative("placement_translation_mm", 0) * 1e-3;
  if (f.Has("placement_rotation_deg")) d->placement_rotation_rad = f.NonNegative("placement_rotation_deg", 0) * kDeg;
  d->light_scale = f.Positive("light_scale", d->light_scale);
}

const std::initializer_list<const char*> kViewpointKeys = {"radius_mm", "azimuth_step_deg", "polar_step_deg",
                                                           "azimuth_range_deg", "polar_range_deg"};
const std::initializer_list<const char*> kAnnotationKeys = {
    "chroma_gray", "use_depth", "depth_threshold_mm", "invalid_depth_is_background", "open_radius_px",
    "keep_largest_component", "voxel_mm", "remove_outliers"};
const std::initializer_list<const char*> kFaultKeys = {"hand_eye_translation_mm", "hand_eye_rotation_deg",
                                                       "joint_offset_deg", "placement_translation_mm",
                                                       "placement_rotation_deg", "light_scale"};

}  // namespace

DatasetScenarioConfig LoadDatasetScenario(const std::string& path) {
  DatasetScenarioConfig c;
  yaml_detail::ScenarioFile file(path, "dataset_cell",
                                 {"arm", "object_pose", "parts", "ci_parts", "seed", "camera", "calibration", "motion",
                                  "viewpoints", "annotation", "faults", "cases"});
  Fields& f = file.fields();
  static_cast<yaml_detail::ScenarioHead&>(c) = file.head();
  c.calibration_error = ReadCalibrationError(f, "calibration", /*extrinsics=*/false);
  auto model_file = [&](const std::string& sub, const std::string& name, const std::string& field) {
    const fs::path p = fs::path(c.models_dir) / sub / (name + ".xml");
    if (!yaml_detail::IsRegularFile(p)) f.Fail(field, "unknown model '" + name + "' (no " + p.string() + ")");
    return p.string();
  };

  if (f.Has("arm")) {
    Fields a(path, "arm", f.Node("arm"),
             {"model", "tool", "camera", "base_position_m", "permissible_joint_range_deg", "link_clearance"});
    if (a.Has("link_clearance")) {
      try {
        c.clearance_rule = control::ParseLinkClearanceRule(a.Required<std::string>("link_clearance"));
      } catch (const std::invalid_argument& e) {
        a.Fail("arm.link_clearance", e.what());
      }
    }
    a.Optional("model", &c.arm_model);
    a.Optional("tool", &c.tool_model);
    a.Optional("camera", &c.camera_name);
    if (a.Has("base_position_m")) {
      const auto p = Numbers(a, "base_position_m", 3);
      c.arm_base_world = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    if (a.Has("permissible_joint_range_deg")) {
      const YAML::Node r = a.Node("permissible_joint_range_deg");
      if (!r.IsSequence() || r.size() != 6) a.Fail("arm.permissible_joint_range_deg", "expected 6 [min, max] pairs");
      for (int j = 0; j < 6; ++j) {
        try {
          const double lo = r[j][0].as<double>() * kDeg, hi = r[j][1].as<double>() * kDeg;
          if (!(r[j].size() == 2 && lo < hi)) throw YAML::Exception(YAML::Mark(), "");
          if (lo < c.permissible.lower[j] - 1e-9 || hi > c.permissible.upper[j] + 1e-9) {
            a.Fail("arm.permissible_joint_range_deg[" + std::to_string(j) + "]", "outside the arm's joint limits (+-360 deg)");
          }
          c.permissible.lower[j] = lo;
          c.permissible.upper[j] = hi;
        } catch (const YAML::Exception&) {
          a.Fail("arm.permissible_joint_range_deg[" + std::to_string(j) + "]", "expected [min, max] with min < max");
        }
      }
    }
  }
  model_file("robots", c.arm_model, "arm.model");
  model_file("sensors", c.tool_model, "arm.tool");

  if (f.Has("object_pose")) {
    Fields o(path, "object_pose", f.Node("object_pose"), {"position_mm", "euler_xyz_deg"});
    Eigen::Vector3d t(0, -0.7, 0), e(90, 0, 180);
    if (o.Has("position_mm")) {
      const auto p = Numbers(o, "position_mm", 3);
      t = Eigen::Vector3d(p[0], p[1], p[2]) * 1e-3;
    }
    if (o.Has("euler_xyz_deg")) {
      const auto p = Numbers(o, "euler_xyz_deg", 3);
      e = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    c.X_base_object.translation() = t;
    c.X_base_object.linear() = (Eigen::AngleAxisd(e[0] * kDeg, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(e[1] * kDeg, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(e[2] * kDeg, Eigen::Vector3d::UnitZ()))
                                   .toRotationMatrix();
  } else {
    f.Fail("object_pose", "required field missing (paper 003: position_mm [0, -700, 0], euler_xyz_deg [90, 0, 180])");
  }

  auto read_parts = [&](const std::string& key) {
    std::vector<std::string> parts;
    const YAML::Node n = f.Node(key);
    if (!n.IsSequence() || n.size() == 0) f.Fail(key, "expected a non-empty list of part classes (models/connectors/<class>.xml)");
    std::set<std::string> seen;
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string field = key + "[" + std::to_string(i) + "]";
      std::string p;
      try {
        p = n[i].as<std::string>();
      } catch (const YAML::Exception&) {
        f.Fail(field, "expected a string");
      }
      if (!seen.insert(p).second) f.Fail(field, "duplicate part '" + p + "'");
      model_file("connectors", p, field);
      parts.push_back(p);
    }
    return parts;
  };
  if (!f.Has("parts")) f.Fail("parts", "required field missing");
  c.parts = read_parts("parts");
  c.ci_parts = f.Has("ci_parts") ? read_parts("ci_parts") : c.parts;
  for (size_t i = 0; i < c.ci_parts.size(); ++i) {
    if (std::find(c.parts.begin(), c.parts.end(), c.ci_parts[i]) == c.parts.end()) {
      f.Fail("ci_parts[" + std::to_string(i) + "]", "'" + c.ci_parts[i] + "' is not in parts");
    }
  }
  f.Optional("seed", &c.seed);

  if (f.Has("camera")) {
    Fields k(path, "camera", f.Node("camera"), {"width", "height", "depth_noise", "min_range_m", "multisamples"});
    k.Optional("width", &c.width);
    k.Optional("height", &c.height);
    c.multisamples = k.Multisamples("multisamples", c.multisamples);
    if (c.width < 16 || c.height < 16 || c.width > 4096 || c.height > 4096) {
      k.Fail("camera.width/height", "must be within 16..4096 pixels");
    }
    c.depth_noise.kind = yaml_detail::ReadParsed(k, "depth_noise", "active_stereo", sim::ParseDepthNoiseKind);
    c.depth_noise.stereo.min_range_m = k.Positive("min_range_m", 0.11);
  } else {
    c.depth_noise.kind = sim::DepthNoiseKind::kActiveStereo;
    c.depth_noise.stereo.min_range_m = 0.11;  // D435 at 640 x 480
  }

  if (f.Has("motion")) {
    Fields m(path, "motion", f.Node("motion"),
             {"tool_speed_mps", "tool_rotation_speed_deg_s", "tool_accel_mps2", "tool_rotation_accel_deg_s2"});
    c.motion.tool_linear_speed_mps = m.Positive("tool_speed_mps", c.motion.tool_linear_speed_mps);
    c.motion.tool_angular_speed_radps = m.Positive("tool_rotation_speed_deg_s", c.motion.tool_angular_speed_radps / kDeg) * kDeg;
    c.motion.tool_linear_accel_mps2 = m.Positive("tool_accel_mps2", c.motion.tool_linear_accel_mps2);
    c.motion.tool_angular_accel_radps2 = m.Positive("tool_rotation_accel_deg_s2", c.motion.tool_angular_accel_radps2 / kDeg) * kDeg;
  }

  DatasetCase base;
  base.name = "nominal";
  if (f.Has("viewpoints")) ReadViewpoints(Fields(path, "viewpoints", f.Node("viewpoints"), kViewpointKeys), &base.viewpoints);
  if (f.Has("annotation")) ReadAnnotation(Fields(path, "annotation", f.Node("annotation"), kAnnotationKeys), &base.annotation);
  if (f.Has("faults")) ReadFaults(Fields(path, "faults", f.Node("faults"), kFaultKeys), &base.faults);
  base.criteria = yaml_detail::ReadCriteria(f, "criteria");
  CheckCriteriaMetrics(path, "criteria", base.criteria, DatasetCellMetrics());

  if (f.Has("cases")) {
    const YAML::Node cases = f.Node("cases");
    if (!cases.IsSequence() || cases.size() == 0) f.Fail("cases", "expected a non-empty list");
    std::set<std::string> names;
    for (size_t i = 0; i < cases.size(); ++i) {
      const std::string p = "cases[" + std::to_string(i) + "]";
      Fields k(path, p, cases[i], {"name", "description", "viewpoints", "annotation", "faults", "criteria"});
      DatasetCase dc = base;  // a case overrides the scenario's sections field by field
      dc.name = k.Required<std::string>("name");
      if (dc.name.empty() || dc.name.find_first_of("/\\ .") != std::string::npos) {
        k.Fail(p + ".name", "must be a plain folder name (no '/', '\\', ' ' or '.')");
      }
      if (!names.insert(dc.name).second) k.Fail(p + ".name", "duplicate case '" + dc.name + "'");
      if (k.Has("viewpoints")) ReadViewpoints(Fields(path, p + ".viewpoints", k.Node("viewpoints"), kViewpointKeys), &dc.viewpoints);
      if (k.Has("annotation")) ReadAnnotation(Fields(path, p + ".annotation", k.Node("annotation"), kAnnotationKeys), &dc.annotation);
      if (k.Has("faults")) ReadFaults(Fields(path, p + ".faults", k.Node("faults"), kFaultKeys), &dc.faults);
      if (k.Has("criteria")) {
        const auto own = yaml_detail::ReadCriteria(k, "criteria");
        CheckCriteriaMetrics(path, p + ".criteria", own, DatasetCellMetrics());
        dc.criteria.insert(dc.criteria.end(), own.begin(), own.end());
      }
      c.cases.push_back(dc);
    }
  } else {
    c.cases.push_back(base);
  }
  return c;
}

}  // namespace scenarios
