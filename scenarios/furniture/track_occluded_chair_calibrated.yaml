# The calibrated twin of track_occluded_chair.yaml (issue 11 item 7): the simulated detector with the error model fitted to the
# learned detector on keypoint_dataset/furniture_heldout (its detector_calibration.yaml, pasted below), so that
# the fast simulated loop predicts the learned one (track_occluded_chair_learned.yaml). Everything else is the simulated twin's.
# Reference Sec. V-A2 / V-B3 (000_aeaa6fb15fb4acfc): a mobile chair is driven by an operator along a path in a
# cluttered living room while one fixed Kinect watches; its tracked pose is compared with ground truth (Vicon
# in the reference) at every camera frame. Here the path crosses twice behind a bookshelf that stands 2 m in
# front of the camera on its line of sight, hiding the chair completely for up to about 3 s (the full-occlusion
# duration the reference says a single camera tolerates, Sec. VI), and passes the sofa and a table that hide
# its legs (partial occlusion). Only X, Y and yaw are scored, as in the reference.
kind: furniture
name: furniture/track_occluded_chair_calibrated
description: One Omnibot-carried chair on a 70 s scripted path, partly and for up to 3 s fully occluded; simulated detector calibrated to the learned one.
scene: ../../scenes/living_room.xml
duration_s: 70
seeds: 3
ci_seeds: 1
camera: {name: kinect, width: 640, height: 480, rate_hz: 15, depth_noise: tof}
detector: {kind: simulated, pixel_noise_px: 2.950, far_range_start_m: 4.0, far_pixel_noise_per_m: 0.000, keypoint_miss_rate: 0.1382, keypoint_miss_rate_per_m: 0.0180, instance_miss_rate: 0.2166, class_confusion_rate: 0.0334, false_instances_per_frame: 0.3700}
static_objects:
  # the occluder: faces the camera from 3 m along its central line of sight; the path crosses 1.3 m behind it
  - {name: bookshelf, model: bookshelf, pose: {x: -0.54, y: -0.44, yaw_deg: -140.4}}
  - {name: sofa, model: sofa, pose: {x: -2.0, y: 1.95, yaw_deg: -90}}
  - {name: dining_table, model: table, pose: {x: 2.3, y: -1.75, yaw_deg: 90}}
  - {name: static_chair, model: chair, pose: {x: 2.3, y: -0.2, yaw_deg: 160}}
  - {name: coffee_table, model: coffee_table, pose: {x: -2.35, y: -0.3, yaw_deg: 90}}
  - {name: plant, model: plant, pose: {x: 2.65, y: 2.15}}
robots:
  - name: omnibot
    model: omnibot
    carries: {name: mobile_chair, model: chair}
    start: {x: -0.49, y: 1.55, yaw_deg: -50}
    path_speed_mps: 0.33
    path_yaw_rate_radps: 0.5
    # A loop, twice: behind the bookshelf (full occlusion), toward the camera on its right, across in front
    # of the bookshelf where the frame's lower border cuts the legs, and back up its left side.
    path:
      - {x: 1.43, y: -0.77, yaw_deg: -50}   # behind the bookshelf, 4.3 m from the camera
      - {x: 0.4, y: -1.8, yaw_deg: -135}
      - {x: -1.7, y: -1.2, yaw_deg: 160}
      - {x: -1.3, y: 0.6, yaw_deg: 80}
      - {x: -0.49, y: 1.55, yaw_deg: -50}
      - {x: 1.43, y: -0.77, yaw_deg: -50}   # behind it again
      - {x: 0.4, y: -1.8, yaw_deg: 135}
      - {x: -1.7, y: -1.2, yaw_deg: 90}
      - {x: -1.3, y: 0.6, yaw_deg: 0}
      - {x: -0.49, y: 1.55, yaw_deg: -90}
      - {x: -1.3, y: 0.6, yaw_deg: 180}
scoring: {success_position_tolerance_m: 0.10, success_yaw_tolerance_deg: 9.4, settle_s: 3.0}
criteria:
  - {metric: ate_mean_x_m, op: "<=", threshold: 0.042, reference: "Sec. V-B3: mean absolute trajectory error x 0.042 m"}
  - {metric: ate_mean_y_m, op: "<=", threshold: 0.054, reference: "Sec. V-B3: mean ATE y 0.054 m"}
  - {metric: ate_mean_yaw_deg, op: "<=", threshold: 3.55, reference: "Sec. V-B3: mean ATE yaw 3.55 deg"}
  - {metric: ate_max_x_m, op: "<=", threshold: 0.221, reference: "Sec. V-B3: max ATE x 0.221 m"}
  - {metric: ate_max_y_m, op: "<=", threshold: 0.259, reference: "Sec. V-B3: max ATE y 0.259 m"}
  - {metric: ate_max_yaw_deg, op: "<=", threshold: 22.27, reference: "Sec. V-B3: max ATE yaw 22.27 deg"}
  - {metric: lost_track_frames, op: "<=", threshold: 0, reference: "Sec. V-B3 / VI: the Kalman tracker keeps a chair hidden for about 3 s"}
  # checks on the scenario itself: it must really hide the chair, but not longer than the reference tolerates
  - {metric: longest_full_occlusion_s, op: ">=", threshold: 2.0, reference: "scenario design: a full occlusion of 2-3.5 s"}
  - {metric: longest_full_occlusion_s, op: "<=", threshold: 3.5, reference: "Sec. VI: about 3 s of full occlusion is tolerated"}
