#include "control/door_target_selector.h"

#include <cmath>

namespace control {

DoorTargetSelector::DoorTargetSelector(DoorTargetConfig config) : config_(std::move(config)) {}

void DoorTargetSelector::Reset() {
  target_id_ = -1;
  first_seen_from_.setZero();
  last_position_.setZero();
}

void DoorTargetSelector::Update(const std::vector<MapLandmark>& map, const common::PlanarPose& odom) {
  const MapLandmark* held = nullptr;
  for (const auto& e : map) {
    if (e.id == target_id_) held = &e;
  }
  if (held) {
    last_position_ = held->position_odom;
  } else if (target_id_ >= 0) {
    // The held entry merged into an older one (or was forgotten): follow the entry now at its place, keeping the
    // approach direction it was first seen from.
    target_id_ = -1;
    double nearest = config_.follow_radius_m;
    for (const auto& e : map) {
      if (e.class_name != config_.door_class || (e.position_odom - last_position_).norm() > nearest) continue;
      nearest = (e.position_odom - last_position_).norm();
      target_id_ = e.id;
    }
  }
  if (target_id_ < 0) {
    // The door the user points the chair at: the mapped door nearest the chair's heading.
    double best = config_.pick_bearing_rad;
    for (const auto& e : map) {
      if (e.class_name != config_.door_class) continue;
      const double bearing = std::abs(common::AngleDiff(
          std::atan2(e.position_odom.y() - odom.y, e.position_odom.x() - odom.x), odom.yaw));
      if (bearing < best) {
        best = bearing;
        target_id_ = e.id;
        last_position_ = e.position_odom;
        first_seen_from_ = Eigen::Vector3d(odom.x, odom.y, 0.0);
      }
    }
  }
}

DoorEstimate DoorTargetSelector::Door(const std::vector<MapLandmark>& map, double stamp) const {
  DoorEstimate door;
  for (const auto& e : map) {
    if (e.id != target_id_) continue;
    door = DoorFromMapEntry(e.position_odom, first_seen_from_);
    // Prefer the door plane fitted to the depth: the direction it was first seen from is off by the angle of the
    // chair's offset from the door's axis, and that error would remain at the stop pose.
    const Eigen::Vector2d n = e.normal_odom.head<2>();
    if (e.normal_count >= config_.min_normals && n.norm() > 0.5) {
      door.normal_odom = n.normalized();
      if (door.normal_odom.dot(first_seen_from_.head<2>() - e.position_odom.head<2>()) < 0) door.normal_odom *= -1.0;
    }
    door.stamp = stamp;
  }
  return door;
}

}  // namespace control
