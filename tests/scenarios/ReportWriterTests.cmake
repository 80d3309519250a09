# Tests of the scenario result writers, and report_demo, which writes a report.html from synthetic runs so
# that the page can be looked at without running a scenario. Included by tests/scenarios/CMakeLists.txt.
add_executable(report_writer_test ${CMAKE_CURRENT_LIST_DIR}/report_writer_test.cc)
target_link_libraries(report_writer_test PRIVATE testbed::report GTest::gtest_main testbed_warnings)
# The prefix lets `ctest -R report` select these tests.
gtest_discover_tests(report_writer_test TEST_PREFIX "report_writer.")

add_executable(report_demo ${CMAKE_CURRENT_LIST_DIR}/report_demo.cc)
target_link_libraries(report_demo PRIVATE testbed::report testbed_warnings)

# The wheelchair report page, from a synthetic wheelchair.json; also writes a demo page to look at.
add_executable(wheelchair_report_test ${CMAKE_CURRENT_LIST_DIR}/wheelchair_report_test.cc)
target_link_libraries(wheelchair_report_test PRIVATE testbed::wheelchair_report GTest::gtest_main testbed_warnings)
gtest_discover_tests(wheelchair_report_test TEST_PREFIX "report_writer.")
