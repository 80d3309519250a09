# scenarios/: the fixed core (core/), what report pages share (reporting/), one package per system, and the
# `testbed` CLI (cli/), which only dispatches. Adding a system is adding a folder with a CMakeLists.txt that
# builds its target and declares it with testbed_add_scenario_system, and one add_subdirectory line below.

# Declares a system to the CLI: KIND (the scenario files' `kind:`), TARGET (its library), HEADER and FACTORY
# (a function returning std::unique_ptr<scenarios::ScenarioSystem>). cli/ generates the registration from these.
function(testbed_add_scenario_system)
  cmake_parse_arguments(S "" "KIND;TARGET;HEADER;FACTORY" "" ${ARGN})
  foreach(arg KIND TARGET HEADER FACTORY)
    if(NOT S_${arg})
      message(FATAL_ERROR "testbed_add_scenario_system: ${arg} missing")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY TESTBED_SCENARIO_SYSTEMS "${S_KIND}")
  set_property(GLOBAL PROPERTY TESTBED_SYSTEM_${S_KIND}_TARGET "${S_TARGET}")
  set_property(GLOBAL PROPERTY TESTBED_SYSTEM_${S_KIND}_HEADER "${S_HEADER}")
  set_property(GLOBAL PROPERTY TESTBED_SYSTEM_${S_KIND}_FACTORY "${S_FACTORY}")
endfunction()

add_subdirectory(core)
add_subdirectory(reporting)
add_subdirectory(furniture)
add_subdirectory(wheelchair)
add_subdirectory(dataset_cell)
add_subdirectory(cli)  # last: it registers every system declared above
