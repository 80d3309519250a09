#include "sim/simulated_box_detector.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>

namespace sim {

BoxDetectorClassConfig PaperDoorClass() {
  BoxDetectorClassConfig c;
  c.base_recall = 0.85;
  c.min_box_px = 24.0;  // never reached by a door at 1-6 m (>= 137 px)
  c.far_start_m = 4.0;
  c.recall_drop_per_m = 0.075;
  c.jitter_frac = 0.04;
  c.score_mean = 0.85;
  c.score_std = 0.08;
  c.false_positive_share = 0.715;
  c.false_positive_width_px = 158.0;  // a door at 3.5 m, the middle of 1-6 m
  c.false_positive_height_px = 351.0;
  return c;
}

BoxDetectorClassConfig PaperHandleClass() {
  BoxDetectorClassConfig c;
  c.base_recall = 0.74;
  c.min_box_px = 20.0;
  c.far_start_m = 4.0;
  c.recall_drop_per_m = 0.0;  // the size falloff already is the distance falloff of a small object
  c.jitter_frac = 0.06;
  c.score_mean = 0.65;
  c.score_std = 0.12;
  c.false_positive_share = 0.285;
  c.false_positive_width_px = 21.0;  // a handle at 3.5 m
  c.false_positive_height_px = 7.0;
  return c;
}

namespace {

void Require(bool ok, const std::string& field, const std::string& expected, double value) {
  if (!ok) {
    throw std::invalid_argument("SimulatedBoxDetectorConfig." + field + ": expected " + expected + ", got " +
                                std::to_string(value));
  }
}
void RequireInUnit(const std::string& field, double v) {
  Require(std::isfinite(v) && v >= 0.0 && v <= 1.0, field, "a value in [0, 1]", v);
}
void RequireNonNegative(const std::string& field, double v) {
  Require(std::isfinite(v) && v >= 0.0, field, "a finite value >= 0", v);
}
void RequirePositive(const std::string& field, double v) {
  Require(std::isfinite(v) && v > 0.0, field, "a finite value > 0", v);
}

// SplitMix64 (Steele et al. 2014): decorrelates the nearby integers (seed, frame, stream) into generator seeds.
uint64_t Mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
std::mt19937_64 StreamRng(uint64_t seed, uint64_t frame, uint64_t stream) {
  return std::mt19937_64(Mix(Mix(Mix(seed) ^ frame) ^ stream));
}

struct VisibleStats {
  int pixels = 0;
  int umin = std::numeric_limits<int>::max(), umax = -1, vmin = std::numeric_limits<int>::max(), vmax = -1;
  double depth_sum = 0.0;
  int depth_n = 0;
};

void CheckImages(const cv::Mat& segmentation, const cv::Mat& depth) {
  if (segmentation.empty() || segmentation.type() != CV_32SC1) {
    throw std::invalid_argument("SimulatedBoxDetector::Detect: segmentation must be a non-empty CV_32SC1 image");
  }
  if (depth.type() != CV_32FC1 || depth.size() != segmentation.size()) {
    throw std::invalid_argument("SimulatedBoxDetector::Detect: depth must be CV_32FC1 of the segmentation's size");
  }
}

// ---- Silhouette estimate -------------------------------------------------------------------------------------

using Point2 = Eigen::Vector2d;

// Andrew's monotone chain; counter-clockwise hull without collinear points.
std::vector<Point2> ConvexHull(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  const auto cross = [](const Point2& o, const Point2& a, const Point2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Point2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Points of a sphere's silhouette seen from the camera origin: the circle where the tangent cone touches it.
void AppendSphereRim(const Eigen::Vector3d& centre_camera, double radius, std::vector<Eigen::Vector3d>* out) {
  const double d = centre_camera.norm();
  if (d <= radius) return;  // the camera is inside: no silhouette to speak of
  const Eigen::Vector3d axis = centre_camera / d;
  const Eigen::Vector3d q = centre_camera * (1.0 - radius * radius / (d * d));
  const double rho = radius * std::sqrt(d * d - radius * radius) / d;
  const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  constexpr int kRim = 64;
  for (int i = 0; i < kRim; ++i) {
    const double a = 2.0 * M_PI * i / kRim;
    out->push_back(q + rho * (std::cos(a) * e1 + std::sin(a) * e2));
  }
}

// Points in the camera frame whose convex hull projects onto the geom's silhouette.
std::vector<Eigen::Vector3d> SilhouettePoints(const mjModel* m, const mjData* d, int g,
                                              const Eigen::Isometry3d& X_camera_world) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = d->geom_xmat[9 * g + i];
  Eigen::Isometry3d X_world_geom = Eigen::Isometry3d::Identity();
  X_world_geom.linear() = R;
  X_world_geom.translation() << d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2];
  const Eigen::Isometry3d X_camera_geom = X_camera_world * X_world_geom;
  const double* s = m->geom_size + 3 * g;
  std::vector<Eigen::Vector3d> pts;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      for (int i = 0; i < 8; ++i) {
        pts.push_back(X_camera_geom *
                      Eigen::Vector3d((i & 1 ? 1 : -1) * s[0], (i & 2 ? 1 : -1) * s[1], (i & 4 ? 1 : -1) * s[2]));
      }
      break;
    case mjGEOM_SPHERE:
      AppendSphereRim(X_camera_geom.translation(), s[0], &pts);
      break;
    case mjGEOM_CAPSULE:  // the hull of its two end spheres
      AppendSphereRim(X_camera_geom * Eigen::Vector3d(0, 0, s[1]), s[0], &pts);
      AppendSphereRim(X_camera_geom * Eigen::Vector3d(0, 0, -s[1]), s[0], &pts);
      break;
    case mjGEOM_CYLINDER: {  // the hull of its two rims
      constexpr int kRim = 64;
      for (int i = 0; i < kRim; ++i) {
        const double a = 2.0 * M_PI * i / kRim;
        for (double z : {s[1], -s[1]}) {
          pts.push_back(X_camera_geom * Eigen::Vector3d(s[0] * std::cos(a), s[0] * std::sin(a), z));
        }
      }
      break;
    }
    case mjGEOM_ELLIPSOID: {  // dense points on it (Fibonacci lattice): within about 1 % of its silhouette
      constexpr int kPoints = 400;
      const double golden = M_PI * (3.0 - std::sqrt(5.0));
      for (int i = 0; i < kPoints; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / kPoints, r = std::sqrt(1.0 - z * z), a = golden * i;
        pts.push_back(X_camera_geom * Eigen::Vector3d(s[0] * r * std::cos(a), s[1] * r * std::sin(a), s[2] * z));
      }
      break;
    }
    case mjGEOM_MESH: {  // compiled mesh vertices are in the geom frame
      const int mesh = m->geom_dataid[g];
      for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
        const float* v = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + i);
        pts.push_back(X_camera_geom * Eigen::Vector3d(v[0], v[1], v[2]));
      }
      break;
    }
    default:
      throw std::invalid_argument("ProjectedSilhouettePixels: geom " + std::to_string(g) +
                                  " is a plane or height field, which has no silhouette to estimate; pass "
                                  "amodal pixel counts instead");
  }
  return pts;
}

}  // namespace

