kind: mobile_manipulator
name: aimm/dock_envelope
description: >-
  The accurate-docking envelope of paper 002 (Sec. 4): the AIMM starts facing the docking station at attack angles of
  -50 to +50 deg from the station's normal and at 0.4 to 2 m of its docking camera from the ArUco marker, and docks
  with the marker docking law at 20 Hz on the rendered docking camera frames. The reference docks from almost any
  distance and fails only beyond 45 deg closer than 60 cm, where the marker leaves the camera's view.
scene: ../../scenes/workshop.xml
task: dock_envelope
# At the charging station in the west bay: its approach is clear of the workstation's table for every start.
docking:
  marker_site: charging_marker
  docked_pose_site: charging_pose
  marker_id: 8
  dictionary: DICT_4X4_50
  marker_side_m: 0.15
  camera: docking_cam
  width: 640
  height: 480
  rate_hz: 20
  controller:
    max_linear_mps: 0.25
    max_angular_deg_s: 20
    position_tolerance_m: 0.005
    yaw_tolerance_deg: 0.3
    lost_frames: 10
    timeout_s: 40
  success_position_m: 0.02
  success_yaw_deg: 1.0
envelope:
  attack_angles_deg: [-50, -40, -30, -20, -10, 0, 10, 20, 30, 40, 50]
  distances_m: [0.4, 0.6, 0.8, 1.2, 1.6, 2.0]
  ci_attack_angles_deg: [-50, -30, -10, 10, 30, 50]
  ci_distances_m: [0.4, 1.2, 2.0]
  reference_failure_angle_deg: 45
  reference_failure_distance_m: 0.6
# The stated mounting of the docking camera is 2 cm and 1 deg off: the reference is recorded through it, so it cancels
# (paper: "it is not necessary to perform an accurate calibration of the camera's position").
calibration:
  translation_error_mm: 20
  rotation_error_deg: 1.0
criteria:
  - {metric: dock_success_rate_outside_reference_region, op: ">=", threshold: 1.0,
     reference: "paper 002 Sec. 4: docks from almost any distance, failing only beyond 45 deg closer than 60 cm"}
  - {metric: failure_outside_reference_region, op: "<=", threshold: 0,
     reference: "paper 002 Sec. 4: no failures outside that region"}
  - {metric: dock_position_error_max_m, op: "<=", threshold: 0.02,
     reference: "ours: the success tolerance (the paper gives no docking accuracy)"}
  - {metric: dock_yaw_error_max_deg, op: "<=", threshold: 1.0,
     reference: "ours: the success tolerance (the paper gives no docking accuracy)"}
