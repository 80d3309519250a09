// The build's revision and the versions of the libraries that shape a run's numbers, for replay bundles
// (scenarios/core/scenario_runner.h, ReplayContext): what someone reproducing a failure needs to match.
#pragma once

#include <nlohmann/json.hpp>

namespace scenarios::cli {

// {"revision", "mujoco", "opencv", "eigen", "nlohmann_json", "compiler"}.
nlohmann::json BuildInfo();

}  // namespace scenarios::cli
