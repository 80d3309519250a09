// Label-accuracy measures for automatically labelled datasets (paper 003 labels vs the simulator's exact
// ground truth): oriented 3D box IoU, pose errors, point-cloud distance and coverage, and the
// aggregation of per-image errors into per-class and overall metrics. No simulator type appears here.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "scenarios/core/metric_catalogue.h"

namespace scenarios {

// An oriented box: pose of its centre frame and full extents along that frame's axes.
struct OrientedBox {
  Eigen::Isometry3d X_frame_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

// Volume IoU of two oriented boxes in the same frame, by counting a regular grid of `samples_per_axis`^3
// points over the first box's frame bounds of both boxes (deterministic; error ~ 1/samples_per_axis).
double OrientedBoxIoU(const OrientedBox& a, const OrientedBox& b, int samples_per_axis = 40);

double TranslationErrorM(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth);
double RotationErrorRad(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth);

// Share of `surface` points that have a cloud point within `radius_m` (voxel hashing, exact within radius).
double SurfaceCoverage(const std::vector<Eigen::Vector3d>& surface, const std::vector<Eigen::Vector3d>& cloud,
                       double radius_m);

// Per-image label errors, as scored.
struct ImageLabelError {
  std::string part;  // class, e.g. "A0"
  int view = 0;      // viewpoint index (generation order)
  double polar_deg = 0, azimuth_deg = 0;
  bool labelled = false;  // the automatic mask was not empty
  double mask_iou = 0, bbox_iou = 0;
  double trans_err_nominal_mm = 0, trans_err_refined_mm = 0, rot_err_deg = 0;
  double box3d_iou = 0;
  int visible_px = 0;
};

// Per part (class) results that are not per image.
struct PartLabelSummary {
  std::string part;
  bool box_ok = false;
  double box3d_size_err_mm = 0;   // max abs extent error of the estimated 3D box
  double cloud_to_model_mm_mean = 0, cloud_to_model_mm_p95 = 0;
  double cloud_coverage = 0;
  int cloud_points = 0;
  double acquisition_s = 0;  // simulated robot time for this part's views
  int samples = 0;
};

// Percentile (linear interpolation) of a list; NaN for an empty list.
double Percentile(std::vector<double> v, double q);

// Metrics over the images (and parts) given: images, label_yield, mask_iou_mean/p05/min,
// bbox_iou_mean/p05, trans_err_nominal_mm_mean/p95, trans_err_refined_mm_mean/p95/max, rot_err_deg_mean/max,
// box3d_iou_mean/min, cloud_to_model_mm_mean/p95, cloud_coverage_mean/min, acquisition_s_per_sample.
std::map<std::string, double> AggregateLabelErrors(const std::vector<ImageLabelError>& images,
                                                   const std::vector<PartLabelSummary>& parts);

// Every metric of a dataset case (AggregateLabelErrors and the runner's timings): unit and meaning. Each case is
// one seed of the scenario core; the summary holds them per case as "<case>.<metric>" (kPooled: nothing pools
// across cases).
const MetricCatalogue& DatasetCellMetrics();

}  // namespace scenarios
