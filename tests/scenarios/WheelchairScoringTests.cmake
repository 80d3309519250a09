# Wheelchair scoring on hand-built frames, samples and maps whose answers are worked out by hand.
add_executable(wheelchair_scoring_test ${CMAKE_CURRENT_LIST_DIR}/wheelchair_scoring_test.cc)
target_link_libraries(wheelchair_scoring_test PRIVATE testbed::wheelchair_scoring GTest::gtest_main testbed_warnings)
gtest_discover_tests(wheelchair_scoring_test TEST_PREFIX "scenarios.")
