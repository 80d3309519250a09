# Unit tests of sim/ (scene composition, world, rendering, sensor and detector error models, omni drive).
# The "sim." prefix lets `ctest -R sim` select them. Tests read scenes/ and models/ from the source tree.
foreach(name
    scene_composer_test
    offscreen_renderer_test
    depth_sensor_model_test
    specular_depth_model_test
    simulated_keypoint_detector_test
    world_instability_test
    simulated_omni_drive_test
    dataset_cell_test
    simulated_box_detector_test
    simulated_tracking_odometry_test
    wheelchair_model_test
    aimm_model_test
    simulated_differential_drive_test
    world_queries_test
    simulated_laser_test
    workshop_scene_test
    appearance_randomiser_test
    keypoint_labels_test)
  add_executable(sim_${name} ${name}.cc)
  # The deployable libraries too: some tests check the simulator against them (e.g. the drive's kinematics).
  target_link_libraries(sim_${name} PRIVATE testbed::sim testbed::control testbed::perception testbed::mujoco_gtest_main
                        testbed_warnings)
  target_compile_definitions(sim_${name} PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(sim_${name} TEST_PREFIX "sim.")
endforeach()
# The asset-file tests write small PNGs.
target_link_libraries(sim_scene_composer_test PRIVATE opencv_imgcodecs)
# The robot-model tests write their camera views as PNGs (model_test_support.h).
target_link_libraries(sim_wheelchair_model_test PRIVATE opencv_imgcodecs opencv_imgproc)
target_link_libraries(sim_aimm_model_test PRIVATE opencv_imgcodecs opencv_imgproc)
# The specular depth test writes its rendered depth before/after as a colour-mapped PNG.
target_link_libraries(sim_specular_depth_model_test PRIVATE opencv_imgcodecs opencv_imgproc)
# The workshop's marker and chessboard are read back with OpenCV's detectors (aruco, calib3d).
target_link_libraries(sim_workshop_scene_test PRIVATE opencv_aruco opencv_calib3d opencv_imgcodecs)
# Writes the workshop's textures (the committed PNGs in models/textures/ are its output; workshop_scene_test checks).
add_executable(sim_make_workshop_textures make_workshop_textures.cc)
target_link_libraries(sim_make_workshop_textures PRIVATE opencv_aruco opencv_imgcodecs testbed_warnings)
