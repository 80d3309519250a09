# Shared test support: the gtest main of every test that runs MuJoCo (fails a test on any MuJoCo warning).
add_library(testbed_mujoco_gtest_main STATIC mujoco_gtest_main.cc)
add_library(testbed::mujoco_gtest_main ALIAS testbed_mujoco_gtest_main)
target_include_directories(testbed_mujoco_gtest_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(testbed_mujoco_gtest_main PUBLIC GTest::gtest testbed_mujoco PRIVATE testbed::common testbed_warnings)
