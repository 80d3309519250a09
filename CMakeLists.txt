cmake_minimum_required(VERSION 3.22)
project(assistive_robot_testbed VERSION 0.1.0 LANGUAGES CXX)

# Module graph (shared/CONVENTIONS.md): common <- perception, control <- sim <- scenarios.
# perception/ and control/ never link MuJoCo or GL; only sim/ and scenarios/ do.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TESTBED_BUILD_TESTS "Build unit and scenario tests" ON)
option(TESTBED_BUILD_BENCH "Build benchmarks" ON)
option(TESTBED_WITH_EGL "Also build the EGL rendering backend (GPU machines)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)

# Warnings are strict per target, not global, so third-party headers stay quiet.
add_library(testbed_warnings INTERFACE)
target_compile_options(testbed_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(common)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(scenarios)

if(TESTBED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TESTBED_BUILD_BENCH)
  add_subdirectory(bench)
endif()
