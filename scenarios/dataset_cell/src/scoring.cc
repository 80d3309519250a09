#include "scenarios/dataset_cell/scoring.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace scenarios {

double OrientedBoxIoU(const OrientedBox& a, const OrientedBox& b, int n) {
  const double va = a.size.prod(), vb = b.size.prod();
  if (!(va > 0) || !(vb > 0)) return 0.0;
  // Grid over the bounds of both boxes, expressed in a's frame.
  const Eigen::Isometry3d X_a_b = a.X_frame_box.inverse() * b.X_frame_box;
  Eigen::AlignedBox3d bounds;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1 ? 0.5 : -0.5), (i & 2 ? 0.5 : -0.5), (i & 4 ? 0.5 : -0.5));
    bounds.extend(s.cwiseProduct(a.size));
    bounds.extend(X_a_b * s.cwiseProduct(b.size));
  }
  const Eigen::Isometry3d X_b_a = X_a_b.inverse();
  const Eigen::Vector3d step = bounds.sizes() / n;
  const Eigen::Vector3d ha = a.size / 2, hb = b.size / 2;
  long in_both = 0;
  long in_a = 0, in_b = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d p = bounds.min() + Eigen::Vector3d((i + 0.5) * step.x(), (j + 0.5) * step.y(), (k + 0.5) * step.z());
        const bool ia = (p.cwiseAbs() - ha).maxCoeff() <= 0;
        const bool ib = ((X_b_a * p).cwiseAbs() - hb).maxCoeff() <= 0;
        in_a += ia;
        in_b += ib;
        in_both += ia && ib;
      }
    }
  }
  const long uni = in_a + in_b - in_both;
  return uni > 0 ? static_cast<double>(in_both) / uni : 0.0;
}

double TranslationErrorM(const Eigen::Isometry3d& e, const Eigen::Isometry3d& t) {
  return (e.translation() - t.translation()).norm();
}

double RotationErrorRad(const Eigen::Isometry3d& e, const Eigen::Isometry3d& t) {
  return Eigen::AngleAxisd(e.linear().transpose() * t.linear()).angle();
}

double SurfaceCoverage(const std::vector<Eigen::Vector3d>& surface, const std::vector<Eigen::Vector3d>& cloud,
                       double radius) {
  if (surface.empty()) return std::numeric_limits<double>::quiet_NaN();
  auto key = [radius](int x, int y, int z) {
    return (static_cast<int64_t>(x) * 73856093) ^ (static_cast<int64_t>(y) * 19349663) ^ (static_cast<int64_t>(z) * 83492791);
  };
  std::unordered_multimap<int64_t, Eigen::Vector3d> grid;
  for (const auto& p : cloud) {
    grid.emplace(key(std::floor(p.x() / radius), std::floor(p.y() / radius), std::floor(p.z() / radius)), p);
  }
  size_t covered = 0;
  for (const auto& s : surface) {
    const int cx = std::floor(s.x() / radius), cy = std::floor(s.y() / radius), cz = std::floor(s.z() / radius);
    bool hit = false;
    for (int dx = -1; dx <= 1 && !hit; ++dx) {
      for (int dy = -1; dy <= 1 && !hit; ++dy) {
        for (int dz = -1; dz <= 1 && !hit; ++dz) {
          auto range = grid.equal_range(key(cx + dx, cy + dy, cz + dz));
          for (auto it = range.first; it != range.second; ++it) {
            if ((it->second - s).norm() <= radius) {
              hit = true;
              break;
            }
          }
        }
      }
    }
    covered += hit;
  }
  return static_cast<double>(covered) / surface.size();
}

double Percentile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

namespace {
double Mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v) {
    if (std::isfinite(x)) {
      s += x;
      ++n;
    }
  }
  return n ? s / n : std::numeric_limits<double>::quiet_NaN();
}
double Max(const std::vector<double>& v) { return Percentile(v, 1.0); }
double Min(const std::vector<double>& v) { return Percentile(v, 0.0); }
}  // namespace

