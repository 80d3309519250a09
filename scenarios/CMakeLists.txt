# scenarios/: the fixed core (core/), what report pages share (reporting/), one package per system, and the
# `testbed` CLI (cli/), which only dispatches. Adding a system is adding a folder with a CMakeLists.txt that
# calls testbed_add_scenario_system, and one add_subdirectory line below.

# Builds and declares a system: NAME (its folder and target, testbed_<NAME>, alias testbed::<NAME>), KIND (the
# scenario files' `kind:`), FACTORY (a function returning std::unique_ptr<scenarios::ScenarioSystem>, declared in
# scenarios/<NAME>/system.h) and SOURCES. Every system links the same: the core, reporting, the simulator and the
# deployable libraries. cli/ generates the registration from these declarations.
find_package(spdlog REQUIRED)
function(testbed_add_scenario_system)
  cmake_parse_arguments(S "" "NAME;KIND;FACTORY" "SOURCES" ${ARGN})
  foreach(arg NAME KIND FACTORY SOURCES)
    if(NOT S_${arg})
      message(FATAL_ERROR "testbed_add_scenario_system: ${arg} missing")
    endif()
  endforeach()
  set(target testbed_${S_NAME})
  add_library(${target} STATIC ${S_SOURCES})
  add_library(testbed::${S_NAME} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${target}
    PUBLIC testbed::scenario_core testbed::reporting testbed::sim testbed::perception testbed::control
    PRIVATE yaml-cpp spdlog::spdlog opencv_imgproc opencv_imgcodecs testbed_warnings)
  set_property(GLOBAL APPEND PROPERTY TESTBED_SCENARIO_SYSTEMS "${S_KIND}")
  set_property(GLOBAL PROPERTY TESTBED_SYSTEM_${S_KIND}_TARGET "${target}")
  set_property(GLOBAL PROPERTY TESTBED_SYSTEM_${S_KIND}_HEADER "scenarios/${S_NAME}/system.h")
  set_property(GLOBAL PROPERTY TESTBED_SYSTEM_${S_KIND}_FACTORY "${S_FACTORY}")
endfunction()

add_subdirectory(core)
add_subdirectory(reporting)
add_subdirectory(furniture)
add_subdirectory(wheelchair)
add_subdirectory(dataset_cell)
add_subdirectory(mobile_manipulator)
add_subdirectory(keypoint_dataset)
add_subdirectory(cli)  # last: it registers every system declared above
