# libFuzzer harnesses (TESTBED_FUZZ=ON, clang): every scenario loader, the registry's dispatch on `kind:`, the
# run-record and baseline-summary readers, and scene composition into MuJoCo. Each harness aborts on any exception
# that is not the user-error tier (scenarios::ScenarioError, sim::SceneError). Run them with scripts/run_fuzz.sh.

# Each system's loader compiled on its own (config.cc, the metric catalogue in scoring.cc, what config.cc calls), not
# the whole system library: the runners and report pages are most of this instrumented build's compile time on a
# 2-core machine, and no loader calls them. The loaders do call perception's config validation (Validate()).
function(testbed_fuzz_loader system)
  set(target fuzz_loader_${system})
  set(dir ${PROJECT_SOURCE_DIR}/scenarios/${system})
  list(TRANSFORM ARGN PREPEND ${dir}/src/)
  add_library(${target} STATIC ${ARGN})
  target_include_directories(${target} PUBLIC ${dir}/include)
  target_link_libraries(${target}
    PUBLIC testbed::scenario_core testbed::reporting testbed::sim testbed::perception testbed::control
    PRIVATE yaml-cpp)
endfunction()
testbed_fuzz_loader(furniture config.cc scoring.cc)
testbed_fuzz_loader(wheelchair config.cc scoring.cc linear_sum_assignment.cc)
testbed_fuzz_loader(dataset_cell config.cc scoring.cc)
testbed_fuzz_loader(mobile_manipulator config.cc scoring.cc behaviour_config.cc hand_eye_task.cc)
testbed_fuzz_loader(keypoint_dataset config.cc scoring.cc)

# testbed_fuzz_target(NAME LIBRARIES...): build-fuzz/fuzz/fuzz_<NAME> from <NAME>_fuzz.cc.
function(testbed_fuzz_target name)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cc)
  # sim/scene_composer.h and scenarios/core/scenario_error.h (header only): every harness checks the same contract.
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sim/include
                             ${PROJECT_SOURCE_DIR}/scenarios/core/include)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} testbed_warnings)
  target_compile_definitions(fuzz_${name} PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  set_property(GLOBAL APPEND PROPERTY TESTBED_FUZZ_TARGETS fuzz_${name})
endfunction()

testbed_fuzz_target(furniture_loader fuzz_loader_furniture)
testbed_fuzz_target(wheelchair_loader fuzz_loader_wheelchair)
testbed_fuzz_target(dataset_loader fuzz_loader_dataset_cell)
testbed_fuzz_target(mobile_manipulator_loader fuzz_loader_mobile_manipulator)
testbed_fuzz_target(registry_dispatch fuzz_loader_furniture fuzz_loader_wheelchair fuzz_loader_dataset_cell
                    fuzz_loader_mobile_manipulator)
testbed_fuzz_target(keypoint_dataset_loader fuzz_loader_keypoint_dataset)
# Sweep files, and their points' overrides applied to a furniture scenario as `testbed sweep` does.
testbed_fuzz_target(sweep_loader testbed::scenario_core fuzz_loader_furniture)
testbed_fuzz_target(run_record testbed::scenario_core)
testbed_fuzz_target(baseline_summary testbed::scenario_core)
testbed_fuzz_target(scene_compose testbed::sim)

# `cmake --build build-fuzz --target fuzz_all`: the harnesses and what they link, nothing else.
get_property(fuzz_targets GLOBAL PROPERTY TESTBED_FUZZ_TARGETS)
add_custom_target(fuzz_all)
add_dependencies(fuzz_all ${fuzz_targets})
