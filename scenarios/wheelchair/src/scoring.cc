#include "scenarios/wheelchair/scoring.h"

#include "perception/box_iou.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <tuple>

#include "scenarios/core/camera_faults.h"
#include "scenarios/wheelchair/linear_sum_assignment.h"

namespace scenarios {

const MetricCatalogue& WheelchairMetrics() {
  static const MetricCatalogue k = [] {
    MetricCatalogue c;
    const Pooling P = Pooling::kPooled;
    for (const std::string cls : {"door", "handle"}) {
      const std::string of = " (" + cls + "s)";
      c.Add({cls + "_precision", "1", P, "detections matching a true box (IoU >= 0.5) / detections" + of});
      c.Add({cls + "_recall", "1", P, "true boxes matched by a detection / true boxes" + of});
      c.Add({cls + "_iou_mean", "1", P, "mean IoU of the matched detections" + of});
      c.Add({cls + "_iou_median", "1", P, "median IoU of the matched detections" + of});
      c.Add({cls + "_iou_std", "1", P, "standard deviation of the matched IoUs" + of});
      c.Add({cls + "_share_iou_above_half", "1", P, "share of detections whose best IoU exceeds 0.5, false positives included" + of});
      c.Add({cls + "_detections", "count", P, "detections" + of});
      c.Add({cls + "_depth_median_cm", "cm", P, "median |median box depth - true depth|" + of});
      c.Add({cls + "_depth_mean_cm", "cm", P, "mean depth error" + of});
      c.Add({cls + "_depth_std_cm", "cm", P, "standard deviation of the depth error" + of});
      c.Add({cls + "_depth_median_pct", "%", P, "median depth error relative to the true depth" + of});
      c.Add({cls + "_depth_mean_pct", "%", P, "mean relative depth error" + of});
      c.Add({cls + "_depth_std_pct", "%", P, "standard deviation of the relative depth error" + of});
      c.Add({cls + "_centre_depth_median_cm", "cm", P, "median depth error of the centre-pixel baseline" + of});
      c.Add({cls + "_centre_depth_mean_cm", "cm", P, "mean depth error of the centre-pixel baseline" + of});
      c.Add({cls + "_mota", "1", P, "CLEAR MOT accuracy, 1 - (misses + false positives + switches) / truths" + of});
      c.Add({cls + "_id_switches", "count", P, "identity switches" + of});
      c.Add({cls + "_fragmentations", "count", P, "track fragmentations" + of});
      c.Add({cls + "_idf1", "1", P, "identity F1 (Ristani et al. 2016) as py-motmetrics computes it" + of});
      c.Add({cls + "_map_error_mean_m", "m", P, "mean 3D distance of a mapped object to its truth" + of});
      c.Add({cls + "_map_error_max_m", "m", P, "largest 3D map error" + of});
      c.Add({cls + "_map_horizontal_error_mean_m", "m", P, "mean map error on the floor plane" + of});
      c.Add({cls + "_map_horizontal_error_max_m", "m", P, "largest map error on the floor plane" + of});
      c.Add({cls + "_map_phantoms", "count", P, "map entries matching no object" + of});
    }
    c.Add({"depth_samples", "count", P, "correct detections with a median depth"});
    c.Add({"depth_mean_distance_m", "m", P, "mean true distance of the depth samples"});
    c.Add({"depth_median_cm", "cm", P, "median |median box depth - true depth| (ref 001, Table 2)"});
    c.Add({"depth_mean_cm", "cm", P, "mean depth error"});
    c.Add({"depth_std_cm", "cm", P, "standard deviation of the depth error"});
    c.Add({"depth_median_pct", "%", P, "median relative depth error"});
    c.Add({"depth_mean_pct", "%", P, "mean relative depth error"});
    c.Add({"depth_std_pct", "%", P, "standard deviation of the relative depth error"});
    c.Add({"centre_depth_median_cm", "cm", P, "median depth error of the centre-pixel baseline"});
    c.Add({"centre_depth_mean_cm", "cm", P, "mean depth error of the centre-pixel baseline"});
    c.Add({"centre_depth_median_pct", "%", P, "median relative depth error of the centre-pixel baseline"});
    c.Add({"centre_depth_mean_pct", "%", P, "mean relative depth error of the centre-pixel baseline"});
    c.Add({"mota", "1", P, "CLEAR MOT accuracy over both classes"});
    c.Add({"motp_iou", "1", P, "mean IoU of the matched track boxes"});
    c.Add({"motp_iou_distance", "1", P, "CLEAR MOTP as py-motmetrics reports it: mean 1 - IoU of the matches"});
    c.Add({"idf1", "1", P, "identity F1 over both classes (py-motmetrics OVERALL)"});
    c.Add({"id_switches", "count", P, "identity switches over both classes"});
    c.Add({"fragmentations", "count", P, "track fragmentations over both classes"});
    c.Add({"map_expected", "count", P, "objects the map was handed enough placements of"});
    c.Add({"map_missed", "count", P, "expected objects without a map entry"});
    c.Add({"map_phantoms", "count", P, "map entries matching no object"});
    c.Add({"approach_success_rate", "1", Pooling::kRate, "arrived in front of the right door within the tolerances"});
    c.Add({"approach_position_error_mean_m", "m", Pooling::kMean, "distance of the final pose to the stop pose"});
    c.Add({"approach_position_error_max_m", "m", Pooling::kMax, "largest final position error"});
    c.Add({"approach_heading_error_mean_deg", "deg", Pooling::kMean, "final heading error to square on the door"});
    c.Add({"approach_heading_error_max_deg", "deg", Pooling::kMax, "largest final heading error"});
    c.Add({"approach_time_mean_s", "s", Pooling::kMean, "time to arrive"});
    c.Add({"handle_found_rate", "1", Pooling::kRate, "a handle reported after arrival"});
    c.Add({"handle_error_mean_m", "m", Pooling::kMean, "3D error of the reported handle"});
    c.Add({"handle_error_max_m", "m", Pooling::kMax, "largest 3D error of the reported handle"});
    c.Add({"t265_drift_pct_max", "%", Pooling::kMax, "T265 end-point position error / distance driven"});
    c.Add({"t265_drift_m_max", "m", Pooling::kMax, "T265 end-point position error"});
    c.Add({"t265_yaw_drift_deg_max", "deg", Pooling::kMax, "T265 end-point heading error"});
    c.Add({"wheel_drift_pct_max", "%", Pooling::kMax, "wheel-odometry end-point error / distance driven"});
    c.Add({"wheel_drift_m_max", "m", Pooling::kMax, "wheel-odometry end-point position error"});
    c.Add({"wheel_yaw_drift_deg_max", "deg", Pooling::kMax, "wheel-odometry end-point heading error"});
    c.Add({"distance_m_mean", "m", Pooling::kMean, "distance driven"});
    c.Add({"frames", "count", Pooling::kSum, "camera frames"});
    c.Add({"real_time_factor", "1", Pooling::kMean, "simulated seconds per wall-clock second", true});
    for (MetricSpec& spec : CameraFaultMetricSpecs()) c.Add(spec);  // scenarios with `faults:` only
    return c;
  }();
  return k;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double s = 0.0;
  for (double x : v) s += x;
  return s / v.size();
}

// Median with the two middle values averaged for an even count; NaN when empty.
double Median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

// Sample standard deviation (n - 1): the scored runs are samples of the method's behaviour, not the population.
double SampleStd(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  const double m = Mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

void ValidateDepthSamples(const std::vector<DepthSample>& samples) {
  for (const auto& s : samples) {
    if (!std::isfinite(s.true_m) || !std::isfinite(s.measured_m) || !(s.true_m > 0.0)) {
      throw std::invalid_argument("depth sample of class '" + s.class_name +
                                  "' needs finite distances and true_m > 0");
    }
  }
}

double RelativeErrorPct(const DepthSample& s) { return 100.0 * std::abs(s.measured_m - s.true_m) / s.true_m; }

std::string FormatG(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// A candidate pair for greedy one-to-one assignment: sort key, then the two indices.
struct Candidate {
  double key;
  int a, b;
};

// Greedy one-to-one: candidates in the order given, each a and b used once. Returns the accepted candidates.
std::vector<Candidate> GreedyAssign(const std::vector<Candidate>& sorted, size_t na, size_t nb) {
  std::vector<bool> used_a(na, false), used_b(nb, false);
  std::vector<Candidate> out;
  for (const auto& c : sorted) {
    if (used_a[c.a] || used_b[c.b]) continue;
    used_a[c.a] = used_b[c.b] = true;
    out.push_back(c);
  }
  return out;
}

// Decreasing key, ties by lower a then lower b (deterministic, independent of the sort algorithm).
void SortDescending(std::vector<Candidate>* c) {
  std::sort(c->begin(), c->end(), [](const Candidate& l, const Candidate& r) {
    if (l.key != r.key) return l.key > r.key;
    return std::tie(l.a, l.b) < std::tie(r.a, r.b);
  });
}

void SortAscending(std::vector<Candidate>* c) {
  std::sort(c->begin(), c->end(), [](const Candidate& l, const Candidate& r) {
    if (l.key != r.key) return l.key < r.key;
    return std::tie(l.a, l.b) < std::tie(r.a, r.b);
  });
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Detection

std::vector<DetectionMatch> MatchDetections(const DetectionFrame& frame, double min_iou) {
  // Pairs only form within a class, so one global greedy pass is the same as one pass per class.
  std::vector<Candidate> cands;
  for (size_t d = 0; d < frame.detections.size(); ++d) {
    for (size_t t = 0; t < frame.truth.size(); ++t) {
      if (frame.detections[d].class_name != frame.truth[t].class_name) continue;
      const double iou = perception::BoxIoU(frame.detections[d], frame.truth[t].box);
      if (iou >= min_iou) cands.push_back({iou, static_cast<int>(d), static_cast<int>(t)});
    }
  }
  SortDescending(&cands);
  std::vector<DetectionMatch> out;
  for (const auto& c : GreedyAssign(cands, frame.detections.size(), frame.truth.size())) {
    out.push_back({c.a, c.b, c.key});
  }
  std::sort(out.begin(), out.end(), [](const DetectionMatch& l, const DetectionMatch& r) {
    return l.detection < r.detection;
  });
  return out;
}

std::map<std::string, ClassDetectionStats> ScoreDetections(const std::vector<DetectionFrame>& frames,
                                                           double min_iou) {
  std::map<std::string, ClassDetectionStats> stats;
  for (const auto& f : frames) {
    for (const auto& t : f.truth) ++stats[t.class_name].truths;
    for (size_t d = 0; d < f.detections.size(); ++d) {
      const auto& det = f.detections[d];
      auto& s = stats[det.class_name];
      ++s.detections;
      double best = 0.0;
      for (const auto& t : f.truth) {
        if (t.class_name == det.class_name) best = std::max(best, perception::BoxIoU(det, t.box));
      }
      s.best_ious.push_back(best);
    }
    for (const auto& m : MatchDetections(f, min_iou)) {
      auto& s = stats[f.detections[m.detection].class_name];
      ++s.tp;
      s.matched_ious.push_back(m.iou);
    }
  }
  for (auto& [name, s] : stats) {
    s.fp = s.detections - s.tp;
    s.fn = s.truths - s.tp;
    if (s.detections > 0) s.precision = static_cast<double>(s.tp) / s.detections;
    if (s.truths > 0) s.recall = static_cast<double>(s.tp) / s.truths;
    s.iou_mean = Mean(s.matched_ious);
    s.iou_median = Median(s.matched_ious);
    s.iou_std = SampleStd(s.matched_ious);
    if (!s.best_ious.empty()) {
      // Strictly above 0.5, as ref 001 words it, whatever `min_iou` the matching used.
      const auto above = std::count_if(s.best_ious.begin(), s.best_ious.end(), [](double v) { return v > 0.5; });
      s.share_best_iou_above_half = static_cast<double>(above) / s.best_ious.size();
    }
  }
  return stats;
}

// ---------------------------------------------------------------------------------------------------------------
// Depth

DepthErrorStats SummariseDepthErrors(const std::vector<DepthSample>& samples) {
  ValidateDepthSamples(samples);
  DepthErrorStats out;
  out.n = static_cast<int>(samples.size());
  if (samples.empty()) return out;
  std::vector<double> cm, pct, signed_cm, true_m;
  for (const auto& s : samples) {
    const double e = s.measured_m - s.true_m;
    cm.push_back(100.0 * std::abs(e));
    pct.push_back(RelativeErrorPct(s));
    signed_cm.push_back(100.0 * e);
    true_m.push_back(s.true_m);
  }
  out.median_cm = Median(cm);
  out.mean_cm = Mean(cm);
  out.std_cm = SampleStd(cm);
  out.median_pct = Median(pct);
  out.mean_pct = Mean(pct);
  out.std_pct = SampleStd(pct);
  out.mean_true_m = Mean(true_m);
  out.signed_mean_cm = Mean(signed_cm);
  return out;
}

std::vector<std::pair<std::string, DepthErrorStats>> DepthErrorsByBand(const std::vector<DepthSample>& samples,
                                                                       const std::vector<double>& edges) {
  if (edges.size() < 2) throw std::invalid_argument("depth bands need at least two edges");
  for (size_t i = 0; i < edges.size(); ++i) {
    const bool last = i + 1 == edges.size();
    const bool ok = std::isfinite(edges[i]) || (last && edges[i] == std::numeric_limits<double>::infinity());
    if (!ok) throw std::invalid_argument("depth band edges must be finite (the last may be +infinity)");
    if (i > 0 && !(edges[i] > edges[i - 1])) throw std::invalid_argument("depth band edges must strictly increase");
  }
  ValidateDepthSamples(samples);
  std::vector<std::pair<std::string, DepthErrorStats>> out;
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    const double lo = edges[i], hi = edges[i + 1];
    std::vector<DepthSample> in;
    for (const auto& s : samples) {
      if (s.true_m >= lo && s.true_m < hi) in.push_back(s);
    }
    const std::string label = std::isinf(hi) ? ">= " + FormatG(lo) + " m" : FormatG(lo) + "-" + FormatG(hi) + " m";
    out.emplace_back(label, SummariseDepthErrors(in));
  }
  return out;
}

std::vector<std::pair<double, double>> SlidingRelativeError(std::vector<DepthSample> samples, int window) {
  if (window < 1) throw std::invalid_argument("sliding window must hold at least one sample");
  ValidateDepthSamples(samples);
  std::stable_sort(samples.begin(), samples.end(),
                   [](const DepthSample& a, const DepthSample& b) { return a.true_m < b.true_m; });
  std::vector<std::pair<double, double>> out;
  const size_t w = static_cast<size_t>(window);
  if (samples.size() < w) return out;
  // Sum each window afresh rather than with a running sum: n is small and this keeps every point exact to rounding.
  for (size_t i = 0; i + w <= samples.size(); ++i) {
    double d = 0.0, e = 0.0;
    for (size_t k = i; k < i + w; ++k) {
      d += samples[k].true_m;
      e += RelativeErrorPct(samples[k]);
    }
    out.emplace_back(d / w, e / w);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Tracking

MotStats ScoreMotDistances(const std::vector<MotDistanceFrame>& updates) {
  MotStats out;
  out.frames = static_cast<int>(updates.size());
  // MOTAccumulator state: each object's last hypothesis (self.m) and the objects matched in the previous update.
  std::map<int, int> last_hyp_of_object;
  std::set<int> matched_previous;
  struct ObjectHistory {
    int present = 0, matched = 0;
    bool ever_matched = false, missed_since_match = false;
  };
  std::map<int, ObjectHistory> history;
  std::map<int, int> hyp_frames;                   // hypothesis id -> updates present (motmetrics hcs)
  std::map<std::pair<int, int>, int> pair_frames;  // (object, hypothesis) -> updates with a finite distance (tps)
  double distance_sum = 0.0;

  for (const auto& u : updates) {
    const size_t no = u.object_ids.size(), nh = u.hypothesis_ids.size();
    if (static_cast<size_t>(u.distances.rows()) != no || static_cast<size_t>(u.distances.cols()) != nh) {
      if (no * nh != 0 || u.distances.size() != 0) {
        throw std::invalid_argument("MOT update: distances are " + std::to_string(u.distances.rows()) + " x " +
                                    std::to_string(u.distances.cols()) + " for " + std::to_string(no) +
                                    " objects and " + std::to_string(nh) + " hypotheses");
      }
    }
    if (std::set<int>(u.object_ids.begin(), u.object_ids.end()).size() != no) {
      throw std::invalid_argument("MOT update holds an object id twice");
    }
    if (std::set<int>(u.hypothesis_ids.begin(), u.hypothesis_ids.end()).size() != nh) {
      throw std::invalid_argument("MOT update holds a hypothesis id twice");
    }
    for (size_t i = 0; i < no; ++i) {
      for (size_t j = 0; j < nh; ++j) {
        if (std::isfinite(u.distances(i, j))) ++pair_frames[{u.object_ids[i], u.hypothesis_ids[j]}];
      }
    }
    for (int h : u.hypothesis_ids) ++hyp_frames[h];

    std::vector<int> hyp_of_object(no, -1);
    std::vector<bool> hyp_used(nh, false);
    if (no > 0 && nh > 0) {
      // 1. Carry forward the correspondences of the previous update that are still valid.
      for (size_t i = 0; i < no; ++i) {
        const int oid = u.object_ids[i];
        if (!matched_previous.count(oid)) continue;
        const int hprev = last_hyp_of_object.at(oid);
        for (size_t j = 0; j < nh; ++j) {
          if (hyp_used[j] || u.hypothesis_ids[j] != hprev) continue;
          if (std::isfinite(u.distances(i, j))) {
            hyp_of_object[i] = static_cast<int>(j);
            hyp_used[j] = true;
          }
          break;
        }
      }
      // 2. The rest: the most pairs, then the least total distance, over the valid pairs left.
      Eigen::MatrixXd rest = u.distances;
      for (size_t i = 0; i < no; ++i) {
        if (hyp_of_object[i] >= 0) rest.row(i).setConstant(kNaN);
      }
      for (size_t j = 0; j < nh; ++j) {
        if (hyp_used[j]) rest.col(j).setConstant(kNaN);
      }
      for (const auto& [i, j] : MotMetricsAssignment(rest)) {
        const int oid = u.object_ids[i], hid = u.hypothesis_ids[j];
        const auto last = last_hyp_of_object.find(oid);
        if (last != last_hyp_of_object.end() && last->second != hid) ++out.id_switches;
        last_hyp_of_object[oid] = hid;
        hyp_of_object[i] = j;
        hyp_used[j] = true;
      }
    }

    // 3. Misses, false positives and per-object history.
    matched_previous.clear();
    out.truths += static_cast<int>(no);
    out.predictions += static_cast<int>(nh);
    for (size_t i = 0; i < no; ++i) {
      const int oid = u.object_ids[i];
      auto& h = history[oid];
      ++h.present;
      if (hyp_of_object[i] < 0) {
        ++out.misses;
        h.missed_since_match = h.ever_matched;
        continue;
      }
      ++out.matches;
      ++h.matched;
      distance_sum += u.distances(i, hyp_of_object[i]);
      if (h.missed_since_match) ++out.fragmentations;
      h.ever_matched = true;
      h.missed_since_match = false;
      matched_previous.insert(oid);
    }
    for (bool used : hyp_used) out.false_positives += !used;
  }

  out.truth_objects = static_cast<int>(history.size());
  out.track_ids = static_cast<int>(hyp_frames.size());
  for (const auto& [oid, h] : history) {
    const double ratio = static_cast<double>(h.matched) / h.present;
    out.mostly_tracked += ratio >= 0.8;
    out.partially_tracked += ratio >= 0.2 && ratio < 0.8;
    out.mostly_lost += ratio < 0.2;
  }
  if (out.truths > 0) {
    out.mota = 1.0 - static_cast<double>(out.misses + out.false_positives + out.id_switches) / out.truths;
  }
  if (out.matches > 0) {
    out.motp_iou_distance = distance_sum / out.matches;
    out.motp_iou = 1.0 - out.motp_iou_distance;
  }

  // IDF1 (motmetrics id_global_assignment): rows are the objects then one dummy per hypothesis, columns the
  // hypotheses then one dummy per object. Object o with hypothesis h costs its unshared frames, fn = n_o - tp(o, h)
  // plus fp = n_h - tp(o, h); o with its own dummy costs fn = n_o, h with its own dummy fp = n_h; other dummies are
  // do-not-pair, and dummy with dummy is free.
  const int no = static_cast<int>(history.size()), nh = static_cast<int>(hyp_frames.size());
  if (no + nh > 0) {
    std::map<int, int> row_of_object, col_of_hyp;
    for (const auto& [oid, h] : history) row_of_object.emplace(oid, static_cast<int>(row_of_object.size()));
    for (const auto& [hid, n] : hyp_frames) col_of_hyp.emplace(hid, static_cast<int>(col_of_hyp.size()));
    Eigen::MatrixXd fp = Eigen::MatrixXd::Zero(no + nh, no + nh), fn = fp;
    fp.bottomLeftCorner(nh, nh).setConstant(kNaN);
    fn.topRightCorner(no, no).setConstant(kNaN);
    for (const auto& [oid, h] : history) {
      const int r = row_of_object.at(oid);
      fn.row(r).head(nh).setConstant(h.present);
      fn(r, nh + r) = h.present;
    }
    for (const auto& [hid, n] : hyp_frames) {
      const int c = col_of_hyp.at(hid);
      fp.col(c).head(no).setConstant(n);
      fp(no + c, c) = n;
    }
    for (const auto& [key, n] : pair_frames) {
      const int r = row_of_object.at(key.first), c = col_of_hyp.at(key.second);
      fp(r, c) -= n;
      fn(r, c) -= n;
    }
    double idfp = 0.0, idfn = 0.0;
    for (const auto& [r, c] : MotMetricsAssignment(fp + fn)) {
      idfp += fp(r, c);
      idfn += fn(r, c);
    }
    out.idfp = static_cast<int>(std::lround(idfp));
    out.idfn = static_cast<int>(std::lround(idfn));
  }
  out.idtp = out.truths - out.idfn;
  if (out.idtp + out.idfp > 0) out.idp = static_cast<double>(out.idtp) / (out.idtp + out.idfp);
  if (out.idtp + out.idfn > 0) out.idr = static_cast<double>(out.idtp) / (out.idtp + out.idfn);
  if (out.truths + out.predictions > 0) out.idf1 = 2.0 * out.idtp / (out.truths + out.predictions);
  return out;
}

MotStats ScoreMot(const std::vector<MotFrame>& frames, double min_iou, const std::string& class_filter) {
  std::set<std::string> classes;
  for (const auto& frame : frames) {
    for (const auto& t : frame.truth) classes.insert(t.class_name);
    for (const auto& h : frame.hypotheses) classes.insert(h.class_name);
  }
  if (!class_filter.empty()) classes = {class_filter};
  const double max_distance = 1.0 - min_iou;
  std::vector<MotStats> per_class;
  for (const auto& cls : classes) {
    // The class's own sequence: frames without a box of it dropped, boxes in increasing id order.
    std::vector<MotDistanceFrame> updates;
    for (const auto& frame : frames) {
      std::vector<const TruthBox*> truth;
      std::vector<const TrackHypothesis*> hyps;
      for (const auto& t : frame.truth) {
        if (t.class_name == cls) truth.push_back(&t);
      }
      for (const auto& h : frame.hypotheses) {
        if (h.class_name == cls) hyps.push_back(&h);
      }
      if (truth.empty() && hyps.empty()) continue;
      std::sort(truth.begin(), truth.end(),
                [](const TruthBox* a, const TruthBox* b) { return a->object_id < b->object_id; });
      std::sort(hyps.begin(), hyps.end(),
                [](const TrackHypothesis* a, const TrackHypothesis* b) { return a->track_id < b->track_id; });
      MotDistanceFrame u;
      for (size_t i = 0; i < truth.size(); ++i) {
        if (i > 0 && truth[i]->object_id == truth[i - 1]->object_id) {
          throw std::invalid_argument("MOT frame holds object id " + std::to_string(truth[i]->object_id) +
                                      " twice (class '" + cls + "')");
        }
        u.object_ids.push_back(truth[i]->object_id);
      }
      for (size_t j = 0; j < hyps.size(); ++j) {
        if (j > 0 && hyps[j]->track_id == hyps[j - 1]->track_id) {
          throw std::invalid_argument("MOT frame holds track id " + std::to_string(hyps[j]->track_id) +
                                      " twice (class '" + cls + "')");
        }
        u.hypothesis_ids.push_back(hyps[j]->track_id);
      }
      // 1 - IoU, NaN beyond the gate (motmetrics.distances.iou_matrix with max_iou = 1 - min_iou).
      u.distances.resize(static_cast<Eigen::Index>(truth.size()), static_cast<Eigen::Index>(hyps.size()));
      for (size_t i = 0; i < truth.size(); ++i) {
        for (size_t j = 0; j < hyps.size(); ++j) {
          const double d = 1.0 - perception::BoxIoU(truth[i]->box, hyps[j]->box);
          u.distances(i, j) = d > max_distance ? kNaN : d;
        }
      }
      updates.push_back(std::move(u));
    }
    per_class.push_back(ScoreMotDistances(updates));
  }
  MotStats out = PoolMotStats(per_class);
  out.frames = static_cast<int>(frames.size());
  return out;
}

MotStats PoolMotStats(const std::vector<MotStats>& sequences) {
  MotStats out;
  double distance = 0.0, iou = 0.0;
  for (const auto& s : sequences) {
    out.frames += s.frames;
    out.truths += s.truths;
    out.matches += s.matches;
    out.false_positives += s.false_positives;
    out.misses += s.misses;
    out.id_switches += s.id_switches;
    out.fragmentations += s.fragmentations;
    out.predictions += s.predictions;
    out.truth_objects += s.truth_objects;
    out.track_ids += s.track_ids;
    out.mostly_tracked += s.mostly_tracked;
    out.partially_tracked += s.partially_tracked;
    out.mostly_lost += s.mostly_lost;
    out.idtp += s.idtp;
    out.idfp += s.idfp;
    out.idfn += s.idfn;
    if (s.matches > 0) {
      distance += s.motp_iou_distance * s.matches;
      iou += s.motp_iou * s.matches;
    }
  }
  if (out.truths > 0) {
    out.mota = 1.0 - static_cast<double>(out.misses + out.false_positives + out.id_switches) / out.truths;
  }
  if (out.matches > 0) {
    out.motp_iou_distance = distance / out.matches;
    out.motp_iou = iou / out.matches;
  }
  if (out.idtp + out.idfp > 0) out.idp = static_cast<double>(out.idtp) / (out.idtp + out.idfp);
  if (out.idtp + out.idfn > 0) out.idr = static_cast<double>(out.idtp) / (out.idtp + out.idfn);
  if (out.truths + out.predictions > 0) out.idf1 = 2.0 * out.idtp / (out.truths + out.predictions);
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Semantic map

MapScore ScoreSemanticMap(const std::vector<MapTruthObject>& truth, const std::vector<MapEntryEstimate>& entries,
                          const std::map<std::string, double>& gate_m) {
  for (const auto& [name, gate] : gate_m) {
    if (!(gate > 0.0)) throw std::invalid_argument("map gate of class '" + name + "' must be positive");
  }
  std::set<std::string> classes;
  for (const auto& t : truth) classes.insert(t.class_name);
  for (const auto& e : entries) classes.insert(e.class_name);
  for (const auto& c : classes) {
    if (!gate_m.count(c)) throw std::invalid_argument("no map gate for class '" + c + "'");
  }

  // Same-class pairs only, so one global pass is the same as one pass per class.
  std::vector<Candidate> cands;
  for (size_t i = 0; i < truth.size(); ++i) {
    for (size_t j = 0; j < entries.size(); ++j) {
      if (truth[i].class_name != entries[j].class_name) continue;
      const double d = (entries[j].position - truth[i].position).head<2>().norm();
      if (d <= gate_m.at(truth[i].class_name)) cands.push_back({d, static_cast<int>(i), static_cast<int>(j)});
    }
  }
  SortAscending(&cands);
  const auto matches = GreedyAssign(cands, truth.size(), entries.size());

  MapScore out;
  std::vector<bool> entry_used(entries.size(), false);
  for (const auto& t : truth) {
    MapObjectError o;
    o.name = t.name;
    o.class_name = t.class_name;
    o.expected = t.expected;
    out.objects.push_back(o);
  }
  for (const auto& m : matches) {
    auto& o = out.objects[m.a];
    const auto& e = entries[m.b];
    o.mapped = true;
    o.entry_id = e.id;
    o.error_m = (e.position - truth[m.a].position).norm();
    o.horizontal_error_m = m.key;
    entry_used[m.b] = true;
  }
  std::map<std::string, std::vector<double>> errors;
  for (const auto& c : classes) errors[c];
  for (const auto& o : out.objects) {
    out.expected += o.expected;
    out.mapped_expected += o.expected && o.mapped;
    out.missed += o.expected && !o.mapped;
    if (o.mapped) errors[o.class_name].push_back(o.error_m);
  }
  for (size_t j = 0; j < entries.size(); ++j) {
    if (!entry_used[j]) out.phantom_entry_ids.push_back(entries[j].id);
  }
  std::sort(out.phantom_entry_ids.begin(), out.phantom_entry_ids.end());
  out.phantoms = static_cast<int>(out.phantom_entry_ids.size());
  for (const auto& [c, v] : errors) {
    out.error_mean_m[c] = Mean(v);
    out.error_max_m[c] = v.empty() ? kNaN : *std::max_element(v.begin(), v.end());
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Odometry

DriftStats OdometryDrift(const common::PlanarPose& true_start_world, const common::PlanarPose& true_end_world,
                         const common::PlanarPose& odom_end, double distance_m) {
  // The true end pose in the start frame: start^-1 ∘ end, the motion the odometry should have reported.
  const double c = std::cos(true_start_world.yaw), s = std::sin(true_start_world.yaw);
  const double dx = true_end_world.x - true_start_world.x, dy = true_end_world.y - true_start_world.y;
  const double rel_x = c * dx + s * dy, rel_y = -s * dx + c * dy;
  const double rel_yaw = common::AngleDiff(true_end_world.yaw, true_start_world.yaw);
  DriftStats out;
  out.distance_m = distance_m;
  out.position_error_m = std::hypot(odom_end.x - rel_x, odom_end.y - rel_y);
  if (distance_m > 0.0) out.position_error_pct = 100.0 * out.position_error_m / distance_m;
  out.yaw_error_deg = common::RadToDeg(common::AngleDiff(odom_end.yaw, rel_yaw));
  return out;
}

common::PlanarPose OdomToWorld(const common::PlanarPose& true_start_world, const common::PlanarPose& odom) {
  const double c = std::cos(true_start_world.yaw), s = std::sin(true_start_world.yaw);
  return {true_start_world.x + c * odom.x - s * odom.y, true_start_world.y + s * odom.x + c * odom.y,
          common::WrapAngle(true_start_world.yaw + odom.yaw)};
}

}  // namespace scenarios
