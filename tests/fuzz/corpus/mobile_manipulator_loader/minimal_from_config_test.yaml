kind: mobile_manipulator
name: test/aimm
scene: ../../scenes/workshop.xml
task: dock_envelope
envelope: {attack_angles_deg: [-20, 0, 20], distances_m: [0.5, 1.0], ci_attack_angles_deg: [0], ci_distances_m: [1.0]}
criteria:
  - {metric: dock_success_rate_outside_reference_region, op: ">=", threshold: 1.0}
