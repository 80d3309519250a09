// Plain message types of the arm: a six-joint configuration and a time-parameterised joint move, what a planner
// (control/joint_move.h) hands to a joint controller (the UR's movej, or sim/simulated_arm.h). Types only: no
// algorithm, no dependency but Eigen, so the simulator executes moves without linking the planners.
#pragma once

#include <Eigen/Core>

namespace control {

using JointVector = Eigen::Matrix<double, 6, 1>;

// q(s) = q0 + s (q1 - q0), s in [0, 1], with a trapezoidal s(t) (triangular when cruise speed is never reached):
// accelerate at `accel`, cruise at `cruise_rate`, decelerate at `accel`; at rest at both ends.
struct JointMove {
  JointVector q0 = JointVector::Zero();
  JointVector q1 = JointVector::Zero();
  double duration_s = 0.0;
  double cruise_rate = 0.0;  // peak ds/dt, 1/s
  double accel = 0.0;        // |d2s/dt2| while accelerating or decelerating, 1/s^2

  // s(t), clamped to [0, 1] outside [0, duration_s].
  double PathParameter(double t) const {
    if (duration_s <= 0.0 || t >= duration_s) return 1.0;
    if (t <= 0.0) return 0.0;
    const double t_ramp = cruise_rate / accel;
    if (t < t_ramp) return 0.5 * accel * t * t;
    if (t <= duration_s - t_ramp) return 0.5 * accel * t_ramp * t_ramp + cruise_rate * (t - t_ramp);
    const double left = duration_s - t;
    return 1.0 - 0.5 * accel * left * left;
  }
  // ds/dt.
  double PathRate(double t) const {
    if (duration_s <= 0.0 || t <= 0.0 || t >= duration_s) return 0.0;
    const double t_ramp = cruise_rate / accel;
    if (t < t_ramp) return accel * t;
    if (t <= duration_s - t_ramp) return cruise_rate;
    return accel * (duration_s - t);
  }
  // q0 before t = 0, exactly q1 from t = duration_s on.
  JointVector Position(double t) const {
    if (t >= duration_s) return q1;
    return q0 + PathParameter(t) * (q1 - q0);
  }
  JointVector Velocity(double t) const { return PathRate(t) * (q1 - q0); }
};

}  // namespace control
