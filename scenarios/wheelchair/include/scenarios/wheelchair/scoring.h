// Scoring for the smart-wheelchair scenarios (ref 001, Lecrosnier et al. 2021: door and handle detection with
// YOLOv3, median depth over the box, SORT tracking, a semantic map of doors and handles, odometry): detection
// precision / recall and IoU against the exact visible boxes (ref 001 Sec. 5.1, IoU threshold 0.5), depth errors
// overall, by distance band and as ref 001 Fig. 11's sliding relative error, CLEAR MOT (Bernardin & Stiefelhagen
// 2008) and IDF1 (Ristani et al. 2016) tracking measures as py-motmetrics computes them, semantic-map entry errors
// and odometry drift. Plain data in, numbers out: the scenario runner fills these structs from the simulator's ground
// truth, so no simulator type appears here and the scorers can be tested on hand-built inputs.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/planar_pose.h"
#include "perception/box_detection.h"
#include "scenarios/core/metric_catalogue.h"

namespace scenarios {

// Every metric of a wheelchair scenario: unit, meaning and pooling over seeds. Detection, depth, tracking and map
// figures pool from every seed's frames and samples (kPooled: PoolWheelchairMetrics in wheelchair/runner.h);
// the approach and odometry figures are per seed.
const MetricCatalogue& WheelchairMetrics();

// ---------------------------------------------------------------------------------------------------------------
// Detection

// One ground-truth object visible in a frame (what an annotator would box).
struct TruthBox {
  int object_id = -1;            // stable across frames
  std::string class_name;        // the class that counts (box.class_name is not read)
  perception::BoxDetection box;  // exact visible box
  double distance_m = 0.0;       // true depth of the object's centre (informational)
};

// One image: the objects visible in it and what the detector reported.
struct DetectionFrame {
  std::vector<TruthBox> truth;
  std::vector<perception::BoxDetection> detections;
};

// A detection paired with a truth box; indices into the frame's vectors.
struct DetectionMatch {
  int detection = -1;
  int truth = -1;
  double iou = 0.0;
};

// Greedy per class (ref 001 Sec. 5.1): all same-class (detection, truth) pairs with IoU >= min_iou, sorted by
// decreasing IoU (ties: lower detection index, then lower truth index), each detection and truth used at most once.
// Greedy rather than optimal assignment because that is what detector benchmarks (and ref 001) do; with IoU >= 0.5
// the two agree except in contrived overlaps. Returned sorted by detection index.
std::vector<DetectionMatch> MatchDetections(const DetectionFrame& frame, double min_iou = 0.5);

// Detection measures of one class over a set of frames.
struct ClassDetectionStats {
  int detections = 0, truths = 0, tp = 0, fp = 0, fn = 0;
  double precision = std::numeric_limits<double>::quiet_NaN();  // tp / detections; NaN when no detections
  double recall = std::numeric_limits<double>::quiet_NaN();     // tp / truths; NaN when no truths
  // Over the matched (TP) pairs; std = sample std (n - 1), NaN for n < 2; all NaN without matches.
  double iou_mean = std::numeric_limits<double>::quiet_NaN();
  double iou_median = std::numeric_limits<double>::quiet_NaN();
  double iou_std = std::numeric_limits<double>::quiet_NaN();
  // Over ALL detections of the class: the share whose best IoU with any same-class truth box of its frame exceeds 0.5
  // (a false positive counts with its best overlap, 0 if none). This is how ref 001's "89 % of IoUs above 0.5" can go
  // with an IoU std of 0.05: the share includes the false positives. NaN when no detections.
  double share_best_iou_above_half = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> matched_ious;  // for histograms, in frame then detection order
  std::vector<double> best_ious;     // per detection, in frame order
};

// Per class name appearing in any truth box or detection. `min_iou` as MatchDetections.
std::map<std::string, ClassDetectionStats> ScoreDetections(const std::vector<DetectionFrame>& frames,
                                                           double min_iou = 0.5);

// ---------------------------------------------------------------------------------------------------------------
// Depth

// One object distance as the method measured it (ref 001: median depth over the detected box) and the truth.
struct DepthSample {
  std::string class_name;
  double true_m = 0.0;      // > 0
  double measured_m = 0.0;  // the method's distance
};

// Depth error summary; every std is the sample std (n - 1), NaN for n < 2; everything NaN for n = 0.
struct DepthErrorStats {
  int n = 0;
  // Of |measured - true| * 100.
  double median_cm = std::numeric_limits<double>::quiet_NaN();
  double mean_cm = std::numeric_limits<double>::quiet_NaN();
  double std_cm = std::numeric_limits<double>::quiet_NaN();
  // Of 100 * |measured - true| / true.
  double median_pct = std::numeric_limits<double>::quiet_NaN();
  double mean_pct = std::numeric_limits<double>::quiet_NaN();
  double std_pct = std::numeric_limits<double>::quiet_NaN();
  double mean_true_m = std::numeric_limits<double>::quiet_NaN();
  double signed_mean_cm = std::numeric_limits<double>::quiet_NaN();  // mean of (measured - true) * 100: the bias
};

// Absolute and relative depth errors of the samples. Samples with non-finite values or true_m <= 0 throw
// std::invalid_argument (a relative error against a non-positive distance means the caller's data is broken).
DepthErrorStats SummariseDepthErrors(const std::vector<DepthSample>& samples);

// Bands [edges[i], edges[i+1]) of true_m; the last edge may be +infinity. Label "a-b m" or ">= a m" for an infinite
// upper edge, numbers printed with %g (e.g. "2-3 m", ">= 5 m"). Every band is returned, empty ones with n = 0, so
// tables from different runs line up. Samples outside all bands are left out (but still validated). Throws
// std::invalid_argument when edges has < 2 entries, is not strictly increasing, or has a non-finite edge other than a
// +infinity last one, and for the samples SummariseDepthErrors rejects.
std::vector<std::pair<std::string, DepthErrorStats>> DepthErrorsByBand(const std::vector<DepthSample>& samples,
                                                                       const std::vector<double>& edges);

// Ref 001 Fig. 11: samples sorted by true distance (stable), then the centred `window`-point moving average of the
// relative error (%, of |measured - true| / true) against the moving average of the true distance; windows that do not
// fit at the ends are left out (n - window + 1 points). Each point is (mean true distance m, mean relative error %).
// Empty when n < window. Throws std::invalid_argument for window < 1 and for the samples SummariseDepthErrors rejects.
std::vector<std::pair<double, double>> SlidingRelativeError(std::vector<DepthSample> samples, int window = 5);

// ---------------------------------------------------------------------------------------------------------------
// Tracking: CLEAR MOT (Bernardin & Stiefelhagen 2008) and IDF1 (Ristani et al. 2016) on boxes, as py-motmetrics.

// One box of the tracker's output (ref 001: SORT) in a frame.
struct TrackHypothesis {
  int track_id = 0;
  std::string class_name;
  perception::BoxDetection box;
};

// One frame: the visible objects and the tracker's boxes.
struct MotFrame {
  std::vector<TruthBox> truth;
  std::vector<TrackHypothesis> hypotheses;  // the tracker's output this frame
};

// CLEAR MOT and identity (IDF1) counts and scores, named after py-motmetrics' metrics where they differ.
struct MotStats {
  int frames = 0;  // frames given (MOTChallenge seqLength); pooled: summed
  int truths = 0;  // truth boxes (motmetrics num_objects)
  // Matched pairs, identity switches included (motmetrics' num_detections = num_matches + num_switches).
  int matches = 0;
  int false_positives = 0, misses = 0, id_switches = 0, fragmentations = 0;
  int predictions = 0;  // hypothesis boxes (motmetrics num_predictions) = matches + false_positives
  double mota = std::numeric_limits<double>::quiet_NaN();  // 1 - (misses + fp + id_switches) / truths; NaN: no truths
  // motmetrics' MOTP for IoU distances: the mean of 1 - IoU over the matched pairs (0 is perfect); NaN without matches.
  double motp_iou_distance = std::numeric_limits<double>::quiet_NaN();
  double motp_iou = std::numeric_limits<double>::quiet_NaN();  // the mean IoU over the matched pairs; NaN: none
  int truth_objects = 0;      // distinct object ids with a truth box (motmetrics num_unique_objects)
  int track_ids = 0;          // distinct hypothesis ids
  int mostly_tracked = 0;     // objects matched in >= 80 % of the frames they appear in
  int partially_tracked = 0;  // in [20 %, 80 %)
  int mostly_lost = 0;        // in < 20 %
  // Identity measures (Ristani et al. 2016, Sec. 4): ground-truth ids and hypothesis ids matched one to one over the
  // whole sequence so that the frames they share (a valid pair, same gate as the per-frame matching) are the most.
  int idtp = 0, idfp = 0, idfn = 0;  // idtp + idfn = truths, idtp + idfp = predictions
  double idp = std::numeric_limits<double>::quiet_NaN();   // idtp / (idtp + idfp); NaN: no hypotheses
  double idr = std::numeric_limits<double>::quiet_NaN();   // idtp / (idtp + idfn); NaN: no truths
  double idf1 = std::numeric_limits<double>::quiet_NaN();  // 2 idtp / (truths + predictions); NaN: neither
};

// One update of py-motmetrics' MOTAccumulator: the ids present and their distances, NaN (or any non-finite value)
// marking a pair that must not be matched.
struct MotDistanceFrame {
  std::vector<int> object_ids, hypothesis_ids;
  Eigen::MatrixXd distances;  // object_ids.size() x hypothesis_ids.size(); may be 0 x 0 when either is empty
};

// CLEAR MOT and IDF1 of one sequence of updates, as py-motmetrics computes them (MOTAccumulator.update per element,
// then metrics.create().compute with motchallenge_metrics):
// - Every element is an update, an empty one too. Each finite distance is a valid pair, whatever its size (the gate
//   is the caller's).
// - Per update: first every object matched in the previous update keeps its hypothesis while that is present and the
//   pair valid; then the rest is assigned by MotMetricsAssignment (the most pairs, then the least total distance,
//   SciPy's tie-breaks). An assigned object whose last hypothesis, however long ago, differs is an identity switch
//   (max_switch_time infinite).
// - A fragmentation: between an object's first and last matched updates, each change from matched to missed.
// - MOTP: the mean matched distance (motp_iou = 1 - that, meaningful for IoU distances only).
// - IDF1: motmetrics' id_global_assignment, the (objects + hypotheses)-square cost matrix of false negatives plus false
//   positives (a pair's shared frames: the updates where its distance is finite), solved by MotMetricsAssignment.
// frames = the number of updates. Throws std::invalid_argument for a distance matrix of the wrong shape or an id
// given twice in one update.
MotStats ScoreMotDistances(const std::vector<MotDistanceFrame>& updates);

// CLEAR MOT and IDF1 of the boxes, as py-motmetrics computes them from the MOTChallenge files of the frames
// (mot_challenge.h; utils.compare_to_groundtruth with distth = 1 - min_iou, then ScoreMotDistances' rules):
// - Distance 1 - IoU; a pair is valid when the distance is <= 1 - min_iou (iou_matrix(max_iou): a larger distance is
//   NaN, do-not-pair).
// - Each class is its own sequence (as the files hold them: one sequence per class), and the result with an empty
//   `class_filter` is their pooled OVERALL (PoolMotStats); so a track never matches an object of another class.
//   `class_filter` non-empty: that class alone.
// - Only frames holding a box of the class are updates: a frame without any has no row in the files, so motmetrics
//   never sees it. Within a frame, boxes are taken in increasing id order (the files' row order).
// frames = frames.size(). Throws std::invalid_argument when a frame holds an object id or a track id twice within a
// class considered.
MotStats ScoreMot(const std::vector<MotFrame>& frames, double min_iou = 0.5, const std::string& class_filter = "");

// py-motmetrics' OVERALL row (MetricsHost.compute_many(generate_overall=True)) over sequences scored apart: counts
// summed (frames too), MOTA, IDP, IDR and IDF1 from the sums, MOTP and the mean IoU weighted by matches. Sequences
// without matches add nothing to the MOTP (motmetrics' motp_m would turn the whole row NaN: 0 * NaN).
MotStats PoolMotStats(const std::vector<MotStats>& sequences);

// ---------------------------------------------------------------------------------------------------------------
// Semantic map: the map's entries against the true objects, in the world frame.

// A true object the map may hold.
struct MapTruthObject {
  std::string name, class_name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  // The map should hold it (it was detected often enough); unexpected objects still absorb entries.
  bool expected = true;
};

// One entry of the semantic map as the method built it.
struct MapEntryEstimate {
  int id = 0;
  std::string class_name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int observations = 0;
};

// One true object's fate in the map.
struct MapObjectError {
  std::string name, class_name;
  bool expected = true;
  bool mapped = false;
  int entry_id = -1;
  double error_m = std::numeric_limits<double>::quiet_NaN();             // 3D distance entry - truth
  double horizontal_error_m = std::numeric_limits<double>::quiet_NaN();  // in x, y only
};

// The whole map's score.
struct MapScore {
  std::vector<MapObjectError> objects;  // in the truth order
  std::vector<int> phantom_entry_ids;   // entries matched to no true object (incl. duplicates), increasing
  int expected = 0, mapped_expected = 0, missed = 0, phantoms = 0;
  // Per class in truth or entries, of error_m over mapped objects (expected or not); NaN when none is mapped.
  std::map<std::string, double> error_mean_m, error_max_m;
};

// Per class: all (truth, entry) pairs within gate_m.at(class) (horizontal distance, inclusive) matched greedily by
// increasing horizontal distance (ties: lower truth index, then lower entry index), each truth and entry once. The gate
// is horizontal because a door's or handle's height is the least informative coordinate for navigation. A missed
// object: expected and unmatched. A phantom: an unmatched entry (a second entry on an already mapped object is a
// phantom too: a duplicate). Throws std::invalid_argument when a class present in truth or entries has no gate, or a
// gate is not positive.
MapScore ScoreSemanticMap(const std::vector<MapTruthObject>& truth, const std::vector<MapEntryEstimate>& entries,
                          const std::map<std::string, double>& gate_m);

// ---------------------------------------------------------------------------------------------------------------
// Odometry

// Odometry drift at the end of a run: the odometry reading (in its own frame, which starts at identity at true_start)
// against the true motion since the start expressed in the start frame.
struct DriftStats {
  double distance_m = 0.0;        // the given path length
  double position_error_m = 0.0;  // |odom_end.xy - relative_truth.xy|
  // 100 * position_error_m / distance_m; NaN when distance_m <= 0.
  double position_error_pct = std::numeric_limits<double>::quiet_NaN();
  double yaw_error_deg = 0.0;  // wrapped odom yaw - relative truth yaw, signed, degrees
};

// Drift of `odom_end` (odometry frame) against the true motion from `true_start_world` to `true_end_world`, over a path
// of `distance_m` (the caller's path length, so the percentage is per distance driven, not per displacement).
DriftStats OdometryDrift(const common::PlanarPose& true_start_world, const common::PlanarPose& true_end_world,
                         const common::PlanarPose& odom_end, double distance_m);

// The odometry pose mapped to the world with the true start pose (for top-down plots): true_start ∘ odom.
common::PlanarPose OdomToWorld(const common::PlanarPose& true_start_world, const common::PlanarPose& odom);

}  // namespace scenarios
