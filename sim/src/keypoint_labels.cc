#include "sim/keypoint_labels.h"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

bool SegmentationShows(const World& world, const cv::Mat& seg, int u, int v, int w, int instance_body) {
  const mjModel* m = world.model();
  for (int r = std::max(0, v - w); r <= std::min(seg.rows - 1, v + w); ++r) {
    for (int c = std::max(0, u - w); c <= std::min(seg.cols - 1, u + w); ++c) {
      const int geom = seg.at<int>(r, c);
      if (geom >= 0 && world.InstanceOfBody(m->geom_bodyid[geom]) == instance_body) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<KeypointLabel> LabelKeypoints(const World& world, const RenderedImages& img,
                                          const perception::CameraCalibration& cal, const DetectableObject& obj,
                                          const KeypointVisibilityConfig& config) {
  const Eigen::Isometry3d X_camera_world = cal.X_world_camera.inverse();
  const auto& K = cal.intrinsics;
  std::vector<KeypointLabel> labels(obj.keypoint_sites.size());
  for (size_t k = 0; k < obj.keypoint_sites.size(); ++k) {
    KeypointLabel& l = labels[k];
    const Eigen::Vector3d p = X_camera_world * world.SitePosition(obj.keypoint_sites[k]);
    if (p.z() <= 0.05) continue;
    l.in_front = true;
    l.depth_m = p.z();
    l.uv = K.Project(p);
    const int u = static_cast<int>(std::lround(l.uv.x())), v = static_cast<int>(std::lround(l.uv.y()));
    if (u < 0 || v < 0 || u >= K.width || v >= K.height) continue;
    l.in_frame = true;
    const float rendered = img.depth.at<float>(v, u);
    if (rendered > 0.0f && rendered < p.z() - config.depth_tolerance_m) continue;  // occluded
    if (!SegmentationShows(world, img.segmentation, u, v, config.window_px, obj.body)) continue;
    l.visible = true;
  }
  return labels;
}

std::vector<int> HalfTurnSymmetry(const perception::KeypointModel& model, double tolerance_m) {
  const size_t n = model.points_object.size();
  std::vector<int> perm(n, -1);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d& p = model.points_object[k];
    const Eigen::Vector3d turned(-p.x(), -p.y(), p.z());
    for (size_t j = 0; j < n; ++j) {
      if ((model.points_object[j] - turned).norm() <= tolerance_m) perm[k] = static_cast<int>(j);
    }
    if (perm[k] < 0) return {};
  }
  return perm;
}

void CanonicaliseSymmetricLabels(const std::vector<int>& symmetry, const Eigen::Isometry3d& X_world_object,
                                 const Eigen::Vector3d& camera_position_world, std::vector<KeypointLabel>* labels) {
  if (symmetry.empty()) return;
  const Eigen::Vector3d front = X_world_object.linear().col(0);
  const Eigen::Vector3d to_camera = camera_position_world - X_world_object.translation();
  if (front.head<2>().dot(to_camera.head<2>()) >= 0.0) return;
  const std::vector<KeypointLabel> as_built = *labels;
  for (size_t k = 0; k < symmetry.size(); ++k) (*labels)[k] = as_built[symmetry[k]];
}

}  // namespace sim
