# Viewpoint-density sweep of paper 003, Sec. 6.7.1 (Tables 5-6): N = 10, 20, 40, 80 viewpoints, five polar
# rings each with 2, 4, 8, 16 azimuths. The paper measures what detectors trained on each set achieve; here we
# measure what density does to the labels themselves: per-image labels should not depend on N (the three
# reference views of the refinement are captured in every case), the fused cloud's coverage of the part does.
kind: dataset_cell
name: dataset_cell/viewpoint_density
description: >-
  N = 10, 20, 40, 80 hemisphere viewpoints (paper 003 Sec. 6.7.1): label accuracy per N and the fused cloud's
  coverage of the part.
scene: ../../scenes/dataset_cell.xml
seed: 2
# The paper's strict rule (no link inside the hemisphere) has no UR5 solution for four rim views and for
# several moves between rings in this cell (control/viewpoint_acquisition_planner.h): the occlusion rule it
# stands for is used instead: no link in the camera's view at a viewpoint, none within 8 cm of the part.
arm: {link_clearance: view_frustum}
object_pose: {position_mm: [0, -700, 0], euler_xyz_deg: [90, 0, 180]}
parts: [a0, c, f, k, q]
ci_parts: [a0, q]
faults: {hand_eye_translation_mm: 0.5, hand_eye_rotation_deg: 0.1, joint_offset_deg: 0.01, placement_translation_mm: 2.0, placement_rotation_deg: 1.0}
criteria:
  - {metric: label_yield, op: ">=", threshold: 0.99, reference: "an image without a label is an unlabelled positive in training"}
  - {metric: mask_iou_mean, op: ">=", threshold: 0.90, reference: "as dataset/reference_cell"}
  - {metric: bbox_iou_mean, op: ">=", threshold: 0.90, reference: "as dataset/reference_cell"}
  - {metric: trans_err_refined_mm_p95, op: "<=", threshold: 2.0, reference: "as dataset/reference_cell: ADD-0.1d of the smallest part"}
cases:
  - name: n10
    viewpoints: {azimuth_step_deg: 180}
  - name: n20
    viewpoints: {azimuth_step_deg: 90}
  - name: n40
    viewpoints: {azimuth_step_deg: 45}
    criteria:
      - {metric: cloud_coverage_mean, op: ">=", threshold: 0.85, reference: "a cloud usable as the part model covers 85% of what the hemisphere can see (n10 covers less)"}
  - name: n80
    viewpoints: {azimuth_step_deg: 22.5}
    criteria:
      - {metric: cloud_coverage_mean, op: ">=", threshold: 0.85, reference: "a cloud usable as the part model covers 85% of what the hemisphere can see"}
