# The reference experiment of ref 001 (Lecrosnier et al. 2021, Sec. 4.3 and 5, Fig. 6): four freestanding doors of
# different colours and handle shapes on an arc in the lab; the wheelchair drives through the scene and turns to face
# each door in turn while the perception layer detects doors and handles (simulated YOLOv3, calibrated on Table 1),
# measures their distance by the median depth in the box (D435), tracks them with SORT and maps them with the T265
# odometry. Scored against ground truth: Table 1 (detection), Table 2 (depth error), plus tracking, map and drift.
#
# Depth: D435-like active stereo. The frame-wide disparity offset is Intel's datasheet figure (absolute accuracy
# +-2 % at 2 m = 0.31 px at f = 615 px, b = 50 mm; sim/depth_sensor_model.h), not fitted to the paper's Table 2.
# The path starts 5 m from the doors and ends at the arc's centre (3 m), so the distances cover the paper's range
# (mean 3.75 m over its 960 detections).
kind: wheelchair
name: wheelchair/door_arc
description: >-
  Ref 001's experiment: four doors on an arc, the chair drives in and turns to face each in turn; detection, median
  depth, SORT and the semantic map scored against ground truth.
scene: ../../scenes/wheelchair_lab.xml
seeds: 3
ci_seeds: 1
duration_s: 90
robot: {model: wheelchair, camera: d435_color, camera_site: d435, base_site: base}
camera: {width: 640, height: 480, rate_hz: 10, depth_noise: active_stereo, min_range_m: 0.3, max_range_m: 10,
         sigma_disparity_px: 0.08, sigma_disparity_offset_px: 0.31}
objects: {door_: door, handle_: handle}
# A door less than half inside the image is not detected: the detector of ref 001 was trained on whole doors.
detector: {min_in_image_fraction: 0.5}
tracker: {iou_threshold: 0.3, max_age: 1, min_hits: 3}
# The map takes placements from at most 6 m: the D435's depth error grows with z^2 (about 1 m at 10 m). Its radii
# follow the depth error: at 3.75 m one frame's distance is off by 14 cm (1 sigma, the datasheet's disparity offset),
# so a handle's placements spread over about 0.3 m along the view. An entry needs 10 placements (1 s of a confirmed
# track at 10 Hz) to be reported.
map: {cluster_radius_door_m: 0.6, cluster_radius_handle_m: 0.3, min_observations: 10, max_depth_m: 6}
start: {position_m: [-4.2, 0.0], yaw_deg: 0, jitter_m: 0.1, jitter_yaw_deg: 3}
drive:
  speed_mps: 0.5
  turn_rate_deg_s: 35
  path:
    - {wait_s: 1}
    - {turn_to_deg: 25}
    - {wait_s: 1}
    - {turn_to_deg: -25}
    - {wait_s: 1}
    - {turn_to_deg: 0}
    - {goto: [-2.5, 0.0]}
    - {turn_to_deg: 35}
    - {wait_s: 1}
    - {turn_to_deg: 12}
    - {wait_s: 1}
    - {turn_to_deg: -12}
    - {wait_s: 1}
    - {turn_to_deg: -35}
    - {wait_s: 1}
    - {turn_to_deg: 0}
    - {goto: [-1.0, 0.0]}
    - {turn_to_deg: 45}
    - {wait_s: 1.5}
    - {turn_to_deg: 15}
    - {wait_s: 1.5}
    - {turn_to_deg: -15}
    - {wait_s: 1.5}
    - {turn_to_deg: -45}
    - {wait_s: 1.5}
    - {turn_to_deg: 0}
scoring: {depth_bands_m: [0, 2, 3, 4, 5, inf], map_gate_door_m: 1.0, map_gate_handle_m: 0.3}
criteria:
  # Detection (the simulated detector is calibrated on Table 1; these check that the closed chain, with its own
  # visibility, distances and occlusions, lands within 0.05 of the reference).
  - {metric: door_precision, op: ">=", threshold: 0.85, reference: "ref 001 Table 1: door precision 0.90"}
  - {metric: door_recall, op: ">=", threshold: 0.75, reference: "ref 001 Table 1: door recall 0.80"}
  - {metric: door_iou_mean, op: ">=", threshold: 0.84, reference: "ref 001 Table 1: door IoU mean 0.89"}
  - {metric: door_share_iou_above_half, op: ">=", threshold: 0.84, reference: "ref 001 Sec. 5.1: 89 % of door IoUs above 0.5"}
  - {metric: handle_precision, op: ">=", threshold: 0.80, reference: "ref 001 Table 1: handle precision 0.85"}
  - {metric: handle_recall, op: ">=", threshold: 0.24, reference: "ref 001 Table 1: handle recall 0.29"}
  # Depth (the deployable median-depth code on D435-like depth): at least as good as the reference.
  - {metric: depth_median_cm, op: "<=", threshold: 15.6, reference: "ref 001 Table 2: median 15.6 cm"}
  - {metric: depth_mean_cm, op: "<=", threshold: 18.1, reference: "ref 001 Table 2: mean 18.1 cm"}
  - {metric: depth_median_pct, op: "<=", threshold: 3.2, reference: "ref 001 Table 2: median 3.2 %"}
  - {metric: depth_mean_pct, op: "<=", threshold: 3.8, reference: "ref 001 Table 2: mean 3.8 %"}
  # Map and odometry (no figures in the reference): every door seen often enough is mapped once, within a quarter
  # of a door width; the T265 stays within 2 % of the distance (Intel: about 1 %).
  - {metric: map_missed, op: "<=", threshold: 0, reference: "a door or handle detected >= min_observations times is in the map"}
  - {metric: door_map_horizontal_error_max_m, op: "<=", threshold: 0.25, reference: "a quarter of the 0.9 m leaf, on the floor plane: the approach can aim at it"}
  - {metric: t265_drift_pct_max, op: "<=", threshold: 2.0, reference: "Intel T265: about 1 % of the distance"}
