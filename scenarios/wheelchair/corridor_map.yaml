# Ref 001's target environment (Sec. 5: a home "with rooms, corridors, doors, handles"): the chair drives the length of
# a 1.4 m wide corridor with five doors in its walls (three handle shapes, low-contrast doors, one door open into its
# room) while SORT tracks doors and handles and the semantic map is built from T265 odometry. Scores the map (position
# error per door and handle, missed and phantom entries), tracking (MOTA, identity switches, fragmentations) and the
# odometry drift. The corridor is too narrow to turn on the spot, so the path is one straight drive.
kind: wheelchair
name: wheelchair/corridor_map
description: >-
  Scripted drive down a home corridor with five doors; semantic map, SORT tracking and odometry drift scored.
scene: ../../scenes/home_corridor.xml
seeds: 3
ci_seeds: 1
duration_s: 40
camera: {width: 640, height: 480, rate_hz: 10, depth_noise: active_stereo, sigma_disparity_offset_px: 0.31}
# A door less than half inside the image is not detected: the detector of ref 001 was trained on whole doors.
detector: {min_in_image_fraction: 0.5}
# The map takes placements from at most 6 m: the D435's depth error grows with z^2 (about 1 m at 10 m). Its radii
# follow the depth error: at 3.75 m one frame's distance is off by 14 cm (1 sigma, the datasheet's disparity offset),
# so a handle's placements spread over about 0.3 m along the view. An entry needs 10 placements (1 s of a confirmed
# track at 10 Hz) to be reported.
map: {cluster_radius_door_m: 0.6, cluster_radius_handle_m: 0.3, min_observations: 10, max_depth_m: 6}
start: {site: wheelchair_start, yaw_deg: 0, jitter_m: 0.05, jitter_yaw_deg: 1}
drive:
  speed_mps: 0.5
  path:
    - {wait_s: 1}
    - {goto: [4.3, 0.0]}
    - {wait_s: 1}
scoring: {depth_bands_m: [0, 2, 3, 4, 5, inf], map_gate_door_m: 1.0, map_gate_handle_m: 0.3}
criteria:
  - {metric: map_missed, op: "<=", threshold: 0, reference: "a door or handle detected >= min_observations times is in the map"}
  - {metric: door_map_phantoms, op: "<=", threshold: 0, reference: "no door entry without a door: the chair would drive to a wall"}
  - {metric: door_map_horizontal_error_max_m, op: "<=", threshold: 0.25, reference: "a quarter of the 0.9 m leaf, on the floor plane: the approach can aim at it"}
  - {metric: handle_map_error_max_m, op: "<=", threshold: 0.15, reference: "within reach of a gripper's pre-grasp search"}
  - {metric: door_mota, op: ">=", threshold: 0.5, reference: "SORT on a 0.80-recall detector: MOTA is bounded by the recall"}
  - {metric: t265_drift_pct_max, op: "<=", threshold: 2.0, reference: "Intel T265: about 1 % of the distance"}
