// A convex collision primitive (box, cylinder, sphere, capsule) posed in its owner's frame: the common currency
// in which sim/ hands a part's CAD primitives to control/ and control/ describes the robot, the table and the
// gripper for its clearance checks (paper 002 Sec. 2.4, the touch-the-centroid skill). Plain data, Eigen only.
#pragma once

#include <string>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace common {

enum class PrimitiveType { kBox, kCylinder, kSphere, kCapsule };

// Cylinders and capsules have their axis along the shape frame's z, centred on its origin (MuJoCo's convention).
struct PrimitiveShape {
  std::string name;
  PrimitiveType type = PrimitiveType::kBox;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // X_owner_shape
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();      // box: half extents along the shape's x, y, z
  double radius_m = 0.0;                                    // cylinder, sphere, capsule
  double half_length_m = 0.0;  // cylinder: half its height; capsule: half the segment, caps not included

  static PrimitiveShape Box(std::string name, const Eigen::Isometry3d& pose, const Eigen::Vector3d& half_size) {
    PrimitiveShape s;
    s.name = std::move(name);
    s.type = PrimitiveType::kBox;
    s.pose = pose;
    s.half_size = half_size;
    return s;
  }
  static PrimitiveShape Cylinder(std::string name, const Eigen::Isometry3d& pose, double radius_m,
                                 double half_length_m) {
    PrimitiveShape s;
    s.name = std::move(name);
    s.type = PrimitiveType::kCylinder;
    s.pose = pose;
    s.radius_m = radius_m;
    s.half_length_m = half_length_m;
    return s;
  }
  static PrimitiveShape Sphere(std::string name, const Eigen::Isometry3d& pose, double radius_m) {
    PrimitiveShape s;
    s.name = std::move(name);
    s.type = PrimitiveType::kSphere;
    s.pose = pose;
    s.radius_m = radius_m;
    return s;
  }
  static PrimitiveShape Capsule(std::string name, const Eigen::Isometry3d& pose, double radius_m,
                                double half_length_m) {
    PrimitiveShape s = Cylinder(std::move(name), pose, radius_m, half_length_m);
    s.type = PrimitiveType::kCapsule;
    return s;
  }

  // Half extents of the shape's own axis-aligned bounding box (in the shape frame).
  Eigen::Vector3d LocalHalfExtents() const {
    switch (type) {
      case PrimitiveType::kBox: return half_size;
      case PrimitiveType::kSphere: return Eigen::Vector3d::Constant(radius_m);
      case PrimitiveType::kCylinder: return Eigen::Vector3d(radius_m, radius_m, half_length_m);
      case PrimitiveType::kCapsule: return Eigen::Vector3d(radius_m, radius_m, half_length_m + radius_m);
    }
    return Eigen::Vector3d::Zero();
  }
};

}  // namespace common