std::map<std::string, double> AggregateLabelErrors(const std::vector<ImageLabelError>& images,
                                                   const std::vector<PartLabelSummary>& parts) {
  std::map<std::string, double> m;
  std::vector<double> mask, box, tn, tr, rot, b3;
  int labelled = 0;
  for (const auto& i : images) {
    labelled += i.labelled;
    // An image without a label scores 0 IoU: a missing label is as bad for training as a wrong one.
    mask.push_back(i.labelled ? i.mask_iou : 0.0);
    box.push_back(i.labelled ? i.bbox_iou : 0.0);
    b3.push_back(i.box3d_iou);
    tn.push_back(i.trans_err_nominal_mm);
    tr.push_back(i.trans_err_refined_mm);
    rot.push_back(i.rot_err_deg);
  }
  m["images"] = images.size();
  m["label_yield"] = images.empty() ? 0.0 : static_cast<double>(labelled) / images.size();
  m["mask_iou_mean"] = Mean(mask);
  m["mask_iou_p05"] = Percentile(mask, 0.05);
  m["mask_iou_min"] = Min(mask);
  m["bbox_iou_mean"] = Mean(box);
  m["bbox_iou_p05"] = Percentile(box, 0.05);
  m["trans_err_nominal_mm_mean"] = Mean(tn);
  m["trans_err_nominal_mm_p95"] = Percentile(tn, 0.95);
  m["trans_err_refined_mm_mean"] = Mean(tr);
  m["trans_err_refined_mm_p95"] = Percentile(tr, 0.95);
  m["trans_err_refined_mm_max"] = Max(tr);
  m["rot_err_deg_mean"] = Mean(rot);
  m["rot_err_deg_max"] = Max(rot);
  m["box3d_iou_mean"] = Mean(b3);
  m["box3d_iou_min"] = Min(b3);
  std::vector<double> cm, cp, cov, size_err, boxes_ok;
  double acq = 0;
  int samples = 0;
  for (const auto& p : parts) {
    cm.push_back(p.cloud_to_model_mm_mean);
    cp.push_back(p.cloud_to_model_mm_p95);
    cov.push_back(p.cloud_coverage);
    size_err.push_back(p.box3d_size_err_mm);
    boxes_ok.push_back(p.box_ok ? 1.0 : 0.0);
    acq += p.acquisition_s;
    samples += p.samples;
  }
  m["cloud_to_model_mm_mean"] = Mean(cm);
  m["cloud_to_model_mm_p95"] = Max(cp);
  m["cloud_coverage_mean"] = Mean(cov);
  m["cloud_coverage_min"] = Min(cov);
  m["box3d_size_err_mm_max"] = Max(size_err);
  m["box3d_estimated_share"] = Mean(boxes_ok);
  m["acquisition_s_per_sample"] = samples ? acq / samples : std::numeric_limits<double>::quiet_NaN();
  return m;
}

const MetricCatalogue& DatasetCellMetrics() {
  const Pooling P = Pooling::kPooled;
  static const MetricCatalogue k = {
      {"images", "count", P, "exported images"},
      {"label_yield", "1", P, "images with a non-empty automatic mask / images"},
      {"mask_iou_mean", "1", P, "mean IoU of the automatic mask with the exact visible mask (unlabelled = 0)"},
      {"mask_iou_p05", "1", P, "5th percentile of the mask IoU"},
      {"mask_iou_min", "1", P, "smallest mask IoU"},
      {"bbox_iou_mean", "1", P, "mean IoU of the automatic 2D box with the exact one"},
      {"bbox_iou_p05", "1", P, "5th percentile of the box IoU"},
      {"trans_err_nominal_mm_mean", "mm", P, "mean translation error of the kinematic (nominal) pose label"},
      {"trans_err_nominal_mm_p95", "mm", P, "95th percentile of the nominal pose error"},
      {"trans_err_refined_mm_mean", "mm", P, "mean translation error of the refined pose label"},
      {"trans_err_refined_mm_p95", "mm", P, "95th percentile of the refined pose error"},
      {"trans_err_refined_mm_max", "mm", P, "largest refined pose error"},
      {"rot_err_deg_mean", "deg", P, "mean rotation error of the pose label"},
      {"rot_err_deg_max", "deg", P, "largest rotation error"},
      {"box3d_iou_mean", "1", P, "mean volume IoU of the estimated 3D box with the exact one"},
      {"box3d_iou_min", "1", P, "smallest 3D box IoU"},
      {"cloud_to_model_mm_mean", "mm", P, "mean distance of the fused cloud's points to the part's surface"},
      {"cloud_to_model_mm_p95", "mm", P, "largest per-part 95th percentile of that distance"},
      {"cloud_coverage_mean", "1", P, "share of the viewable surface within 1.5 mm of a cloud point, mean over parts"},
      {"cloud_coverage_min", "1", P, "smallest per-part coverage"},
      {"box3d_size_err_mm_max", "mm", P, "largest extent error of an estimated 3D box"},
      {"box3d_estimated_share", "1", P, "parts whose 3D box could be estimated"},
      {"acquisition_s_per_sample", "s", P, "simulated robot time per exported image"},
      {"render_ms_per_sample", "ms", P, "render time per exported image", true},
      {"annotation_ms_per_sample", "ms", P, "annotation time per exported image", true},
      {"storage_ms_per_sample", "ms", P, "export time per exported image", true},
  };
  return k;
}

}  // namespace scenarios
