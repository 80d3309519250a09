#include "control/omni_wheel_kinematics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/SVD>

namespace control {

OmniBaseGeometry MakeSymmetricOmniBase(int n_wheels, double base_radius_m, double wheel_radius_m,
                                       double max_wheel_speed_radps, double first_wheel_angle_rad) {
  if (n_wheels < 0) throw std::invalid_argument("MakeSymmetricOmniBase: n_wheels must be >= 0");
  OmniBaseGeometry g;
  g.wheel_radius_m = wheel_radius_m;
  g.max_wheel_speed_radps = max_wheel_speed_radps;
  for (int i = 0; i < n_wheels; ++i) {
    const double a = first_wheel_angle_rad + 2.0 * common::kPi * i / n_wheels;
    g.wheels.push_back({base_radius_m * std::cos(a), base_radius_m * std::sin(a), a + common::kPi / 2.0});
  }
  return g;
}

OmniWheelKinematics::OmniWheelKinematics(OmniBaseGeometry geometry) : geometry_(std::move(geometry)) {
  const auto n = static_cast<Eigen::Index>(geometry_.wheels.size());
  if (n < 3) throw std::invalid_argument("OmniWheelKinematics: need >= 3 wheels, got " + std::to_string(n));
  if (!(geometry_.wheel_radius_m > 0.0))
    throw std::invalid_argument("OmniWheelKinematics: wheel_radius_m must be > 0");
  if (!(geometry_.max_wheel_speed_radps > 0.0))
    throw std::invalid_argument("OmniWheelKinematics: max_wheel_speed_radps must be > 0");

  // Row i: d_i . (v + w z x r_i) / r_wheel, with z x (x, y) = (-y, x).
  jacobian_.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const OmniWheel& w = geometry_.wheels[static_cast<size_t>(i)];
    const double c = std::cos(w.drive_angle_rad), s = std::sin(w.drive_angle_rad);
    jacobian_.row(i) << c, s, w.x_m * s - w.y_m * c;
  }
  jacobian_ /= geometry_.wheel_radius_m;

  const Eigen::JacobiSVD<Eigen::MatrixX3d> svd(jacobian_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::Vector3d sv = svd.singularValues();
  // Relative threshold: a near-singular base would demand huge wheel speeds for some twist.
  if (!(sv(2) > 1e-9 * sv(0)))
    throw std::invalid_argument(
        "OmniWheelKinematics: wheel layout is degenerate (Jacobian rank < 3; some twist cannot be produced)");
  inverse_ = svd.matrixV() * sv.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
}

std::vector<double> OmniWheelKinematics::WheelSpeeds(const common::BodyTwist& t) const {
  const Eigen::VectorXd w = jacobian_ * Eigen::Vector3d(t.vx, t.vy, t.wz);
  return {w.data(), w.data() + w.size()};
}

common::BodyTwist OmniWheelKinematics::Twist(const std::vector<double>& wheel_speeds) const {
  if (static_cast<Eigen::Index>(wheel_speeds.size()) != jacobian_.rows())
    throw std::invalid_argument("OmniWheelKinematics::Twist: expected " + std::to_string(jacobian_.rows()) +
                                " wheel speeds, got " + std::to_string(wheel_speeds.size()));
  const Eigen::Vector3d t =
      inverse_ * Eigen::Map<const Eigen::VectorXd>(wheel_speeds.data(), jacobian_.rows());
  return {t(0), t(1), t(2)};
}

std::vector<double> OmniWheelKinematics::SaturatedWheelSpeeds(const common::BodyTwist& twist,
                                                              double* scale_out) const {
  std::vector<double> speeds = WheelSpeeds(twist);
  double largest = 0.0;
  for (double s : speeds) largest = std::max(largest, std::abs(s));
  const double scale = largest > geometry_.max_wheel_speed_radps ? geometry_.max_wheel_speed_radps / largest : 1.0;
  for (double& s : speeds) s *= scale;
  if (scale_out != nullptr) *scale_out = scale;
  return speeds;
}

}  // namespace control
