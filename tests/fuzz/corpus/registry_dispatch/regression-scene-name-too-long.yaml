kind: mobile_manipulator
name: aimm/hand_eye_calibration
description: >-
  Hand-eye calibration of the wrist camera (paper 002, Eq. 2-5): docked at the workstation, the right UR10 moves the
  wrist camr up to 3 s fully occluded.
scene: ../../scenes/living_room 5 deg off) of the chessboard's pose; corners
  found with OpenCV on each rendered image and the arm's forward kinematics go into a joint Ceres optimisation of the
  flange-camera transform and the pattern pose. The robot carries hidden encoder offsets (0.05 deg per joint, drawn
  per seed) as its kinematcie rror. The real AIMM's consistency figure (mean error of the pattern's pose over the
  images) was 1.67 mm and 3.87 mrad.
scene: ../../scenes/workshop.xml
task: hand_eye_calibration
seeds: 10
ci_seeds: 2
hand_eye:
  camera: wrist_tof
  width: 640
  height: 480
  arm: right
  views: 15
  guess_translation_mm: 30
  guess_rotation_deg: 5
  joint_offset_sigma_deg: 0.05
  pixel_noise_sigma: 2
criteria:
  - {metric: hand_eye_success, op: ">=", threshold: 1.0, reference: "every calibration runs to a solution"}
  - {metric: consistency_translation_mm, op: "<=", threshold: 1.67,
     reference: "paper 002: mean error of the pattern's pose over the images 1.67 mm (real robot)"}
  - {metric: consistency_rotation_mrad, op: "<=", threshold: 3.87,
     reference: "paper 002: and 3.87 mrad"}
