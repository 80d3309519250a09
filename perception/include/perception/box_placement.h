// Places a frame's tracked boxes in the odometry frame for the semantic map, as the smart wheelchair of ref 001
// (Sec. 4.3) does: each track that took a detection this frame is placed at its box centre back-projected at the
// box's median depth, through the camera's mounting on the base and the odometry pose; boxes cut by the image's
// side border are skipped (their centre is not the object's), and doors also carry their plane's normal fitted to
// the depth inside the box, so the chair can stop square to them. Deployable: depth image, boxes, tracks,
// calibration and odometry in; map observations out.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "perception/box_depth.h"
#include "perception/semantic_map.h"
#include "perception/sort_tracker.h"
#include "perception/types.h"

namespace perception {

struct BoxPlacementConfig {
  BoxPlaneConfig plane;                            // the plane fit of classes in plane_classes
  std::set<std::string> plane_classes = {"door"};  // whose observations carry a normal
  double side_border_margin_px = 2.0;              // BoxCutBySideBorder
};

struct PlacedBox {
  SemanticObservation observation;
  int detection_index = -1;  // the detection it was placed from
};

// `depths[i]` is the measured depth of detections[i] (MeasureBoxDepth, median method). Tracks without a detection
// this frame, or whose detection has no valid depth, are not placed.
std::vector<PlacedBox> PlaceTrackedBoxes(const cv::Mat& depth, const std::vector<BoxDetection>& detections,
                                         const std::vector<BoxDepth>& depths, const std::vector<SortTrack>& tracks,
                                         const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_odom_base,
                                         const Eigen::Isometry3d& X_base_camera, double stamp,
                                         const BoxPlacementConfig& config);

}  // namespace perception
