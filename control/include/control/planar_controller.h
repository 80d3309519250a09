// Interface for driving a holonomic base to a planar goal from a pose estimate, and the factory that builds the
// controllers a scenario file names. Follows the closed-loop control setup of ref 000 (assistive furniture),
// Sec. V "3) Closed-loop Control": goal and estimate in, body-frame velocity command out, called at 15 Hz.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/planar_pose.h"

namespace control {

struct ControllerOutput {
  common::BodyTwist twist;  // in the ROBOT body frame
  bool goal_reached = false;
  std::string phase;  // "translate", "rotate", "track" (simultaneous), "hold"
};

class PlanarController {
 public:
  virtual ~PlanarController();
  // Called once per control tick. Stateful (phase, hysteresis); Reset() before reusing on a new run.
  virtual ControllerOutput Compute(const common::PlanarPose& estimate_world,
                                   const common::PlanarPose& goal_world) = 0;
  virtual void Reset() = 0;
  virtual std::string name() const = 0;
};

// Bad controller configuration (a scenario-file mistake). `field` is "name" or the offending parameter key, so the
// caller can report file + field.
class ControllerConfigError : public std::invalid_argument {
 public:
  ControllerConfigError(std::string field, const std::string& message);
  std::string field;
};

using ControllerParams = std::map<std::string, double>;

// Keys absent from `params` keep the config struct's defaults; unknown keys and invalid values throw
// ControllerConfigError.
std::unique_ptr<PlanarController> MakePlanarController(const std::string& name, const ControllerParams& params);
std::vector<std::string> PlanarControllerNames();

// Rotates a world-frame planar velocity into the body frame of a robot at `yaw_world` (rotation by -yaw).
common::BodyTwist WorldToBodyTwist(double vx_world, double vy_world, double wz, double yaw_world);

}  // namespace control