void SimulatedBoxDetectorConfig::Validate() const {
  if (classes.empty()) throw std::invalid_argument("SimulatedBoxDetectorConfig.classes: expected at least one class");
  double share_sum = 0.0;
  for (const auto& [name, c] : classes) {
    if (name.empty()) throw std::invalid_argument("SimulatedBoxDetectorConfig.classes: a class name is empty");
    const std::string f = "classes." + name + ".";
    RequireInUnit(f + "base_recall", c.base_recall);
    RequireNonNegative(f + "min_box_px", c.min_box_px);
    RequireNonNegative(f + "far_start_m", c.far_start_m);
    RequireNonNegative(f + "recall_drop_per_m", c.recall_drop_per_m);
    RequireNonNegative(f + "jitter_frac", c.jitter_frac);
    RequireInUnit(f + "score_mean", c.score_mean);
    RequireNonNegative(f + "score_std", c.score_std);
    RequireNonNegative(f + "false_positive_share", c.false_positive_share);
    RequirePositive(f + "false_positive_width_px", c.false_positive_width_px);
    RequirePositive(f + "false_positive_height_px", c.false_positive_height_px);
    share_sum += c.false_positive_share;
  }
  RequireNonNegative("false_positives_per_frame", false_positives_per_frame);
  if (false_positives_per_frame > 0.0) {
    Require(share_sum > 0.0, "classes.*.false_positive_share", "a positive sum when false_positives_per_frame > 0",
            share_sum);
  }
  RequireInUnit("class_confusion_rate", class_confusion_rate);
  Require(min_pixels >= 1, "min_pixels", "an integer >= 1", min_pixels);
  RequireInUnit("min_visible_fraction", min_visible_fraction);
  RequireInUnit("min_in_image_fraction", min_in_image_fraction);
}

