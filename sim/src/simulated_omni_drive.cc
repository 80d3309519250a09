#include "sim/simulated_omni_drive.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace sim {

control::OmniBaseGeometry OmniGeometryFromModel(const World& world, const std::string& robot,
                                                double max_wheel_speed_radps) {
  const mjModel* m = world.model();
  const int body = world.BodyId(robot);
  control::OmniBaseGeometry g;
  g.max_wheel_speed_radps = max_wheel_speed_radps;
  for (int i = 0;; ++i) {
    const std::string site = robot + "/wheel_" + std::to_string(i);
    const int s = mj_name2id(m, mjOBJ_SITE, site.c_str());
    if (s < 0) break;
    if (m->site_bodyid[s] != body) throw SceneError(robot, site, "wheel site must sit on the robot's root body");
    const double x = m->site_pos[3 * s], y = m->site_pos[3 * s + 1];
    g.wheels.push_back({x, y, std::atan2(y, x) + M_PI / 2});  // omni wheels roll tangentially
    const std::string geom = site + "_geom";
    const int gid = mj_name2id(m, mjOBJ_GEOM, geom.c_str());
    if (gid < 0) throw SceneError(robot, geom, "wheel geom missing (its radius is the wheel radius)");
    g.wheel_radius_m = m->geom_size[3 * gid];
  }
  if (g.wheels.size() < 3) throw SceneError(robot, "wheel_i sites", "an omni base needs at least 3 wheels");
  return g;
}

SimulatedOmniDrive::SimulatedOmniDrive(const World& world, const std::string& robot, OmniMotorConfig config)
    : handles_(world.Robot(robot)),
      config_(config),
      geometry_(OmniGeometryFromModel(world, robot, config.max_wheel_speed_radps)) {
  // Wheel i at p_i rolling along d_i: the contact point's velocity v + wz (-y_i, x_i) has the component
  // r * omega_i along d_i.
  Eigen::MatrixX3d rolling(static_cast<Eigen::Index>(geometry_.wheels.size()), 3);
  for (size_t i = 0; i < geometry_.wheels.size(); ++i) {
    const auto& w = geometry_.wheels[i];
    const double c = std::cos(w.drive_angle_rad), s = std::sin(w.drive_angle_rad);
    rolling.row(static_cast<Eigen::Index>(i)) << c, s, w.x_m * s - w.y_m * c;
  }
  rolling_.compute(rolling);
  if (rolling_.rank() < 3) {
    throw SceneError(robot, "wheel_i sites", "the wheel layout cannot produce every twist (degenerate drive directions)");
  }
  Reset();
}

void SimulatedOmniDrive::Reset() {
  command_.assign(geometry_.wheels.size(), 0.0);
  actual_ = command_;
}

void SimulatedOmniDrive::CommandWheelSpeeds(const std::vector<double>& w) {
  if (w.size() != command_.size()) throw std::invalid_argument("wheel speed command has the wrong size");
  for (size_t i = 0; i < w.size(); ++i) {
    command_[i] = std::clamp(w[i], -config_.max_wheel_speed_radps, config_.max_wheel_speed_radps);
  }
}

void SimulatedOmniDrive::Apply(World& world, double dt) {
  const double alpha = 1.0 - std::exp(-dt / config_.time_constant_s);
  for (size_t i = 0; i < actual_.size(); ++i) actual_[i] += alpha * (command_[i] - actual_[i]);
  // The twist the wheels' rolling imposes (least squares when more than three wheels disagree).
  Eigen::VectorXd rim(static_cast<Eigen::Index>(actual_.size()));
  for (size_t i = 0; i < actual_.size(); ++i) rim(static_cast<Eigen::Index>(i)) = geometry_.wheel_radius_m * actual_[i];
  const Eigen::Vector3d twist = rolling_.solve(rim);
  const common::BodyTwist t{twist(0), twist(1), twist(2)};
  mjData* d = world.data();
  const double yaw = d->qpos[handles_.qpos_adr[2]];
  const double c = std::cos(yaw), s = std::sin(yaw);
  d->ctrl[handles_.actuator[0]] = c * t.vx - s * t.vy;  // the planar joints move in world axes
  d->ctrl[handles_.actuator[1]] = s * t.vx + c * t.vy;
  d->ctrl[handles_.actuator[2]] = t.wz;
}

}  // namespace sim
