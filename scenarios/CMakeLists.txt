# scenarios/: scenario files, loader, runner, scorers, report writers and the `testbed` CLI.
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

include(${CMAKE_CURRENT_SOURCE_DIR}/ReportWriter.cmake)
# Wheelchair scoring (detections, depth, MOT, semantic map, drift): plain data in, numbers out.
include(${CMAKE_CURRENT_SOURCE_DIR}/WheelchairScoring.cmake)

add_library(testbed_scenarios STATIC
  src/scenario_config.cc
  src/scoring.cc
  src/runner.cc
  src/dataset_config.cc
  src/dataset_scoring.cc
  src/dataset_runner.cc
  src/wheelchair_config.cc
  src/wheelchair_runner.cc
)
add_library(testbed::scenarios ALIAS testbed_scenarios)
target_include_directories(testbed_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_scenarios
  PUBLIC testbed::sim testbed::perception testbed::control testbed::report testbed::dataset_export
         testbed::label_report testbed::wheelchair_scoring testbed::wheelchair_report
  PRIVATE yaml-cpp spdlog::spdlog opencv_imgproc opencv_imgcodecs testbed_warnings)

add_executable(testbed src/testbed_main.cc)
target_link_libraries(testbed PRIVATE testbed::scenarios CLI11::CLI11 spdlog::spdlog opencv_imgproc opencv_imgcodecs testbed_warnings)

# Dataset exporters: BOP scenes, COCO and YOLO labels (shared/CONVENTIONS.md, Outputs). No simulator
# dependency, so the dataset runner and users' own tools can link it alone.
add_library(testbed_dataset_export STATIC src/dataset_export.cc)
add_library(testbed::dataset_export ALIAS testbed_dataset_export)
target_include_directories(testbed_dataset_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_dataset_export
  PUBLIC Eigen3::Eigen opencv_core nlohmann_json::nlohmann_json testbed::perception
  PRIVATE opencv_imgproc opencv_imgcodecs testbed_warnings)
