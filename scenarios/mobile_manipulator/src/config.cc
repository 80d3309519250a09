#include "scenarios/mobile_manipulator/config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "control/planar_controller.h"
#include "scenarios/core/yaml_fields.h"
#include "scenarios/mobile_manipulator/behaviour_config.h"
#include "scenarios/mobile_manipulator/scoring.h"

namespace scenarios {
namespace fs = std::filesystem;
using yaml_detail::Fields;

namespace {

constexpr double kDeg = M_PI / 180.0;
// A bound on a scenario's seed count, far above any real run, so that counts multiplied or summed stay within int.
constexpr long long kMaxSeeds = 1000000;

std::vector<double> NumberList(Fields& f, const std::string& key, double scale) {
  const YAML::Node node = f.Node(key);
  std::vector<double> v;
  try {
    if (node.IsSequence() && node.size() >= 1) {
      for (size_t i = 0; i < node.size(); ++i) v.push_back(node[i].as<double>() * scale);
      return v;
    }
  } catch (const YAML::Exception&) {
  }
  f.Fail(f.Path(key), "expected a non-empty list of numbers");
}

// A camera's `width` and `height` (pixels) under `at`.
void ReadImageSize(Fields& k, const std::string& at, int* width, int* height) {
  k.Optional("width", width);
  k.Optional("height", height);
  if (*width < 16 || *height < 16 || *width > 1280 || *height > 1024) {
    k.Fail(at + ".width/height", "must be within 16..1280 x 16..1024 pixels");
  }
}

bool Contains(const std::vector<double>& v, double x) {
  return std::any_of(v.begin(), v.end(), [&](double y) { return std::abs(x - y) < 1e-9; });
}

void ReadController(Fields k, control::MarkerDockingConfig* d) {
  d->linear_gain = k.Positive("linear_gain", d->linear_gain);
  d->angular_gain = k.Positive("angular_gain", d->angular_gain);
  d->max_linear_mps = k.Positive("max_linear_mps", d->max_linear_mps);
  d->max_angular_radps = k.Positive("max_angular_deg_s", d->max_angular_radps / kDeg) * kDeg;
  d->position_tolerance_m = k.Positive("position_tolerance_m", d->position_tolerance_m);
  d->yaw_tolerance_rad = k.Positive("yaw_tolerance_deg", d->yaw_tolerance_rad / kDeg) * kDeg;
  k.Optional("settle_frames", &d->settle_frames);
  if (d->settle_frames < 1) k.Fail(k.Path("settle_frames"), "must be >= 1");
  k.Optional("lost_frames", &d->lost_frames);
  if (d->lost_frames < 1) k.Fail(k.Path("lost_frames"), "must be >= 1");
  d->timeout_s = k.Positive("timeout_s", d->timeout_s);
  d->min_linear_mps = k.NonNegative("min_linear_mps", d->min_linear_mps);
  d->min_angular_radps = k.NonNegative("min_angular_deg_s", d->min_angular_radps / kDeg) * kDeg;
  // The three terms that keep the marker in view; 0 switches each off (0, 0, 0: the plain proportional law).
  d->bearing_blend_m = k.NonNegative("bearing_blend_m", d->bearing_blend_m);
  d->line_of_sight_rate_share = k.NonNegative("line_of_sight_rate_share", d->line_of_sight_rate_share);
  d->min_range_share = k.NonNegative("min_range_share", d->min_range_share);
}

void ReadObstacles(const std::string& path, const std::string& models_dir, Fields& n, NavigationConfig* nav) {
  if (n.Has("obstacles")) {
    auto& o = nav->obstacles;
    Fields k(path, "navigation.obstacles", n.Node("obstacles"),
             {"models", "per_seed", "min_from_start_m", "min_from_goal_m", "max_lateral_offset_m", "min_separation_m"});
    const YAML::Node models = k.Node("models");
    if (!models.IsSequence() || models.size() == 0) k.Fail("navigation.obstacles.models", "expected a non-empty list of model names");
    for (size_t i = 0; i < models.size(); ++i) {
      const std::string at = "navigation.obstacles.models[" + std::to_string(i) + "]";
      UnmappedObstaclesConfig::Model m;
      try {
        m.model = models[i].as<std::string>();
      } catch (const YAML::Exception&) {
        k.Fail(at, "expected a model name");
      }
      m.model_file = (fs::path(models_dir) / "obstacles" / (m.model + ".xml")).string();
      if (!yaml_detail::IsRegularFile(m.model_file)) k.Fail(at, "unknown obstacle '" + m.model + "' (no " + m.model_file + ")");
      for (const auto& other : o.models) {
        if (other.model == m.model) k.Fail(at, "'" + m.model + "' listed twice (each model is one instance)");
      }
      o.models.push_back(m);
    }
    k.Optional("per_seed", &o.per_seed);
    if (o.per_seed < 0 || o.per_seed > static_cast<int>(o.models.size())) {
      k.Fail("navigation.obstacles.per_seed", "must be within 0..the number of models (" + std::to_string(o.models.size()) + ")");
    }
    o.min_from_start_m = k.NonNegative("min_from_start_m", o.min_from_start_m);
    o.min_from_goal_m = k.NonNegative("min_from_goal_m", o.min_from_goal_m);
    o.max_lateral_offset_m = k.NonNegative("max_lateral_offset_m", o.max_lateral_offset_m);
    o.min_separation_m = k.NonNegative("min_separation_m", o.min_separation_m);
  }
  auto& cam = nav->obstacle_camera;
  cam.noise.kind = sim::DepthNoiseKind::kActiveStereo;
  if (n.Has("obstacle_camera")) {
    cam.enabled = true;
    Fields k(path, "navigation.obstacle_camera", n.Node("obstacle_camera"),
             {"camera", "width", "height", "rate_hz", "depth_noise", "stride_px", "max_range_m", "min_height_m",
              "max_height_m", "min_points_per_cell", "footprint_margin_m", "map_match_radius_m", "mark_every_frame", "mark_padding_m", "laser_max_range_m",
              "laser_map_match_radius_m",
              "replan_skip_m", "max_replans"});
    k.Optional("camera", &cam.camera);
    ReadImageSize(k, "navigation.obstacle_camera", &cam.width, &cam.height);
    cam.rate_hz = k.Positive("rate_hz", cam.rate_hz);
    if (k.Has("depth_noise")) {
      std::string kind;
      k.Optional("depth_noise", &kind);
      try {
        cam.noise.kind = sim::ParseDepthNoiseKind(kind);
      } catch (const std::invalid_argument& e) {
        k.Fail("navigation.obstacle_camera.depth_noise", e.what());
      }
    }
    auto& d = cam.detection;
    k.Optional("stride_px", &d.stride_px);
    d.max_range_m = k.Positive("max_range_m", d.max_range_m);
    k.Optional("min_height_m", &d.min_height_m);
    d.max_height_m = k.Positive("max_height_m", d.max_height_m);
    k.Optional("min_points_per_cell", &d.min_points_per_cell);
    cam.footprint_margin_m = k.NonNegative("footprint_margin_m", cam.footprint_margin_m);
    cam.map_match_radius_m = k.Positive("map_match_radius_m", cam.map_match_radius_m);
    k.Optional("mark_every_frame", &cam.mark_every_frame);
    cam.replan_skip_m = k.NonNegative("replan_skip_m", cam.replan_skip_m);
    cam.mark_padding_m = k.NonNegative("mark_padding_m", cam.mark_padding_m);
    cam.laser_max_range_m = k.NonNegative("laser_max_range_m", cam.laser_max_range_m);
    cam.laser_map_match_radius_m = k.Positive("laser_map_match_radius_m", cam.laser_map_match_radius_m);
    k.Optional("max_replans", &cam.max_replans);
    if (cam.max_replans < 0) k.Fail("navigation.obstacle_camera.max_replans", "must be >= 0");
    try {
      d.Validate();
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const auto dot = what.find('.'), colon = what.find(':');
      const std::string field = (dot != std::string::npos && colon != std::string::npos) ? what.substr(dot + 1, colon - dot - 1) : "";
      k.Fail("navigation.obstacle_camera" + (field.empty() ? std::string() : "." + field), what);
    }
  }
  if (nav->obstacles.per_seed > 0 && !cam.enabled) {
    n.Fail("navigation.obstacle_camera", "required when navigation.obstacles.per_seed > 0 (nothing else sees them)");
  }
}

void ReadNavigation(const std::string& path, const std::string& models_dir, Fields& f, NavigationConfig* n) {
  if (!f.Has("navigation")) return;
  Fields k(path, "navigation", f.Node("navigation"),
           {"obstacles", "obstacle_camera", "map_resolution_m", "survey_start", "survey_spacing_m", "inscribed_radius_m", "inflation_radius_m",
            "cruise_speed_mps", "particles", "laser_range_sigma_m", "laser_rate_hz", "control_rate_hz",
            "start_clearance_m", "start_min_distance_m", "initial_error_m", "initial_error_deg", "predock_distance_m",
            "predock_min_angle_deg", "predock_max_angle_deg", "timeout_s"});
  n->survey.resolution_m = k.Positive("map_resolution_m", n->survey.resolution_m);
  if (k.Has("survey_start")) {
    const std::vector<double> p = NumberList(k, "survey_start", 1.0);
    if (p.size() != 2) k.Fail("navigation.survey_start", "expected [x, y] in metres");
    n->survey.start_x = p[0];
    n->survey.start_y = p[1];
  }
  n->survey.viewpoint_spacing_m = k.Positive("survey_spacing_m", n->survey.viewpoint_spacing_m);
  n->inflation.inscribed_radius_m = k.Positive("inscribed_radius_m", n->inflation.inscribed_radius_m);
  n->inflation.inflation_radius_m = k.Positive("inflation_radius_m", n->inflation.inflation_radius_m);
  if (n->inflation.inflation_radius_m < n->inflation.inscribed_radius_m) {
    k.Fail("navigation.inflation_radius_m", "must be >= inscribed_radius_m");
  }
  n->follower.max_speed_mps = k.Positive("cruise_speed_mps", n->follower.max_speed_mps);
  k.Optional("particles", &n->localization.num_particles);
  if (n->localization.num_particles < 10) k.Fail("navigation.particles", "must be >= 10");
  n->laser.range_sigma_m = k.NonNegative("laser_range_sigma_m", n->laser.range_sigma_m);
  n->laser_rate_hz = k.Positive("laser_rate_hz", n->laser_rate_hz);
  n->control_rate_hz = k.Positive("control_rate_hz", n->control_rate_hz);
  n->start_clearance_m = k.Positive("start_clearance_m", n->start_clearance_m);
  n->start_min_distance_m = k.NonNegative("start_min_distance_m", n->start_min_distance_m);
  n->initial_error_m = k.NonNegative("initial_error_m", n->initial_error_m);
  n->initial_error_rad = k.NonNegative("initial_error_deg", n->initial_error_rad / kDeg) * kDeg;
  n->predock_distance_m = k.Positive("predock_distance_m", n->predock_distance_m);
  k.Optional("predock_min_angle_deg", &n->predock_min_angle_rad);
  if (k.Has("predock_min_angle_deg")) n->predock_min_angle_rad *= kDeg;
  k.Optional("predock_max_angle_deg", &n->predock_max_angle_rad);
  if (k.Has("predock_max_angle_deg")) n->predock_max_angle_rad *= kDeg;
  if (std::abs(n->predock_min_angle_rad) > 80 * kDeg || std::abs(n->predock_max_angle_rad) > 80 * kDeg) {
    k.Fail("navigation.predock_max_angle_deg", "the angles must lie within +-80");
  }
  if (n->predock_min_angle_rad > n->predock_max_angle_rad) {
    k.Fail("navigation.predock_min_angle_deg", "must be <= predock_max_angle_deg");
  }
  n->timeout_s = k.Positive("timeout_s", n->timeout_s);
  ReadObstacles(path, models_dir, k, n);
}

void ReadHandEye(const std::string& path, Fields& f, HandEyeTaskConfig* h) {
  if (f.Has("hand_eye")) {
    Fields k(path, "hand_eye", f.Node("hand_eye"),
             {"camera", "camera_site", "width", "height", "arm", "torso_lift_m", "torso_rotate_deg", "pattern_site",
              "views", "view_distance_m", "max_tilt_deg", "max_roll_deg", "guess_translation_mm", "guess_rotation_deg",
              "joint_offset_sigma_deg", "pixel_noise_sigma"});
    k.Optional("camera", &h->camera);
    k.Optional("camera_site", &h->camera_site);
    k.Optional("width", &h->width);
    k.Optional("height", &h->height);
    if (h->width < 16 || h->height < 16 || h->width > 1280 || h->height > 1024) {
      k.Fail("hand_eye.width/height", "must be within 16..1280 x 16..1024 pixels");
    }
    k.Optional("arm", &h->arm);
    h->torso_lift_m = k.NonNegative("torso_lift_m", h->torso_lift_m);
    if (h->torso_lift_m > 0.67) k.Fail("hand_eye.torso_lift_m", "the torso lifts at most 0.67 m");
    k.Optional("torso_rotate_deg", &h->torso_rotate_rad);
    if (k.Has("torso_rotate_deg")) h->torso_rotate_rad *= kDeg;
    k.Optional("pattern_site", &h->pattern_site);
    k.Optional("views", &h->viewpoints.num_views);
    if (h->viewpoints.num_views < 3) k.Fail("hand_eye.views", "must be >= 3");
    h->viewpoints.distance_m = k.Positive("view_distance_m", h->viewpoints.distance_m);
    h->viewpoints.max_tilt_rad = k.NonNegative("max_tilt_deg", h->viewpoints.max_tilt_rad / kDeg) * kDeg;
    h->viewpoints.max_roll_rad = k.NonNegative("max_roll_deg", h->viewpoints.max_roll_rad / kDeg) * kDeg;
    const double t = k.NonNegative("guess_translation_mm", h->guess_camera_translation_m * 1000.0) / 1000.0;
    const double r = k.NonNegative("guess_rotation_deg", h->guess_camera_rotation_rad / kDeg) * kDeg;
    h->guess_camera_translation_m = h->guess_pattern_translation_m = t;
    h->guess_camera_rotation_rad = h->guess_pattern_rotation_rad = r;
    h->joint_offset_sigma_rad = k.NonNegative("joint_offset_sigma_deg", h->joint_offset_sigma_rad / kDeg) * kDeg;
    h->pixel_noise_sigma = k.NonNegative("pixel_noise_sigma", h->pixel_noise_sigma);
  }
  try {
    h->Validate();
  } catch (const std::invalid_argument& e) {
    f.Fail("hand_eye", e.what());
  }
}

void ReadFetch(const std::string& path, const std::string& models_dir, Fields& f, FetchPartConfig* p) {
  if (!f.Has("fetch")) f.Fail("fetch", "required for task fetch_part");
  Fields k(path, "fetch", f.Node("fetch"),
           {"parts", "start_site", "table_site", "placement", "look_at_base", "views", "camera", "camera_site", "width",
            "height", "contact_tolerance_mm", "undock_distance_m", "undock_speed_mps",
            "arm_settle_s", "depth_noise", "specular", "pose", "touch", "part_area_radius_m"});
  const YAML::Node parts = k.Node("parts");
  if (!parts.IsSequence() || parts.size() == 0) k.Fail("fetch.parts", "expected a non-empty list of parts");
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string at = "fetch.parts[" + std::to_string(i) + "]";
    Fields q(path, at, parts[i], {"model", "runs", "symmetric"});
    FetchPart part;
    part.model = q.Required<std::string>("model");
    part.model_file = (fs::path(models_dir) / "parts" / (part.model + ".xml")).string();
    if (!yaml_detail::IsRegularFile(part.model_file)) {
      q.Fail(at + ".model", "unknown part '" + part.model + "' (no " + part.model_file + ")");
    }
    for (const auto& other : p->parts) {
      if (other.model == part.model) q.Fail(at + ".model", "part '" + part.model + "' listed twice");
    }
    q.Optional("runs", &part.runs);
    if (part.runs < 1 || part.runs > kMaxSeeds) q.Fail(at + ".runs", "must be within 1.." + std::to_string(kMaxSeeds));
    q.Optional("symmetric", &part.symmetric);
    p->parts.push_back(part);
  }
  k.Optional("start_site", &p->start_site);
  k.Optional("table_site", &p->table_site);
  if (k.Has("placement")) {
    Fields q(path, "fetch.placement", k.Node("placement"), {"center_m", "half_extent_m"});
    if (q.Has("center_m")) {
      const std::vector<double> v = NumberList(q, "center_m", 1.0);
      if (v.size() != 2) q.Fail("fetch.placement.center_m", "expected [x, y] in the table-top frame, metres");
      p->placement_x_m = v[0];
      p->placement_y_m = v[1];
    }
    if (q.Has("half_extent_m")) {
      const std::vector<double> v = NumberList(q, "half_extent_m", 1.0);
      if (v.size() != 2 || v[0] < 0 || v[1] < 0) q.Fail("fetch.placement.half_extent_m", "expected [hx, hy] >= 0, metres");
      p->placement_half_x_m = v[0];
      p->placement_half_y_m = v[1];
    }
  }
  if (k.Has("look_at_base")) {
    const std::vector<double> v = NumberList(k, "look_at_base", 1.0);
    if (v.size() != 3) k.Fail("fetch.look_at_base", "expected [x, y, z] in the docked base frame, metres");
    p->look_at_base = Eigen::Vector3d(v[0], v[1], v[2]);
    p->look_at_given = true;
  }
  if (k.Has("views")) {
    const YAML::Node views = k.Node("views");
    if (!views.IsSequence() || views.size() == 0) k.Fail("fetch.views", "expected a non-empty list of viewpoints");
    p->views.clear();
    for (size_t i = 0; i < views.size(); ++i) {
      const std::string at = "fetch.views[" + std::to_string(i) + "]";
      Fields q(path, at, views[i], {"distance_m", "elevation_deg", "azimuth_deg"});
      ObservationView v;
      v.distance_m = q.Positive("distance_m", v.distance_m);
      q.Optional("elevation_deg", &v.elevation_rad);
      if (q.Has("elevation_deg")) v.elevation_rad *= kDeg;
      if (!(v.elevation_rad > 0 && v.elevation_rad <= M_PI / 2 + 1e-9)) q.Fail(at + ".elevation_deg", "must be in (0, 90]");
      q.Optional("azimuth_deg", &v.azimuth_rad);
      if (q.Has("azimuth_deg")) v.azimuth_rad *= kDeg;
      p->views.push_back(v);
    }
  }
  k.Optional("camera", &p->camera);
  k.Optional("camera_site", &p->camera_site);
  k.Optional("width", &p->width);
  k.Optional("height", &p->height);
  if (p->width < 16 || p->height < 16 || p->width > 1280 || p->height > 1024) {
    k.Fail("fetch.width/height", "must be within 16..1280 x 16..1024 pixels");
  }
  p->contact_tolerance_m = k.Positive("contact_tolerance_mm", p->contact_tolerance_m * 1000.0) / 1000.0;
  p->undock_distance_m = k.Positive("undock_distance_m", p->undock_distance_m);
  p->undock_speed_mps = k.Positive("undock_speed_mps", p->undock_speed_mps);
  p->arm_settle_s = k.NonNegative("arm_settle_s", p->arm_settle_s);
  p->part_area_radius_m = k.Positive("part_area_radius_m", p->part_area_radius_m);
  p->depth_noise.kind = sim::DepthNoiseKind::kTimeOfFlight;
  if (k.Has("depth_noise")) {
    const std::string kind = k.Required<std::string>("depth_noise");
    try {
      p->depth_noise.kind = sim::ParseDepthNoiseKind(kind);
    } catch (const std::invalid_argument& e) {
      k.Fail("fetch.depth_noise", e.what());
    }
  }
  if (k.Has("specular")) {
    Fields q(path, "fetch.specular", k.Node("specular"), {"enabled", "multipath_bias_mm"});
    q.Optional("enabled", &p->specular_enabled);
    p->specular.multipath_bias_m = q.NonNegative("multipath_bias_mm", p->specular.multipath_bias_m * 1000.0) / 1000.0;
  }
  try {
    sim::ValidateSpecularDepthConfig(p->specular);
  } catch (const std::invalid_argument& e) {
    k.Fail("fetch.specular", e.what());
  }
  if (k.Has("pose")) {
    Fields q(path, "fetch.pose", k.Node("pose"), {"voxel_mm", "min_fitness", "max_rmse_mm", "global_max_iterations"});
    p->pose.voxel_m = q.Positive("voxel_mm", p->pose.voxel_m * 1000.0) / 1000.0;
    p->pose.min_fitness = q.Rate("min_fitness", p->pose.min_fitness);
    p->pose.max_rmse_m = q.Positive("max_rmse_mm", p->pose.max_rmse_m * 1000.0) / 1000.0;
    q.Optional("global_max_iterations", &p->pose.global_max_iterations);
  }
  try {
    p->pose.Validate();
  } catch (const std::invalid_argument& e) {
    k.Fail("fetch.pose", e.what());
  }
  if (k.Has("touch")) {
    Fields q(path, "fetch.touch", k.Node("touch"),
             {"approach_height_m", "precontact_height_m", "retreat_height_m", "clearance_mm"});
    p->touch.approach_height_m = q.Positive("approach_height_m", p->touch.approach_height_m);
    p->touch.precontact_height_m = q.Positive("precontact_height_m", p->touch.precontact_height_m);
    p->touch.retreat_height_m = q.Positive("retreat_height_m", p->touch.retreat_height_m);
    p->touch.clearance_m = q.NonNegative("clearance_mm", p->touch.clearance_m * 1000.0) / 1000.0;
  }
  try {
    p->touch.Validate();
  } catch (const std::invalid_argument& e) {
    k.Fail("fetch.touch", e.what());
  }
}

}  // namespace

