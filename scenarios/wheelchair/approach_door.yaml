# Ref 001's scenario (i) of Sec. 6: "the system detects a door and automatically controls the wheelchair to navigate
# to it, and then detects the handle". Closed loop on the deployable chain only: the door-approach controller
# (control/door_approach_controller.h) drives on the T265 odometry to the semantic-map entry of the door the chair
# points at, stops 1 m in front of it facing it, and then reports the handle's 3D position from the map. Ten seeds of
# start poses 3.5 m in front of door_2 (jittered in position and heading). Success = arrived at the right door within
# the controller's tolerances, measured with the true poses.
kind: wheelchair
name: wheelchair/approach_door
description: >-
  Closed loop: the chair drives from 3.5 m to 1 m in front of a door found in its semantic map, facing it, and reports
  the handle; 10 seeds.
scene: ../../scenes/wheelchair_lab.xml
seeds: 10
ci_seeds: 3
duration_s: 50
camera: {width: 640, height: 480, rate_hz: 10, depth_noise: active_stereo, sigma_disparity_offset_px: 0.31}
# A door less than half inside the image is not detected: the detector of ref 001 was trained on whole doors.
detector: {min_in_image_fraction: 0.5}
# The map takes placements from at most 6 m: the D435's depth error grows with z^2 (about 1 m at 10 m). Its radii
# follow the depth error: at 3.75 m one frame's distance is off by 14 cm (1 sigma, the datasheet's disparity offset),
# so a handle's placements spread over about 0.3 m along the view. An entry needs 10 placements (1 s of a confirmed
# track at 10 Hz) to be reported.
map: {cluster_radius_door_m: 0.6, cluster_radius_handle_m: 0.3, min_observations: 10, max_depth_m: 6}
start: {position_m: [-1.483, -0.129], yaw_deg: 15, jitter_m: 0.3, jitter_yaw_deg: 6}
approach:
  target: door_2
  stop_distance_m: 1.0
  position_tolerance_m: 0.10
  heading_tolerance_deg: 5.7
  cruise_speed_mps: 0.4
  timeout_s: 40
  handle_search_s: 2
scoring: {map_gate_door_m: 1.0, map_gate_handle_m: 0.3}
criteria:
  - {metric: approach_success_rate, op: ">=", threshold: 0.9, reference: "at most one start in ten may fail (Sec. 6 scenario i)"}
  - {metric: approach_position_error_max_m, op: "<=", threshold: 0.10, reference: "the controller's position tolerance"}
  - {metric: approach_heading_error_max_deg, op: "<=", threshold: 5.7, reference: "the controller's heading tolerance (0.1 rad)"}
  - {metric: handle_found_rate, op: ">=", threshold: 0.9, reference: "the handle is re-detected after arrival (Sec. 6)"}
  - {metric: handle_error_max_m, op: "<=", threshold: 0.10, reference: "within reach of a gripper's pre-grasp search"}