ObjectTable ObjectTable::FromGeomNamePrefixes(const mjModel* model,
                                              const std::map<std::string, std::string>& prefix_to_class) {
  if (!model) throw std::invalid_argument("ObjectTable::FromGeomNamePrefixes: model is null");
  for (const auto& [prefix, cls] : prefix_to_class) {
    if (prefix.empty() || cls.empty()) {
      throw std::invalid_argument("ObjectTable::FromGeomNamePrefixes: empty prefix or class ('" + prefix + "' -> '" +
                                  cls + "')");
    }
  }
  ObjectTable table;
  std::set<std::string> used;
  // (root body, class) -> instance id, and the depth of the body its name comes from.
  std::map<std::pair<int, std::string>, int> id_of_root_class;
  std::map<int, int> name_depth;
  int next_id = 0;
  for (int g = 0; g < model->ngeom; ++g) {
    const char* raw = mj_id2name(model, mjOBJ_GEOM, g);
    if (!raw) continue;
    const std::string name(raw);
    const std::pair<const std::string, std::string>* best = nullptr;
    for (const auto& entry : prefix_to_class) {
      if (name.compare(0, entry.first.size(), entry.first) == 0 &&
          (!best || entry.first.size() > best->first.size())) {
        best = &entry;
      }
    }
    if (!best) continue;
    used.insert(best->first);
    const int body = model->geom_bodyid[g];
    int id;
    if (body == 0) {
      id = next_id++;
      table.instance_names[id] = name;
    } else {
      int root = body, depth = 0;
      while (model->body_parentid[root] != 0) {
        root = model->body_parentid[root];
        ++depth;
      }
      const auto key = std::make_pair(root, best->second);
      auto it = id_of_root_class.find(key);
      if (it == id_of_root_class.end()) it = id_of_root_class.emplace(key, next_id++).first;
      id = it->second;
      // Named after the outermost body holding a geom of the instance: the door's frame, the handle's own body.
      const auto known = name_depth.find(id);
      if (known == name_depth.end() || depth < known->second) {
        name_depth[id] = depth;
        const char* body_name = mj_id2name(model, mjOBJ_BODY, body);
        table.instance_names[id] = body_name ? body_name : "body" + std::to_string(body);
      }
    }
    table.by_geom[g] = {id, best->second};
  }
  for (const auto& entry : prefix_to_class) {
    if (!used.count(entry.first)) {
      throw std::invalid_argument("ObjectTable::FromGeomNamePrefixes: prefix '" + entry.first +
                                  "' matches no geom name (or only geoms a longer prefix claims)");
    }
  }
  return table;
}

namespace {

// Points less than this in front of the camera are left out of the projections.
constexpr double kMinDepth = 0.01;

// The geoms of each wanted instance (all when `instance_ids` is empty), after checking the inputs the projections
// need; `who` names the caller in the error.
std::map<int, std::vector<int>> GeomsOfInstances(const char* who, const ObjectTable& objects, const mjModel* model,
                                                 const mjData* data, const perception::CameraCalibration& calibration,
                                                 const std::vector<int>& instance_ids) {
  const auto& K = calibration.intrinsics;
  if (!model || !data || K.width <= 0 || K.height <= 0) {
    throw std::invalid_argument(std::string(who) + ": needs a model, data and a calibration with an image size");
  }
  const std::set<int> wanted(instance_ids.begin(), instance_ids.end());
  std::map<int, std::vector<int>> geoms_of;
  for (const auto& [g, label] : objects.by_geom) {
    if (g < 0 || g >= model->ngeom) {
      throw std::invalid_argument(std::string(who) + ": geom id " + std::to_string(g) + " not in the model");
    }
    if (wanted.empty() || wanted.count(label.instance_id)) geoms_of[label.instance_id].push_back(g);
  }
  return geoms_of;
}

}  // namespace

