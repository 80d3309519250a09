# scenarios/wheelchair: the smart wheelchair system (ref 001): door and handle detection, median box depth, SORT,
# semantic map and the door approach, scored against ground truth. Config and loader, runner, scoring (plain data
# in, numbers out), report page, and its ScenarioSystem.
find_package(spdlog REQUIRED)

add_library(testbed_wheelchair STATIC
  src/config.cc
  src/scoring.cc
  src/linear_sum_assignment.cc
  src/mot_challenge.cc
  src/runner.cc
  src/report_page.cc
  src/system.cc
)
add_library(testbed::wheelchair ALIAS testbed_wheelchair)
target_include_directories(testbed_wheelchair PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_wheelchair
  PUBLIC testbed::scenario_core testbed::reporting testbed::sim testbed::perception testbed::control
  PRIVATE yaml-cpp spdlog::spdlog opencv_imgproc opencv_imgcodecs testbed_warnings)

testbed_add_scenario_system(KIND wheelchair TARGET testbed_wheelchair HEADER scenarios/wheelchair/system.h
                            FACTORY scenarios::MakeWheelchairSystem)
