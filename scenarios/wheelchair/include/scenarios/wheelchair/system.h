// The wheelchair system (kind: wheelchair) behind the scenario core's interface (scenarios/core/scenario_system.h):
// loads scenarios/wheelchair/*.yaml, runs seeds with WheelchairRunner, writes TUM trajectories per seed (truth,
// T265, wheel odometry), wheelchair.json and report.html.
#pragma once

#include <memory>

#include "scenarios/core/scenario_system.h"

namespace scenarios {

std::unique_ptr<ScenarioSystem> MakeWheelchairSystem();

}  // namespace scenarios
