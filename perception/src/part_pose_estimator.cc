#include "perception/part_pose_estimator.h"

#include <pcl/features/fpfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/sample_consensus_prerejective.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace perception {
namespace {

using PointN = pcl::PointNormal;
using CloudN = pcl::PointCloud<PointN>;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Features = pcl::PointCloud<pcl::FPFHSignature33>;

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void Bad(const std::string& field, const std::string& expected) {
  throw std::invalid_argument("PartPoseConfig." + field + ": expected " + expected);
}

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  // Milliseconds since construction or the last Lap.
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - start_).count();
    start_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// A rotation taking unit vector a onto unit vector b (the shortest one).
Eigen::Matrix3d RotationBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
}

// The model downsampled onto the voxel grid, with its normals averaged per voxel and renormalised.
CloudN::Ptr DownsampleModel(const PartModel& model, double voxel_m) {
  CloudN::Ptr full(new CloudN);
  full->reserve(model.points.size());
  for (size_t i = 0; i < model.points.size(); ++i) {
    PointN p;
    p.x = static_cast<float>(model.points[i].x());
    p.y = static_cast<float>(model.points[i].y());
    p.z = static_cast<float>(model.points[i].z());
    p.normal_x = static_cast<float>(model.normals[i].x());
    p.normal_y = static_cast<float>(model.normals[i].y());
    p.normal_z = static_cast<float>(model.normals[i].z());
    full->push_back(p);
  }
  CloudN::Ptr out(new CloudN);
  pcl::VoxelGrid<PointN> grid;
  const float leaf = static_cast<float>(voxel_m);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setInputCloud(full);
  grid.filter(*out);
  // Voxels straddling a sharp edge average opposite normals: drop the few whose average nearly cancels.
  CloudN::Ptr kept(new CloudN);
  kept->reserve(out->size());
  for (PointN p : *out) {
    Eigen::Vector3f n(p.normal_x, p.normal_y, p.normal_z);
    const float norm = n.norm();
    if (norm < 0.3f) continue;
    n /= norm;
    p.normal_x = n.x();
    p.normal_y = n.y();
    p.normal_z = n.z();
    kept->push_back(p);
  }
  return kept;
}

// FPFH of `cloud` (all of it, or at `indices` with their neighbourhoods from all of it).
void ComputeFpfh(const CloudN::Ptr& cloud, double radius_m, Features* out, const pcl::IndicesPtr& indices = nullptr) {
  pcl::FPFHEstimation<PointN, PointN, pcl::FPFHSignature33> estimation;
  pcl::search::KdTree<PointN>::Ptr tree(new pcl::search::KdTree<PointN>);
  estimation.setInputCloud(cloud);
  if (indices) estimation.setIndices(indices);
  estimation.setInputNormals(cloud);
  estimation.setSearchMethod(tree);
  estimation.setRadiusSearch(radius_m);
  estimation.compute(*out);
}

