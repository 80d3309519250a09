# Deployable perception library: RGB-D frames, calibration and keypoint detections in; planar object
# poses and tracks out, and the automatic dataset annotation (masks, boxes, refined poses, point clouds);
# for the mobile manipulator the docking marker's pose, the wrist camera's hand-eye calibration and laser
# localisation on the recorded map.
# No simulator dependency: the same code must run on the robot (shared/CONVENTIONS.md).
# OpenCV's calib3d (PnP, chessboard corners, hand-eye) and contrib aruco are PRIVATE too: no public header
# names their types.
# PCL and Ceres are PRIVATE and confined to a few .cc files (PCL: object_point_cloud_fusion.cc,
# part_pose_estimator.cc, pose_error.cc; Ceres: three_view_refinement.cc, hand_eye_calibration.cc): their headers
# compile slowly and must not reach users of the library.
# PCL's io component optionally pulls in VTK, whose Debian config needs MPI for C (a language this
# project does not enable) and which we do not use (PLY only): keep it out.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK TRUE)
find_package(PCL 1.10 REQUIRED QUIET COMPONENTS common io filters kdtree search sample_consensus features
  segmentation registration)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The plain message types perception/ takes in (camera calibration, RGB-D frames, keypoint and box detections):
# what a camera driver or a detector hands over, and what the simulator produces. Types only, in their own
# include folder, so sim/ can produce them without seeing (or linking) any algorithm.
add_library(testbed_perception_messages INTERFACE)
add_library(testbed::perception_messages ALIAS testbed_perception_messages)
target_include_directories(testbed_perception_messages INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/messages)
target_link_libraries(testbed_perception_messages INTERFACE Eigen3::Eigen opencv_core)

add_library(testbed_perception
  src/depth_lifting.cc
  src/depth_obstacle_points.cc
  src/robust_keypoint_registration.cc
  src/keypoint_pose_estimator.cc
  src/stage_timer.cc
  src/constant_velocity_tracker.cc
  src/object_segmentation.cc
  src/three_view_refinement.cc
  src/object_point_cloud_fusion.cc
  src/dataset_annotator.cc
  src/box_iou.cc
  src/box_depth.cc
  src/hungarian_assignment.cc
  src/sort_tracker.cc
  src/semantic_map.cc
  src/track_binding.cc
  src/box_placement.cc
  src/aruco_marker_pose.cc
  src/hand_eye_calibration.cc
  src/laser_localization.cc
  src/part_pose_estimator.cc
  src/pose_error.cc
  src/learned_keypoint_detector.cc
)
add_library(testbed::perception ALIAS testbed_perception)
# GCC 12 reports -Warray-bounds inside Eigen's umeyama as PCL's TransformationEstimationSVD (used by
# SampleConsensusPrerejective) instantiates it: a known false positive of Eigen's unaligned SSE loads.
set_source_files_properties(src/part_pose_estimator.cc PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
target_include_directories(testbed_perception
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${OpenCV_INCLUDE_DIRS})
target_include_directories(testbed_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(testbed_perception PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(testbed_perception
  PUBLIC testbed::perception_messages Eigen3::Eigen opencv_core opencv_imgproc testbed::common
  PRIVATE testbed_warnings ${PCL_LIBRARIES} Ceres::ceres opencv_calib3d opencv_aruco opencv_dnn
    nlohmann_json::nlohmann_json)
