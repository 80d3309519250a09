// Shared validation for the controller config structs (private to the library).
#pragma once

#include <cmath>
#include <string>

#include "control/planar_controller.h"

namespace control {

// `!(value > 0)` also rejects NaN.
inline void RequirePositive(const char* key, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw ControllerConfigError(key, std::string(key) + " must be a positive finite number, got " +
                                         std::to_string(value));
}

inline void RequireRetriggerFactor(double value) {
  if (!(value >= 1.0) || !std::isfinite(value))
    throw ControllerConfigError("retrigger_factor",
                                "retrigger_factor must be >= 1 (1 = no hysteresis), got " + std::to_string(value));
}

}  // namespace control
