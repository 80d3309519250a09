// report.html of a keypoint dataset: what the set holds, the detector's scores per class beside the reference's
// (paper 000 Table I), example images with their labels, and the images the detector did worst on.
#pragma once

#include <vector>

#include "perception/types.h"
#include "scenarios/core/output_dir.h"
#include "scenarios/core/run_record.h"
#include "scenarios/keypoint_dataset/config.h"
#include "scenarios/keypoint_dataset/scoring.h"

namespace scenarios {

// `images` and `ids` (their seeds) in seed order; the image files are read from the staged images/ folder.
void WriteKeypointDatasetPage(const KeypointDatasetConfig& config, const std::vector<perception::KeypointModel>& classes,
                              const ScenarioSummary& summary, const std::vector<const EvaluatedImage*>& images,
                              const std::vector<int>& ids, bool evaluated, const OutputDir& out);

}  // namespace scenarios
