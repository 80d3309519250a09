kind: mobile_manipulator
name: aimm/nav_dock
description: >-
  Navigation and accurate docking of paper 002 (Sec. 2.1.1 and 4): from a start anywhere in the workshop the AIMM
  localises on its recorded laser map (AMCL on the two safety lasers with swerve wheel odometry), plans with Dijkstra
  on the inflated map, follows the path to a pre-docking pose in front of the workstation's station (on a ray 0 to 30
  deg from its normal), and docks on the station's ArUco marker with the docking law at 20 Hz. Obstacles the map does
  not hold stand on each seed's route; the torso D435 and the lasers mark them on the navigation's map and it replans
  round them. The reference succeeded 40 of 40 times from different starts and target orientations.
scene: ../../scenes/workshop.xml
task: nav_dock
seeds: 40
ci_seeds: 4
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
  start_clearance_m: 0.9
  start_min_distance_m: 5.0
  initial_error_m: 0.2
  initial_error_deg: 5
  predock_distance_m: 1.2
  # The workstation's table stands beside the station on the +y side (counter-clockwise): a pre-docking pose there
  # would put the base on the table. The targets vary over the open side.
  predock_min_angle_deg: -30
  predock_max_angle_deg: 0
  timeout_s: 120
  # Obstacles absent from the recorded map, placed on each seed's first planned route: only the torso D435 sees all
  # of them (the empty pallet lies below the lasers' plane, the trolley shows them only its legs), and only the lasers
  # see them in the last metre before the base (the D435 sees the floor from 1.2 m ahead).
  obstacles:
    models: [carton_stack, pallet_empty, tool_trolley]
    per_seed: 2
    min_from_start_m: 2.5
    min_from_goal_m: 2.5
    max_lateral_offset_m: 0.3
    min_separation_m: 3.0
  obstacle_camera:
    camera: torso_d435
    width: 320
    height: 240
    rate_hz: 5
    depth_noise: active_stereo
    max_range_m: 4.0
    min_height_m: 0.06
    min_points_per_cell: 3
    mark_padding_m: 0.15
    laser_max_range_m: 3.0          # the lasers mark too (0: the camera alone)
    laser_map_match_radius_m: 0.25
    max_replans: 12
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
criteria:
  - {metric: nav_dock_success, op: ">=", threshold: 1.0,
     reference: "paper 002 Sec. 4: navigation and accurate docking succeeded 40 of 40 times"}
  - {metric: dock_position_error_max_m, op: "<=", threshold: 0.02,
     reference: "ours: the success tolerance (the paper gives no docking accuracy)"}
  - {metric: nav_collision_frames, op: "<=", threshold: 0, reference: "ours: navigation never touches the scene"}
  - {metric: unmapped_obstacle_clearance_min_m, op: ">=", threshold: 0.10,
     reference: "ours: the base keeps 10 cm from the obstacles only the torso camera sees (paper 002 avoids obstacles absent from the map)"}
