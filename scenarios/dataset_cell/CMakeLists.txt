# scenarios/dataset_cell: the UR5 eye-in-hand dataset cell (ref 003): viewpoint plans, rendering, automatic
# labels scored against the exact ones, BOP / COCO / YOLO export, the label-accuracy page, and its ScenarioSystem.
find_package(spdlog REQUIRED)

add_library(testbed_dataset_cell STATIC
  src/config.cc
  src/scoring.cc
  src/export.cc
  src/runner.cc
  src/label_accuracy_page.cc
  src/system.cc
)
add_library(testbed::dataset_cell ALIAS testbed_dataset_cell)
target_include_directories(testbed_dataset_cell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_dataset_cell
  PUBLIC testbed::scenario_core testbed::reporting testbed::sim testbed::perception testbed::control
  PRIVATE yaml-cpp spdlog::spdlog opencv_imgproc opencv_imgcodecs testbed_warnings)

testbed_add_scenario_system(KIND dataset_cell TARGET testbed_dataset_cell HEADER scenarios/dataset_cell/system.h
                            FACTORY scenarios::MakeDatasetCellSystem)
