#include "scenarios/keypoint_dataset/config.h"

#include <filesystem>
#include <set>

#include "common/planar_pose.h"
#include "scenarios/keypoint_dataset/scoring.h"

namespace scenarios {
namespace fs = std::filesystem;
using yaml_detail::Fields;

DatasetLayout ParseDatasetLayout(const std::string& name) {
  if (name == "scatter") return DatasetLayout::kScatter;
  if (name == "line_of_sight") return DatasetLayout::kLineOfSight;
  throw std::invalid_argument("unknown layout '" + name + "' (expected scatter or line_of_sight)");
}

namespace {

void ReadInterval(Fields& f, const std::string& key, double* lo, double* hi) {
  if (!f.Has(key)) return;
  const YAML::Node n = f.Node(key);
  try {
    if (n.IsSequence() && n.size() == 2) {
      *lo = n[0].as<double>();
      *hi = n[1].as<double>();
      if (*lo > *hi) f.Fail(f.Path(key), "range [min, max] has min > max");
      return;
    }
  } catch (const YAML::Exception&) {
  }
  f.Fail(f.Path(key), "expected a [min, max] range");
}

std::string CheckedModel(const KeypointDatasetConfig& c, Fields& f, const std::string& key) {
  const std::string model = f.Required<std::string>(key);
  for (const char* sub : {"furniture", "robots"}) {
    if (yaml_detail::IsRegularFile(fs::path(c.models_dir) / sub / (model + ".xml"))) return model;
  }
  f.Fail(f.Path(key), "unknown model '" + model + "' (neither " + c.models_dir + "/furniture/" + model + ".xml nor " +
                          c.models_dir + "/robots/" + model + ".xml exists)");
}

}  // namespace

KeypointDatasetConfig LoadKeypointDatasetScenario(const std::string& path) {
  KeypointDatasetConfig c;
  yaml_detail::ScenarioFile file(path, "keypoint_dataset",
                                 {"images", "ci_images", "seed_offset", "camera", "layout", "area", "objects",
                                  "appearance", "labels", "evaluate"});
  Fields& f = file.fields();
  static_cast<yaml_detail::ScenarioHead&>(c) = file.head();
  f.Optional("images", &c.images);
  c.ci_images = std::min(c.ci_images, c.images);
  f.Optional("ci_images", &c.ci_images);
  if (c.images < 1) f.Fail("images", "must be >= 1");
  if (c.ci_images < 1 || c.ci_images > c.images) f.Fail("ci_images", "must be within 1..images");
  f.Optional("seed_offset", &c.seed_offset);
  if (c.seed_offset < 0) f.Fail("seed_offset", "must be >= 0");

  if (f.Has("camera")) {
    Fields k(path, "camera", f.Node("camera"),
             {"name", "width", "height", "multisamples", "position_jitter_m", "angle_jitter_deg"});
    k.Optional("name", &c.camera);
    k.Optional("width", &c.width);
    k.Optional("height", &c.height);
    if (c.width < 16 || c.height < 16 || c.width > 4096 || c.height > 4096) {
      k.Fail("camera.width/height", "must be within 16..4096 pixels");
    }
    c.multisamples = k.Multisamples("multisamples", c.multisamples);
    c.appearance.camera_position_jitter_m = k.NonNegative("position_jitter_m", c.appearance.camera_position_jitter_m);
    c.appearance.camera_angle_jitter_rad =
        common::DegToRad(k.NonNegative("angle_jitter_deg", common::RadToDeg(c.appearance.camera_angle_jitter_rad)));
  }
  c.layout = yaml_detail::ReadParsed(f, "layout", "scatter", ParseDatasetLayout);
  if (f.Has("area")) {
    Fields a(path, "area", f.Node("area"), {"x", "y"});
    ReadInterval(a, "x", &c.area_x_min, &c.area_x_max);
    ReadInterval(a, "y", &c.area_y_min, &c.area_y_max);
  }
  if (f.Has("appearance")) {
    Fields a(path, "appearance", f.Node("appearance"), {"recolour_rate", "light_scale", "light_direction_jitter_deg"});
    c.appearance.recolour_rate = a.Rate("recolour_rate", c.appearance.recolour_rate);
    ReadInterval(a, "light_scale", &c.appearance.light_scale_min, &c.appearance.light_scale_max);
    if (c.appearance.light_scale_min <= 0.0) a.Fail("appearance.light_scale", "must be > 0");
    c.appearance.light_direction_jitter_rad = common::DegToRad(
        a.NonNegative("light_direction_jitter_deg", common::RadToDeg(c.appearance.light_direction_jitter_rad)));
  }
  if (f.Has("labels")) {
    Fields l(path, "labels", f.Node("labels"), {"visibility_depth_tolerance_m", "visibility_window_px", "min_visible_keypoints"});
    c.visibility.depth_tolerance_m = l.Positive("visibility_depth_tolerance_m", c.visibility.depth_tolerance_m);
    l.Optional("visibility_window_px", &c.visibility.window_px);
    if (c.visibility.window_px < 0) l.Fail("labels.visibility_window_px", "must be >= 0");
    l.Optional("min_visible_keypoints", &c.min_visible_keypoints);
    if (c.min_visible_keypoints < 1) l.Fail("labels.min_visible_keypoints", "must be >= 1");
  }
  if (f.Has("evaluate")) {
    Fields e(path, "evaluate", f.Node("evaluate"), {"model", "oks_sigma"});
    c.evaluate_model = (fs::path(path).parent_path() / e.Required<std::string>("model")).lexically_normal().string();
    if (!yaml_detail::IsRegularFile(c.evaluate_model)) e.Fail("evaluate.model", "no such file: " + c.evaluate_model);
    c.oks_sigma = e.Positive("oks_sigma", c.oks_sigma);
  }

  if (!f.Has("objects")) f.Fail("objects", "required field missing");
  const YAML::Node list = f.Node("objects");
  if (!list.IsSequence() || list.size() == 0) f.Fail("objects", "expected a non-empty list");
  std::set<std::string> names;
  auto claim = [&](const std::string& field, const std::string& n) {
    if (n.empty() || n.find('/') != std::string::npos) f.Fail(field, "name must be non-empty without '/'");
    if (!names.insert(n).second) f.Fail(field, "duplicate name '" + n + "'");
  };
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = "objects[" + std::to_string(i) + "]";
    Fields o(path, p, list[i], {"name", "model", "carries", "probability"});
    DatasetObjectConfig d;
    d.name = o.Required<std::string>("name");
    claim(p + ".name", d.name);
    d.model = CheckedModel(c, o, "model");
    if (o.Has("carries")) {
      Fields k(path, p + ".carries", o.Node("carries"), {"name", "model"});
      d.carried_name = k.Required<std::string>("name");
      claim(p + ".carries.name", d.carried_name);
      d.carried_model = CheckedModel(c, k, "model");
    }
    d.probability = o.Rate("probability", d.probability);
    c.objects.push_back(d);
  }
  c.criteria = yaml_detail::ReadCriteria(f, "criteria");
  CheckCriteriaMetrics(path, "criteria", c.criteria, KeypointDatasetMetrics());
  return c;
}

}  // namespace scenarios
