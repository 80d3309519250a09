#include "scenarios/core/lockstep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace scenarios {

LockstepSchedule::LockstepSchedule(double timestep_s, double duration_s)
    : timestep_s_(timestep_s), total_steps_(static_cast<int>(std::lround(duration_s / timestep_s))) {
  if (!(timestep_s > 0.0) || !(duration_s >= 0.0)) throw std::invalid_argument("LockstepSchedule: bad timestep or duration");
}

int LockstepSchedule::StepsPer(double rate_hz) const {
  return std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz * timestep_s_))));
}

}  // namespace scenarios
