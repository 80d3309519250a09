# Reference Sec. V-B4 (000_aeaa6fb15fb4acfc): of 10 closed-loop runs, "one trial failed because of far distance
# from the camera, making the detection of 2D skeletons unstable". This scenario shows that degradation: one
# Omnibot-carried chair is driven, translate-then-rotate at 15 Hz on the visual estimate, to a goal drawn per
# seed anywhere between about 3 m and 7 m from the camera (the far end of the room). Success and steady-state
# error are reported overall and for near (< 4.5 m) and far (>= 5.5 m) goals.
kind: furniture
name: furniture/goal_distance_sweep
description: One chair to goals 3-7 m from the camera; success and steady-state error versus distance.
scene: ../../scenes/living_room.xml
duration_s: 50
seeds: 10
ci_seeds: 4
camera: {name: kinect, width: 640, height: 480, rate_hz: 15, depth_noise: tof}
control:
  rate_hz: 15
  controller: translate_then_rotate
  params: {linear_speed_mps: 0.15, angular_speed_radps: 0.3, position_tolerance_m: 0.03, yaw_tolerance_rad: 0.05}
static_objects:
  - {name: sofa, model: sofa, pose: {x: -2.0, y: 1.95, yaw_deg: -90}}
  - {name: dining_table, model: table, pose: {x: 2.3, y: -1.75, yaw_deg: 90}}
  - {name: plant, model: plant, pose: {x: -2.6, y: -0.2}}
robots:
  - name: omnibot
    model: omnibot
    carries: {name: mobile_chair, model: chair}
    start: {x: [-0.6, -0.2], y: [-1.0, -0.6], yaw_deg: [30, 50]}
    goal: {x: [0.0, 2.5], y: [0.0, 2.1], yaw_deg: [-120, 120]}
scoring: {success_position_tolerance_m: 0.10, success_yaw_tolerance_deg: 9.4, settle_s: 3.0}
criteria:
  - {metric: success_rate_near_goals, op: ">=", threshold: 0.9, reference: "Sec. V-B4: 90% success; the failure was far from the camera"}
  - {metric: success_rate, op: ">=", threshold: 0.7, reference: "Sec. V-B4: 90% success over 10 runs with goals at mixed distances"}
