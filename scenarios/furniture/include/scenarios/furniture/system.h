// The furniture system (kind: furniture) behind the scenario core's interface (scenarios/core/scenario_system.h):
// loads scenarios/furniture/*.yaml, runs seeds with FurnitureRunner, writes TUM trajectories per seed and
// report.html.
#pragma once

#include <memory>

#include "scenarios/core/scenario_system.h"

namespace scenarios {

std::unique_ptr<ScenarioSystem> MakeFurnitureSystem();

}  // namespace scenarios
