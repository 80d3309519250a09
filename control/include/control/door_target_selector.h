// Which door the smart wheelchair of ref 001 approaches (Sec. 5.2): the user points the chair at a door; the
// selector picks the mapped door nearest the chair's heading, then keeps following it while the semantic map
// refines it (also when its entry merges into another), and hands the approach controller
// (control/door_approach_controller.h) the door's estimate each tick: its centre, and its facing from the
// plane fitted to the depth when the map holds enough normals, else from where the chair first saw it.
// Deployable: map landmarks and odometry in; a door estimate out.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/planar_pose.h"
#include "control/door_approach_controller.h"

namespace control {

// A semantic-map entry as control/ needs it (perception::SemanticMapEntry, in the odometry frame).
struct MapLandmark {
  int id = 0;
  std::string class_name;
  Eigen::Vector3d position_odom = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_odom = Eigen::Vector3d::Zero();  // mean plane normal; zero = none
  int normal_count = 0;                                   // observations that gave a normal
};

struct DoorTargetConfig {
  std::string door_class = "door";
  double pick_bearing_rad = 0.6;  // a door is picked when it lies within this angle of the chair's heading
  double follow_radius_m = 0.6;   // the chosen entry vanished (merged): follow the door entry this close to it
  int min_normals = 3;            // fewer plane normals: face the door from where it was first seen
};

class DoorTargetSelector {
 public:
  explicit DoorTargetSelector(DoorTargetConfig config = {});
  void Reset();

  // After a map update: follow the chosen door, or pick one when none is chosen.
  void Update(const std::vector<MapLandmark>& map, const common::PlanarPose& odom_pose);
  // The chosen door as the approach controller takes it (valid = false when none is chosen or it is not in the
  // map), stamped `stamp`.
  DoorEstimate Door(const std::vector<MapLandmark>& map, double stamp) const;
  // The chosen entry's id, -1 when none.
  int target_id() const { return target_id_; }

 private:
  DoorTargetConfig config_;
  int target_id_ = -1;
  Eigen::Vector3d first_seen_from_ = Eigen::Vector3d::Zero();  // where the chair stood when it picked the door
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();    // the chosen entry's last known mean
};

}  // namespace control
