# One executable per component; the "perception." prefix lets `ctest -R perception` select them.
foreach(name
    depth_lifting_test
    robust_keypoint_registration_test
    keypoint_pose_estimator_test
    constant_velocity_tracker_test)
  add_executable(perception_${name} ${name}.cc)
  target_link_libraries(perception_${name} PRIVATE testbed::perception GTest::gtest_main testbed_warnings)
  gtest_discover_tests(perception_${name} TEST_PREFIX "perception.")
endforeach()
