# scenarios/furniture: the furniture system (ref 000): omni robots carrying furniture in the living room, tracked
# by the fixed Kinect. Config and loader, runner, scoring, report page, and its ScenarioSystem.
find_package(spdlog REQUIRED)

add_library(testbed_furniture STATIC
  src/config.cc
  src/runner.cc
  src/scoring.cc
  src/report_page.cc
  src/system.cc
)
add_library(testbed::furniture ALIAS testbed_furniture)
target_include_directories(testbed_furniture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_furniture
  PUBLIC testbed::scenario_core testbed::reporting testbed::sim testbed::perception testbed::control
  PRIVATE yaml-cpp spdlog::spdlog opencv_imgproc opencv_imgcodecs testbed_warnings)

testbed_add_scenario_system(KIND furniture TARGET testbed_furniture HEADER scenarios/furniture/system.h
                            FACTORY scenarios::MakeFurnitureSystem)
