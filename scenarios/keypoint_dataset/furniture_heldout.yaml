# Held-out set of the furniture keypoint detector (issue 11 items 1 and 4): the training set's room and pool with
# other seeds (image i draws from stream i + 100000). With `evaluate`, the shipped detector runs on every image and
# is scored against the labels: PCK@0.1 and OKS AP per class, as paper 000 Table I reports its detector on real images.
kind: keypoint_dataset
name: keypoint_dataset/furniture_heldout
description: Held-out living-room furniture keypoints (other seeds), scoring the shipped learned detector.
scene: ../../scenes/living_room.xml
images: 300
ci_images: 40
seed_offset: 100000
camera: {name: kinect, width: 640, height: 480, multisamples: 4, position_jitter_m: 0.15, angle_jitter_deg: 4}
layout: scatter
area: {x: [-2.6, 2.7], y: [-2.1, 2.2]}
appearance: {recolour_rate: 0.6, light_scale: [0.55, 1.4], light_direction_jitter_deg: 20}
objects:
  - {name: chair_a, model: chair, probability: 0.9}
  - {name: chair_b, model: chair, probability: 0.7}
  - {name: chair_c, model: chair, probability: 0.5}
  - {name: chair_d, model: chair, probability: 0.3}
  - {name: omnibot_a, model: omnibot, carries: {name: carried_chair_a, model: chair}, probability: 0.6}
  - {name: omnibot_b, model: omnibot, carries: {name: carried_chair_b, model: chair}, probability: 0.4}
  - {name: sofa, model: sofa, probability: 0.6}
  - {name: table, model: table, probability: 0.6}
  - {name: bookshelf, model: bookshelf, probability: 0.4}
  - {name: plant, model: plant, probability: 0.5}
  - {name: floor_lamp, model: floor_lamp, probability: 0.4}
  - {name: coffee_table, model: coffee_table, probability: 0.4}
evaluate: {model: ../../models/detectors/furniture_keypoints.json}
criteria:
  # The issue's goal: chair PCK >= 95 % on held-out rendered rooms (the reference's detector: 95.2 % on real images).
  - {metric: pck_chair, op: ">=", threshold: 0.95, reference: "issue 11 goal; paper 000 Table I chair PCK 95.2 %"}