std::map<int, int> ProjectedSilhouettePixels(const ObjectTable& objects, const mjModel* model, const mjData* data,
                                             const perception::CameraCalibration& calibration,
                                             const std::vector<int>& instance_ids) {
  const auto& K = calibration.intrinsics;
  const auto geoms_of = GeomsOfInstances("ProjectedSilhouettePixels", objects, model, data, calibration, instance_ids);
  const Eigen::Isometry3d X_camera_world = calibration.X_world_camera.inverse();
  std::map<int, int> out;
  for (const auto& [id, geoms] : geoms_of) {
    // Pixel-centre spans of each geom's silhouette per row; their union per row is the instance's.
    std::vector<std::vector<std::pair<int, int>>> spans(K.height);
    for (int g : geoms) {
      std::vector<Point2> uv;
      for (const auto& p : SilhouettePoints(model, data, g, X_camera_world)) {
        if (p.z() >= kMinDepth) uv.push_back(K.Project(p));
      }
      const std::vector<Point2> hull = ConvexHull(uv);
      if (hull.size() < 3) continue;
      double ymin = hull[0].y(), ymax = hull[0].y();
      for (const auto& q : hull) {
        ymin = std::min(ymin, q.y());
        ymax = std::max(ymax, q.y());
      }
      const int r0 = std::max(0, static_cast<int>(std::ceil(ymin)));
      const int r1 = std::min(K.height - 1, static_cast<int>(std::floor(ymax)));
      for (int r = r0; r <= r1; ++r) {
        double xl = std::numeric_limits<double>::infinity(), xr = -xl;
        for (size_t i = 0; i < hull.size(); ++i) {
          const Point2& a = hull[i];
          const Point2& b = hull[(i + 1) % hull.size()];
          if ((a.y() - r) * (b.y() - r) > 0.0) continue;  // the edge does not reach this row
          if (a.y() == b.y()) {
            xl = std::min({xl, a.x(), b.x()});
            xr = std::max({xr, a.x(), b.x()});
          } else {
            const double x = a.x() + (r - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            xl = std::min(xl, x);
            xr = std::max(xr, x);
          }
        }
        const int c0 = static_cast<int>(std::max(0.0, std::ceil(xl)));
        const int c1 = static_cast<int>(std::min(K.width - 1.0, std::floor(xr)));
        if (c0 <= c1) spans[r].emplace_back(c0, c1);
      }
    }
    int pixels = 0;
    for (auto& row : spans) {
      std::sort(row.begin(), row.end());
      int end = -1;  // last column counted in this row
      for (const auto& [c0, c1] : row) {
        if (c1 <= end) continue;
        pixels += c1 - std::max(c0, end + 1) + 1;
        end = c1;
      }
    }
    out[id] = pixels;
  }
  return out;
}

std::map<int, double> ProjectedInImageFraction(const ObjectTable& objects, const mjModel* model, const mjData* data,
                                              const perception::CameraCalibration& calibration,
                                              const std::vector<int>& instance_ids) {
  const auto& K = calibration.intrinsics;
  const auto geoms_of = GeomsOfInstances("ProjectedInImageFraction", objects, model, data, calibration, instance_ids);
  const Eigen::Isometry3d X_camera_world = calibration.X_world_camera.inverse();
  std::map<int, double> out;
  for (const auto& [id, geoms] : geoms_of) {
    double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
    bool behind = false;
    for (int g : geoms) {
      for (const auto& p : SilhouettePoints(model, data, g, X_camera_world)) {
        if (p.z() < kMinDepth) {
          behind = true;
          continue;
        }
        const Point2 q = K.Project(p);
        u0 = std::min(u0, q.x());
        u1 = std::max(u1, q.x());
        v0 = std::min(v0, q.y());
        v1 = std::max(v1, q.y());
      }
    }
    // Pixel centres 0..W-1 cover [-0.5, W - 0.5).
    const double area = std::max(0.0, u1 - u0) * std::max(0.0, v1 - v0);
    const double inside = std::max(0.0, std::min(u1, K.width - 0.5) - std::max(u0, -0.5)) *
                          std::max(0.0, std::min(v1, K.height - 0.5) - std::max(v0, -0.5));
    // Part of it behind the camera: it reaches far out of the view, whatever the points in front give.
    out[id] = area > 0.0 ? std::min(1.0, inside / area) * (behind ? 0.5 : 1.0) : 0.0;
  }
  return out;
}

SimulatedBoxDetector::SimulatedBoxDetector(ObjectTable objects, SimulatedBoxDetectorConfig config)
    : objects_(std::move(objects)), config_(std::move(config)) {
  config_.Validate();
  std::map<int, Instance> by_id;
  int max_geom = -1;
  for (const auto& [g, label] : objects_.by_geom) {
    if (g < 0) throw std::invalid_argument("SimulatedBoxDetector: negative geom id " + std::to_string(g));
    if (label.instance_id < 0) {
      throw std::invalid_argument("SimulatedBoxDetector: geom " + std::to_string(g) + " has a negative instance id");
    }
    if (!config_.classes.count(label.class_name)) {
      throw std::invalid_argument("SimulatedBoxDetector: class '" + label.class_name + "' of instance " +
                                  std::to_string(label.instance_id) +
                                  " has no entry in SimulatedBoxDetectorConfig.classes");
    }
    auto [it, inserted] = by_id.try_emplace(label.instance_id);
    if (inserted) {
      it->second.id = label.instance_id;
      it->second.class_name = label.class_name;
      const auto name = objects_.instance_names.find(label.instance_id);
      it->second.name = name != objects_.instance_names.end() ? name->second : std::to_string(label.instance_id);
    } else if (it->second.class_name != label.class_name) {
      throw std::invalid_argument("SimulatedBoxDetector: instance " + std::to_string(label.instance_id) +
                                  " has geoms of classes '" + it->second.class_name + "' and '" + label.class_name +
                                  "'");
    }
    max_geom = std::max(max_geom, g);
  }
  std::map<int, int> slot_of_id;
  for (auto& [id, inst] : by_id) {
    slot_of_id[id] = static_cast<int>(instances_.size());
    instances_.push_back(std::move(inst));
  }
  slot_of_geom_.assign(max_geom + 1, -1);
  for (const auto& [g, label] : objects_.by_geom) slot_of_geom_[g] = slot_of_id.at(label.instance_id);
}

std::vector<perception::BoxDetection> SimulatedBoxDetector::Detect(const cv::Mat& segmentation, const cv::Mat& depth,
                                                                   const mjModel* model, const mjData* data,
                                                                   const perception::CameraCalibration& calibration,
                                                                   uint64_t frame_index,
                                                                   BoxDetectorGroundTruth* truth) const {
  CheckImages(segmentation, depth);
  if (calibration.intrinsics.width != segmentation.cols || calibration.intrinsics.height != segmentation.rows) {
    throw std::invalid_argument("SimulatedBoxDetector::Detect: calibration size differs from the segmentation's");
  }
  // Estimate only the instances in view: the rest are no candidates whatever their silhouette.
  std::set<int> seen;
  for (int r = 0; r < segmentation.rows; ++r) {
    const int* row = segmentation.ptr<int>(r);
    for (int c = 0; c < segmentation.cols; ++c) {
      const int g = row[c];
      if (g >= 0 && g < static_cast<int>(slot_of_geom_.size()) && slot_of_geom_[g] >= 0) {
        seen.insert(instances_[slot_of_geom_[g]].id);
      }
    }
  }
  const std::map<int, int> amodal =
      seen.empty() ? std::map<int, int>{}
                   : ProjectedSilhouettePixels(objects_, model, data, calibration, {seen.begin(), seen.end()});
  if (config_.min_in_image_fraction <= 0.0 || seen.empty()) return Detect(segmentation, depth, amodal, frame_index, truth);
  const std::map<int, double> in_image =
      ProjectedInImageFraction(objects_, model, data, calibration, {seen.begin(), seen.end()});
  return Detect(segmentation, depth, amodal, frame_index, truth, &in_image);
}

std::vector<perception::BoxDetection> SimulatedBoxDetector::Detect(const cv::Mat& segmentation, const cv::Mat& depth,
                                                                   const std::map<int, int>& amodal_pixels,
                                                                   uint64_t frame_index,
                                                                   BoxDetectorGroundTruth* truth,
                                                                   const std::map<int, double>* in_image_fraction) const {
  CheckImages(segmentation, depth);
  if (config_.min_in_image_fraction > 0.0 && !in_image_fraction) {
    throw std::invalid_argument("SimulatedBoxDetector::Detect: min_in_image_fraction > 0 needs in_image_fraction");
  }
  const int W = segmentation.cols, H = segmentation.rows;

  // One pass over the image: pixel count, extreme pixels and depth of each known instance.
  std::vector<VisibleStats> stats(instances_.size());
  for (int r = 0; r < H; ++r) {
    const int* seg = segmentation.ptr<int>(r);
    const float* z = depth.ptr<float>(r);
    for (int c = 0; c < W; ++c) {
      const int g = seg[c];
      if (g < 0 || g >= static_cast<int>(slot_of_geom_.size()) || slot_of_geom_[g] < 0) continue;
      VisibleStats& s = stats[slot_of_geom_[g]];
      ++s.pixels;
      s.umin = std::min(s.umin, c);
      s.umax = std::max(s.umax, c);
      s.vmin = std::min(s.vmin, r);
      s.vmax = std::max(s.vmax, r);
      if (std::isfinite(z[c]) && z[c] > 0.0f) {
        s.depth_sum += z[c];
        ++s.depth_n;
      }
    }
  }

  // A reported box and where it came from, so that truth can point at it after sorting by score.
  struct Reported {
    perception::BoxDetection box;
    int candidate = -1;  // index into the candidates, -1 for a false positive
  };
  std::vector<Reported> reported;
  std::vector<BoxCandidateTruth> candidates;
  std::vector<std::string> class_names;
  for (const auto& entry : config_.classes) class_names.push_back(entry.first);

  // The jittered, image-clipped box; at least one pixel wide and high.
  const auto jitter = [&](double lo, double hi, double sigma, double n_lo, double n_hi, int limit) {
    double a = std::max(lo + sigma * n_lo, -0.5), b = std::min(hi + sigma * n_hi, limit - 0.5);
    if (b - a < 1.0) {
      const double centre = std::clamp(0.5 * (a + b), 0.0, limit - 1.0);
      a = centre - 0.5;
      b = centre + 0.5;
    }
    return std::make_pair(a, b - a);
  };

  for (size_t k = 0; k < instances_.size(); ++k) {
    const Instance& inst = instances_[k];
    const VisibleStats& s = stats[k];
    if (s.pixels == 0) continue;
    const auto amodal = amodal_pixels.find(inst.id);
    if (amodal == amodal_pixels.end()) {
      throw std::invalid_argument("SimulatedBoxDetector::Detect: amodal_pixels has no count for instance " +
                                  std::to_string(inst.id) + " ('" + inst.name + "'), which is visible");
    }
    // An estimate below the visible count (or zero) errs towards keeping the instance a candidate.
    const double fraction = amodal->second > 0 ? std::min(1.0, double(s.pixels) / amodal->second) : 1.0;
    if (s.pixels < config_.min_pixels || fraction < config_.min_visible_fraction) continue;
    double in_image = 1.0;
    if (in_image_fraction) {
      const auto it = in_image_fraction->find(inst.id);
      if (it == in_image_fraction->end()) {
        throw std::invalid_argument("SimulatedBoxDetector::Detect: in_image_fraction has no value for instance " +
                                    std::to_string(inst.id) + " ('" + inst.name + "'), which is visible");
      }
      in_image = it->second;
      if (in_image < config_.min_in_image_fraction) continue;
    }

    BoxCandidateTruth t;
    t.instance_id = inst.id;
    t.instance_name = inst.name;
    t.class_name = inst.class_name;
    t.visible_box.class_name = inst.class_name;
    t.visible_box.score = 1.0;
    t.visible_box.x = s.umin - 0.5;
    t.visible_box.y = s.vmin - 0.5;
    t.visible_box.width = s.umax - s.umin + 1;
    t.visible_box.height = s.vmax - s.vmin + 1;
    t.visible_pixels = s.pixels;
    t.visible_fraction = fraction;
    t.in_image_fraction = in_image;
    t.distance_m = s.depth_n > 0 ? s.depth_sum / s.depth_n : std::numeric_limits<double>::quiet_NaN();

    const BoxDetectorClassConfig& c = config_.classes.at(inst.class_name);
    const double size = std::sqrt(t.visible_box.width * t.visible_box.height);
    const double size_factor =
        c.min_box_px > 0.0 ? std::clamp((size - 0.5 * c.min_box_px) / (0.5 * c.min_box_px), 0.0, 1.0) : 1.0;
    const double beyond = std::isfinite(t.distance_m) ? std::max(0.0, t.distance_m - c.far_start_m) : 0.0;
    t.detection_probability = std::clamp(c.base_recall - c.recall_drop_per_m * beyond, 0.0, 1.0) * size_factor;

    // Every draw is made whatever its outcome, in a fixed order, from this instance's own stream.
    std::mt19937_64 rng = StreamRng(config_.seed, frame_index, static_cast<uint64_t>(inst.id) + 1);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const double u_detect = uni(rng);
    double n[4];
    for (double& v : n) v = gauss(rng);
    const double u_confuse = uni(rng);
    const double u_other = uni(rng);
    const double n_score = gauss(rng);

    if (u_detect < t.detection_probability) {
      perception::BoxDetection box;
      const auto [x, w] = jitter(t.visible_box.x, t.visible_box.x + t.visible_box.width,
                                 c.jitter_frac * t.visible_box.width, n[0], n[1], W);
      const auto [y, h] = jitter(t.visible_box.y, t.visible_box.y + t.visible_box.height,
                                 c.jitter_frac * t.visible_box.height, n[2], n[3], H);
      box.x = x;
      box.width = w;
      box.y = y;
      box.height = h;
      box.class_name = inst.class_name;
      if (class_names.size() > 1 && u_confuse < config_.class_confusion_rate) {
        std::vector<const std::string*> others;
        for (const auto& name : class_names) {
          if (name != inst.class_name) others.push_back(&name);
        }
        box.class_name = *others[std::min(others.size() - 1, static_cast<size_t>(u_other * others.size()))];
      }
      box.score = std::clamp(c.score_mean + c.score_std * n_score, 0.0, 1.0);
      t.detected = true;
      reported.push_back({box, static_cast<int>(candidates.size())});
    }
    candidates.push_back(std::move(t));
  }

  // False positives: their own stream, so they do not depend on which objects are in view.
  if (config_.false_positives_per_frame > 0.0) {
    std::mt19937_64 rng = StreamRng(config_.seed, frame_index, 0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::vector<double> shares;
    for (const auto& entry : config_.classes) shares.push_back(entry.second.false_positive_share);
    std::discrete_distribution<size_t> pick(shares.begin(), shares.end());
    const int count = std::poisson_distribution<int>(config_.false_positives_per_frame)(rng);
    for (int i = 0; i < count; ++i) {
      const std::string& name = class_names[pick(rng)];
      const BoxDetectorClassConfig& c = config_.classes.at(name);
      const double factor = std::exp(std::log(2.0) * (2.0 * uni(rng) - 1.0));
      perception::BoxDetection box;
      box.class_name = name;
      box.width = std::clamp(c.false_positive_width_px * factor, 1.0, double(W));
      box.height = std::clamp(c.false_positive_height_px * factor, 1.0, double(H));
      box.x = -0.5 + uni(rng) * (W - box.width);
      box.y = -0.5 + uni(rng) * (H - box.height);
      box.score = std::clamp(c.score_mean + c.score_std * gauss(rng), 0.0, 1.0);
      reported.push_back({box, -1});
    }
  }

  std::vector<size_t> order(reported.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return reported[a].box.score > reported[b].box.score; });
  std::vector<perception::BoxDetection> out;
  out.reserve(order.size());
  std::vector<int> false_positives;
  for (size_t i = 0; i < order.size(); ++i) {
    const Reported& r = reported[order[i]];
    if (r.candidate >= 0) {
      candidates[r.candidate].detection_index = static_cast<int>(i);
    } else {
      false_positives.push_back(static_cast<int>(i));
    }
    out.push_back(r.box);
  }
  if (truth) {
    truth->candidates = std::move(candidates);
    truth->false_positive_indices = std::move(false_positives);
  }
  return out;
}

}  // namespace sim
