# Deployable control library: estimates and goals in, body twists and wheel speeds out.
# No simulator dependency: the same code must run on the robot (shared/CONVENTIONS.md).
add_library(testbed_control
  src/planar_controller.cc
  src/translate_then_rotate.cc
  src/proportional_holonomic.cc
  src/omni_wheel_kinematics.cc
)
add_library(testbed::control ALIAS testbed_control)
target_include_directories(testbed_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_control
  PUBLIC Eigen3::Eigen testbed::common
  PRIVATE testbed_warnings)
