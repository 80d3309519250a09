# sim/: the only module that knows MuJoCo, OSMesa/EGL and ground truth. It produces and consumes the plain
# message types of perception/ and control/ (their messages/ folders), never their algorithms: a kinematics or
# detection bug in the deployable code must not cancel itself in closed loop.
# Debian's mujocoConfig.cmake points at a qhull include folder that no package installs, so the
# library is imported by hand.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(testbed_mujoco INTERFACE)
target_include_directories(testbed_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(testbed_mujoco INTERFACE ${MUJOCO_LIBRARY})
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

add_library(testbed_sim STATIC
  src/scene_composer.cc
  src/world.cc
  src/offscreen_renderer.cc
  src/depth_sensor_model.cc
  src/specular_depth_model.cc
  src/keypoint_labels.cc
  src/appearance_randomiser.cc
  src/simulated_keypoint_detector.cc
  src/simulated_omni_drive.cc
  src/simulated_arm.cc
  src/instance_geometry.cc
  src/simulated_box_detector.cc
  src/simulated_tracking_odometry.cc
  src/simulated_differential_drive.cc
  src/scene_top_view.cc
  src/simulated_laser.cc
  src/occupancy_map_recorder.cc
  src/simulated_swerve_drive.cc
)
add_library(testbed::sim ALIAS testbed_sim)
target_include_directories(testbed_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_sim
  PUBLIC testbed_mujoco testbed::perception_messages testbed::control_messages testbed::common opencv_core
  PRIVATE PkgConfig::OSMESA PkgConfig::TINYXML2 opencv_imgproc testbed_warnings)
if(TESTBED_WITH_EGL)
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
  target_link_libraries(testbed_sim PRIVATE PkgConfig::EGL)
  target_compile_definitions(testbed_sim PRIVATE TESTBED_WITH_EGL)
endif()
