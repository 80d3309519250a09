kind: mobile_manipulator
name: aimm/fetch_part
description: >-
  The whole operation of paper 002 (Sec. 4, Table 2): from its charging spot the AIMM navigates to the workstation
  (AMCL on the recorded laser map, Dijkstra, the path follower), docks on the station's ArUco marker, calibrates its
  wrist camera on the chessboard (Eq. 2-5), estimates the part's 6D pose from the wrist ToF camera's depth (table
  removed, FPFH + consensus, ICP), touches the part's centroid with the gripper's fingertip midpoint, retracts and
  undocks, sequenced by the behaviour below (FlexBE-like). Thirty runs over the six parts split as the reference's
  Table 2 (7/4/5/3/6/5); the reference succeeded 25 of 30 times, failing on the reflective part 4 (0 of 3).
scene: ../../scenes/workshop.xml
task: fetch_part
ci_seeds: 6
fetch:
  parts:
    - {model: part_1, runs: 7}
    - {model: part_2, runs: 4}
    - {model: part_3, runs: 5, symmetric: true}
    - {model: part_4, runs: 3}
    - {model: part_5, runs: 6, symmetric: true}
    - {model: part_6, runs: 5, symmetric: true}
  start_site: charging_pose
  placement: {center_m: [-0.25, -0.05], half_extent_m: [0.08, 0.06]}
  views:
    - {distance_m: 0.65, elevation_deg: 70, azimuth_deg: -90}
    - {distance_m: 0.65, elevation_deg: 55, azimuth_deg: -60}
  contact_tolerance_mm: 10
hand_eye:
  camera: wrist_tof
  width: 640
  height: 480
  arm: right
  # The torso turned 40 deg toward the table: straight, the table lies near the right arm's base axis, where a tool
  # pointing down cannot reach the table top (the UR's shoulder singularity); turned, every part pose is in reach.
  torso_rotate_deg: -40
  views: 15
  guess_translation_mm: 30
  guess_rotation_deg: 5
  joint_offset_sigma_deg: 0.05
  pixel_noise_sigma: 2
navigation:
  map_resolution_m: 0.05
  survey_start: [-7.0, 0.0]   # the west aisle
  survey_spacing_m: 1.0
  inscribed_radius_m: 0.6    # between the base's inscribed (0.40) and circumscribed (0.72) radius
  inflation_radius_m: 1.2
  cruise_speed_mps: 0.8
  particles: 1000
  laser_range_sigma_m: 0.01
  laser_rate_hz: 10
  control_rate_hz: 20
  initial_error_m: 0.2
  initial_error_deg: 5
  predock_distance_m: 1.2
  # The workstation's table stands beside the station on the +y side (counter-clockwise): a pre-docking pose there
  # would put the base on the table. The targets vary over the open side.
  predock_min_angle_deg: -30
  predock_max_angle_deg: 0
  timeout_s: 120
docking:
  marker_id: 7
  controller:
    max_linear_mps: 0.25
    max_angular_deg_s: 20
    position_tolerance_m: 0.005
    yaw_tolerance_deg: 0.3
    lost_frames: 10
    timeout_s: 40
  success_position_m: 0.02
  success_yaw_deg: 1.0
calibration:
  translation_error_mm: 20
  rotation_error_deg: 1.0
# The operation as a FlexBE-like behaviour (paper 002, Sec. 2.4, Fig. 7): each skill ends in an outcome, and each
# outcome names the next state or the behaviour's outcome. Recoveries: a lost marker backs off and docks again; a
# poor fit, no part found, an unreachable part or a missed touch re-estimate from the second viewpoint.
behaviour:
  initial: navigate
  outcomes: [finished, failed]
  states:
    - {name: navigate, skill: navigate, max_entries: 2,
       transitions: {succeeded: dock, blocked: navigate, localisation_lost: failed, timeout: failed}}
    - {name: dock, skill: dock, max_entries: 2,
       transitions: {succeeded: calibrate, marker_lost: redock, timeout: redock}}
    - {name: redock, skill: undock, params: {distance_m: 0.8},
       transitions: {succeeded: dock, failed: failed}}
    - {name: calibrate, skill: calibrate, transitions: {succeeded: estimate, failed: failed}}
    - {name: estimate, skill: estimate, params: {view: 0},
       transitions: {succeeded: grasp, no_part: estimate_other_view, poor_fit: estimate_other_view}}
    - {name: estimate_other_view, skill: estimate, params: {view: 1}, max_entries: 2,
       transitions: {succeeded: grasp, no_part: failed, poor_fit: failed}}
    - {name: grasp, skill: grasp, max_entries: 2,
       transitions: {succeeded: undock, unreachable: estimate_other_view, missed: estimate_other_view}}
    - {name: undock, skill: undock, transitions: {succeeded: finished, failed: failed}}
criteria:
  - {metric: fetch_success, op: ">=", threshold: 0.8333,
     reference: "paper 002 Table 2: the whole operation succeeded 25 of 30 times"}
  - {metric: fetch_success_rate_part_1, op: ">=", threshold: 0.857, reference: "paper 002 Table 2: object 1, 6 of 7"}
  - {metric: fetch_success_rate_part_2, op: ">=", threshold: 0.75, reference: "paper 002 Table 2: object 2, 3 of 4"}
  - {metric: fetch_success_rate_part_3, op: ">=", threshold: 1.0, reference: "paper 002 Table 2: object 3, 5 of 5"}
  - {metric: fetch_success_rate_part_5, op: ">=", threshold: 1.0, reference: "paper 002 Table 2: object 5, 6 of 6"}
  - {metric: fetch_success_rate_part_6, op: ">=", threshold: 1.0, reference: "paper 002 Table 2: object 6, 5 of 5"}
  - {metric: dock_success, op: ">=", threshold: 1.0,
     reference: "paper 002 Sec. 4: navigation and accurate docking succeeded 40 of 40 times"}
