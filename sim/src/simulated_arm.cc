#include "sim/simulated_arm.h"

#include <cmath>
#include <utility>

namespace sim {

SimulatedArm::SimulatedArm(World* world, const std::string& arm_name, ArmServoConfig config)
    : world_(world), handles_(world->Arm(arm_name)), config_(config) {
  if (handles_.joint.size() != 6) {
    throw SceneError(arm_name, "joints", "expected a 6-joint arm, found " + std::to_string(handles_.joint.size()));
  }
}

SimulatedArm::SimulatedArm(World* world, World::ArmHandles handles, ArmServoConfig config)
    : world_(world), handles_(std::move(handles)), config_(config) {
  if (handles_.joint.size() != 6) {
    const char* flange = mj_id2name(world->model(), mjOBJ_BODY, handles_.flange_body);
    throw SceneError(flange ? flange : "arm", "joints",
                     "expected a 6-joint arm, found " + std::to_string(handles_.joint.size()));
  }
}

void SimulatedArm::TeleportTo(const control::JointVector& q) {
  mjData* d = world_->data();
  for (int i = 0; i < 6; ++i) {
    d->qpos[handles_.qpos_adr[i]] = q[i] + offset_[i];
    d->qvel[handles_.dof_adr[i]] = 0.0;
    d->ctrl[handles_.actuator[i]] = q[i] + offset_[i];
  }
  world_->Forward();
}

control::JointVector SimulatedArm::TrueJointPositions() const {
  control::JointVector q;
  for (int i = 0; i < 6; ++i) q[i] = world_->data()->qpos[handles_.qpos_adr[i]];
  return q;
}

void SimulatedArm::ApplyCommand(const control::JointVector& q, const control::JointVector& qd) {
  const mjModel* m = world_->model();
  mjData* d = world_->data();
  for (int i = 0; i < 6; ++i) {
    const int dof = handles_.dof_adr[i];
    d->ctrl[handles_.actuator[i]] = q[i] + offset_[i];
    // Gravity and Coriolis compensation (qfrc_bias of the last step) and feed-forward against the joint
    // damping, which the implicit integrator applies to the absolute joint velocity.
    d->qfrc_applied[dof] = d->qfrc_bias[dof] + m->dof_damping[dof] * qd[i];
  }
}

ArmMoveResult SimulatedArm::Execute(const control::JointMove& move) {
  ArmMoveResult r;
  r.motion_s = move.duration_s;
  const double dt = world_->timestep();
  const int steps = static_cast<int>(std::ceil(move.duration_s / dt));
  for (int k = 1; k <= steps; ++k) {
    const double t = std::min(k * dt, move.duration_s);
    ApplyCommand(move.Position(t), move.Velocity(t));
    if (auto bad = world_->Step()) {
      r.failure = *bad;
      return r;
    }
  }
  const control::JointVector target = move.Position(move.duration_s);
  const int max_settle_steps = static_cast<int>(std::ceil(config_.max_settle_s / dt));
  for (int k = 0;; ++k) {
    const mjData* d = world_->data();
    double err = 0.0, vel = 0.0;
    for (int i = 0; i < 6; ++i) {
      err = std::max(err, std::abs(d->qpos[handles_.qpos_adr[i]] - (target[i] + offset_[i])));
      vel = std::max(vel, std::abs(d->qvel[handles_.dof_adr[i]]));
    }
    if (err <= config_.settle_position_tol_rad && vel <= config_.settle_velocity_tol_radps) {
      r.residual_rad = err;
      r.settle_s = k * dt;
      return r;
    }
    if (k >= max_settle_steps) {
      r.residual_rad = err;
      r.settle_s = k * dt;
      r.failure = "arm did not settle within " + std::to_string(config_.max_settle_s) + " s (joint error " +
                  std::to_string(err) + " rad)";
      return r;
    }
    ApplyCommand(target, control::JointVector::Zero());
    if (auto bad = world_->Step()) {
      r.failure = *bad;
      return r;
    }
  }
}

}  // namespace sim
