kind: furniture
name: test/minimal
scene: ../../scenes/living_room.xml
duration_s: 5
camera: {name: kinect, width: 64, height: 48}
control:
  controller: translate_then_rotate
  params: {linear_speed_mps: 0.1}
static_objects:
  - {name: shelf, model: bookshelf, pose: {x: 2.5, y: [0.1, 0.3], yaw_deg: 180}}
robots:
  - name: bot
    model: omnibot
    carries: {name: chair, model: chair}
    start: {x: [-0.1, 0.1], y: 0, yaw_deg: [-5, 5]}
    goal: {x: 1, y: 0.5, yaw_deg: 90}
criteria:
  - {metric: success_rate, op: ">=", threshold: 0.9}
