# Header-only geometry vocabulary shared by every module (planar poses, angle wrapping).
add_library(testbed_common INTERFACE)
add_library(testbed::common ALIAS testbed_common)
target_include_directories(testbed_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
# primitive_shape.h is posed with Eigen.
target_link_libraries(testbed_common INTERFACE Eigen3::Eigen)
