# scenarios/furniture: the furniture system (ref 000): omni robots carrying furniture in the living room, tracked
# by the fixed Kinect. Config and loader, runner, scoring, report page, and its ScenarioSystem.
testbed_add_scenario_system(NAME furniture KIND furniture FACTORY scenarios::MakeFurnitureSystem
  SOURCES
    src/config.cc
    src/runner.cc
    src/scoring.cc
    src/report_page.cc
    src/system.cc
)