int FetchPartConfig::TotalRuns() const {
  int n = 0;
  for (const auto& p : parts) n += p.runs;
  return n;
}

int FetchPartConfig::PartOfSeed(int seed) const {
  const int total = TotalRuns();
  if (parts.empty() || seed < 1) throw std::logic_error("PartOfSeed: no parts or seed < 1");
  // Round-robin over the parts, skipping those whose runs are used up; beyond the total, the order repeats.
  const int k = (seed - 1) % total;
  std::vector<int> left;
  for (const auto& p : parts) left.push_back(p.runs);
  int n = 0;
  for (;;) {
    for (size_t i = 0; i < parts.size(); ++i) {
      if (left[i] == 0) continue;
      --left[i];
      if (n++ == k) return static_cast<int>(i);
    }
  }
}

EnvelopeCell MobileManipulatorScenarioConfig::CellOfSeed(int seed) const {
  // The coarse grid first (CI), then the remaining cells, each in angle-major order; then repeats of the lot.
  std::vector<std::pair<double, double>> cells;
  for (double a : envelope.ci_attack_angles_rad) {
    for (double d : envelope.ci_distances_m) cells.emplace_back(a, d);
  }
  for (double a : envelope.attack_angles_rad) {
    for (double d : envelope.distances_m) {
      if (Contains(envelope.ci_attack_angles_rad, a) && Contains(envelope.ci_distances_m, d)) continue;
      cells.emplace_back(a, d);
    }
  }
  const int n = static_cast<int>(cells.size());
  if (n == 0 || seed < 1) throw std::logic_error("CellOfSeed: no envelope cells or seed < 1");
  const int k = (seed - 1) % n;
  EnvelopeCell cell;
  cell.attack_angle_rad = cells[k].first;
  cell.distance_m = cells[k].second;
  cell.repeat = (seed - 1) / n;
  cell.in_reference_failure_region = std::abs(cell.attack_angle_rad) > envelope.reference_failure_angle_rad + 1e-9 &&
                                     cell.distance_m < envelope.reference_failure_distance_m - 1e-9;
  return cell;
}

