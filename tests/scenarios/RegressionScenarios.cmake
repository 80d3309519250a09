# The shipped scenarios as regression tests: each runs in CI form (`--ci`: the scenario's ci_seeds, or ci_parts
# for datasets; the same pass criteria) and passes when the CLI exits 0, i.e. every criterion held. Results,
# including the reports and junit.xml, land in <build>/scenario_results/<name>/.
function(add_scenario_regression_test scenario)
  string(REPLACE "/" "." test_name "${scenario}")
  string(REPLACE "/" "_" out_name "${scenario}")
  add_test(NAME scenario.${test_name}
           COMMAND testbed run ${CMAKE_SOURCE_DIR}/scenarios/${scenario}.yaml --ci
                   --out ${CMAKE_BINARY_DIR}/scenario_results/${out_name})
  set_tests_properties(scenario.${test_name} PROPERTIES TIMEOUT 1500 LABELS scenario
                       FIXTURES_SETUP results.${test_name})
endfunction()

# Replays one seed of a regression test's run alone (`testbed run FILE --seed K`) and checks that it reproduces the
# full run's numbers and per-seed files exactly: a failing seed can be rerun by itself.
function(add_scenario_replay_test scenario seed)
  string(REPLACE "/" "." test_name "${scenario}")
  string(REPLACE "/" "_" out_name "${scenario}")
  set(replay ${CMAKE_BINARY_DIR}/scenario_results/replay_${out_name}_seed${seed})
  add_test(NAME scenario.replay.${test_name}
           COMMAND bash -c "\"$0\" run \"$1\" --ci --seed $2 --out \"$3\" >/dev/null 2>&1; \"$4\" \"$5\" \"$3\""
                   $<TARGET_FILE:testbed> ${CMAKE_SOURCE_DIR}/scenarios/${scenario}.yaml ${seed} ${replay}
                   $<TARGET_FILE:scenarios_replay_check> ${CMAKE_BINARY_DIR}/scenario_results/${out_name})
  set_tests_properties(scenario.replay.${test_name} PROPERTIES TIMEOUT 1500 LABELS scenario
                       FIXTURES_REQUIRED results.${test_name})
endfunction()

# Furniture (kind: furniture).
foreach(scenario
    furniture/track_occluded_chair
    furniture/two_chairs_swap
    furniture/goal_distance_sweep
    furniture/two_chairs_swap_learned)
  add_scenario_regression_test(${scenario})
endforeach()

# Wheelchair (kind: wheelchair).
foreach(scenario
    wheelchair/door_arc
    wheelchair/corridor_map
    wheelchair/approach_door)
  add_scenario_regression_test(${scenario})
endforeach()

# Dataset cell (kind: dataset_cell): every case's criteria must hold.
foreach(scenario
    dataset_cell/reference_cell
    dataset_cell/viewpoint_density
    dataset_cell/background_removal
    dataset_cell/fault_sensitivity)
  add_scenario_regression_test(${scenario})
endforeach()

# Keypoint datasets (kind: keypoint_dataset): the training set renders and is labelled (CI: 8 images). The held-out
# sets (furniture_heldout, furniture_line_of_sight) carry the issue's detector goals as criteria, which the shipped
# network does not meet yet (README, "Learned detectors"): they run in the suite, not as regression tests.
add_scenario_regression_test(keypoint_dataset/furniture_train)

# Mobile manipulator (kind: mobile_manipulator).
foreach(scenario
    mobile_manipulator/dock_envelope
    mobile_manipulator/nav_dock
    mobile_manipulator/hand_eye_calibration
    mobile_manipulator/fetch_part)
  add_scenario_regression_test(${scenario})
endforeach()

# One replay per system, of its last CI seed (it ran after the others in the full run) or its last case.
add_scenario_replay_test(furniture/goal_distance_sweep 4)
add_scenario_replay_test(wheelchair/approach_door 3)
add_scenario_replay_test(dataset_cell/reference_cell 1)
add_scenario_replay_test(mobile_manipulator/dock_envelope 18)
