#include "scenarios/furniture/scoring.h"
#include "scenarios/core/camera_faults.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scenarios {

const MetricCatalogue& FurnitureMetrics() {
  static const MetricCatalogue k = [] {
    MetricCatalogue m = {
      {"ate_mean_x_m", "m", Pooling::kMean, "mean |x_est - x_gt| over tracked frames"},
      {"ate_mean_y_m", "m", Pooling::kMean, "mean |y_est - y_gt|"},
      {"ate_mean_yaw_deg", "deg", Pooling::kMean, "mean |yaw_est - yaw_gt|"},
      {"ate_max_x_m", "m", Pooling::kMax, "max |x_est - x_gt|"},
      {"ate_max_y_m", "m", Pooling::kMax, "max |y_est - y_gt|"},
      {"ate_max_yaw_deg", "deg", Pooling::kMax, "max |yaw_est - yaw_gt|"},
      {"lost_track_frames", "count", Pooling::kSum, "frames without a track bound to a scored object, after its first"},
      {"lost_track_fraction", "1", Pooling::kMean, "lost_track_frames / frames"},
      {"longest_full_occlusion_s", "s", Pooling::kMax, "longest time a scored object had no visible keypoint"},
      {"partially_occluded_fraction", "1", Pooling::kMean, "frames with some but not all keypoints visible"},
      {"success_rate", "1", Pooling::kRate, "robots within the success tolerance for the final settle_s"},
      {"steady_state_translation_m", "m", Pooling::kMean, "mean GT distance to the goal over the final settle_s"},
      {"steady_state_rotation_deg", "deg", Pooling::kMean, "mean GT |yaw error| over the final settle_s"},
      {"time_to_goal_s", "s", Pooling::kMean, "time after which a successful robot stayed within tolerance"},
      {"goal_distance_from_camera_m", "m", Pooling::kMean, "ground distance from the camera to the goal"},
      {"success_rate_near_goals", "1", Pooling::kMean, "success_rate of runs whose goal is < 4.5 m from the camera"},
      {"success_rate_far_goals", "1", Pooling::kMean, "success_rate of runs whose goal is >= 5.5 m from the camera"},
      {"steady_state_translation_near_m", "m", Pooling::kMean, "steady_state_translation_m of near-goal runs"},
      {"steady_state_translation_far_m", "m", Pooling::kMean, "steady_state_translation_m of far-goal runs"},
      {"real_time_factor", "1", Pooling::kMean, "simulated seconds per wall-clock second", true},
      {"timing_*_ms", "ms", Pooling::kMean, "mean wall time of a pipeline stage per call", true},
    };
    for (MetricSpec& spec : CameraFaultMetricSpecs()) m.Add(spec);  // scenarios with `faults:` only
    return m;
  }();
  return k;
}

namespace {

double Mean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

}  // namespace

void ScoreFurnitureRun(const FurnitureScenarioConfig& config, const std::vector<VisibilityTrace>& visibility,
                       FurnitureRun* run) {
  std::vector<double> ex, ey, eyaw;
  int lost = 0, frames = 0, partial = 0, vis_frames = 0;
  double longest_hidden = 0.0;
  std::vector<double> success, ss_t, ss_r, ttg, goal_dist;
  for (const auto& obj : run->objects) {
    bool seen_track = false;
    for (size_t i = 0; i < obj.t.size(); ++i) {
      ++frames;
      if (!obj.estimate_valid[i]) {
        if (seen_track) ++lost;
        continue;
      }
      seen_track = true;
      ex.push_back(std::abs(obj.estimate[i].x - obj.ground_truth[i].x));
      ey.push_back(std::abs(obj.estimate[i].y - obj.ground_truth[i].y));
      eyaw.push_back(std::abs(common::RadToDeg(common::AngleDiff(obj.estimate[i].yaw, obj.ground_truth[i].yaw))));
    }
    for (const auto& vt : visibility) {
      if (vt.object_name != obj.object_name) continue;
      double hidden_since = -1.0;
      for (size_t i = 0; i < vt.visible_keypoints.size() && i < obj.t.size(); ++i) {
        ++vis_frames;
        const int v = vt.visible_keypoints[i];
        if (v > 0 && v < 8) ++partial;  // every benchmark set has at least 8 keypoints
        if (v == 0) {
          if (hidden_since < 0) hidden_since = obj.t[i];
          longest_hidden = std::max(longest_hidden, obj.t[i] - hidden_since + 1.0 / config.camera.rate_hz);
        } else {
          hidden_since = -1.0;
        }
      }
    }
    if (!obj.goal) continue;
    // Closed loop, on ground truth: within tolerance for every frame of the final settle_s.
    const double t_end = obj.t.empty() ? 0.0 : obj.t.back();
    bool ok = !obj.t.empty();
    double entered = -1.0;
    std::vector<double> dt, dr;
    for (size_t i = 0; i < obj.t.size(); ++i) {
      const double d = std::hypot(obj.ground_truth[i].x - obj.goal->x, obj.ground_truth[i].y - obj.goal->y);
      const double r = std::abs(common::AngleDiff(obj.ground_truth[i].yaw, obj.goal->yaw));
      const bool within = d <= config.scoring.success_position_tolerance_m && r <= config.scoring.success_yaw_tolerance_rad;
      if (within && entered < 0) entered = obj.t[i];
      if (!within) entered = -1.0;
      if (obj.t[i] >= t_end - config.scoring.settle_s) {
        dt.push_back(d);
        dr.push_back(common::RadToDeg(r));
        ok = ok && within;
      }
    }
    success.push_back(ok ? 1.0 : 0.0);
    ss_t.push_back(Mean(dt));
    ss_r.push_back(Mean(dr));
    if (ok) ttg.push_back(entered);
  }
  auto& m = run->metrics;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m["ate_mean_x_m"] = Mean(ex);
  m["ate_mean_y_m"] = Mean(ey);
  m["ate_mean_yaw_deg"] = Mean(eyaw);
  m["ate_max_x_m"] = ex.empty() ? nan : *std::max_element(ex.begin(), ex.end());
  m["ate_max_y_m"] = ey.empty() ? nan : *std::max_element(ey.begin(), ey.end());
  m["ate_max_yaw_deg"] = eyaw.empty() ? nan : *std::max_element(eyaw.begin(), eyaw.end());
  m["lost_track_frames"] = lost;
  m["lost_track_fraction"] = frames ? static_cast<double>(lost) / frames : nan;
  m["longest_full_occlusion_s"] = longest_hidden;
  m["partially_occluded_fraction"] = vis_frames ? static_cast<double>(partial) / vis_frames : nan;
  if (!success.empty()) {
    m["success_rate"] = Mean(success);
    m["steady_state_translation_m"] = Mean(ss_t);
    m["steady_state_rotation_deg"] = Mean(ss_r);
    m["time_to_goal_s"] = Mean(ttg);
  }
  m["real_time_factor"] = run->wall_s > 0 ? run->sim_duration_s / run->wall_s : nan;
}

}  // namespace scenarios
