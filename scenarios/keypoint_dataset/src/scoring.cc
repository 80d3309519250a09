#include "scenarios/keypoint_dataset/scoring.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace scenarios {

const MetricCatalogue& KeypointDatasetMetrics() {
  static const MetricCatalogue catalogue{
      {"images", "count", Pooling::kSum, "images rendered and labelled"},
      {"objects_placed", "count", Pooling::kMean, "objects of the pool standing in an image (mean)"},
      {"instances_labelled", "count", Pooling::kSum, "instances with a label (a keypoint in the frame or a visible pixel)"},
      {"detectable_instances", "count", Pooling::kSum, "labelled instances with at least min_visible_keypoints visible"},
      {"detectable_per_image", "count", Pooling::kMean, "detectable instances per image (mean)"},
      {"detectable_*", "count", Pooling::kSum, "detectable instances of a class"},
      {"visible_keypoint_fraction", "1", Pooling::kMean, "visible (v = 2) among in-frame keypoints of an image"},
      {"pck", "1", Pooling::kPooled, "PCK@0.1 over every class's visible keypoints (evaluate only)"},
      {"pck_*", "1", Pooling::kPooled, "PCK@0.1 of a class: visible keypoints within 0.1 max(w, h) (evaluate only)"},
      {"oks_ap_*", "1", Pooling::kPooled, "COCO keypoint AP of a class, OKS 0.50:0.95 (evaluate only)"},
      {"oks_ap50_*", "1", Pooling::kPooled, "COCO keypoint AP of a class at OKS 0.50 (evaluate only)"},
      {"oks_ar_*", "1", Pooling::kPooled, "COCO keypoint AR of a class, OKS 0.50:0.95 (evaluate only)"},
      {"instance_recall_*", "1", Pooling::kPooled, "detectable instances of a class with a matched detection (evaluate only)"},
      {"false_instances_per_image", "count", Pooling::kPooled, "detections matched to no labelled instance, per image (evaluate only)"},
      {"keypoint_error_px_median", "px", Pooling::kPooled, "median pixel error of matched visible keypoints (evaluate only)"},
      {"keypoint_error_px_p90", "px", Pooling::kPooled, "90th percentile of the same (evaluate only)"},
      {"fitted_*", "1", Pooling::kPooled, "the simulated detector's error model fitted to the learned one (evaluate only; units in the names: px, per m, per image)"},
      {"timing_*_ms", "ms", Pooling::kMean, "mean time per image of a stage", true},
  };
  return catalogue;
}

