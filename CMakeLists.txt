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

option(TESTBED_FUZZ "Build the libFuzzer harnesses of tests/fuzz and only what they link (clang; own build folder)" OFF)
option(TESTBED_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer build for the non-rendering unit tests (own build folder)" OFF)

# Both instrument every target of the build folder (libraries included), so they get a folder of their own:
# scripts/run_fuzz.sh (build-fuzz) and scripts/run_sanitizers.sh (build-sanitize). A UB report stops the process,
# so that ctest and libFuzzer see it as a failure, not as a line in a log.
if(TESTBED_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TESTBED_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-16")
  endif()
  # Libraries get coverage instrumentation only; the harnesses add -fsanitize=fuzzer (libFuzzer's main).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(TESTBED_BUILD_TESTS OFF)
  set(TESTBED_BUILD_BENCH OFF)
elseif(TESTBED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(TESTBED_BUILD_BENCH OFF)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco dnn)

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
if(TESTBED_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TESTBED_BUILD_BENCH)
  add_subdirectory(bench)
endif()
