find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(support)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(scenarios)
