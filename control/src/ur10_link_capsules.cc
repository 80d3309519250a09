#include "control/ur10_link_capsules.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace control {
namespace {

// The capsule of radius r + margin around the cylinder of radius r on segment a-b: the capsule's end sphere
// centred h inside the cylinder's end face reaches its rim when h^2 + r^2 = (r + margin)^2.
LinkCapsule AroundCylinder(std::string name, int frame, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
                           double margin) {
  const double R = r + margin;
  const double inset = std::sqrt(R * R - r * r);
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  LinkCapsule c;
  c.name = std::move(name);
  c.frame = frame;
  c.radius_m = R;
  if (length <= 2.0 * inset) {
    // Too short for the inset: one sphere at the middle, large enough for the rims.
    c.a = c.b = 0.5 * (a + b);
    c.radius_m = std::max(R, std::hypot(r, 0.5 * length));
    return c;
  }
  const Eigen::Vector3d u = axis / length;
  c.a = a + inset * u;
  c.b = b - inset * u;
  return c;
}

}  // namespace

std::vector<LinkCapsule> Ur10LinkCapsules(double margin_m) {
  if (!(margin_m >= 0.0) || !std::isfinite(margin_m))
    throw std::invalid_argument("Ur10LinkCapsules: margin_m must be >= 0, got " + std::to_string(margin_m));
  using V = Eigen::Vector3d;
  const double m = margin_m;
  return {
      AroundCylinder("pan", 1, V(0, -0.0873, 0), V(0, 0, 0), 0.075, m),
      AroundCylinder("shoulder", 1, V(0, 0, -0.088), V(0, 0, 0.298), 0.075, m),
      AroundCylinder("upper_arm", 2, V(0.582, 0, 0.220941), V(0.027, 0, 0.220941), 0.060, m),
      AroundCylinder("elbow", 2, V(0, 0, -0.017), V(0, 0, 0.292), 0.062, m),
      AroundCylinder("forearm", 3, V(0.5423, 0, 0.049041), V(0.0323, 0, 0.049041), 0.045, m),
      AroundCylinder("wrist_1", 4, V(0, -0.1739, 0), V(0, 0, 0), 0.046, m),
      AroundCylinder("wrist_2", 5, V(0, 0, 0), V(0, 0.1727, 0), 0.046, m),
      AroundCylinder("wrist_3", 6, V(0, 0, -0.1492), V(0, 0, 0.025), 0.0465, m),
  };
}

GripperShapes AimmGripperShapes(double finger_opening_m) {
  if (!(finger_opening_m >= 0.0 && finger_opening_m <= kAimmFingerTravelM))
    throw std::invalid_argument("AimmGripperShapes: finger_opening_m must be in [0, 0.05], got " +
                                std::to_string(finger_opening_m));
  auto at = [](double x, double y, double z) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() << x, y, z;
    return X;
  };
  using common::PrimitiveShape;
  using V = Eigen::Vector3d;
  GripperShapes g;
  g.body = {
      PrimitiveShape::Box("gripper_housing", at(0, 0, 0.0725), V(0.05, 0.065, 0.0475)),
      PrimitiveShape::Box("tof_bracket", at(0.065, 0, 0.04), V(0.02, 0.03, 0.005)),
      PrimitiveShape::Box("tof_housing", at(0.10, 0, 0.0685), V(0.02, 0.051, 0.0315)),
  };
  // Finger a slides along +y, b along -y (aimm.xml right_finger_a / _b). The finger box covers the finger geom
  // (y 0.005..0.017 off the slide) and its pad (y 0.001..0.005) from the body origin (z 0.12) to the tip (0.22).
  const double o = finger_opening_m;
  const double z0 = kAimmFingerBaseZ;
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "a" : "b";
    g.fingers.push_back(PrimitiveShape::Box("jaw_" + s, at(0, side * (o + 0.016), z0 + 0.008), V(0.016, 0.015, 0.008)));
    g.fingers.push_back(PrimitiveShape::Box("finger_" + s, at(0, side * (o + 0.009), z0 + 0.05), V(0.01, 0.008, 0.05)));
  }
  return g;
}

}  // namespace control
