#include "perception/box_placement.h"

#include <stdexcept>

namespace perception {

std::vector<PlacedBox> PlaceTrackedBoxes(const cv::Mat& depth, const std::vector<BoxDetection>& detections,
                                         const std::vector<BoxDepth>& depths, const std::vector<SortTrack>& tracks,
                                         const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_odom_base,
                                         const Eigen::Isometry3d& X_base_camera, double stamp,
                                         const BoxPlacementConfig& config) {
  if (depths.size() != detections.size()) {
    throw std::invalid_argument("PlaceTrackedBoxes: " + std::to_string(depths.size()) + " depths for " +
                                std::to_string(detections.size()) + " detections");
  }
  std::vector<PlacedBox> out;
  for (const auto& tr : tracks) {
    if (tr.detection_index < 0 || !depths[tr.detection_index].ok) continue;
    const BoxDetection& det = detections[tr.detection_index];
    if (BoxCutBySideBorder(det, intrinsics.width, config.side_border_margin_px)) continue;
    const double z = depths[tr.detection_index].depth_m;
    const Eigen::Vector3d p_camera = BoxCentreInCamera(det, z, intrinsics);
    PlacedBox placed;
    placed.detection_index = tr.detection_index;
    placed.observation = {tr.class_name, tr.id, CameraPointToOdom(X_odom_base, X_base_camera, p_camera), stamp, z};
    if (config.plane_classes.count(tr.class_name)) {
      // The plane's normal, for stopping square to it (the map's position alone does not say which way it faces).
      const BoxPlane plane = FitBoxPlane(depth, det, intrinsics, config.plane);
      if (plane.ok) placed.observation.normal_odom = X_odom_base.linear() * X_base_camera.linear() * plane.normal_camera;
    }
    out.push_back(placed);
  }
  return out;
}

}  // namespace perception
