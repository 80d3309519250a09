# scenarios/wheelchair: the smart wheelchair system (ref 001): door and handle detection, median box depth, SORT,
# semantic map and the door approach, scored against ground truth. Config and loader, runner, scoring (plain data
# in, numbers out), MOTChallenge files, report page, and its ScenarioSystem.
testbed_add_scenario_system(NAME wheelchair KIND wheelchair FACTORY scenarios::MakeWheelchairSystem
  SOURCES
    src/config.cc
    src/scoring.cc
    src/linear_sum_assignment.cc
    src/mot_challenge.cc
    src/runner.cc
    src/report_page.cc
    src/system.cc
)
