#include "control/planar_controller.h"

#include <cmath>
#include <utility>

#include "control/proportional_holonomic.h"
#include "control/translate_then_rotate.h"

namespace control {
namespace {

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

using ParamTable = std::vector<std::pair<std::string, double*>>;

// Writes `params` into the config fields of `table`; a key the table does not know is a typo, never ignored.
void ApplyParams(const std::string& controller, const ControllerParams& params, const ParamTable& table) {
  for (const auto& [key, value] : params) {
    double* target = nullptr;
    for (const auto& [name, field] : table)
      if (name == key) target = field;
    if (target == nullptr) {
      std::vector<std::string> keys;
      for (const auto& entry : table) keys.push_back(entry.first);
      throw ControllerConfigError(key, "unknown parameter '" + key + "' for controller '" + controller +
                                           "'; valid parameters: " + JoinNames(keys));
    }
    *target = value;
  }
}

}  // namespace

PlanarController::~PlanarController() = default;

ControllerConfigError::ControllerConfigError(std::string field_name, const std::string& message)
    : std::invalid_argument(message), field(std::move(field_name)) {}

common::BodyTwist WorldToBodyTwist(double vx_world, double vy_world, double wz, double yaw_world) {
  const double c = std::cos(yaw_world), s = std::sin(yaw_world);
  return {c * vx_world + s * vy_world, -s * vx_world + c * vy_world, wz};
}

std::vector<std::string> PlanarControllerNames() { return {"translate_then_rotate", "proportional_holonomic"}; }

std::unique_ptr<PlanarController> MakePlanarController(const std::string& name, const ControllerParams& params) {
  if (name == "translate_then_rotate") {
    TranslateThenRotateConfig c;
    ApplyParams(name, params,
                {{"linear_speed_mps", &c.linear_speed_mps},
                 {"angular_speed_radps", &c.angular_speed_radps},
                 {"position_tolerance_m", &c.position_tolerance_m},
                 {"yaw_tolerance_rad", &c.yaw_tolerance_rad},
                 {"retrigger_factor", &c.retrigger_factor}});
    return std::make_unique<TranslateThenRotate>(c);
  }
  if (name == "proportional_holonomic") {
    ProportionalHolonomicConfig c;
    ApplyParams(name, params,
                {{"kp_xy", &c.kp_xy},
                 {"kp_yaw", &c.kp_yaw},
                 {"max_speed_mps", &c.max_speed_mps},
                 {"max_yaw_rate_radps", &c.max_yaw_rate_radps},
                 {"position_tolerance_m", &c.position_tolerance_m},
                 {"yaw_tolerance_rad", &c.yaw_tolerance_rad},
                 {"retrigger_factor", &c.retrigger_factor}});
    return std::make_unique<ProportionalHolonomic>(c);
  }
  throw ControllerConfigError("name", "unknown controller '" + name +
                                          "'; valid controllers: " + JoinNames(PlanarControllerNames()));
}

}  // namespace control
