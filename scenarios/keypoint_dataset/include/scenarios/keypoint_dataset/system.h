// The keypoint-dataset system (kind: keypoint_dataset): renders and labels a training or held-out set, and with
// `evaluate` scores a learned detector on it (scenarios/keypoint_dataset/config.h).
#pragma once

#include <memory>

#include "scenarios/core/scenario_system.h"

namespace scenarios {

std::unique_ptr<ScenarioSystem> MakeKeypointDatasetSystem();

}  // namespace scenarios