MobileManipulatorScenarioConfig LoadMobileManipulatorScenario(const std::string& path) {
  MobileManipulatorScenarioConfig c;
  yaml_detail::ScenarioFile file(path, "mobile_manipulator",
                                 {"task", "robot", "swerve", "docking", "envelope", "navigation", "hand_eye", "calibration",
                                  "seeds", "ci_seeds", "fetch", "behaviour"});
  Fields& f = file.fields();
  static_cast<yaml_detail::ScenarioHead&>(c) = file.head();

  const std::string task = f.Required<std::string>("task");
  if (task == "dock_envelope") {
    c.task = MobileManipulatorScenarioConfig::Task::kDockEnvelope;
  } else if (task == "nav_dock") {
    c.task = MobileManipulatorScenarioConfig::Task::kNavDock;
  } else if (task == "hand_eye_calibration") {
    c.task = MobileManipulatorScenarioConfig::Task::kHandEyeCalibration;
  } else if (task == "fetch_part") {
    c.task = MobileManipulatorScenarioConfig::Task::kFetchPart;
  } else {
    f.Fail("task", "unknown task '" + task +
                       "' (expected one of: dock_envelope, nav_dock, hand_eye_calibration, fetch_part)");
  }
  const bool fetch_task = c.task == MobileManipulatorScenarioConfig::Task::kFetchPart;
  const bool hand_eye_task = c.task == MobileManipulatorScenarioConfig::Task::kHandEyeCalibration;
  if (!hand_eye_task && !fetch_task && f.Has("hand_eye")) {
    f.Fail("hand_eye", "only for tasks hand_eye_calibration and fetch_part");
  }
  if (!fetch_task && f.Has("fetch")) f.Fail("fetch", "only for task fetch_part");
  const bool envelope_task = c.task == MobileManipulatorScenarioConfig::Task::kDockEnvelope;

  if (f.Has("robot")) {
    Fields r(path, "robot", f.Node("robot"), {"model", "instance"});
    r.Optional("model", &c.robot_model);
    r.Optional("instance", &c.robot);
  }
  const fs::path robot_file = fs::path(c.models_dir) / "robots" / (c.robot_model + ".xml");
  if (!yaml_detail::IsRegularFile(robot_file)) {
    f.Fail("robot.model", "unknown model '" + c.robot_model + "' (no " + robot_file.string() + ")");
  }
  if (f.Has("swerve")) {
    Fields s(path, "swerve", f.Node("swerve"),
             {"max_speed_mps", "max_yaw_rate_deg_s", "max_wheel_rate_radps", "max_steer_rate_deg_s"});
    auto& g = c.swerve;
    g.max_speed_mps = s.Positive("max_speed_mps", g.max_speed_mps);
    g.max_yaw_rate_radps = s.Positive("max_yaw_rate_deg_s", g.max_yaw_rate_radps / kDeg) * kDeg;
    g.max_wheel_rate_radps = s.Positive("max_wheel_rate_radps", g.max_wheel_rate_radps);
    g.max_steer_rate_radps = s.Positive("max_steer_rate_deg_s", g.max_steer_rate_radps / kDeg) * kDeg;
  }
  c.calibration_error = ReadCalibrationError(f, "calibration");

  auto& d = c.docking;
  if (f.Has("docking")) {
    Fields k(path, "docking", f.Node("docking"),
             {"marker_site", "docked_pose_site", "marker_id", "dictionary", "marker_side_m", "camera", "width", "height",
              "multisamples", "rate_hz", "controller", "success_position_m", "success_yaw_deg"});
    k.Optional("marker_site", &d.station_marker_site);
    k.Optional("docked_pose_site", &d.docked_pose_site);
    k.Optional("marker_id", &d.marker_id);
    if (d.marker_id < 0) k.Fail("docking.marker_id", "must be >= 0");
    k.Optional("dictionary", &d.dictionary);
    d.marker_side_m = k.Positive("marker_side_m", d.marker_side_m);
    k.Optional("camera", &d.camera);
    ReadImageSize(k, "docking", &d.width, &d.height);
    d.multisamples = k.Multisamples("multisamples", d.multisamples);
    d.rate_hz = k.Positive("rate_hz", d.rate_hz);
    if (k.Has("controller")) ReadController(Fields(path, "docking.controller", k.Node("controller"),
                                                   {"linear_gain", "angular_gain", "max_linear_mps", "max_angular_deg_s",
                                                    "position_tolerance_m", "yaw_tolerance_deg", "settle_frames",
                                                    "lost_frames", "timeout_s", "min_linear_mps", "min_angular_deg_s",
                                                    "bearing_blend_m", "line_of_sight_rate_share", "min_range_share"}),
                                            &d.controller);
    d.success_position_m = k.Positive("success_position_m", d.success_position_m);
    d.success_yaw_rad = k.Positive("success_yaw_deg", d.success_yaw_rad / kDeg) * kDeg;
  }
  try {
    d.controller.Validate();
  } catch (const control::ControllerConfigError& e) {
    f.Fail("docking.controller." + e.field, e.what());
  }

  auto& e = c.envelope;
  if (!envelope_task && f.Has("envelope")) f.Fail("envelope", "only for task dock_envelope");
  if (!(c.task == MobileManipulatorScenarioConfig::Task::kNavDock) && !fetch_task && f.Has("navigation")) {
    f.Fail("navigation", "only for tasks nav_dock and fetch_part");
  }
  if (envelope_task) {
    if (f.Has("seeds") || f.Has("ci_seeds")) f.Fail("seeds", "task dock_envelope runs one seed per envelope cell");
    if (!f.Has("envelope")) f.Fail("envelope", "required for task dock_envelope");
    Fields k(path, "envelope", f.Node("envelope"),
             {"attack_angles_deg", "distances_m", "ci_attack_angles_deg", "ci_distances_m", "reference_failure_angle_deg",
              "reference_failure_distance_m", "repeats"});
    e.attack_angles_rad = NumberList(k, "attack_angles_deg", kDeg);
    e.distances_m = NumberList(k, "distances_m", 1.0);
    for (double a : e.attack_angles_rad) {
      if (std::abs(a) > 90 * kDeg) k.Fail("envelope.attack_angles_deg", "must lie within +-90");
    }
    for (double x : e.distances_m) {
      if (!(x > 0)) k.Fail("envelope.distances_m", "must be > 0");
    }
    e.ci_attack_angles_rad = k.Has("ci_attack_angles_deg") ? NumberList(k, "ci_attack_angles_deg", kDeg) : e.attack_angles_rad;
    e.ci_distances_m = k.Has("ci_distances_m") ? NumberList(k, "ci_distances_m", 1.0) : e.distances_m;
    for (double a : e.ci_attack_angles_rad) {
      if (!Contains(e.attack_angles_rad, a)) k.Fail("envelope.ci_attack_angles_deg", "must be a subset of attack_angles_deg");
    }
    for (double x : e.ci_distances_m) {
      if (!Contains(e.distances_m, x)) k.Fail("envelope.ci_distances_m", "must be a subset of distances_m");
    }
    e.reference_failure_angle_rad = k.Positive("reference_failure_angle_deg", e.reference_failure_angle_rad / kDeg) * kDeg;
    e.reference_failure_distance_m = k.Positive("reference_failure_distance_m", e.reference_failure_distance_m);
    k.Optional("repeats", &e.repeats);
    if (e.repeats < 1) k.Fail("envelope.repeats", "must be >= 1");
    // One seed per cell and repeat; the CI form runs the coarse grid once.
    // In 64 bits and bounded: `repeats: 2000000000` overflowed int (undefined behaviour) into a negative seed count.
    const long long seeds = static_cast<long long>(e.attack_angles_rad.size() * e.distances_m.size()) * e.repeats;
    if (seeds > kMaxSeeds) k.Fail("envelope.repeats", "cells x repeats must be <= " + std::to_string(kMaxSeeds) + " seeds");
    c.seeds = static_cast<int>(seeds);
    c.ci_seeds = static_cast<int>(e.ci_attack_angles_rad.size() * e.ci_distances_m.size());
  } else {
    if (fetch_task) {
      // One seed per run of Table 2's split; the CI form runs the first ci_seeds (one of each part first).
      ReadFetch(path, c.models_dir, f, &c.fetch);
      if (f.Has("seeds")) f.Fail("seeds", "task fetch_part runs one seed per part run (fetch.parts[].runs)");
      c.seeds = c.fetch.TotalRuns();
      c.ci_seeds = c.seeds;
      f.Optional("ci_seeds", &c.ci_seeds);
      if (c.ci_seeds < 1 || c.ci_seeds > c.seeds) f.Fail("ci_seeds", "must be within 1..the total runs");
      ReadHandEye(path, f, &c.hand_eye);
      ReadNavigation(path, c.models_dir, f, &c.navigation);
      if (!f.Has("behaviour")) f.Fail("behaviour", "required for task fetch_part (the state machine over the skills)");
      c.fetch.behaviour = LoadBehaviour(f.Node("behaviour"), path, "behaviour", control::AimmSkillCatalogue());
      // The grasp works from the calibration the calibrate skill estimated: an estimate needs one before it.
      bool calibrates = false, estimates = false;
      for (const auto& st : c.fetch.behaviour.states) {
        calibrates |= st.skill == "calibrate";
        estimates |= st.skill == "estimate";
      }
      if (estimates && !calibrates) {
        f.Fail("behaviour.states", "an estimate state needs a calibrate state (the wrist camera's mount is estimated, never "
                                   "taken from the simulator)");
      }
      for (size_t i = 0; i < c.fetch.behaviour.states.size(); ++i) {
        const auto& st = c.fetch.behaviour.states[i];
        if (st.skill == "estimate" && st.params.count("view")) {
          const double v = st.params.at("view");
          if (v < 0 || v != std::floor(v) || v >= static_cast<double>(c.fetch.views.size())) {
            f.Fail("behaviour.states[" + std::to_string(i) + "].params.view",
                   "no viewpoint " + std::to_string(v) + " (fetch.views has " + std::to_string(c.fetch.views.size()) + ")");
          }
        }
      }
    } else {
      file.ReadSeeds(&c.seeds, &c.ci_seeds);
      if (hand_eye_task) {
        ReadHandEye(path, f, &c.hand_eye);
      } else {
        ReadNavigation(path, c.models_dir, f, &c.navigation);
      }
    }
  }
  c.criteria = yaml_detail::ReadCriteria(f, "criteria");
  CheckCriteriaMetrics(path, "criteria", c.criteria, MobileManipulatorMetrics());
  return c;
}

}  // namespace scenarios
