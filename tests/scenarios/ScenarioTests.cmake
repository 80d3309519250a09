# Tests of the scenario loader and of the `testbed` CLI's handling of bad input. Included by
# tests/scenarios/CMakeLists.txt; the "scenarios." prefix lets `ctest -R scenarios` select them.
add_executable(scenario_config_test ${CMAKE_CURRENT_LIST_DIR}/scenario_config_test.cc)
target_link_libraries(scenario_config_test PRIVATE testbed::scenarios GTest::gtest_main testbed_warnings)
target_compile_definitions(scenario_config_test PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(scenario_config_test TEST_PREFIX "scenarios.")

# Every kind of bad input exits with 2, one stderr line naming file and field, and no output folder.
add_test(NAME scenarios.cli_bad_input
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli_bad_input_test.sh $<TARGET_FILE:testbed>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input_scratch)

# Scoring on synthetic records, and the runner end to end on a short scenario (OSMesa).
foreach(name scoring_test runner_test dataset_scenario_test wheelchair_config_test)
  add_executable(${name} ${CMAKE_CURRENT_LIST_DIR}/${name}.cc)
  target_link_libraries(${name} PRIVATE testbed::scenarios GTest::gtest_main testbed_warnings)
  target_compile_definitions(${name} PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} TEST_PREFIX "scenarios.")
endforeach()
