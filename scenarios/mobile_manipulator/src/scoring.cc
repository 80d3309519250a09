#include "scenarios/mobile_manipulator/scoring.h"

#include <algorithm>
#include <cmath>

#include "scenarios/mobile_manipulator/runner.h"

namespace scenarios {

const MetricCatalogue& MobileManipulatorMetrics() {
  static const MetricCatalogue k = [] {
    MetricCatalogue c;
    const Pooling P = Pooling::kPooled;
    c.Add({"dock_success", "1", Pooling::kRate,
           "docked: the law reported docked and the base stands within the success tolerance of the true docked pose"});
    c.Add({"docked_reported", "1", Pooling::kRate, "the docking law reported docked"});
    c.Add({"marker_lost", "1", Pooling::kRate, "the marker left the docking camera's view for lost_frames frames"});
    c.Add({"dock_timeout", "1", Pooling::kRate, "the law ran out of time"});
    c.Add({"dock_position_error_m", "m", Pooling::kMean, "distance of the base from the true docked pose at the end"});
    c.Add({"dock_longitudinal_error_m", "m", Pooling::kMean, "signed error along the docked pose's x (into the station)"});
    c.Add({"dock_lateral_error_m", "m", Pooling::kMean, "signed error across the docked pose's x"});
    c.Add({"dock_yaw_error_deg", "deg", Pooling::kMean, "|heading error| against the true docked pose at the end"});
    c.Add({"dock_time_s", "s", Pooling::kMean, "time from the start to the law's end state"});
    c.Add({"dock_path_length_m", "m", Pooling::kMean, "path length of the base during docking"});
    c.Add({"attack_angle_deg", "deg", Pooling::kMean, "the seed's attack angle from the station's normal"});
    c.Add({"start_distance_m", "m", Pooling::kMean, "the seed's distance of the docking camera from the marker"});
    c.Add({"in_reference_failure_region", "1", Pooling::kMean,
           "the seed's cell lies where the reference fails (beyond the angle, closer than the distance)"});
    c.Add({"failure_outside_reference_region", "count", Pooling::kSum,
           "runs that did not dock although their cell lies outside the reference's failure region"});
    c.Add({"marker_position_error_mean_mm", "mm", Pooling::kMean,
           "mean error of the estimated marker position in the camera frame over the frames it was found"});
    c.Add({"collision_frames", "count", Pooling::kSum,
           "docking frames in which the robot touched anything but the floor (read from the simulator's contacts)"});
    c.Add({"marker_seen_share", "1", Pooling::kMean, "share of docking frames in which the marker was found"});
    c.Add({"reference_pose_offset_m", "m", Pooling::kMax,
           "how far from the docked pose site the robot settled when the reference was recorded"});
    c.Add({"nav_success", "1", Pooling::kRate, "navigation reached the pre-docking pose (the path follower arrived)"});
    c.Add({"nav_dock_success", "1", Pooling::kRate, "navigation arrived and docking succeeded: the whole operation"});
    c.Add({"nav_time_s", "s", Pooling::kMean, "time from the start to arrival at the pre-docking pose"});
    c.Add({"nav_path_length_m", "m", Pooling::kMean, "length of the path the base drove while navigating"});
    c.Add({"nav_planned_length_m", "m", Pooling::kMean, "length of the global planner's path"});
    c.Add({"closest_obstacle_distance_m", "m", Pooling::kMean,
           "closest approach of the base's centre to a mapped obstacle cell while navigating"});
    c.Add({"nav_collision_frames", "count", Pooling::kSum, "navigation ticks in which the robot touched the scene"});
    c.Add({"nav_obstacles_placed", "count", Pooling::kSum,
           "unmapped obstacles placed on the run's planned route (navigation.obstacles)"});
    c.Add({"nav_replans", "count", Pooling::kMean,
           "global replans after the path follower reported the route blocked by what the torso camera saw"});
    c.Add({"unmapped_obstacle_clearance_m", "m", Pooling::kMean,
           "closest approach of the robot's footprint to an unmapped obstacle's footprint while navigating (runs with "
           "obstacles)"});
    c.Add({"obstacle_frames", "count", Pooling::kMean, "torso camera frames the navigation took"});
    c.Add({"localisation_error_mean_m", "m", Pooling::kMean, "mean distance of AMCL's estimate from the true base"});
    c.Add({"localisation_error_max_m", "m", Pooling::kMax, "largest distance of AMCL's estimate from the true base"});
    c.Add({"arrival_position_error_m", "m", Pooling::kMean, "true base to the pre-docking goal at arrival"});
    c.Add({"arrival_yaw_error_deg", "deg", Pooling::kMean, "true heading against the pre-docking goal's at arrival"});
    // Hand-eye calibration (paper 002, Eq. 2-5); scenarios/mobile_manipulator/hand_eye_task.h.
    c.Add({"hand_eye_success", "1", Pooling::kRate, "the calibration ran to a solution"});
    c.Add({"hand_eye_translation_error_mm", "mm", Pooling::kMean, "estimated flange-camera transform vs the true one"});
    c.Add({"hand_eye_rotation_error_mrad", "mrad", Pooling::kMean, "its rotation error"});
    c.Add({"pattern_translation_error_mm", "mm", Pooling::kMean, "estimated pattern pose in the arm base vs the true one"});
    c.Add({"pattern_rotation_error_mrad", "mrad", Pooling::kMean, "its rotation error"});
    c.Add({"consistency_translation_mm", "mm", Pooling::kMean,
           "the paper's figure: mean error of the pattern's pose over the images (paper: 1.67 mm)"});
    c.Add({"consistency_rotation_mrad", "mrad", Pooling::kMean, "its rotation part (paper: 3.87 mrad)"});
    c.Add({"reprojection_rms_px", "px", Pooling::kMean, "RMS reprojection error of the chessboard corners at the solution"});
    c.Add({"views_planned", "count", Pooling::kMean, "viewpoints generated around the rough pattern pose"});
    c.Add({"views_unreachable", "count", Pooling::kSum, "viewpoints without an inverse-kinematics solution"});
    c.Add({"views_not_settled", "count", Pooling::kSum, "moves after which the arm did not settle"});
    c.Add({"views_not_detected", "count", Pooling::kSum, "images in which the chessboard was not found"});
    c.Add({"views_detected", "count", Pooling::kMean, "images in which the chessboard was found"});
    c.Add({"views_used", "count", Pooling::kMean, "images the solver used"});
    c.Add({"guess_hand_eye_translation_error_mm", "mm", Pooling::kMean, "the rough initial guess's error (mount)"});
    c.Add({"guess_hand_eye_rotation_error_mrad", "mrad", Pooling::kMean, "and its rotation error"});
    c.Add({"guess_pattern_translation_error_mm", "mm", Pooling::kMean, "the rough initial guess's error (pattern)"});
    c.Add({"guess_pattern_rotation_error_mrad", "mrad", Pooling::kMean, "and its rotation error"});
    c.Add({"acquisition_s", "s", Pooling::kMean, "simulated time to visit the viewpoints and take the images"});
    c.Add({"arm_base_drift_mm", "mm", Pooling::kMax, "how far the arm's base moved during the task (the base settling)"});
    // The whole operation (paper 002, Sec. 4, Tables 1 and 2); scenarios/mobile_manipulator/fetch_part.cc.
    c.Add({"fetch_success", "1", Pooling::kRate,
           "the operation succeeded: the behaviour finished, navigation arrived, docking within tolerance of the true "
           "docked pose, and the fingertip midpoint within the contact tolerance of the true centroid with a finger "
           "touching the part (paper 002 Table 2)"});
    c.Add({"behaviour_finished", "1", Pooling::kRate, "the behaviour reached its `finished` outcome"});
    c.Add({"part_number", "1", Pooling::kMean, "the part this run fetched (1-based index into fetch.parts)"});
    c.Add({"estimate_attempts", "count", Pooling::kMean, "estimate skill runs in the operation"});
    c.Add({"grasp_attempts", "count", Pooling::kMean, "grasp skill runs in the operation"});
    c.Add({"behaviour_steps", "count", Pooling::kMean, "skill states the behaviour went through"});
    c.Add({"operation_time_s", "s", Pooling::kMean, "simulated time from the first skill's start to the last one's end"});
    c.Add({"undock_distance_m", "m", Pooling::kMean, "how far the undock skill backed off (odometry)"});
    c.Add({"pose_add_s_mm", "mm", Pooling::kMean,
           "ADD (asymmetric parts) or ADD-S (symmetric) of the last pose estimate against the true pose"});
    c.Add({"pose_add_s_accepted", "1", Pooling::kRate, "the last estimate's ADD(S) is below 0.1 of the part's diameter"});
    c.Add({"pose_centroid_error_mm", "mm", Pooling::kMean, "estimated centroid (the model's, placed) vs the true one"});
    c.Add({"pose_rotation_error_deg", "deg", Pooling::kMean,
           "rotation error of the last estimate (meaningless about the axis of a symmetric part)"});
    c.Add({"specular_dropped_share", "1", Pooling::kMean,
           "share of the reflective pixels in the wrist image that the specular model dropped"});
    c.Add({"specular_mean_bias_mm", "mm", Pooling::kMean, "mean depth bias of the reflective pixels it kept (multipath)"});
    c.Add({"tcp_centroid_error_mm", "mm", Pooling::kMean,
           "true fingertip midpoint (site right_tcp) to the part's true centre of mass, arrived at contact, fingers open"});
    c.Add({"tcp_centroid_error_closed_mm", "mm", Pooling::kMean,
           "the same with the fingers closed on the part (a finger closing first pushes the arm's servos aside)"});
    c.Add({"finger_part_contacts", "count", Pooling::kMean, "finger-part contacts in the simulator with the fingers closed"});
    c.Add({"grasp_centroid_contact", "1", Pooling::kRate,
           "grasp-centroid contact: a finger touches the part and the fingertip midpoint is within the tolerance"});
    c.Add({"grasp_motion_s", "s", Pooling::kMean, "simulated time of the arm's grasp moves"});
    for (int k = 1; k <= 6; ++k) {
      const std::string part = "part_" + std::to_string(k);
      c.Add({"fetch_success_rate_" + part, "1", P, "operations that succeeded with " + part + " (paper 002 Table 2)"});
      c.Add({"add_s_accuracy_" + part, "1", P,
             "estimates of " + part + " with ADD(S) under 0.1 d (paper 002 Table 1 reports ADD(S) per object)"});
    }
    c.Add({"hand_eye_translation_error_max_mm", "mm", P, "largest flange-camera translation error over the seeds"});
    c.Add({"hand_eye_rotation_error_max_mrad", "mrad", P, "largest flange-camera rotation error over the seeds"});
    c.Add({"closest_obstacle_distance_min_m", "m", P, "closest approach to a mapped obstacle over every run"});
    c.Add({"unmapped_obstacle_clearance_min_m", "m", P,
           "closest approach of the robot's footprint to an unmapped obstacle over every run with obstacles"});
    c.Add({"dock_success_rate_outside_reference_region", "1", P,
           "docked runs / runs whose cell lies outside the reference's failure region"});
    c.Add({"dock_success_rate_in_reference_region", "1", P, "docked runs / runs inside the reference's failure region"});
    c.Add({"dock_position_error_max_m", "m", P, "largest final position error of the docked runs"});
    c.Add({"dock_yaw_error_max_deg", "deg", P, "largest final heading error of the docked runs"});
    c.Add({"dock_position_error_docked_mean_m", "m", P, "mean final position error of the docked runs"});
    return c;
  }();
  return k;
}

std::map<std::string, double> PoolMobileManipulatorMetrics(const std::vector<const MobileManipulatorSeedResult*>& seeds,
                                                           bool envelope) {
  int outside = 0, outside_ok = 0, inside = 0, inside_ok = 0, ok = 0;
  double pos_max = NAN, yaw_max = NAN, pos_sum = 0.0;
  for (const auto* s : seeds) {
    const auto& m = s->record.metrics;
    const bool success = m.count("dock_success") && m.at("dock_success") > 0.5;
    if (s->cell.in_reference_failure_region) {
      ++inside;
      inside_ok += success;
    } else {
      ++outside;
      outside_ok += success;
    }
    if (!success || !m.count("dock_position_error_m")) continue;
    ++ok;
    pos_sum += m.at("dock_position_error_m");
    pos_max = std::isnan(pos_max) ? m.at("dock_position_error_m") : std::max(pos_max, m.at("dock_position_error_m"));
    yaw_max = std::isnan(yaw_max) ? m.at("dock_yaw_error_deg") : std::max(yaw_max, m.at("dock_yaw_error_deg"));
  }
  std::map<std::string, double> pooled = {{"dock_position_error_max_m", pos_max},
                                          {"dock_yaw_error_max_deg", yaw_max},
                                          {"dock_position_error_docked_mean_m", ok ? pos_sum / ok : NAN}};
  for (const char* k : {"hand_eye_translation_error", "hand_eye_rotation_error"}) {
    const std::string unit = std::string(k) == "hand_eye_translation_error" ? "_mm" : "_mrad";
    double worst = NAN;
    for (const auto* s : seeds) {
      const auto it = s->record.metrics.find(k + unit);
      if (it != s->record.metrics.end() && std::isfinite(it->second)) worst = std::isnan(worst) ? it->second : std::max(worst, it->second);
    }
    if (!std::isnan(worst)) pooled[std::string(k) + "_max" + unit] = worst;
  }
  // Task fetch_part: per part (Table 2's rows and Table 1's ADD(S)).
  std::map<std::string, std::pair<int, int>> fetched, accepted;
  for (const auto* s : seeds) {
    if (s->part.empty()) continue;
    const auto& m = s->record.metrics;
    auto& f = fetched[s->part];
    ++f.first;
    f.second += m.count("fetch_success") && m.at("fetch_success") > 0.5;
    if (m.count("pose_add_s_accepted")) {
      auto& a = accepted[s->part];
      ++a.first;
      a.second += m.at("pose_add_s_accepted") > 0.5;
    }
  }
  for (const auto& [part, n] : fetched) {
    if (MobileManipulatorMetrics().Find("fetch_success_rate_" + part)) {
      pooled["fetch_success_rate_" + part] = static_cast<double>(n.second) / n.first;
    }
  }
  for (const auto& [part, n] : accepted) {
    if (MobileManipulatorMetrics().Find("add_s_accuracy_" + part)) {
      pooled["add_s_accuracy_" + part] = static_cast<double>(n.second) / n.first;
    }
  }
  if (envelope) {
    pooled["dock_success_rate_outside_reference_region"] = outside ? static_cast<double>(outside_ok) / outside : NAN;
    pooled["dock_success_rate_in_reference_region"] = inside ? static_cast<double>(inside_ok) / inside : NAN;
  } else {
    double closest = NAN;
    for (const auto* s : seeds) {
      const auto it = s->record.metrics.find("closest_obstacle_distance_m");
      if (it != s->record.metrics.end() && std::isfinite(it->second)) {
        closest = std::isnan(closest) ? it->second : std::min(closest, it->second);
      }
    }
    pooled["closest_obstacle_distance_min_m"] = closest;
    double clearance = NAN;
    for (const auto* s : seeds) {
      const auto it = s->record.metrics.find("unmapped_obstacle_clearance_m");
      if (it != s->record.metrics.end() && std::isfinite(it->second)) {
        clearance = std::isnan(clearance) ? it->second : std::min(clearance, it->second);
      }
    }
    if (!std::isnan(clearance)) pooled["unmapped_obstacle_clearance_min_m"] = clearance;
  }
  return pooled;
}

}  // namespace scenarios
