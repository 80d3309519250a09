// Ground-plane pose and angle helpers shared by perception/, control/ and the scorers.
// Convention (shared/CONVENTIONS.md): world z up, yaw about +z, wrapped to (-pi, pi].
#pragma once

#include <cmath>

namespace common {

constexpr double kPi = 3.14159265358979323846;

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

// Signed shortest difference a - b, wrapped to (-pi, pi].
inline double AngleDiff(double a, double b) { return WrapAngle(a - b); }

inline double RadToDeg(double r) { return r * 180.0 / kPi; }
inline double DegToRad(double d) { return d * kPi / 180.0; }

// Pose of an object on the ground plane, in the world frame.
struct PlanarPose {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad, (-pi, pi]
};

// Velocity of a body expressed in its own frame (x forward, y left).
struct BodyTwist {
  double vx = 0.0;  // m/s
  double vy = 0.0;  // m/s
  double wz = 0.0;  // rad/s
};

}  // namespace common
