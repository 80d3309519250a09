kind: wheelchair
name: test/wheelchair
scene: ../../scenes/wheelchair_lab.xml
seeds: 2
camera: {width: 64, height: 48, rate_hz: 5}
start: {position_m: [-1, 0], yaw_deg: 10}
drive:
  speed_mps: 0.4
  path:
    - {goto: [0, 0]}
    - {turn_to_deg: 90}
    - {wait_s: 1}
criteria:
  - {metric: door_precision, op: ">=", threshold: 0.5}
