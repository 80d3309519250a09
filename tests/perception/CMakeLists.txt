# One executable per component; the "perception." prefix lets `ctest -R perception` select them.
foreach(name
    depth_lifting_test
    depth_obstacle_points_test
    robust_keypoint_registration_test
    keypoint_pose_estimator_test
    constant_velocity_tracker_test
    object_segmentation_test
    three_view_refinement_test
    object_point_cloud_fusion_test
    dataset_annotator_test
    box_depth_test
    hungarian_assignment_test
    sort_tracker_test
    semantic_map_test
    track_binding_test
    box_placement_test
    aruco_marker_pose_test
    hand_eye_calibration_test
    laser_localization_test
    part_pose_estimator_test
    part_pose_real_render_test
    pose_error_test)
  add_executable(perception_${name} ${name}.cc)
  target_link_libraries(perception_${name} PRIVATE testbed::perception GTest::gtest_main testbed_warnings)
  gtest_discover_tests(perception_${name} TEST_PREFIX "perception.")
endforeach()
# The assignment solver is private to the library (perception/src); its test reaches in.
target_include_directories(perception_hungarian_assignment_test PRIVATE ${PROJECT_SOURCE_DIR}/perception/src)
# The synthetic images draw markers and distort with OpenCV's aruco and calib3d (synthetic_camera_images.h).
target_link_libraries(perception_aruco_marker_pose_test PRIVATE opencv_aruco opencv_calib3d)
target_link_libraries(perception_hand_eye_calibration_test PRIVATE opencv_calib3d)
# Real renders of aimm/fetch_part (tests/perception/data): 16-bit depth PNGs with their JSON, the parts' MJCF.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(perception_part_pose_real_render_test PRIVATE opencv_imgcodecs opencv_imgproc
                      nlohmann_json::nlohmann_json)
target_compile_definitions(perception_part_pose_real_render_test PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
