// The mobile-manipulator system (kind: mobile_manipulator, paper 002's AIMM) behind the scenario core's interface
// (scenarios/core/scenario_system.h): loads scenarios/mobile_manipulator/aimm/*.yaml, runs seeds with
// MobileManipulatorRunner, writes TUM trajectories per seed, aimm.json and report.html (the envelope map beside the
// reference's failure region, the docking paths, the criteria).
#pragma once

#include <memory>

#include "scenarios/core/scenario_system.h"

namespace scenarios {

std::unique_ptr<ScenarioSystem> MakeMobileManipulatorSystem();

}  // namespace scenarios
