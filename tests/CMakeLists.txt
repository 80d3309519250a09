find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(support)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(scenarios)

# TESTBED_SANITIZE=ON (scripts/run_sanitizers.sh): one target for the unit tests that neither render nor run a
# scenario: perception/, control/, the scenario core and the systems' loaders (config tests). sim/ and the systems'
# runner, scoring and report-page tests are left out (OSMesa rendering, MuJoCo stepping: most of the build and the
# run time), as are the scenario regression and CLI tests.
if(TESTBED_SANITIZE)
  get_property(perception_tests DIRECTORY perception PROPERTY BUILDSYSTEM_TARGETS)
  get_property(control_tests DIRECTORY control PROPERTY BUILDSYSTEM_TARGETS)
  add_custom_target(sanitizer_tests)
  add_dependencies(sanitizer_tests ${perception_tests} ${control_tests}
    scenarios_core_scenario_core_test scenarios_core_result_files_test scenarios_core_stated_calibration_test
    scenarios_core_statistics_test scenarios_furniture_config_test scenarios_wheelchair_config_test
    scenarios_dataset_cell_config_test scenarios_mobile_manipulator_config_test
    scenarios_mobile_manipulator_behaviour_config_test)
endif()
