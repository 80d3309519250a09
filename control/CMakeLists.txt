# Deployable control library: estimates and goals in; body twists, wheel speeds, swerve setpoints, paths, joint
# configurations and timed arm moves out. No simulator dependency: the same code must run on the robot
# (shared/CONVENTIONS.md).

# Bullet (collision and swept-volume checks of the arm, without the simulator). Debian ships a float and a
# double build; we link the double one (bullet-float64), whose pkg-config flags carry BT_USE_DOUBLE_PRECISION:
# mixing a header compiled without it with the float64 libraries (or the reverse) corrupts every btVector3.
# PRIVATE: Bullet stays behind the pimpls of HemisphereIntrusionChecker and ViewOcclusionChecker, out of the
# public headers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET_FLOAT64 REQUIRED IMPORTED_TARGET GLOBAL bullet-float64)
# yaml-cpp reads the map_server map files (occupancy_grid_io); PRIVATE, behind plain-data functions.
find_package(yaml-cpp REQUIRED)

# The plain message types control/ hands out (wheel speed commands, swerve setpoints, wheel layouts, joint
# moves): what a motor driver or joint controller takes, and what the simulator's actuators execute. Types only,
# in their own include folder, so sim/ executes commands without seeing (or linking) the controllers and
# kinematics that make them.
add_library(testbed_control_messages INTERFACE)
add_library(testbed::control_messages ALIAS testbed_control_messages)
target_include_directories(testbed_control_messages INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/messages)
target_link_libraries(testbed_control_messages INTERFACE Eigen3::Eigen)

add_library(testbed_control
  src/planar_controller.cc
  src/translate_then_rotate.cc
  src/proportional_holonomic.cc
  src/omni_wheel_kinematics.cc
  src/ur5_kinematics.cc
  src/hemisphere_viewpoints.cc
  src/hemisphere_intrusion_checker.cc
  src/view_occlusion_checker.cc
  src/link_capsule_shapes.cc
  src/joint_move.cc
  src/ur10_link_capsules.cc
  src/touch_centroid_skill.cc
  src/viewpoint_acquisition_planner.cc
  src/differential_drive_kinematics.cc
  src/door_approach_controller.cc
  src/door_target_selector.cc
  src/marker_docking_controller.cc
  src/swerve_kinematics.cc
  src/occupancy_grid_io.cc
  src/dijkstra_planner.cc
  src/path_follower.cc
  src/swerve_odometry.cc
  src/skill_state_machine.cc
)
add_library(testbed::control ALIAS testbed_control)
target_include_directories(testbed_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_control
  PUBLIC testbed::control_messages Eigen3::Eigen testbed::common
  PRIVATE PkgConfig::BULLET_FLOAT64 yaml-cpp testbed_warnings)
