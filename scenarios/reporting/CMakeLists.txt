# scenarios/reporting: what every system's report pages and data files share: number and JSON formatting, the
# HTML page frame and SVG axis helpers (format.h, html_page.h), and the TUM trajectory writer. No simulator
# dependency, so tools that only read or write results can link it alone.
find_package(nlohmann_json 3 REQUIRED)

add_library(testbed_reporting STATIC
  src/format.cc
  src/html_page.cc
  src/tum.cc
  src/sweep_page.cc
)
add_library(testbed::reporting ALIAS testbed_reporting)
target_include_directories(testbed_reporting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(testbed_reporting
  PUBLIC testbed::scenario_core testbed::common nlohmann_json::nlohmann_json
  PRIVATE testbed_warnings)
