# Chroma key only vs chroma key plus the 350 mm depth threshold (paper 003, Sec. 6.7.2, Tables 7-8), under the
# cell's normal lighting and with the lights dimmed to 60% so that shaded white fabric falls under the key's
# 170 grey level. The paper found chroma keying alone effective under its controlled lighting, with modest
# gains from depth; the dimmed cases show where depth is what keeps the labels usable.
kind: dataset_cell
name: dataset_cell/background_removal
description: >-
  Chroma key vs chroma key + depth threshold (paper 003 Sec. 6.7.2), under normal and dimmed cell lighting.
scene: ../../scenes/dataset_cell.xml
seed: 3
# The paper's strict rule (no link inside the hemisphere) has no UR5 solution for four rim views and for
# several moves between rings in this cell (control/viewpoint_acquisition_planner.h): the occlusion rule it
# stands for is used instead: no link in the camera's view at a viewpoint, none within 8 cm of the part.
arm: {link_clearance: view_frustum}
object_pose: {position_mm: [0, -700, 0], euler_xyz_deg: [90, 0, 180]}
parts: [a0, c, f, k, q]
ci_parts: [a0, q]
viewpoints: {azimuth_step_deg: 45}
faults: {hand_eye_translation_mm: 0.5, hand_eye_rotation_deg: 0.1, joint_offset_deg: 0.01, placement_translation_mm: 2.0, placement_rotation_deg: 1.0}
criteria:
  - {metric: label_yield, op: ">=", threshold: 0.99, reference: "an image without a label is an unlabelled positive in training"}
cases:
  - name: chroma_depth
    annotation: {use_depth: true}
    criteria:
      - {metric: mask_iou_mean, op: ">=", threshold: 0.90, reference: "as dataset/reference_cell"}
      - {metric: bbox_iou_p05, op: ">=", threshold: 0.80, reference: "as dataset/reference_cell"}
  - name: chroma_only
    annotation: {use_depth: false}
    criteria:
      - {metric: mask_iou_mean, op: ">=", threshold: 0.90, reference: "paper Sec. 6.7.2: chroma keying alone is effective under controlled lighting"}
  - name: chroma_depth_dim
    annotation: {use_depth: true}
    faults: {light_scale: 0.6}
    criteria:
      - {metric: mask_iou_mean, op: ">=", threshold: 0.85, reference: "depth keeps the labels usable when the fabric falls under the key"}
  - name: chroma_only_dim
    annotation: {use_depth: false}
    faults: {light_scale: 0.6}
