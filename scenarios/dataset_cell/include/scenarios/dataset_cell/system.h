// The dataset-cell system (kind: dataset_cell) behind the scenario core's interface
// (scenarios/core/scenario_system.h): loads scenarios/dataset_cell/*.yaml; each case is one seed of the core,
// rendered, labelled and exported into DIR/<case>/ by DatasetRunner; writes label_accuracy.json and
// label_accuracy.html.
#pragma once

#include <memory>

#include "scenarios/core/scenario_system.h"

namespace scenarios {

std::unique_ptr<ScenarioSystem> MakeDatasetCellSystem();

}  // namespace scenarios
