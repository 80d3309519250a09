# Held-out arrangement of the furniture keypoint detector (issue 11 item 1): chairs, carried or not, standing along
# the camera's central line of sight at 1.5-6 m, so that they hide each other as in two_chairs_swap's crossing. No
# training image is laid out this way (furniture_train.yaml scatters the pool over the floor).
kind: keypoint_dataset
name: keypoint_dataset/furniture_line_of_sight
description: Held-out arrangement, chairs in a line of sight (mutual occlusion), scoring the shipped learned detector.
scene: ../../scenes/living_room.xml
images: 200
ci_images: 20
seed_offset: 200000
camera: {name: kinect, width: 640, height: 480, multisamples: 4, position_jitter_m: 0.15, angle_jitter_deg: 4}
layout: line_of_sight
area: {x: [-2.6, 2.7], y: [-2.1, 2.2]}
appearance: {recolour_rate: 0.6, light_scale: [0.55, 1.4], light_direction_jitter_deg: 20}
objects:
  - {name: chair_a, model: chair, probability: 0.9}
  - {name: chair_b, model: chair, probability: 0.7}
  - {name: chair_c, model: chair, probability: 0.5}
  - {name: chair_d, model: chair, probability: 0.3}
  - {name: omnibot_a, model: omnibot, carries: {name: carried_chair_a, model: chair}, probability: 0.6}
  - {name: omnibot_b, model: omnibot, carries: {name: carried_chair_b, model: chair}, probability: 0.4}
evaluate: {model: ../../models/detectors/furniture_keypoints.json}
criteria:
  - {metric: pck_chair, op: ">=", threshold: 0.95, reference: "issue 11 goal for held-out rendered rooms; paper 000 Table I chair PCK 95.2 %, Fig. 8 chairs in clutter"}
