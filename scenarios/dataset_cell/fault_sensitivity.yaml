# How each fault knob degrades the automatic labels (one knob at a time, from a fault-free baseline), on
# 20 viewpoints per part. The three-view refinement re-centres the label on the part (it absorbs placement
# translation); rotation errors and calibration errors pass straight into the labels. Criteria sit on the
# cases a user would train on; the others are measured and shown in the report's case comparison.
kind: dataset_cell
name: dataset_cell/fault_sensitivity
description: >-
  One fault knob at a time (hand-eye, joint offsets, placement, lighting): how each moves the labels.
scene: ../../scenes/dataset_cell.xml
seed: 4
# The paper's strict rule (no link inside the hemisphere) has no UR5 solution for four rim views and for
# several moves between rings in this cell (control/viewpoint_acquisition_planner.h): the occlusion rule it
# stands for is used instead: no link in the camera's view at a viewpoint, none within 8 cm of the part.
arm: {link_clearance: view_frustum}
object_pose: {position_mm: [0, -700, 0], euler_xyz_deg: [90, 0, 180]}
parts: [a0, c, f, k, q]
ci_parts: [a0, q]
viewpoints: {azimuth_step_deg: 90}
criteria:
  - {metric: label_yield, op: ">=", threshold: 0.99, reference: "an image without a label is an unlabelled positive in training"}
cases:
  - name: baseline
    criteria:
      - {metric: trans_err_refined_mm_p95, op: "<=", threshold: 1.0, reference: "no faults: the labels are only as wrong as the image processing"}
      - {metric: rot_err_deg_max, op: "<=", threshold: 0.05, reference: "no faults: kinematic rotation labels are exact"}
  - name: placement_5mm
    faults: {placement_translation_mm: 5.0}
    criteria:
      - {metric: trans_err_refined_mm_p95, op: "<=", threshold: 2.0, reference: "the three-view refinement absorbs placement translation (paper Sec. 5.3)"}
  - name: placement_3deg
    faults: {placement_rotation_deg: 3.0}
  - name: hand_eye_2mm
    faults: {hand_eye_translation_mm: 2.0}
  - name: hand_eye_1deg
    faults: {hand_eye_rotation_deg: 1.0}
  - name: joint_offset_0p1deg
    faults: {joint_offset_deg: 0.1}
  - name: light_0p6
    faults: {light_scale: 0.6}
