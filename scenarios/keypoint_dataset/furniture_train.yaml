# The furniture keypoint training set (issue 11 item 1; paper 000 Sec. III-A trains its detector on synthetic
# furniture). The living room of the furniture scenarios seen by its Kinect, with per image: which of the pool's
# objects stand in the room (chairs alone or carried by an Omnibot, the sofa, the table and clutter without
# keypoints), where and how they are turned, their colours, the lights' strength and direction, and the camera
# moved around its mounting. Labels: COCO keypoints, visibility from the rendered depth and segmentation.
# Held-out sets: furniture_heldout.yaml (other seeds) and furniture_line_of_sight.yaml (an arrangement never used here).
kind: keypoint_dataset
name: keypoint_dataset/furniture_train
description: Living-room furniture keypoints (chair, sofa, table), randomised per image, for training.
scene: ../../scenes/living_room.xml
images: 1600
ci_images: 8
seed_offset: 0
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
criteria:
  - {metric: detectable_per_image, op: ">=", threshold: 2.0, reference: "a set with fewer instances per image trains mostly background"}
  - {metric: detectable_chair, op: ">=", threshold: 1, reference: "every class the loop tracks is in the set"}
