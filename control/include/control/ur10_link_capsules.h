// Conservative collision geometry of the AIMM's right arm (paper 002 Sec. 2.1: a UR10 CB3 carrying a parallel
// gripper and a wrist ToF camera): capsules around the UR10 links in UR's DH frames and boxes around the gripper
// in the flange frame (DH frame 6), from the housings of models/robots/aimm.xml. The touch-the-centroid skill
// (Sec. 2.4, control/touch_centroid_skill.h) checks them against the table, the robot's body and the part.
#pragma once

#include <vector>

#include "common/primitive_shape.h"
#include "control/hemisphere_intrusion_checker.h"

namespace control {

// Each capsule contains its housing cylinders of aimm.xml (radius r, axis segment a-b) with margin_m to spare all
// round: radius r + margin, segment ends pulled in by sqrt((r + margin)^2 - r^2) so the rounded ends still cover the
// cylinders' rims. Housings that share a joint axis are merged into one capsule along that axis. In DH frames:
//   name        frame  axis segment of the housings it covers                       housing r
//   pan         1      y1 in [-0.0873, 0]        joint-1 housing (base face to d1)    0.075
//   shoulder    1      z1 in [-0.088, 0.298]     joint-2 housings, inner and outer    0.075
//   upper_arm   2      x2 in [0.027, 0.582] at z2 = 0.220941 (the tube)               0.060
//   elbow       2      z2 in [-0.017, 0.292]     joint-3 housings, outer and inner    0.062
//   forearm     3      x3 in [0.0323, 0.5423] at z3 = 0.049041 (the tube)             0.045
//   wrist_1     4      y4 in [-0.1739, 0]        joint-4 housing (+y4 = joint-4 axis)  0.046
//   wrist_2     5      y5 in [0, 0.1727]         joint-5 housing (-y5 = joint-5 axis)  0.046
//   wrist_3     6      z6 in [-0.1492, 0.025]    joint-6 housing, flange, tool changer 0.0465
// The base (frame 0) never moves and is left out. The pan and shoulder capsules (frame 1) turn only about the
// base axis and the pan one reaches into the arm's own mount: TouchCentroidSkill does not check frame-1 capsules
// against the robot's body (they stay >= 5 cm in front of the mount face; see there).
std::vector<LinkCapsule> Ur10LinkCapsules(double margin_m = 0.005);

// The right arm's gripper in tool0 (= DH frame 6; aimm.xml's `right_tool0`), as boxes exactly the size of the
// model's geoms: nothing is added here, the planner's clearance is the margin.
struct GripperShapes {
  std::vector<common::PrimitiveShape> body;     // housing, ToF bracket, ToF housing
  std::vector<common::PrimitiveShape> fingers;  // jaw_a, finger_a (with pad), jaw_b, finger_b at the opening
};

// Gripper dimensions of aimm.xml.
constexpr double kAimmTcpOffsetM = 0.22;          // right_tcp on tool0's z: the fingertips' midpoint
constexpr double kAimmFingerTravelM = 0.05;       // each finger's slide range [0, 0.05]
constexpr double kAimmPadClosedOffsetM = 0.001;   // pad face off the centre plane at slide 0
constexpr double kAimmFingerBaseZ = 0.12;         // finger bodies start at tool z 0.12 (the housing's face)

// finger_opening_m: each finger's slide (joints right_finger_a / right_finger_b, 0 closed .. 0.05 open); the pads'
// faces are then 2 (finger_opening_m + 0.001) apart. Throws std::invalid_argument outside [0, 0.05].
GripperShapes AimmGripperShapes(double finger_opening_m);

}  // namespace control
