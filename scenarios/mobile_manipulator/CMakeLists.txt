# scenarios/mobile_manipulator: the AIMM of paper 002 in the workshop. This step: accurate docking on the station's
# ArUco marker from the envelope's starts (docking camera -> marker pose -> docking law -> swerve kinematics -> wheel
# servos), scored against the true docked pose. Config and loader, runner, scoring, report page, and its ScenarioSystem.
testbed_add_scenario_system(NAME mobile_manipulator KIND mobile_manipulator FACTORY scenarios::MakeMobileManipulatorSystem
  SOURCES
    src/config.cc
    src/scoring.cc
    src/runner.cc
    src/unmapped_obstacles.cc
    src/report_page.cc
    src/system.cc
    src/hand_eye_task.cc
    src/fetch_part.cc
    src/behaviour_config.cc
    src/behaviour_diagram.cc
)