// Nearest model point within a radius no larger than the cell: a uniform grid over the model, searched in the 27
// cells around the query. The ICP and the scoring ask only "the closest point within r" of a few thousand points;
// FLANN answers each such query through an OpenMP region, which costs more than the search itself.
class NearestGrid {
 public:
  NearestGrid(const CloudN& cloud, double cell_m) : cloud_(cloud), cell_(static_cast<float>(cell_m)) {
    lo_ = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f hi = -lo_;
    for (const PointN& p : cloud) {
      lo_ = lo_.cwiseMin(p.getVector3fMap());
      hi = hi.cwiseMax(p.getVector3fMap());
    }
    for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(std::floor((hi[a] - lo_[a]) / cell_)) + 1;
    start_.assign(static_cast<size_t>(dims_[0]) * dims_[1] * dims_[2] + 1, 0);
    std::vector<int> cell_of(cloud.size());
    for (size_t i = 0; i < cloud.size(); ++i) {
      cell_of[i] = Index(Cell(cloud[i].getVector3fMap()));
      ++start_[static_cast<size_t>(cell_of[i]) + 1];
    }
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(cloud.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (size_t i = 0; i < cloud.size(); ++i) items_[static_cast<size_t>(fill[static_cast<size_t>(cell_of[i])]++)] = static_cast<int>(i);
  }

  // Index of the closest point within max_m (<= the cell size) of q, or -1; *squared_m2 its squared distance.
  int Nearest(const Eigen::Vector3f& q, float max_m, float* squared_m2) const {
    const Eigen::Vector3i c = Cell(q);
    float best = max_m * max_m;
    int found = -1;
    for (int x = std::max(c.x() - 1, 0); x <= std::min(c.x() + 1, dims_[0] - 1); ++x) {
      for (int y = std::max(c.y() - 1, 0); y <= std::min(c.y() + 1, dims_[1] - 1); ++y) {
        for (int z = std::max(c.z() - 1, 0); z <= std::min(c.z() + 1, dims_[2] - 1); ++z) {
          const int cell = Index(Eigen::Vector3i(x, y, z));
          for (int k = start_[static_cast<size_t>(cell)]; k < start_[static_cast<size_t>(cell) + 1]; ++k) {
            const int i = items_[static_cast<size_t>(k)];
            const float d2 = (cloud_[static_cast<size_t>(i)].getVector3fMap() - q).squaredNorm();
            if (d2 <= best) {
              best = d2;
              found = i;
            }
          }
        }
      }
    }
    *squared_m2 = best;
    return found;
  }
  float cell_m() const { return cell_; }

 private:
  Eigen::Vector3i Cell(const Eigen::Vector3f& p) const {
    const Eigen::Vector3f f = (p - lo_) / cell_;
    // Far outside the grid: clamp to two cells beyond it (no neighbours there), avoiding int overflow.
    return f.array().floor().max(-2.0f).min(Eigen::Array3f(dims_[0] + 1, dims_[1] + 1, dims_[2] + 1)).cast<int>();
  }
  int Index(const Eigen::Vector3i& c) const { return (c.x() * dims_[1] + c.y()) * dims_[2] + c.z(); }

  const CloudN& cloud_;
  float cell_;
  Eigen::Vector3f lo_;
  int dims_[3] = {1, 1, 1};
  std::vector<int> start_;
  std::vector<int> items_;
};

struct Hypothesis {
  Eigen::Matrix4f X_part_frame = Eigen::Matrix4f::Identity();  // scene (frame) -> model
  bool from_prior = false;
  double score = -std::numeric_limits<double>::infinity();
  int inliers = 0;
  double fitness = 0.0;
  double rmse_m = 0.0;
  double violation = 0.0;  // of the checked model points
  double in_view = 0.0;    // share of the model points in the image
  double checked = 0.0;    // share of the model points the free-space test could check
};

// Everything the scoring needs, fixed for one estimate.
struct ScoringContext {
  const cv::Mat* depth = nullptr;
  const CameraIntrinsics* intrinsics = nullptr;
  Eigen::Isometry3d X_camera_frame;
  Eigen::Vector3d plane_n;
  double plane_d = 0.0;
  const CloudN* model = nullptr;  // downsampled, model frame
  const NearestGrid* model_grid = nullptr;
  const PartPoseConfig* config = nullptr;
};

ScoringContext MakeScoringContext(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                  const Eigen::Isometry3d& X_frame_camera, const Eigen::Vector3d& plane_n,
                                  double plane_d, const CloudN& model, const NearestGrid& model_grid) {
  ScoringContext context;
  context.depth = &depth;
  context.intrinsics = &intrinsics;
  context.X_camera_frame = X_frame_camera.inverse();
  context.plane_n = plane_n;
  context.plane_d = plane_d;
  context.model = &model;
  context.model_grid = &model_grid;
  return context;
}

// Fitness and rmse of the scene points against the placed model (inliers within inlier_distance_m), and the
// free-space test of the placed model's points against the image. A point under the table contradicts it. A point
// in the image is checked against the front-most surface measured in the 3 x 3 pixels around its projection (the
// window keeps points on a silhouette seen edge-on from rounding onto the background): measured farther than the
// point by more than the margin, the camera saw past it. Not checked, for want of evidence either way, where the
// 5 x 5 pixels around hold an invalid one (a dropout, the ToF's near-range limit, a specular hole: the surface
// that did not return may be the nearer one, and beside such a hole a pose or calibration error of a pixel or two
// lands a correct point on the background) or span more than free_space_edge_jump_m (a depth edge: the same, and
// the ToF's flying pixels lie in between). The violation is the share of the checked points; in_view the share of
// all that project into the image (away from its 2-pixel border).
void Score(const ScoringContext& c, const CloudN& scene, double inlier_distance_m, Hypothesis* h,
           std::vector<Eigen::Vector3d>* violating = nullptr) {
  const Eigen::Matrix4f T = h->X_part_frame;
  if (!T.allFinite()) {  // never chosen
    *h = Hypothesis{T, h->from_prior};
    return;
  }
  const float inlier = static_cast<float>(inlier_distance_m);
  int inliers = 0;
  double sum2 = 0.0;
  for (const PointN& s : scene) {
    const Eigen::Vector3f q = (T * Eigen::Vector4f(s.x, s.y, s.z, 1.0f)).head<3>();
    float squared = 0.0f;
    if (c.model_grid->Nearest(q, inlier, &squared) < 0) continue;
    ++inliers;
    sum2 += squared;
  }
  const Eigen::Isometry3d X_frame_part(T.cast<double>().inverse());
  const Eigen::Isometry3d X_camera_part = c.X_camera_frame * X_frame_part;
  const double margin = c.config->free_space_margin_m;
  const float edge_jump = static_cast<float>(c.config->free_space_edge_jump_m);
  const cv::Mat& depth = *c.depth;
  int violations = 0, checked = 0, in_view = 0;
  for (const PointN& m : *c.model) {
    const Eigen::Vector3d p_model(m.x, m.y, m.z);
    if (c.plane_n.dot(X_frame_part * p_model) + c.plane_d < -margin) {
      ++violations;
      ++checked;
      ++in_view;  // whether in the image or not, the table says no
      if (violating) violating->push_back(X_frame_part * p_model);
      continue;
    }
    const Eigen::Vector3d p_camera = X_camera_part * p_model;
    if (p_camera.z() <= 0.0) continue;
    const Eigen::Vector2d px = c.intrinsics->Project(p_camera);
    const int u0 = static_cast<int>(std::lround(px.x()));
    const int v0 = static_cast<int>(std::lround(px.y()));
    if (u0 < 2 || v0 < 2 || u0 >= depth.cols - 2 || v0 >= depth.rows - 2) continue;
    ++in_view;
    float front = std::numeric_limits<float>::infinity();  // over the 3 x 3 window
    float lo = std::numeric_limits<float>::infinity(), hi = 0.0f;  // over the 5 x 5 window
    bool complete = true;
    for (int v = v0 - 2; v <= v0 + 2 && complete; ++v) {
      const float* row = depth.ptr<float>(v);
      for (int u = u0 - 2; u <= u0 + 2; ++u) {
        const float z = row[u];
        if (!(z > 0.0f)) {  // a pixel that returned nothing may be the nearer surface: no evidence here
          complete = false;
          break;
        }
        lo = std::min(lo, z);
        hi = std::max(hi, z);
        if (std::abs(u - u0) <= 1 && std::abs(v - v0) <= 1) front = std::min(front, z);
      }
    }
    if (!complete || hi - lo > edge_jump) continue;
    ++checked;
    if (static_cast<double>(front) > p_camera.z() + margin) {
      ++violations;
      if (violating) violating->push_back(X_frame_part * p_model);
    }
  }
  const int n_scene = static_cast<int>(scene.size());
  const double n_model = static_cast<double>(std::max<size_t>(1, c.model->size()));
  h->inliers = inliers;
  h->fitness = n_scene > 0 ? static_cast<double>(inliers) / n_scene : 0.0;
  h->rmse_m = inliers > 0 ? std::sqrt(sum2 / inliers) : std::numeric_limits<double>::infinity();
  h->violation = checked > 0 ? static_cast<double>(violations) / checked : 0.0;
  h->in_view = in_view / n_model;
  h->checked = checked / n_model;
  // What lies outside the image weighs like a violation: the views are planned to have the whole part in them.
  h->score = h->fitness - c.config->free_space_weight * (h->violation + (1.0 - h->in_view));
}

// Why a scored hypothesis fails the acceptance thresholds (empty: it passes).
std::string Rejection(const Hypothesis& h, const PartPoseConfig& config) {
  std::ostringstream why;
  if (h.fitness < config.min_fitness) why << "fitness " << h.fitness << " < " << config.min_fitness << "; ";
  if (h.rmse_m > config.max_rmse_m) why << "rmse " << h.rmse_m << " m > " << config.max_rmse_m << "; ";
  if (h.violation > config.max_free_space_violation) {
    why << "free-space violation " << h.violation << " > " << config.max_free_space_violation << "; ";
  }
  if (h.in_view < config.min_in_view_share) {
    why << "in view " << h.in_view << " < " << config.min_in_view_share << " of the model; ";
  }
  return why.str();
}

// Every n-th point, n chosen so that at most max_points remain (deterministic).
CloudN::Ptr Thin(const CloudN& in, int max_points) {
  CloudN::Ptr out(new CloudN);
  const size_t max = static_cast<size_t>(max_points);
  const size_t step = std::max<size_t>(1, (in.size() + max - 1) / max);
  for (size_t i = 0; i < in.size(); i += step) out->push_back(in[i]);
  return out;
}

// Point-to-plane ICP of the scene cluster onto the model's normals (the partial view is the source, so the unseen
// part of the model, its bottom face included, never draws correspondences). Gauss-Newton on the 6-vector
// (rotation, translation) with a little damping: a view that constrains only some directions (a plate seen from
// above, a symmetric part's spin) leaves those where they are. PCL's point-to-plane estimator inverts that
// singular system outright and returns NaN, hence this loop.
Eigen::Matrix4f Refine(const CloudN& scene, const NearestGrid& model_grid, const CloudN& model,
                       const Eigen::Matrix4f& guess, double max_correspondence_m, int iterations) {
  Eigen::Isometry3d T(guess.cast<double>());
  const float max_m = static_cast<float>(max_correspondence_m);
  for (int it = 0; it < iterations; ++it) {
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    int used = 0;
    for (const PointN& s : scene) {
      const Eigen::Vector3d q = T * Eigen::Vector3d(s.x, s.y, s.z);
      float squared = 0.0f;
      const int index = model_grid.Nearest(q.cast<float>(), max_m, &squared);
      if (index < 0) continue;
      const PointN& m = model[static_cast<size_t>(index)];
      const Eigen::Vector3d n(m.normal_x, m.normal_y, m.normal_z);
      const double r = n.dot(q - Eigen::Vector3d(m.x, m.y, m.z));
      Eigen::Matrix<double, 6, 1> J;
      J << q.cross(n), n;
      H += J * J.transpose();
      g += J * r;
      ++used;
    }
    if (used < 6) break;
    const double damping = 1e-6 * H.trace() / 6.0 + 1e-12;
    const Eigen::Matrix<double, 6, 1> x = -(H + damping * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(g);
    if (!x.allFinite()) break;
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    const double angle = x.head<3>().norm();
    if (angle > 0.0) step.linear() = Eigen::AngleAxisd(angle, x.head<3>() / angle).toRotationMatrix();
    step.translation() = x.tail<3>();
    T = step * T;
    if (angle < 1e-6 && x.tail<3>().norm() < 1e-7) break;
  }
  return T.matrix().cast<float>();
}

// X_frame_part for the model resting on its base: model z along the table normal, yaw about it, the model's
// centroid over the cluster's centre and its lowest point on the table.
Eigen::Isometry3d RestingPose(const Eigen::Vector3d& n, double d, const Eigen::Matrix3d& R_yawed,
                              const Eigen::Vector3d& cluster_centre, const Eigen::Vector3d& model_centroid,
                              double model_min_z) {
  const Eigen::Vector3d on_plane = cluster_centre - (n.dot(cluster_centre) + d) * n;
  const Eigen::Vector3d anchor(model_centroid.x(), model_centroid.y(), model_min_z);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_yawed;
  X.translation() = on_plane - R_yawed * anchor;
  return X;
}

// The symmetric model's rotation about its own z chosen so that model x lies as close to frame x as the axis
// allows (or frame y, where the axis is along frame x): any yaw fits the image equally.
Eigen::Isometry3d CanonicalYaw(const Eigen::Isometry3d& X_frame_part) {
  const Eigen::Matrix3d R = X_frame_part.linear();
  const Eigen::Vector3d axis = R.col(2);
  Eigen::Vector3d reference = Eigen::Vector3d::UnitX();
  if (std::abs(axis.dot(reference)) > 0.9) reference = Eigen::Vector3d::UnitY();
  Eigen::Vector3d x = reference - axis.dot(reference) * axis;
  x.normalize();
  Eigen::Matrix3d R_canonical;
  R_canonical.col(0) = x;
  R_canonical.col(1) = axis.cross(x);
  R_canonical.col(2) = axis;
  // Rotating about the model's z axis through the model origin keeps that axis: the translation is unchanged.
  Eigen::Isometry3d out = X_frame_part;
  out.linear() = R_canonical;
  return out;
}

}  // namespace

struct PreparedPartModel::Impl {
  PartModel model;
  double voxel_m = 0.0;
  double fpfh_radius_m = 0.0;
  double min_z = 0.0;  // the model's lowest point: its base, where it rests on the table
  CloudN::Ptr cloud;
  Features::Ptr features;
};

PreparedPartModel::PreparedPartModel(const PartModel& model, const PartPoseConfig& config) {
  model.Validate();
  config.Validate();
  auto impl = std::make_shared<Impl>();
  impl->model = model;
  impl->voxel_m = config.voxel_m;
  impl->fpfh_radius_m = config.fpfh_radius_m;
  impl->min_z = std::numeric_limits<double>::max();
  for (const Eigen::Vector3d& p : model.points) impl->min_z = std::min(impl->min_z, p.z());
  impl->cloud = DownsampleModel(model, config.voxel_m);
  impl->features.reset(new Features);
  ComputeFpfh(impl->cloud, config.fpfh_radius_m, impl->features.get());
  impl_ = std::move(impl);
}

const PartModel& PreparedPartModel::model() const { return impl_->model; }
double PreparedPartModel::voxel_m() const { return impl_->voxel_m; }
double PreparedPartModel::fpfh_radius_m() const { return impl_->fpfh_radius_m; }
int PreparedPartModel::num_points() const { return static_cast<int>(impl_->cloud->size()); }

void PartModel::Validate() const {
  const std::string where = "PartModel '" + name + "'.";
  if (points.empty()) throw std::invalid_argument(where + "points: expected at least one point");
  if (normals.size() != points.size()) {
    throw std::invalid_argument(where + "normals: expected " + std::to_string(points.size()) + " (one per point), got " +
                                std::to_string(normals.size()));
  }
  for (size_t i = 0; i < normals.size(); ++i) {
    if (!(std::abs(normals[i].norm() - 1.0) < 1e-3)) {
      throw std::invalid_argument(where + "normals[" + std::to_string(i) + "]: expected a unit vector");
    }
  }
  if (!(diameter_m > 0.0)) throw std::invalid_argument(where + "diameter_m: expected > 0 (see ModelDiameter)");
}

double ModelDiameter(const std::vector<Eigen::Vector3d>& points) {
  double best2 = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    for (size_t j = i + 1; j < points.size(); ++j) best2 = std::max(best2, (points[i] - points[j]).squaredNorm());
  }
  return std::sqrt(best2);
}

