#include "build_info.h"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <opencv2/core/version.hpp>
#include <string>

#include "scenarios/core/scenario_runner.h"

namespace scenarios::cli {

nlohmann::json BuildInfo() {
  return {{"revision", BuildRevision()},
          {"mujoco", mj_versionString()},
          {"opencv", CV_VERSION},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION)},
          {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) +
                                "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
          {"compiler", __VERSION__}};
}

}  // namespace scenarios::cli
