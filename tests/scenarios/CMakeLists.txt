include(${CMAKE_CURRENT_SOURCE_DIR}/ReportWriterTests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/ScenarioTests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/RegressionScenarios.cmake)
