// Report page of a smart-wheelchair scenario (ref 001, Lecrosnier et al. 2021: door and handle detection,
// median depth over the box, SORT tracking, a semantic map of doors and handles, odometry): criteria, the
// paper's figures beside ours, detection, depth error versus distance (ref 001 Fig. 11), CLEAR MOT tracking
// and per seed a top-down map of the scene, the paths and the semantic map. A self-contained HTML page in the
// style of report.html and label_accuracy.html: inline SVG and CSS, no scripts, no external references.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace scenarios {

// Writes the page for `report` (the wheelchair runner's wheelchair.json):
//   {"scenario", "scenario_file", "description", "passed", "wall_s", "mode": "scripted" | "approach",
//    "criteria": [{"name", "metric", "op", "threshold", "value", "passed", "reference"}],
//    "metrics": {name: number},                       // pooled over the seeds
//    "reference_table": [{"quantity", "reference", "measured", "unit"}],
//    "detection": {class: {"detections", "truths", "tp", "fp", "fn", "precision", "recall", "iou_mean",
//                          "iou_median", "iou_std", "share_best_iou_above_half", "matched_ious": [iou]}},
//    "depth": {"methods": {method: {class: {"n", "median_cm", "mean_cm", "std_cm", "median_pct", "mean_pct",
//                                           "std_pct", "mean_true_m", "signed_mean_cm"}}},
//              "bands": [{"band", "class", "method", ...the same statistics}],
//              "samples": [{"class", "true_m", "median_m", "centre_m", "seed"}],
//              "sliding": {method: [[true_m, pct]]}},
//    "mot": {class: {"frames", "truths", "matches", "false_positives", "misses", "id_switches",
//                    "fragmentations", "mota", "motp_iou", "truth_objects", "track_ids", "mostly_tracked",
//                    "mostly_lost"}},
//    "seeds": [{"seed", "completed", "failure_reason", "wall_s", "sim_duration_s", "metrics": {name: number},
//               "scene": [{"name", "class", "cx", "cy", "sx", "sy", "yaw_deg"}],
//               "truth_path" | "odom_path" | "wheel_odom_path": [[t, x, y, yaw_rad]],
//               "map_truth": [{"name", "class", "x", "y", "z", "expected"}],
//               "map_entries": [{"id", "class", "x", "y", "z", "observations", "matched", "error_m"}],
//               "approach": {"target", "success", "stop_pose": [x, y, yaw_rad], "final_pose": [x, y, yaw_rad],
//                            "position_error_m", "heading_error_deg", "time_to_arrive_s", "handle_found",
//                            "handle_error_m", "state"}}]}
// World frame in metres, x right and y up; scene rectangles are oriented boxes seen from above (sx, sy full
// sizes along the box's own axes, rotated by yaw_deg about the centre). A map entry whose "matched" is null is
// a phantom. Required: "scenario" (string), "seeds" (array) and every seed's "seed" (integer); everything
// else may be missing (its section is left out), and any number may be null (shown as "n/a"). The depth
// scatter draws at most 3000 points (every k-th sample); top-down maps are drawn for the first 12 seeds.
// Throws std::invalid_argument naming the field when a required field is missing or has the wrong type, and
// std::runtime_error naming the path when the file cannot be written. Writes `path + ".tmp"` and renames it
// into place, so a failure never leaves a half-written page under `path`.
void WriteWheelchairReportHtml(const std::string& path, const nlohmann::json& report);

}  // namespace scenarios
