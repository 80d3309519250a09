include(${CMAKE_CURRENT_SOURCE_DIR}/ReportWriterTests.cmake)