void PartPoseConfig::Validate() const {
  if (depth_stride_px < 1) Bad("depth_stride_px", ">= 1");
  if (!(min_depth_m > 0.0)) Bad("min_depth_m", "> 0");
  if (!(max_depth_m > min_depth_m)) Bad("max_depth_m", "> min_depth_m");
  for (int a = 0; a < 3; ++a) {
    if (!(roi_max_m[a] > roi_min_m[a])) Bad("roi_max_m", "> roi_min_m on every axis");
  }
  if (!(voxel_m > 0.0)) Bad("voxel_m", "> 0");
  if (!(table_distance_m > 0.0)) Bad("table_distance_m", "> 0");
  if (!(table_max_angle_rad > 0.0 && table_max_angle_rad < kPi / 2)) Bad("table_max_angle_rad", "in (0, pi/2)");
  if (table_max_iterations < 1) Bad("table_max_iterations", ">= 1");
  if (table_min_points < 3) Bad("table_min_points", ">= 3");
  if (!(above_table_min_m >= 0.0)) Bad("above_table_min_m", ">= 0");
  if (!(above_table_max_m > above_table_min_m)) Bad("above_table_max_m", "> above_table_min_m");
  if (!(cluster_tolerance_m > 0.0)) Bad("cluster_tolerance_m", "> 0");
  if (min_cluster_points < 1) Bad("min_cluster_points", ">= 1");
  if (!(max_cluster_extent_factor > 0.0)) Bad("max_cluster_extent_factor", "> 0");
  if (!(min_cluster_extent_factor >= 0.0 && min_cluster_extent_factor < max_cluster_extent_factor)) {
    Bad("min_cluster_extent_factor", "in [0, max_cluster_extent_factor)");
  }
  if (!(normal_radius_m > 0.0)) Bad("normal_radius_m", "> 0");
  if (!(fpfh_radius_m > normal_radius_m)) Bad("fpfh_radius_m", "> normal_radius_m");
  if (global_max_iterations < 1) Bad("global_max_iterations", ">= 1");
  if (global_correspondence_randomness < 1) Bad("global_correspondence_randomness", ">= 1");
  if (!(global_similarity_threshold >= 0.0 && global_similarity_threshold < 1.0)) {
    Bad("global_similarity_threshold", "in [0, 1)");
  }
  if (!(global_max_correspondence_m > 0.0)) Bad("global_max_correspondence_m", "> 0");
  if (!(global_inlier_fraction > 0.0 && global_inlier_fraction <= 1.0)) Bad("global_inlier_fraction", "in (0, 1]");
  if (global_max_points < 10) Bad("global_max_points", ">= 10");
  if (table_prior_yaws < 0) Bad("table_prior_yaws", ">= 0");
  if (table_prior_refined < 1) Bad("table_prior_refined", ">= 1");
  if (screen_icp_iterations < 0) Bad("screen_icp_iterations", ">= 0");
  if (screen_max_points < 10) Bad("screen_max_points", ">= 10");
  if (hypothesis_max_points < 10) Bad("hypothesis_max_points", ">= 10");
  if (!(icp_max_correspondence_m > 0.0)) Bad("icp_max_correspondence_m", "> 0");
  if (!(icp_final_correspondence_m > 0.0 && icp_final_correspondence_m <= icp_max_correspondence_m)) {
    Bad("icp_final_correspondence_m", "in (0, icp_max_correspondence_m]");
  }
  if (hypothesis_icp_iterations < 1) Bad("hypothesis_icp_iterations", ">= 1");
  if (final_icp_iterations < 0) Bad("final_icp_iterations", ">= 0");
  if (!(inlier_distance_m > 0.0)) Bad("inlier_distance_m", "> 0");
  if (!(free_space_margin_m > 0.0)) Bad("free_space_margin_m", "> 0");
  if (!(free_space_weight >= 0.0)) Bad("free_space_weight", ">= 0");
  if (!(min_fitness >= 0.0 && min_fitness <= 1.0)) Bad("min_fitness", "in [0, 1]");
  if (!(max_rmse_m > 0.0)) Bad("max_rmse_m", "> 0");
  if (!(max_free_space_violation >= 0.0 && max_free_space_violation <= 1.0)) {
    Bad("max_free_space_violation", "in [0, 1]");
  }
  if (!(free_space_edge_jump_m > 0.0)) Bad("free_space_edge_jump_m", "> 0");
  if (!(min_in_view_share >= 0.0 && min_in_view_share <= 1.0)) Bad("min_in_view_share", "in [0, 1]");
  if (max_candidate_clusters < 1) Bad("max_candidate_clusters", ">= 1");
}

