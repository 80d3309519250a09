# scenarios/core: the fixed scenario core that no system edits (kind registry, seed loop, staged output
# folder, criteria, metric catalogue, run records and their files, seed streams, the strict YAML reader).
# No simulator dependency (systems bring MuJoCo through sim/); it knows perception/'s message types only, for
# the calibration a scenario states.
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The build's git revision, recorded in every summary.json (regenerated at each build, rewritten on change).
set(revision_cc ${CMAKE_CURRENT_BINARY_DIR}/build_revision.cc)
add_custom_target(testbed_build_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/src/build_revision.cc.in
          -DOUTPUT=${revision_cc} -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildRevision.cmake
  BYPRODUCTS ${revision_cc}
  COMMENT "Recording the git revision")

add_library(testbed_scenario_core STATIC
  src/text_format.cc
  src/criteria.cc
  src/metric_catalogue.cc
  src/result_files.cc
  src/output_dir.cc
  src/system_registry.cc
  src/scenario_runner.cc
  src/stated_calibration.cc
  src/lockstep.cc
  src/statistics.cc
  src/metric_intervals.cc
  src/baseline.cc
  src/seed_files.cc
  src/shards.cc
  src/scenario_overrides.cc
  src/sweep.cc
  src/camera_faults.cc
  ${revision_cc}
)
add_dependencies(testbed_scenario_core testbed_build_revision)
add_library(testbed::scenario_core ALIAS testbed_scenario_core)
target_include_directories(testbed_scenario_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_scenario_core
  PUBLIC yaml-cpp nlohmann_json::nlohmann_json testbed::perception_messages Eigen3::Eigen
  PRIVATE spdlog::spdlog testbed_warnings)
