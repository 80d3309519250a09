# Wheelchair scoring (ref 001: door/handle detection, median depth, SORT tracking, semantic map, odometry drift):
# plain data in, numbers out. Included by scenarios/CMakeLists.txt; no simulator dependency, so offline tools and
# the wheelchair scenarios can link it alone. The MOTChallenge files of the tracking (mot_challenge) and the
# py-motmetrics assignment (linear_sum_assignment) live here too: they speak MotFrame and serve ScoreMot.
add_library(testbed_wheelchair_scoring STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/wheelchair_scoring.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/linear_sum_assignment.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/mot_challenge.cc)
add_library(testbed::wheelchair_scoring ALIAS testbed_wheelchair_scoring)
target_include_directories(testbed_wheelchair_scoring PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(testbed_wheelchair_scoring
  PUBLIC testbed::perception testbed::common Eigen3::Eigen
  PRIVATE testbed_warnings)
