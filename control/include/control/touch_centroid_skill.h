// Touch-the-centroid skill of the AIMM's right arm (paper 002 Sec. 2.4 and 4): from the part's estimated pose it
// computes the approach, pre-contact, contact and retreat poses ("the grasping task [is] successful if the gripper
// is able to touch the centroid of the object"), solves the UR10's inverse kinematics on one consistent branch and
// checks every waypoint and the joint-linear moves between them against the table, the robot's body and the part
// (Bullet GJK/EPA: link capsules and gripper boxes of control/ur10_link_capsules.h).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/primitive_shape.h"
#include "control/joint_move.h"
#include "control/joint_trajectory.h"
#include "control/ur5_kinematics.h"

namespace control {

struct TouchCentroidConfig {
  double approach_height_m = 0.15;     // TCP above the centroid, along the table normal, at `approach`
  double precontact_height_m = 0.03;   // ... at `pre_contact`: the descent from here to contact is slow
  double retreat_height_m = 0.15;      // ... at `retreat`
  double finger_open_m = 0.05;         // each finger's slide while approaching (0..0.05; pads 2 (x + 1 mm) apart)
  double tcp_offset_m = 0.22;          // TCP on tool0's z (aimm.xml right_tcp)
  double yaw_step_rad = common::kPi / 12;  // spacing of the yaws about the approach axis that are tried
  double clearance_m = 0.005;          // a pair closer than this (Bullet distance) counts as a collision
  // Moves are sampled so that no point of the arm or gripper travels more than this between samples (a bound
  // from each joint's lever arm), ends included.
  double motion_step_m = 0.005;
  // Consecutive waypoints of the descent and retreat whose IK solutions differ by more than this in any joint
  // are a branch flip (near a singularity): the candidate is rejected rather than swung through.
  double max_waypoint_joint_change_rad = 1.0;
  // The table is a box under the estimated plane: `table_thickness_m` deep, +-table_half_extent_m around the
  // centroid's foot point (generous: the real edge is not estimated).
  double table_thickness_m = 0.2;
  double table_half_extent_m = 1.5;
  bool check_move_from_current = true;  // also check the move q_current -> approach
  double capsule_margin_m = 0.005;      // Ur10LinkCapsules margin around the housings
  JointLimits limits;                   // default +-2 pi (aimm.xml's UR10 joints are +-360 deg)
  // Throws std::invalid_argument naming the field for a value out of range (heights > 0 with approach >
  // pre-contact, finger_open_m in [0, 0.05], positive steps, clearance >= 0, lower <= upper).
  void Validate() const;
};

struct TouchCentroidInput {
  Eigen::Isometry3d X_armbase_part = Eigen::Isometry3d::Identity();  // ESTIMATED part pose, arm DH base frame
  Eigen::Vector3d centroid_part = Eigen::Vector3d::Zero();           // centre of mass in the part frame
  std::vector<common::PrimitiveShape> part_shapes;                   // part frame (its CAD model)
  // Estimated table top n.p + d = 0 in the arm base frame, n pointing up (away from the table); n need not be unit.
  Eigen::Vector4d table_plane_armbase = Eigen::Vector4d(0, 0, 1, 0);
  // The robot's own body (base, torso column, shoulder block, mounts) in the arm base frame, fixed during the
  // skill; the caller composes them with the current torso lift and rotation. Checked against the links from
  // frame 2 on and the gripper (frame-1 capsules only spin about the base axis, in front of the mount).
  std::vector<common::PrimitiveShape> robot_shapes;
  JointVector q_current = JointVector::Zero();
};

struct TouchWaypoint {
  std::string name;                    // approach, pre_contact, contact, close, retreat
  Eigen::Isometry3d X_armbase_tcp = Eigen::Isometry3d::Identity();
  JointVector q = JointVector::Zero();
  double finger_opening_m = 0.0;       // each finger's slide at this waypoint
};

enum class TouchPlanStatus { kOk, kUnreachable, kInCollision };
const char* ToString(TouchPlanStatus s);

struct TouchPlan {
  TouchPlanStatus status = TouchPlanStatus::kUnreachable;
  std::string reason;  // empty when kOk
  // approach, pre_contact, contact (fingers open around the centroid), close (same joints, fingers closed to the
  // part's width along the closing axis: the only state where the fingers may touch it), retreat (open again).
  std::vector<TouchWaypoint> waypoints;
  double yaw_rad = 0.0;  // tool x about the table normal, from the part's x axis projected on the table
  double closing_width_m = 0.0;   // part's extent along the fingers' closing axis (through the centroid's line)
  // The smallest Bullet distance of any checked pair at any checked state of the chosen plan (kOk), or of the
  // violating pair (kInCollision), negative for penetration.
  double min_clearance_m = 0.0;
  std::string min_clearance_pair;  // "robot piece vs obstacle", e.g. "finger_a vs part:block"
  std::string failed_at;           // kInCollision: the waypoint or move, e.g. "contact", "approach -> pre_contact"
  int candidates_tried = 0;        // (yaw, IK branch) pairs that were reachable and collision-checked
};

TouchPlan PlanTouchCentroid(const TouchCentroidInput& input, const TouchCentroidConfig& config);

// The joint-linear moves that execute a kOk plan from q_current: current -> approach -> pre_contact -> contact,
// a zero-length move at contact while the gripper closes, then contact -> retreat (the UR's movej, timed by
// PlanJointMove under `limits`). Throws std::invalid_argument for a plan that is not kOk.
std::vector<JointMove> TouchPlanMoves(const TouchPlan& plan, const JointVector& q_current, const MotionLimits& limits,
                                      const DhParameters& dh = DhParameters::Ur10());

}  // namespace control