namespace {

constexpr double kMatchOks = 0.1;  // PCK's instance matching: any real overlap of the skeletons

// cocoeval.py's accumulate for one class and one threshold: precision at 101 recall points, averaged.
struct Scored {
  double score;
  bool tp;
};
double AveragePrecision(std::vector<Scored> dets, int positives, double* recall_out) {
  *recall_out = 0.0;
  if (positives == 0) return std::numeric_limits<double>::quiet_NaN();
  std::stable_sort(dets.begin(), dets.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
  std::vector<double> precision, recall;
  int tp = 0, fp = 0;
  for (const auto& d : dets) {
    (d.tp ? tp : fp) += 1;
    precision.push_back(static_cast<double>(tp) / (tp + fp));
    recall.push_back(static_cast<double>(tp) / positives);
  }
  if (!recall.empty()) *recall_out = recall.back();
  for (int i = static_cast<int>(precision.size()) - 2; i >= 0; --i) precision[i] = std::max(precision[i], precision[i + 1]);
  double sum = 0.0;
  for (int r = 0; r <= 100; ++r) {
    const double target = r / 100.0;
    const auto it = std::lower_bound(recall.begin(), recall.end(), target);
    if (it != recall.end()) sum += precision[it - recall.begin()];
  }
  return sum / 101.0;
}

}  // namespace

double ObjectKeypointSimilarity(const KeypointAnnotation& truth, const perception::KeypointDetection& det,
                                double oks_sigma) {
  const double kappa2 = std::pow(2.0 * oks_sigma, 2);
  const double area = std::max(truth.area, 1.0);
  double sum = 0.0;
  int n = 0;
  for (size_t k = 0; k * 3 < truth.keypoints.size(); ++k) {
    if (truth.keypoints[3 * k + 2] <= 0) continue;
    ++n;
    if (k >= det.keypoints.size()) continue;  // another class's skeleton: the keypoint is missing
    const double dx = det.keypoints[k].u + 0.5 - truth.keypoints[3 * k];
    const double dy = det.keypoints[k].v + 0.5 - truth.keypoints[3 * k + 1];
    sum += std::exp(-(dx * dx + dy * dy) / (2.0 * area * kappa2));
  }
  return n ? sum / n : 0.0;
}

std::map<std::string, ClassEvaluation> EvaluateKeypoints(const std::vector<const EvaluatedImage*>& images,
                                                         const std::vector<perception::KeypointModel>& classes,
                                                         double oks_sigma) {
  std::map<std::string, ClassEvaluation> out;
  std::vector<double> thresholds;
  for (int i = 0; i < 10; ++i) thresholds.push_back(0.5 + 0.05 * i);
  for (const auto& cls : classes) {
    ClassEvaluation& e = out[cls.class_name];
    std::vector<std::vector<Scored>> per_threshold(thresholds.size());
    int positives = 0;
    for (const EvaluatedImage* img : images) {
      std::vector<const KeypointAnnotation*> gt;
      for (const auto& a : img->truth) {
        if (a.class_name == cls.class_name && a.num_keypoints > 0) gt.push_back(&a);
      }
      std::stable_partition(gt.begin(), gt.end(), [](const KeypointAnnotation* a) { return a->detectable; });
      std::vector<const perception::KeypointDetection*> dets;
      for (const auto& d : img->detections) {
        if (d.class_name == cls.class_name) dets.push_back(&d);
      }
      std::stable_sort(dets.begin(), dets.end(), [](auto* a, auto* b) { return a->score > b->score; });
      if (dets.size() > 20) dets.resize(20);
      std::vector<std::vector<double>> oks(dets.size(), std::vector<double>(gt.size()));
      for (size_t d = 0; d < dets.size(); ++d) {
        for (size_t g = 0; g < gt.size(); ++g) oks[d][g] = ObjectKeypointSimilarity(*gt[g], *dets[d], oks_sigma);
      }
      for (const auto* g : gt) positives += g->detectable;

      // cocoeval.py's evaluateImg: instances in order real-then-ignored; a detection takes the best-OKS free instance
      // at or above the threshold, and once it has a real one it never moves to an ignored one.
      auto match = [&](double t, std::vector<Scored>* scored, std::vector<int>* det_to_gt) {
        std::vector<bool> taken(gt.size(), false);
        for (size_t d = 0; d < dets.size(); ++d) {
          int best = -1;
          double best_oks = std::min(t, 1.0 - 1e-10);
          for (size_t g = 0; g < gt.size(); ++g) {
            if (taken[g]) continue;
            if (best >= 0 && gt[best]->detectable && !gt[g]->detectable) break;
            if (oks[d][g] < best_oks) continue;
            best_oks = oks[d][g];
            best = static_cast<int>(g);
          }
          if (det_to_gt) det_to_gt->push_back(best);
          if (best >= 0) taken[best] = true;
          if (best >= 0 && !gt[best]->detectable) continue;  // on an ignore region: neither true nor false
          if (scored) scored->push_back({dets[d]->score, best >= 0});
        }
      };
      for (size_t t = 0; t < thresholds.size(); ++t) match(thresholds[t], &per_threshold[t], nullptr);

      // PCK: the same matching at a loose OKS, then keypoint distances.
      std::vector<int> det_to_gt;
      match(kMatchOks, nullptr, &det_to_gt);
      std::vector<const perception::KeypointDetection*> gt_det(gt.size(), nullptr);
      for (size_t d = 0; d < dets.size(); ++d) {
        if (det_to_gt[d] >= 0) {
          gt_det[det_to_gt[d]] = dets[d];
        } else {
          ++e.false_instances;
          e.unmatched.push_back({img, dets[d]});
        }
      }
      for (size_t g = 0; g < gt.size(); ++g) {
        if (!gt[g]->detectable) continue;
        ++e.instances;
        const double threshold = 0.1 * std::max(gt[g]->bbox[2], gt[g]->bbox[3]);
        if (gt_det[g]) ++e.matched_instances;
        for (size_t k = 0; k * 3 < gt[g]->keypoints.size(); ++k) {
          if (gt[g]->keypoints[3 * k + 2] != 2) continue;
          ++e.visible_keypoints;
          const perception::KeypointDetection* d = gt_det[g];
          ClassEvaluation::Observation obs;
          obs.range_m = gt[g]->range_m;
          obs.matched = d != nullptr;
          if (!d || k >= d->keypoints.size() || d->keypoints[k].score <= 0) {
            e.observations.push_back(obs);
            continue;
          }
          const double du = d->keypoints[k].u + 0.5 - gt[g]->keypoints[3 * k];
          const double dv = d->keypoints[k].v + 0.5 - gt[g]->keypoints[3 * k + 1];
          const double err = std::hypot(du, dv);
          e.pixel_errors.push_back(err);
          e.correct_keypoints += err <= threshold;
          obs.correct = err <= threshold;
          obs.du = du, obs.dv = dv;
          e.observations.push_back(obs);
        }
      }
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    e.pck = e.visible_keypoints ? static_cast<double>(e.correct_keypoints) / e.visible_keypoints : nan;
    double ap_sum = 0.0, ar_sum = 0.0;
    for (size_t t = 0; t < thresholds.size(); ++t) {
      double recall = 0.0;
      const double ap = AveragePrecision(per_threshold[t], positives, &recall);
      if (t == 0) e.oks_ap50 = ap;
      ap_sum += ap;
      ar_sum += recall;
    }
    e.oks_ap = positives ? ap_sum / thresholds.size() : nan;
    e.oks_ar = positives ? ar_sum / thresholds.size() : nan;
    if (!positives) e.oks_ap50 = nan;
  }
  return out;
}

SimulatedDetectorFit FitSimulatedDetector(const std::vector<const EvaluatedImage*>& images,
                                          const std::map<std::string, ClassEvaluation>& evaluation,
                                          sim::SimulatedKeypointDetectorConfig base) {
  SimulatedDetectorFit fit;
  fit.images = static_cast<int>(images.size());
  const double r0 = base.far_range_start_m;
  // Per 0.5 m bin of b (bin 0: b = 0, the near range): sums for the miss rate and the per-axis RMS.
  struct Bin {
    double b_sum = 0, n = 0, missed = 0, sq = 0, axes = 0;
  };
  std::map<int, Bin> bins;
  int instances = 0, matched = 0, confusions = 0, spurious = 0;
  for (const auto& [cls, e] : evaluation) {
    instances += e.instances;
    matched += e.matched_instances;
    for (const auto& o : e.observations) {
      if (!o.matched) continue;  // the instance's miss, counted once below
      const double b = std::max(0.0, o.range_m - r0);
      Bin& bin = bins[b == 0.0 ? 0 : 1 + static_cast<int>(b / 0.5)];
      bin.b_sum += b;
      bin.n += 1;
      ++fit.keypoints;
      if (!o.correct) {
        bin.missed += 1;
        continue;
      }
      bin.sq += o.du * o.du + o.dv * o.dv;
      bin.axes += 2;
    }
    for (const auto& [img, det] : e.unmatched) {
      double u = 0, v = 0;
      int n = 0;
      for (const auto& kp : det->keypoints) {
        if (kp.score > 0) u += kp.u + 0.5, v += kp.v + 0.5, ++n;
      }
      bool inside_other = false;
      for (const auto& a : img->truth) {
        if (n == 0 || a.class_name == det->class_name || !a.detectable) continue;
        inside_other = inside_other || (u / n >= a.bbox[0] && u / n <= a.bbox[0] + a.bbox[2] && v / n >= a.bbox[1] &&
                                        v / n <= a.bbox[1] + a.bbox[3]);
      }
      (inside_other ? confusions : spurious) += 1;
    }
  }
  fit.instances = instances;
  sim::SimulatedKeypointDetectorConfig& c = fit.config;
  c = base;
  const Bin near = bins.count(0) ? bins.at(0) : Bin{};
  c.keypoint_miss_rate = near.n ? near.missed / near.n : base.keypoint_miss_rate;
  c.pixel_noise_px = near.axes ? std::sqrt(near.sq / near.axes) : base.pixel_noise_px;
  // Slopes through the near value: minimise sum w (y - y0 - k b)^2 over the far bins.
  double miss_num = 0, miss_den = 0, sig_num = 0, sig_den = 0;
  for (const auto& [i, bin] : bins) {
    if (i == 0 || bin.n == 0) continue;
    const double b = bin.b_sum / bin.n;
    miss_num += bin.n * b * (bin.missed / bin.n - c.keypoint_miss_rate);
    miss_den += bin.n * b * b;
    if (bin.axes > 0) {
      sig_num += bin.axes * b * (std::sqrt(bin.sq / bin.axes) - c.pixel_noise_px);
      sig_den += bin.axes * b * b;
    }
  }
  c.keypoint_miss_rate_per_m = miss_den > 0 ? std::max(0.0, miss_num / miss_den) : 0.0;
  c.far_pixel_noise_per_m = sig_den > 0 ? std::max(0.0, sig_num / sig_den) : 0.0;
  c.instance_miss_rate = instances ? 1.0 - static_cast<double>(matched) / instances : base.instance_miss_rate;
  c.class_confusion_rate = instances ? static_cast<double>(confusions) / instances : base.class_confusion_rate;
  c.false_instances_per_frame = images.empty() ? base.false_instances_per_frame : static_cast<double>(spurious) / images.size();
  return fit;
}

}  // namespace scenarios
