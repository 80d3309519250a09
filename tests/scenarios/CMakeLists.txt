include(${CMAKE_CURRENT_SOURCE_DIR}/ReportWriterTests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/ScenarioTests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/RegressionScenarios.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/WheelchairScoringTests.cmake)

# BOP / COCO / YOLO exporters on synthetic images, read back as their consumers would.
add_executable(dataset_export_test ${CMAKE_CURRENT_LIST_DIR}/dataset_export_test.cc)
target_link_libraries(dataset_export_test
  PRIVATE testbed::dataset_export GTest::gtest_main opencv_imgproc opencv_imgcodecs testbed_warnings)
gtest_discover_tests(dataset_export_test TEST_PREFIX "scenarios.")

# The label accuracy page of dataset scenarios, from a synthetic label_accuracy.json.
add_executable(label_accuracy_report_test ${CMAKE_CURRENT_LIST_DIR}/label_accuracy_report_test.cc)
target_link_libraries(label_accuracy_report_test PRIVATE testbed::label_report GTest::gtest_main testbed_warnings)
gtest_discover_tests(label_accuracy_report_test TEST_PREFIX "report_writer.")
