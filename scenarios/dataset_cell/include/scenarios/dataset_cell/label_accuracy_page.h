// Label accuracy page of a dataset scenario: how close the automatic labels (mask, 2D box, 6DoF pose, 3D box,
// object point cloud; Wang et al. 2025, shared/references/003) come to the simulator's exact ground truth, per
// case, per class and per image. A self-contained HTML page in the style of report.html (scenarios/furniture/report_page.h):
// inline SVG plots, no scripts, no external references.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace scenarios {

// Writes the page for `label_accuracy` (the dataset runner's label_accuracy.json):
//   {"scenario", "scenario_file", "description", "passed", "wall_s",
//    "cases": [{"name", "description", "passed", "settings": {... "faults": {...}},
//               "overall": {metric: number}, "per_class": {class: {metric: number}},
//               "criteria": [{"name", "metric", "op", "threshold", "value", "passed", "reference"}],
//               "images": [{"part", "view", "polar_deg", "azimuth_deg", "mask_iou", "bbox_iou",
//                           "trans_err_nominal_mm", "trans_err_refined_mm", "rot_err_deg", "visible_px"}],
//               "thumbnails": [{"part", "view", "caption", "png_base64"}]}]}
// Required: "scenario" (string), "cases" (array) and every case's "name" (string); everything else may be
// missing, and any number may be null (shown as "n/a"). Per-image scatter plots show at most 2000 images per
// plot, every k-th one, so that many-image cases keep the page light.
// Throws std::invalid_argument naming the field when a required field is missing or has the wrong type, and
// std::runtime_error naming the path when the file cannot be written. Writes `path + ".tmp"` and renames it
// into place, so a failure never leaves a half-written page under `path`.
void WriteLabelAccuracyHtml(const std::string& path, const nlohmann::json& label_accuracy);

}  // namespace scenarios
