#include "control/swerve_odometry.h"

#include <cmath>
#include <stdexcept>

namespace control {

const common::PlanarPose& SwerveOdometry::Update(const std::array<SwerveModuleState, kSwerveModuleCount>& measured,
                                                 double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt)) throw std::invalid_argument("SwerveOdometry: dt must be >= 0 and finite");
  twist_ = kinematics_.Forward(measured);
  const double yaw_mid = pose_.yaw + 0.5 * twist_.wz * dt;
  const double c = std::cos(yaw_mid), s = std::sin(yaw_mid);
  pose_.x += (c * twist_.vx - s * twist_.vy) * dt;
  pose_.y += (s * twist_.vx + c * twist_.vy) * dt;
  pose_.yaw = common::WrapAngle(pose_.yaw + twist_.wz * dt);
  return pose_;
}

}  // namespace control
