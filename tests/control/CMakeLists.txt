# Unit tests of the control library; the "control." prefix lets `ctest -R control` select them.
foreach(test_name
    translate_then_rotate_test
    proportional_holonomic_test
    omni_wheel_kinematics_test
    planar_controller_factory_test
    ur5_kinematics_test
    hemisphere_viewpoints_test
    hemisphere_intrusion_checker_test
    view_occlusion_checker_test
    joint_move_test
    viewpoint_acquisition_planner_test
    differential_drive_kinematics_test
    door_approach_controller_test
    door_target_selector_test
    swerve_kinematics_test
    occupancy_grid_io_test
    dijkstra_planner_test
    path_follower_test
    marker_docking_controller_test
    swerve_odometry_test
    touch_centroid_skill_test
    skill_state_machine_test)
  add_executable(${test_name} ${test_name}.cc)
  target_link_libraries(${test_name} PRIVATE testbed::control GTest::gtest_main testbed_warnings)
  gtest_discover_tests(${test_name} TEST_PREFIX "control.")
endforeach()
