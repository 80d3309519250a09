# Scenario result writers: summary.json, runs.jsonl, TUM trajectories, junit.xml and report.html
# (shared/CONVENTIONS.md, Outputs). Included by scenarios/CMakeLists.txt; no simulator dependency, so tools
# that only read results can link it alone.
find_package(nlohmann_json 3 REQUIRED)

# src/report_html.{h,cc}: internal pieces of the three HTML pages (report.html, label_accuracy.html,
# wheelchair.html); the page libraries below include it by relative path.
add_library(testbed_report STATIC ${CMAKE_CURRENT_LIST_DIR}/src/report_writer.cc ${CMAKE_CURRENT_LIST_DIR}/src/report_html.cc)
add_library(testbed::report ALIAS testbed_report)
target_include_directories(testbed_report PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(testbed_report
  PUBLIC nlohmann_json::nlohmann_json testbed::common
  PRIVATE testbed_warnings)

# Label accuracy page of dataset scenarios (label_accuracy.json -> label_accuracy.html), in report.html's style.
add_library(testbed_label_report STATIC ${CMAKE_CURRENT_LIST_DIR}/src/label_accuracy_report.cc)
add_library(testbed::label_report ALIAS testbed_label_report)
target_include_directories(testbed_label_report PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(testbed_label_report
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE testbed::report testbed_warnings)

# Report page of the wheelchair scenarios (wheelchair.json -> wheelchair.html), in report.html's style.
add_library(testbed_wheelchair_report STATIC ${CMAKE_CURRENT_LIST_DIR}/src/wheelchair_report.cc)
add_library(testbed::wheelchair_report ALIAS testbed_wheelchair_report)
target_include_directories(testbed_wheelchair_report PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(testbed_wheelchair_report
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE testbed::report testbed_warnings)
