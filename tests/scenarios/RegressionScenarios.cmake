# The shipped scenarios as regression tests: each runs in CI form (`--ci`: the scenario's ci_seeds, or ci_parts
# for datasets; the same pass criteria) and passes when the CLI exits 0, i.e. every criterion held. Results,
# including the reports and junit.xml, land in <build>/scenario_results/<name>/.
function(add_scenario_regression_test scenario)
  string(REPLACE "/" "." test_name "${scenario}")
  string(REPLACE "/" "_" out_name "${scenario}")
  add_test(NAME scenario.${test_name}
           COMMAND testbed run ${CMAKE_SOURCE_DIR}/scenarios/${scenario}.yaml --ci
                   --out ${CMAKE_BINARY_DIR}/scenario_results/${out_name})
  set_tests_properties(scenario.${test_name} PROPERTIES TIMEOUT 1500 LABELS scenario)
endfunction()

# Furniture (kind: furniture).
foreach(scenario
    furniture/track_occluded_chair
    furniture/two_chairs_swap
    furniture/goal_distance_sweep)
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
