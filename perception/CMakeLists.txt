# Deployable perception library: RGB-D frames, calibration and keypoint detections in; planar object
# poses and tracks out. No simulator dependency: the same code must run on the robot
# (shared/CONVENTIONS.md).
add_library(testbed_perception
  src/depth_lifting.cc
  src/robust_keypoint_registration.cc
  src/keypoint_pose_estimator.cc
  src/stage_timer.cc
  src/constant_velocity_tracker.cc
)
add_library(testbed::perception ALIAS testbed_perception)
target_include_directories(testbed_perception
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${OpenCV_INCLUDE_DIRS})
target_link_libraries(testbed_perception
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc testbed::common
  PRIVATE testbed_warnings)
