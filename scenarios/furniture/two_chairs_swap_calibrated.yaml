# The calibrated twin of two_chairs_swap.yaml (issue 11 item 7): the simulated detector with the error model fitted to the
# learned detector on keypoint_dataset/furniture_heldout (its detector_calibration.yaml, pasted below), so that
# the fast simulated loop predicts the learned one (two_chairs_swap_learned.yaml). Everything else is the simulated twin's.
# Reference Sec. V-A3 / V-B4 (000_aeaa6fb15fb4acfc): two mobile chairs start at the left and right ends of the
# camera's view with goals at the opposite ends; they pass each other across the line of sight while two static
# chairs stand on it, so that at one moment four chairs stand in a line in the view (heavy mutual occlusion).
# Starts and the static arrangement vary per seed. Translate-then-rotate control at 15 Hz on the tracked estimate.
kind: furniture
name: furniture/two_chairs_swap_calibrated
description: Two Omnibot-carried chairs swap sides of the view, passing four-in-a-line, 10 seeds; simulated detector calibrated to the learned one.
scene: ../../scenes/living_room.xml
duration_s: 45
seeds: 10
ci_seeds: 4
camera:
  name: kinect
  width: 640
  height: 480
  rate_hz: 15
  depth_noise: tof
detector: {kind: simulated, pixel_noise_px: 2.950, far_range_start_m: 4.0, far_pixel_noise_per_m: 0.000, keypoint_miss_rate: 0.1382, keypoint_miss_rate_per_m: 0.0180, instance_miss_rate: 0.2166, class_confusion_rate: 0.0334, false_instances_per_frame: 0.3700}
control:
  rate_hz: 15
  controller: translate_then_rotate
  params: {linear_speed_mps: 0.15, angular_speed_radps: 0.3, position_tolerance_m: 0.03, yaw_tolerance_rad: 0.05}
static_objects:
  # two static chairs on the camera's central line of sight, behind and in front of the crossing
  - {name: static_chair_near, model: chair, pose: {x: [-0.74, -0.64], y: [-0.62, -0.52], yaw_deg: [-60, -30]}}
  - {name: static_chair_far, model: chair, pose: {x: [1.26, 1.36], y: [1.04, 1.14], yaw_deg: [200, 230]}}
  - {name: sofa, model: sofa, pose: {x: [-1.9, -1.7], y: 1.95, yaw_deg: -90}}
  - {name: dining_table, model: table, pose: {x: [2.1, 2.3], y: [-1.7, -1.5], yaw_deg: [85, 95]}}
  - {name: bookshelf, model: bookshelf, pose: {x: 2.78, y: [0.2, 0.4], yaw_deg: 180}}
  - {name: plant, model: plant, pose: {x: [-2.6, -2.4], y: [-0.3, 0.0]}}
robots:
  - name: omnibot_left
    model: omnibot
    carries: {name: mobile_chair_left, model: chair}
    start: {x: [-1.01, -0.91], y: [1.11, 1.21], yaw_deg: [-5, 5]}
    goal: {x: 0.96, y: -1.16, yaw_deg: 90}
  - name: omnibot_right
    model: omnibot
    carries: {name: mobile_chair_right, model: chair}
    start: {x: [1.53, 1.63], y: [-0.69, -0.59], yaw_deg: [175, 185]}
    goal: {x: -0.34, y: 1.68, yaw_deg: -90}
scoring:
  # The reference counts a run as successful when the chairs reach their goals, without a number. We require
  # the ground-truth pose to stay within 3x the reference's steady-state errors (0.033 m, 3.12 deg) for the
  # last 3 s of the run.
  success_position_tolerance_m: 0.10
  success_yaw_tolerance_deg: 9.4
  settle_s: 3.0
criteria:
  - {metric: success_rate, op: ">=", threshold: 0.9, reference: "Sec. V-B4: 90% of 10 runs reached the goals"}
  - {metric: steady_state_translation_m, op: "<=", threshold: 0.033, reference: "Sec. V-B4: steady-state translation error 0.033 m"}
  - {metric: steady_state_rotation_deg, op: "<=", threshold: 3.12, reference: "Sec. V-B4: steady-state rotation error 3.12 deg"}