const char* ToString(PartPoseStatus status) {
  switch (status) {
    case PartPoseStatus::kOk: return "ok";
    case PartPoseStatus::kNoTable: return "no_table";
    case PartPoseStatus::kNoCluster: return "no_cluster";
    case PartPoseStatus::kRegistrationFailed: return "registration_failed";
    case PartPoseStatus::kPoorFit: return "poor_fit";
  }
  return "unknown";
}

PartPoseResult EstimatePartPose(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                const Eigen::Isometry3d& X_frame_camera, const Eigen::Vector3d& up_in_frame,
                                const PartModel& model, const PartPoseConfig& config, uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  const PreparedPartModel prepared(model, config);
  const double model_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  PartPoseResult result = EstimatePartPose(depth, intrinsics, X_frame_camera, up_in_frame, prepared, config, seed);
  result.stage_ms["model"] = model_ms;
  return result;
}

namespace {

// Largest squared distance between a point of a and one of b, stopping early once it exceeds stop2.
float MaxDistance2(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b, float stop2) {
  float best = 0.0f;
  for (const Eigen::Vector3f& p : a) {
    for (const Eigen::Vector3f& q : b) best = std::max(best, (p - q).squaredNorm());
    if (best > stop2) return best;
  }
  return best;
}

// Throws std::invalid_argument on inputs that EstimatePartPose and ScorePartPose cannot use; `who` names the call.
void CheckInputs(const cv::Mat& depth, const CameraIntrinsics& intrinsics, const Eigen::Vector3d& up_in_frame,
                 const PreparedPartModel& prepared, const PartPoseConfig& config, const char* who) {
  config.Validate();
  if (prepared.voxel_m() != config.voxel_m || prepared.fpfh_radius_m() != config.fpfh_radius_m) {
    throw std::invalid_argument(std::string(who) + ": the model was prepared for voxel_m " +
                                std::to_string(prepared.voxel_m()) + ", fpfh_radius_m " +
                                std::to_string(prepared.fpfh_radius_m()) + ", not this config's");
  }
  if (depth.empty() || depth.type() != CV_32FC1) {
    throw std::invalid_argument(std::string(who) + ": depth must be a non-empty CV_32FC1 image (metres)");
  }
  if (depth.cols != intrinsics.width || depth.rows != intrinsics.height) {
    throw std::invalid_argument(std::string(who) + ": depth is " + std::to_string(depth.cols) + "x" +
                                std::to_string(depth.rows) + ", the intrinsics say " +
                                std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  }
  if (!(up_in_frame.norm() > 0.0)) throw std::invalid_argument(std::string(who) + ": up_in_frame must be non-zero");
}

// The stages before registration, shared by the estimate and the scoring of a given pose: lift, table, cluster.
// Fills result's cloud_points, table_plane and stage_ms; on failure its status and message, and
// returns false. *candidates: the groups of points above the table that may be the part, in the frame, the larger
// first.
bool SegmentPart(const cv::Mat& depth, const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_frame_camera,
                 const Eigen::Vector3d& up, const PartModel& model, const PartPoseConfig& config, Stopwatch& watch,
                 PartPoseResult* result, Eigen::Vector3d* plane_n_out, double* plane_d_out,
                 std::vector<Cloud::Ptr>* candidates) {
  // ---- Lift: valid pixels to the frame, cropped, on the voxel grid.
  Cloud::Ptr lifted(new Cloud);
  {
    const Eigen::Isometry3f X = X_frame_camera.cast<float>();
    const Eigen::Vector3f lo = config.roi_min_m.cast<float>(), hi = config.roi_max_m.cast<float>();
    lifted->reserve(static_cast<size_t>(depth.rows / config.depth_stride_px + 1) *
                    static_cast<size_t>(depth.cols / config.depth_stride_px + 1));
    for (int v = 0; v < depth.rows; v += config.depth_stride_px) {
      const float* row = depth.ptr<float>(v);
      for (int u = 0; u < depth.cols; u += config.depth_stride_px) {
        const float z = row[u];
        if (!(z >= config.min_depth_m && z <= config.max_depth_m)) continue;  // also drops 0 and NaN
        const Eigen::Vector3f p = X * intrinsics.Backproject(u, v, z).cast<float>();
        if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
        lifted->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
      }
    }
  }
  Cloud::Ptr cloud(new Cloud);
  if (!lifted->empty()) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const float leaf = static_cast<float>(config.voxel_m);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.setInputCloud(lifted);
    grid.filter(*cloud);
  }
  result->cloud_points = static_cast<int>(cloud->size());
  result->stage_ms["lift"] = watch.Lap();

  // ---- Table: the dominant plane perpendicular to up.
  Eigen::Vector3d plane_n = up;
  double plane_d = 0.0;
  {
    pcl::ModelCoefficients coefficients;
    pcl::PointIndices inliers;
    if (static_cast<int>(cloud->size()) >= config.table_min_points) {
      pcl::SACSegmentation<pcl::PointXYZ> seg;
      seg.setOptimizeCoefficients(true);
      seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
      seg.setMethodType(pcl::SAC_RANSAC);
      seg.setAxis(up.cast<float>());
      seg.setEpsAngle(config.table_max_angle_rad);
      seg.setDistanceThreshold(config.table_distance_m);
      seg.setMaxIterations(config.table_max_iterations);
      seg.setInputCloud(cloud);
      seg.segment(inliers, coefficients);
    }
    result->stage_ms["table"] = watch.Lap();
    if (static_cast<int>(inliers.indices.size()) < config.table_min_points || coefficients.values.size() != 4) {
      result->status = PartPoseStatus::kNoTable;
      std::ostringstream why;
      why << "no plane within " << config.table_max_angle_rad << " rad of up with " << config.table_min_points
          << " inliers (" << inliers.indices.size() << " of " << cloud->size() << " points)";
      result->message = why.str();
      return false;
    }
    Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
    double d = coefficients.values[3];
    const double norm = n.norm();
    n /= norm;
    d /= norm;
    if (n.dot(up) < 0.0) {
      n = -n;
      d = -d;
    }
    // The optimised coefficients can leave the angle window; a table tilted that far is not the table.
    if (std::acos(std::min(1.0, n.dot(up))) > config.table_max_angle_rad + 1e-6) {
      result->status = PartPoseStatus::kNoTable;
      result->message = "the plane found is tilted beyond table_max_angle_rad from up";
      return false;
    }
    plane_n = n;
    plane_d = d;
    result->table_plane << n, d;
  }

  // ---- Cluster: what lies above the table, grouped; the group of the part's size.
  Cloud::Ptr above(new Cloud);
  for (const pcl::PointXYZ& p : *cloud) {
    const double h = plane_n.dot(Eigen::Vector3d(p.x, p.y, p.z)) + plane_d;
    if (h > config.above_table_min_m && h < config.above_table_max_m) above->push_back(p);
  }
  {
    // Fragments: dropouts (the ToF's near range cutting off a tall part's top, specular holes) split one part into
    // pieces, so groups are taken smaller than a part and merged below.
    std::vector<pcl::PointIndices> clusters;
    if (!above->empty()) {
      pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
      tree->setInputCloud(above);
      pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
      extraction.setClusterTolerance(config.cluster_tolerance_m);
      extraction.setMinClusterSize(std::max(1, config.min_cluster_points / 4));
      extraction.setMaxClusterSize(std::numeric_limits<int>::max());
      extraction.setSearchMethod(tree);
      extraction.setInputCloud(above);
      extraction.extract(clusters);
    }
    // Extent: the largest point distance (exact on up to 1500 points per fragment, evenly thinned beyond: a partial
    // view of the part never spans more than the part's diameter).
    const double max_extent = config.max_cluster_extent_factor * model.diameter_m + 2.0 * config.voxel_m;
    const double min_extent = config.min_cluster_extent_factor * model.diameter_m;
    const float max_extent2 = static_cast<float>(max_extent * max_extent);
    struct Fragment {
      const pcl::PointIndices* indices;
      std::vector<Eigen::Vector3f> sample;
    };
    std::vector<Fragment> fragments;
    int too_large = 0;
    for (const pcl::PointIndices& cluster : clusters) {
      Fragment f{&cluster, {}};
      const size_t step = cluster.indices.size() / 1500 + 1;
      for (size_t j = 0; j < cluster.indices.size(); j += step) {
        f.sample.push_back((*above)[static_cast<size_t>(cluster.indices[j])].getVector3fMap());
      }
      if (MaxDistance2(f.sample, f.sample, max_extent2) > max_extent2) {
        ++too_large;
        continue;
      }
      fragments.push_back(std::move(f));
    }
    // Groups: the largest fragment left, with every other that keeps the group within max_extent (largest first).
    std::stable_sort(fragments.begin(), fragments.end(), [](const Fragment& a, const Fragment& b) {
      return a.indices->indices.size() > b.indices->indices.size();
    });
    const Eigen::Isometry3f X_camera_frame = X_frame_camera.inverse().cast<float>();
    const float border_px = static_cast<float>(2 * config.depth_stride_px);
    std::vector<bool> used(fragments.size(), false);
    std::vector<Cloud::Ptr> groups;
    int too_small = 0, cut = 0;
    for (size_t i = 0; i < fragments.size(); ++i) {
      if (used[i]) continue;
      used[i] = true;
      std::vector<Eigen::Vector3f> sample = fragments[i].sample;
      std::vector<size_t> members{i};
      for (size_t j = i + 1; j < fragments.size(); ++j) {
        if (used[j] || MaxDistance2(sample, fragments[j].sample, max_extent2) > max_extent2) continue;
        used[j] = true;
        members.push_back(j);
        sample.insert(sample.end(), fragments[j].sample.begin(), fragments[j].sample.end());
      }
      Cloud::Ptr g(new Cloud);
      for (const size_t m : members) {
        for (const auto k : fragments[m].indices->indices) g->push_back((*above)[static_cast<size_t>(k)]);
      }
      const double extent = std::sqrt(static_cast<double>(MaxDistance2(sample, sample, max_extent2)));
      if (extent < min_extent || static_cast<int>(g->size()) < config.min_cluster_points) {
        ++too_small;
        continue;
      }
      // Cut by the image's border, a group may be part of something larger than the part that the extent test
      // cannot bound (a wall beyond the table, a tray): not a candidate. Views are planned to hold the whole part.
      bool truncated = false;
      for (const Eigen::Vector3f& q : sample) {
        const Eigen::Vector3f c = X_camera_frame * q;
        if (c.z() <= 0.0f) continue;
        const Eigen::Vector2d px = intrinsics.Project(c.cast<double>());
        if (px.x() < border_px || px.y() < border_px || px.x() > intrinsics.width - 1 - border_px ||
            px.y() > intrinsics.height - 1 - border_px) {
          truncated = true;
          break;
        }
      }
      if (truncated) {
        ++cut;
        continue;
      }
      groups.push_back(std::move(g));
    }
    std::stable_sort(groups.begin(), groups.end(),
                     [](const Cloud::Ptr& a, const Cloud::Ptr& b) { return a->size() > b->size(); });
    result->stage_ms["cluster"] = watch.Lap();
    if (groups.empty()) {
      result->status = PartPoseStatus::kNoCluster;
      std::ostringstream why;
      why << clusters.size() << " group(s) of >= " << std::max(1, config.min_cluster_points / 4)
          << " points above the table (" << above->size() << " points): " << too_large << " wider than "
          << max_extent << " m, the rest merged into " << too_small << " narrower than " << min_extent
          << " m or of fewer than " << config.min_cluster_points << " points and " << cut
          << " cut by the image's border";
      result->message = why.str();
      return false;
    }
    *candidates = std::move(groups);
  }
  *plane_n_out = plane_n;
  *plane_d_out = plane_d;
  return true;
}

// The cluster's points that have a normal (toward the camera), the rest (too few neighbours for a plane: specks,
// stray flying pixels) dropped.
CloudN::Ptr WithNormals(const Cloud& part, const Eigen::Vector3d& camera_in_frame, double radius_m) {
  Cloud::Ptr input(new Cloud(part));
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  pcl::PointCloud<pcl::Normal> normals;
  estimation.setInputCloud(input);
  estimation.setSearchMethod(tree);
  estimation.setRadiusSearch(radius_m);
  estimation.setViewPoint(static_cast<float>(camera_in_frame.x()), static_cast<float>(camera_in_frame.y()),
                          static_cast<float>(camera_in_frame.z()));
  estimation.compute(normals);
  CloudN::Ptr scene(new CloudN);
  for (size_t i = 0; i < input->size(); ++i) {
    if (!std::isfinite(normals[i].normal_x)) continue;
    PointN p;
    p.getVector3fMap() = (*input)[i].getVector3fMap();
    p.normal_x = normals[i].normal_x;
    p.normal_y = normals[i].normal_y;
    p.normal_z = normals[i].normal_z;
    scene->push_back(p);
  }
  return scene;
}

// Registration, refinement and scoring of one candidate cluster (the stages after SegmentPart). Fills result's
// pose, status and report fields and adds to its stage_ms; *score: the chosen hypothesis's (for ranking candidates).
void EstimateOnCluster(const Cloud& part, const Eigen::Isometry3d& X_frame_camera, const PartModel& model,
                       const CloudN::Ptr& model_cloud, const Features::Ptr& model_features, double model_min_z,
                       const ScoringContext& context, const PartPoseConfig& config, uint64_t seed, Stopwatch& watch,
                       PartPoseResult* result, double* score) {
  const Eigen::Vector3d& plane_n = context.plane_n;
  const double plane_d = context.plane_d;
  const NearestGrid& model_grid = *context.model_grid;
  *score = -std::numeric_limits<double>::infinity();
  // ---- Features: scene normals toward the camera, FPFH (the model's come prepared).
  const CloudN::Ptr scene = WithNormals(part, X_frame_camera.translation(), config.normal_radius_m);
  result->cluster_points = static_cast<int>(scene->size());
  Features::Ptr scene_features(new Features);  // at source_indices
  pcl::IndicesPtr source_indices(new pcl::Indices);
  {
    // Only the points the global registration samples need a feature (each consensus check looks all of them up
    // in the model, so they are thinned to global_max_points); their neighbourhoods span the whole cluster.
    const size_t max = static_cast<size_t>(config.global_max_points);
    const size_t step = std::max<size_t>(1, (scene->size() + max - 1) / max);
    for (size_t i = 0; i < scene->size(); i += step) source_indices->push_back(static_cast<int>(i));
    ComputeFpfh(scene, config.fpfh_radius_m, scene_features.get(), source_indices);
    result->stage_ms["features"] += watch.Lap();
  }
  if (static_cast<int>(scene->size()) < config.min_cluster_points) {
    result->status = PartPoseStatus::kNoCluster;
    result->message = "the cluster has too few points with a normal";
    return;
  }
  // ---- Global registration: the scene cluster onto the model (X_part_frame).
  std::vector<Hypothesis> hypotheses;
  {
    CloudN::Ptr source(new CloudN);
    for (const auto i : *source_indices) source->push_back((*scene)[static_cast<size_t>(i)]);
    pcl::SampleConsensusPrerejective<PointN, PointN, pcl::FPFHSignature33> align;
    align.setInputSource(source);
    align.setSourceFeatures(scene_features);
    align.setInputTarget(model_cloud);
    align.setTargetFeatures(model_features);
    align.setMaximumIterations(config.global_max_iterations);
    align.setNumberOfSamples(3);
    align.setCorrespondenceRandomness(config.global_correspondence_randomness);
    align.setSimilarityThreshold(static_cast<float>(config.global_similarity_threshold));
    align.setMaxCorrespondenceDistance(config.global_max_correspondence_m);
    align.setInlierFraction(static_cast<float>(config.global_inlier_fraction));
    CloudN aligned;
    {
      // PCL samples with std::rand(): seed it, and keep other estimates from drawing from it meanwhile.
      static std::mutex rand_mutex;
      std::lock_guard<std::mutex> lock(rand_mutex);
      std::srand(static_cast<unsigned>(seed ^ (seed >> 32)));
      align.align(aligned);
    }
    result->global_converged = align.hasConverged();
    if (result->global_converged) {
      Hypothesis h;
      h.X_part_frame = align.getFinalTransformation();
      hypotheses.push_back(h);
    }
    result->stage_ms["global"] += watch.Lap();
  }

  // ---- Table-prior hypotheses: resting on the base, the global yaw and evenly spaced ones.
  if (config.table_prior_yaws > 0) {
    const double min_z = model_min_z;
    Eigen::Vector4f centre4;
    pcl::compute3DCentroid(*scene, centre4);
    const Eigen::Vector3d centre = centre4.head<3>().cast<double>();
    const Eigen::Matrix3d R_up = RotationBetween(Eigen::Vector3d::UnitZ(), plane_n);
    std::vector<Eigen::Matrix3d> rotations;
    if (result->global_converged) {
      // The global rotation with its tilt removed: the yaw of its model x about the table normal.
      const Eigen::Matrix3d R = Eigen::Isometry3d(hypotheses.front().X_part_frame.cast<double>().inverse()).linear();
      const Eigen::Vector3d x_in_plane = R.col(0) - plane_n.dot(R.col(0)) * plane_n;
      if (x_in_plane.norm() > 0.2) {
        const Eigen::Vector3d x0 = R_up.col(0);
        const double yaw = std::atan2(plane_n.dot(x0.cross(x_in_plane)), x0.dot(x_in_plane));
        rotations.push_back(R_up * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
      }
    }
    for (int k = 0; k < config.table_prior_yaws; ++k) {
      const double yaw = 2.0 * kPi * k / config.table_prior_yaws;
      rotations.push_back(R_up * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    }
    for (const Eigen::Matrix3d& R : rotations) {
      Hypothesis h;
      h.X_part_frame = RestingPose(plane_n, plane_d, R, centre, model.centroid, min_z).inverse().matrix().cast<float>();
      h.from_prior = true;
      hypotheses.push_back(h);
    }
  }
  if (hypotheses.empty()) {
    result->status = PartPoseStatus::kRegistrationFailed;
    result->message = "SampleConsensusPrerejective did not converge and the table prior is off";
    result->stage_ms["icp"] += watch.Lap();
    return;
  }

  // ---- Refinement and scoring, in rounds of growing cost: every hypothesis a few ICP steps on a sparse cluster;
  // the global one and the best table_prior_refined of the prior's more on a denser one; the best of those on all
  // of it.
  const CloudN::Ptr thinned = Thin(*scene, config.hypothesis_max_points);
  const CloudN::Ptr sparse = Thin(*scene, config.screen_max_points);
  for (Hypothesis& h : hypotheses) {
    h.X_part_frame = Refine(*sparse, model_grid, *model_cloud, h.X_part_frame, config.icp_max_correspondence_m,
                            config.screen_icp_iterations);
    Score(context, *sparse, config.icp_max_correspondence_m, &h);
  }
  // Stable: the global hypothesis stays first; equal scores keep the lower yaw.
  std::stable_sort(hypotheses.begin(), hypotheses.end(), [](const Hypothesis& a, const Hypothesis& b) {
    if (a.from_prior != b.from_prior) return !a.from_prior;
    return a.score > b.score;
  });
  const size_t n_global = result->global_converged ? 1 : 0;
  hypotheses.resize(std::min(hypotheses.size(), n_global + static_cast<size_t>(config.table_prior_refined)));
  size_t best = 0;
  for (size_t i = 0; i < hypotheses.size(); ++i) {
    Hypothesis& h = hypotheses[i];
    h.X_part_frame = Refine(*thinned, model_grid, *model_cloud, h.X_part_frame, config.icp_max_correspondence_m,
                            config.hypothesis_icp_iterations);
    Score(context, *scene, config.inlier_distance_m, &h);
    if (h.score > hypotheses[best].score) best = i;
  }
  Hypothesis chosen = hypotheses[best];
  chosen.X_part_frame = Refine(*scene, model_grid, *model_cloud, chosen.X_part_frame,
                               config.icp_final_correspondence_m, config.final_icp_iterations);
  Score(context, *scene, config.inlier_distance_m, &chosen);
  if (chosen.score < hypotheses[best].score) chosen = hypotheses[best];  // the final round made it worse
  result->stage_ms["icp"] += watch.Lap();

  Eigen::Isometry3d X_frame_part(chosen.X_part_frame.cast<double>().inverse());
  // Orthonormalise: the float chain leaves the rotation slightly off.
  X_frame_part.linear() = Eigen::Quaterniond(X_frame_part.linear()).normalized().toRotationMatrix();
  if (model.symmetric) X_frame_part = CanonicalYaw(X_frame_part);
  result->X_frame_part = X_frame_part;
  result->p_frame_centroid = X_frame_part * model.centroid;
  result->inliers = chosen.inliers;
  result->fitness = chosen.fitness;
  result->rmse_m = chosen.rmse_m;
  result->free_space_violation = chosen.violation;
  result->hypotheses = static_cast<int>(hypotheses.size());
  result->from_table_prior = chosen.from_prior;

  result->in_view_share = chosen.in_view;
  result->checked_share = chosen.checked;
  result->message = Rejection(chosen, config);
  result->status = result->message.empty() ? PartPoseStatus::kOk : PartPoseStatus::kPoorFit;
  *score = chosen.score;
}


// Whether candidate a's result is preferable to b's: accepted before rejected before failed, then the higher score.
bool Better(const PartPoseResult& a, double score_a, const PartPoseResult& b, double score_b) {
  auto rank = [](PartPoseStatus s) { return s == PartPoseStatus::kOk ? 2 : s == PartPoseStatus::kPoorFit ? 1 : 0; };
  if (rank(a.status) != rank(b.status)) return rank(a.status) > rank(b.status);
  return score_a > score_b;
}

}  // namespace

PartPoseResult EstimatePartPose(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                const Eigen::Isometry3d& X_frame_camera, const Eigen::Vector3d& up_in_frame,
                                const PreparedPartModel& prepared, const PartPoseConfig& config, uint64_t seed) {
  CheckInputs(depth, intrinsics, up_in_frame, prepared, config, "EstimatePartPose");
  const PartModel& model = prepared.model();
  const Eigen::Vector3d up = up_in_frame.normalized();
  PartPoseResult result;
  Stopwatch watch;
  Eigen::Vector3d plane_n;
  double plane_d = 0.0;
  std::vector<Cloud::Ptr> candidates;
  if (!SegmentPart(depth, intrinsics, X_frame_camera, up, model, config, watch, &result, &plane_n, &plane_d,
                   &candidates)) {
    return result;
  }
  const CloudN::Ptr& model_cloud = prepared.impl_->cloud;
  const NearestGrid model_grid(*model_cloud, std::max(config.icp_max_correspondence_m, config.inlier_distance_m));
  ScoringContext context =
      MakeScoringContext(depth, intrinsics, X_frame_camera, plane_n, plane_d, *model_cloud, model_grid);
  context.config = &config;
  // The candidates in order until one passes: the part is usually the first (a whole view of the right size), so
  // the others cost only when it fails (another object of the part's size, the part cut by the image's border).
  PartPoseResult best;
  double best_score = -std::numeric_limits<double>::infinity();
  std::map<std::string, double> stage_ms = result.stage_ms;
  const size_t n = std::min(candidates.size(), static_cast<size_t>(config.max_candidate_clusters));
  for (size_t k = 0; k < n; ++k) {
    PartPoseResult r = result;
    r.stage_ms = stage_ms;
    double score = 0.0;
    EstimateOnCluster(*candidates[k], X_frame_camera, model, model_cloud, prepared.impl_->features,
                      prepared.impl_->min_z, context, config, seed, watch, &r, &score);
    stage_ms = r.stage_ms;
    if (k == 0 || Better(r, score, best, best_score)) {
      best = r;
      best_score = score;
    }
    if (best.ok()) break;
  }
  best.stage_ms = stage_ms;
  best.candidates = static_cast<int>(candidates.size());
  return best;
}

PartPoseScore ScorePartPose(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                            const Eigen::Isometry3d& X_frame_camera, const Eigen::Vector3d& up_in_frame,
                            const PreparedPartModel& prepared, const PartPoseConfig& config,
                            const Eigen::Isometry3d& X_frame_part) {
  CheckInputs(depth, intrinsics, up_in_frame, prepared, config, "ScorePartPose");
  PartPoseScore out;
  PartPoseResult segmented;
  Stopwatch watch;
  Eigen::Vector3d plane_n;
  double plane_d = 0.0;
  std::vector<Cloud::Ptr> candidates;
  if (!SegmentPart(depth, intrinsics, X_frame_camera, up_in_frame.normalized(), prepared.model(), config, watch,
                   &segmented, &plane_n, &plane_d, &candidates)) {
    out.status = segmented.status;
    out.message = segmented.message;
    return out;
  }
  out.table_plane = segmented.table_plane;
  // The candidate the pose claims: the one whose centre lies nearest the placed model's centroid.
  const Eigen::Vector3f claimed = (X_frame_part * prepared.model().centroid).cast<float>();
  size_t nearest = 0;
  float nearest2 = std::numeric_limits<float>::infinity();
  for (size_t k = 0; k < candidates.size(); ++k) {
    Eigen::Vector4f centre;
    pcl::compute3DCentroid(*candidates[k], centre);
    const float d2 = (centre.head<3>() - claimed).squaredNorm();
    if (d2 < nearest2) {
      nearest2 = d2;
      nearest = k;
    }
  }
  const CloudN::Ptr scene = WithNormals(*candidates[nearest], X_frame_camera.translation(), config.normal_radius_m);
  out.cluster_points = static_cast<int>(scene->size());
  const CloudN& model_cloud = *prepared.impl_->cloud;
  const NearestGrid model_grid(model_cloud, config.inlier_distance_m);
  ScoringContext context =
      MakeScoringContext(depth, intrinsics, X_frame_camera, plane_n, plane_d, model_cloud, model_grid);
  context.config = &config;
  Hypothesis h;
  h.X_part_frame = X_frame_part.inverse().matrix().cast<float>();
  Score(context, *scene, config.inlier_distance_m, &h, &out.violating_points);
  out.inliers = h.inliers;
  out.fitness = h.fitness;
  out.rmse_m = h.rmse_m;
  out.free_space_violation = h.violation;
  out.in_view_share = h.in_view;
  out.checked_share = h.checked;
  out.message = Rejection(h, config);
  out.status = out.message.empty() ? PartPoseStatus::kOk : PartPoseStatus::kPoorFit;
  return out;
}

}  // namespace perception
