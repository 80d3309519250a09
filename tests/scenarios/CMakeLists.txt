# Tests of scenarios/: the core (on a fake system, no simulator), each system's config, runner, scoring and report
# page, the CLI's handling of bad input, and the shipped scenarios as regression tests. Test names start with
# "scenarios.<core|system>." so that `ctest -R scenarios.wheelchair` selects one system.

# testbed_scenario_test(FOLDER NAME LIBRARIES...): one gtest executable, discovered under scenarios.<folder>. The
# systems' tests run MuJoCo: their main fails a test on any MuJoCo warning (tests/support/mujoco_warnings.h).
function(testbed_scenario_test folder name)
  add_executable(scenarios_${folder}_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/${name}.cc)
  target_include_directories(scenarios_${folder}_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(folder STREQUAL "core")
    set(main GTest::gtest_main)
  else()
    set(main testbed::mujoco_gtest_main)
  endif()
  target_link_libraries(scenarios_${folder}_${name} PRIVATE ${ARGN} ${main} testbed_warnings)
  target_compile_definitions(scenarios_${folder}_${name} PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(scenarios_${folder}_${name} TEST_PREFIX "scenarios.${folder}.")
endfunction()

testbed_scenario_test(core scenario_core_test testbed::scenario_core)
testbed_scenario_test(core result_files_test testbed::scenario_core testbed::reporting)
testbed_scenario_test(core stated_calibration_test testbed::scenario_core)
testbed_scenario_test(core statistics_test testbed::scenario_core)
testbed_scenario_test(core overrides_test testbed::scenario_core)
testbed_scenario_test(core camera_faults_test testbed::scenario_core)

foreach(name config_test scoring_test runner_test report_page_test seed_file_test)
  testbed_scenario_test(furniture ${name} testbed::furniture)
endforeach()
# Writes a report.html from synthetic runs, to look at the page without running a scenario.
add_executable(furniture_report_demo ${CMAKE_CURRENT_SOURCE_DIR}/furniture/report_demo.cc)
target_link_libraries(furniture_report_demo PRIVATE testbed::furniture testbed_warnings)

foreach(name config_test scoring_test pooling_test report_page_test seed_file_test)
  testbed_scenario_test(wheelchair ${name} testbed::wheelchair)
endforeach()

foreach(name config_test export_test label_accuracy_page_test seed_file_test)
  testbed_scenario_test(dataset_cell ${name} testbed::dataset_cell opencv_imgproc opencv_imgcodecs)
endforeach()

foreach(name config_test behaviour_config_test behaviour_diagram_test seed_file_test)
  testbed_scenario_test(mobile_manipulator ${name} testbed::mobile_manipulator)
endforeach()
# Writes the fetch-part behaviour's diagram with simulated runs to an HTML page, to look at it without a scenario.
add_executable(behaviour_diagram_demo ${CMAKE_CURRENT_SOURCE_DIR}/mobile_manipulator/behaviour_diagram_demo.cc)
target_include_directories(behaviour_diagram_demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(behaviour_diagram_demo PRIVATE testbed::mobile_manipulator yaml-cpp testbed_warnings)
testbed_scenario_test(mobile_manipulator hand_eye_task_test testbed::mobile_manipulator opencv_imgcodecs)

testbed_scenario_test(keypoint_dataset scoring_test testbed::keypoint_dataset)
# The training script end to end on a tiny rendered set: render, train one epoch, export, load and evaluate in C++
# (issue 11 item 2: the script cannot rot). Needs Debian's python3-torch (scripts/setup.sh installs it).
add_test(NAME scenarios.keypoint_dataset.train_smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/keypoint_dataset/train_smoke_test.sh $<TARGET_FILE:testbed>
                 ${CMAKE_CURRENT_BINARY_DIR}/train_smoke_scratch)
set_tests_properties(scenarios.keypoint_dataset.train_smoke PROPERTIES TIMEOUT 600)

# testbed_cli_test(NAME): scenarios.cli_NAME runs cli_NAME_test.sh on the testbed binary, in a scratch folder of its own.
function(testbed_cli_test name)
  add_test(NAME scenarios.cli_${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_${name}_test.sh $<TARGET_FILE:testbed>
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_${name}_scratch)
endfunction()

# Every kind of bad input exits with 2, one stderr line naming file and field, and no output folder.
testbed_cli_test(bad_input)

# --baseline end to end: a tiny furniture run against its own summary (all unchanged) and against a better one.
testbed_cli_test(baseline)

# Shards (run --shard K/N), merge and --jobs end to end on the tiny furniture scenario: the same summary as one run.
testbed_cli_test(parallel)

# Every camera fault at a high level in each system that has them: every run ends with a verdict, the fault_* metrics
# show what was injected (issue 13 item 3). ~40 s.
testbed_cli_test(faults)

# Replay bundles: written for the failing seeds only; each bundle's replay.sh reproduces its seed (issue 12 item 6).
testbed_cli_test(replay_bundle)

# `testbed sweep` on a tiny scenario: grid order, verdicts, every output file, a point's command reproducing it alone,
# --jobs 2 and a resumed sweep equal to one process (issue 12 item 1). ~50 s.
testbed_cli_test(sweep)

# scripts/cluster/ end to end: Kubernetes' Indexed Job commands (JOB_COMPLETION_INDEX) and a private single-node Slurm
# cluster (slurm_submit.sh: job array + afterany merge job) give the local run's summary. Skipped (77) unless root
# with slurm-wlm and munge installed. ~30 s. Label "cluster": `ctest -L cluster`.
add_test(NAME scenarios.cluster_slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_slurm_test.sh $<TARGET_FILE:testbed>
                 ${CMAKE_CURRENT_BINARY_DIR}/cluster_slurm_scratch)
set_tests_properties(scenarios.cluster_slurm PROPERTIES TIMEOUT 300 LABELS cluster SKIP_RETURN_CODE 77)

# Blinding aimm/nav_dock's obstacle sensing (torso camera, lasers' marking) makes it fail: the avoidance is theirs.
add_test(NAME scenario.mobile_manipulator.nav_dock_blind
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mobile_manipulator/nav_dock_blind_test.sh $<TARGET_FILE:testbed>
                 ${CMAKE_CURRENT_BINARY_DIR}/nav_dock_blind_scratch)
set_tests_properties(scenario.mobile_manipulator.nav_dock_blind PROPERTIES TIMEOUT 900 LABELS scenario)

# Compares a replayed seed (`testbed run FILE --seed K`) with the same seed of the full run (RegressionScenarios).
add_executable(scenarios_replay_check ${CMAKE_CURRENT_SOURCE_DIR}/replay_check.cc)
target_link_libraries(scenarios_replay_check PRIVATE testbed::registered_systems testbed_warnings)

include(${CMAKE_CURRENT_SOURCE_DIR}/RegressionScenarios.cmake)
