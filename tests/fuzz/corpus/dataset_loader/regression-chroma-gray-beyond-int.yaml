kind: dataset_cell
name: test/dataset
scene: ../../scenes/dataset_cell.xml
object_pose: {position_mm: [0, -700, 0], euler_xyz_deg: [90, 0, 180]}
parts: [a0, q]
viewpoints: {azimuth_step_deg: 90}
faults: {placement_translation_mm: 2}
criteria:
  - {metric: mask_iou_mean, op: ">=", threshold: 0.9}
annotation: {chroma_gray: [0, 1e300]}
