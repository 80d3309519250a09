// The autonomous industrial mobile manipulator of paper 002 (models/robots/aimm.xml) against the model contract of
// docs/mobile_manipulator_design.md: it compiles alone and spliced into scenes/living_room.xml without warnings, rests
// on its four swerve wheels, drives straight, sideways and on the spot under the wheel commands the swerve kinematics
// give, tracks steering ramps, lifts and turns its torso, its UR10 arms follow UR's DH product, the right arm reaches a
// table top in front of the robot tool-down, the gripper closes on a part, the Sick scan planes clear the robot, and the
// three cameras see what they are for. The robot is spliced into the scene text here (its body, assets and actuators),
// as a composer would add it; PNGs from its cameras and an overview are written to /tmp for inspection.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/ur10_link_capsules.h"
#include "control/ur5_kinematics.h"
#include "sim/offscreen_renderer.h"
#include "sim/world.h"
#include "model_test_support.h"
#include "sim_test_support.h"

namespace {

using sim_test::Between;
using sim_test::Gl;
using sim_test::ReadText;
using sim_test::SourcePath;
using sim_test::WritePng;

constexpr double kWheelRadius = 0.10;  // m, the tyre geoms' radius
constexpr double kDeg = M_PI / 180;
const char* const kModules[] = {"fl", "fr", "rl", "rr"};
const char* const kArmJoints[] = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};

std::string AimmFile() { return SourcePath("models/robots/aimm.xml"); }

// The living room with the robot's body (at (x, y) on the floor, turned by yaw_deg), its materials and actuators
// spliced in, and `extra` (world geoms, cameras) added to the world body.
std::string SceneWithAimm(double x, double y, double yaw_deg, const std::string& extra = "") {
  const std::string robot = ReadText(AimmFile());
  std::string body = Between(robot, "<worldbody>", "</worldbody>");
  const std::string tag = "<body name=\"aimm\" pos=\"0 0 0\">";
  const size_t at = body.find(tag);
  if (at == std::string::npos) throw std::runtime_error("aimm.xml: no top-level <body name=\"aimm\" pos=\"0 0 0\">");
  std::ostringstream placed;
  placed << "<body name=\"aimm\" pos=\"" << x << " " << y << " 0\" euler=\"0 0 " << yaw_deg << "\">";
  body.replace(at, tag.size(), placed.str());
  std::string xml = ReadText(SourcePath("scenes/living_room.xml"));
  xml.insert(xml.find("</asset>"), Between(robot, "<asset>", "</asset>"));
  xml.insert(xml.rfind("</worldbody>"), body + extra);
  xml.insert(xml.rfind("</mujoco>"), "<actuator>" + Between(robot, "<actuator>", "</actuator>") + "</actuator>\n");
  return xml;
}

// A compiled model with the robot (alone or in the room) and handles to its parts.
class AimmSim {
 public:
  explicit AimmSim(sim::ModelPtr model) : model_(std::move(model)), data_(mj_makeData(model_.get())) {
    robot_ = Id(mjOBJ_BODY, "aimm");
    base_ = Id(mjOBJ_SITE, "base");
    mj_forward(model_.get(), data_.get());
  }
  // The living room with the robot at (x, y, yaw).
  AimmSim(double x, double y, double yaw_deg, const std::string& extra = "")
      : AimmSim(sim::CompileMjcf(SceneWithAimm(x, y, yaw_deg, extra), "living_room.xml + aimm")) {}
  static AimmSim Alone() { return AimmSim(sim::CompileMjcf(ReadText(AimmFile()), "aimm.xml")); }

  const mjModel* m() const { return model_.get(); }
  mjData* d() { return data_.get(); }
  int Id(mjtObj type, const std::string& name) const {
    const int id = mj_name2id(model_.get(), type, name.c_str());
    EXPECT_GE(id, 0) << "no object named " << name;
    return id;
  }
  bool IsRobotGeom(int geom) const { return IsRobotBody(model_->geom_bodyid[geom]); }
  bool IsRobotBody(int b) const {
    for (; b > 0; b = model_->body_parentid[b]) {
      if (b == robot_) return true;
    }
    return false;
  }
  double& Ctrl(const std::string& actuator) { return data_->ctrl[Id(mjOBJ_ACTUATOR, actuator)]; }
  double& Qpos(const std::string& joint) { return data_->qpos[model_->jnt_qposadr[Id(mjOBJ_JOINT, joint)]]; }
  double Qvel(const std::string& joint) const { return data_->qvel[model_->jnt_dofadr[Id(mjOBJ_JOINT, joint)]]; }

  // Sets a joint and its position servo to the same value (for kinematic poses and for holding them).
  void Pose(const std::string& joint, double q) {
    Qpos(joint) = q;
    Ctrl(joint) = q;
  }
  // Every servo of a joint with a position actuator commands the joint's current angle (so nothing moves on the
  // first step), every wheel speed zero.
  void HoldPositions() {
    for (int a = 0; a < model_->nu; ++a) {
      const int j = model_->actuator_trnid[2 * a];
      const bool velocity = model_->actuator_biasprm[10 * a + 2] != 0 && model_->actuator_biasprm[10 * a + 1] == 0;
      data_->ctrl[a] = velocity ? 0.0 : data_->qpos[model_->jnt_qposadr[j]];
    }
  }
  void Steer(const std::array<double, 4>& angles) {
    for (int k = 0; k < 4; ++k) Ctrl(std::string("steer_") + kModules[k]) = angles[k];
  }
  void Drive(const std::array<double, 4>& rates) {
    for (int k = 0; k < 4; ++k) Ctrl(std::string("drive_") + kModules[k]) = rates[k];
  }
  void Run(double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / model_->opt.timestep));
    for (int i = 0; i < steps; ++i) {
      mj_step(model_.get(), data_.get());
      ASSERT_EQ(data_->warning[mjWARN_BADQACC].number, 0) << "unstable";
    }
  }
  std::array<double, 3> BasePosition() const {
    const double* p = data_->site_xpos + 3 * base_;
    return {p[0], p[1], p[2]};
  }
  const double* BaseR() const { return data_->site_xmat + 9 * base_; }
  double Yaw() const { return std::atan2(BaseR()[3], BaseR()[0]); }
  double Pitch() const { return std::asin(-BaseR()[6]); }
  double Roll() const { return std::atan2(BaseR()[7], BaseR()[8]); }

  // Pose of a body or site in the world as a 4 x 4 matrix.
  Eigen::Matrix4d BodyPose(const std::string& body) const { return Pose4(data_->xpos, data_->xmat, Id(mjOBJ_BODY, body)); }
  Eigen::Matrix4d SitePose(const std::string& site) const {
    return Pose4(data_->site_xpos, data_->site_xmat, Id(mjOBJ_SITE, site));
  }
  Eigen::Matrix4d GeomPose(int geom) const { return Pose4(data_->geom_xpos, data_->geom_xmat, geom); }

 private:
  static Eigen::Matrix4d Pose4(const double* pos, const double* mat, int id) {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) T(r, c) = mat[9 * id + 3 * r + c];
      T(r, 3) = pos[3 * id + r];
    }
    return T;
  }

  sim::ModelPtr model_;
  sim::DataPtr data_;
  int robot_ = -1, base_ = -1;
};

double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// UR10 (CB3) DH: A_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
Eigen::Matrix4d Ur10Dh(const std::array<double, 6>& q) {
  const double d[6] = {0.1273, 0, 0, 0.163941, 0.1157, 0.0922};
  const double a[6] = {0, -0.612, -0.5723, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) {
    const double c = std::cos(q[i]), s = std::sin(q[i]), ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
    Eigen::Matrix4d A;
    A << c, -s * ca, s * sa, a[i] * c, s, c * ca, -c * sa, a[i] * s, 0, sa, ca, d[i], 0, 0, 0, 1;
    T = T * A;
  }
  return T;
}

// Damped least squares on one arm's six joints (kinematics only): brings `site` (a site fixed to the arm's last
// link) to `p_world` with its z axis along `z_world`. Random restarts from a seeded generator; the seed for which
// `accept` holds and the error is smallest wins. Returns the position + orientation error norm.
double SolveArm(AimmSim& s, const std::string& side, const std::string& site, const Eigen::Vector3d& p_world,
                const Eigen::Vector3d& z_world, std::array<double, 6>* q_out,
                const std::function<bool(const std::array<double, 6>&)>& accept = nullptr) {
  const mjModel* m = s.m();
  mjData* d = s.d();
  const int sid = s.Id(mjOBJ_SITE, site);
  int dof[6];
  for (int k = 0; k < 6; ++k) dof[k] = m->jnt_dofadr[s.Id(mjOBJ_JOINT, side + "_" + kArmJoints[k])];
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-M_PI, M_PI);
  std::vector<double> jacp(3 * m->nv), jacr(3 * m->nv);
  double best = 1e9;
  for (int restart = 0; restart < 60 && best > 1e-10; ++restart) {
    std::array<double, 6> q;
    for (double& v : q) v = uni(rng);
    double err = 1e9;
    for (int it = 0; it < 300; ++it) {
      for (int k = 0; k < 6; ++k) s.Qpos(side + "_" + kArmJoints[k]) = q[k];
      mj_kinematics(m, d);
      mj_comPos(m, d);
      Eigen::Vector3d p(d->site_xpos + 3 * sid);
      Eigen::Vector3d z(d->site_xmat[9 * sid + 2], d->site_xmat[9 * sid + 5], d->site_xmat[9 * sid + 8]);
      Eigen::Matrix<double, 6, 1> e;
      e << p_world - p, z.cross(z_world);
      err = e.norm();
      if (err < 1e-12) break;
      mj_jacSite(m, d, jacp.data(), jacr.data(), sid);
      Eigen::Matrix<double, 6, 6> J;
      for (int k = 0; k < 6; ++k) {
        for (int r = 0; r < 3; ++r) {
          J(r, k) = jacp[r * m->nv + dof[k]];
          J(3 + r, k) = jacr[r * m->nv + dof[k]];
        }
      }
      const Eigen::Matrix<double, 6, 1> dq =
          (J.transpose() * J + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(J.transpose() * e);
      for (int k = 0; k < 6; ++k) q[k] = Wrap(q[k] + dq[k]);
    }
    if (err < 1e-8 && (!accept || accept(q)) && err < best) {
      best = err;
      *q_out = q;
    }
  }
  if (best < 1e9) {
    for (int k = 0; k < 6; ++k) s.Qpos(side + "_" + kArmJoints[k]) = (*q_out)[k];
  }
  mj_forward(m, d);
  return best;
}

// Elbow above the line from the shoulder to the wrist (world z), the way UR arms usually work.
std::function<bool(const std::array<double, 6>&)> ElbowUp(AimmSim& s, const std::string& side) {
  return [&s, side](const std::array<double, 6>& q) {
    for (int k = 0; k < 6; ++k) s.Qpos(side + "_" + kArmJoints[k]) = q[k];
    mj_kinematics(s.m(), s.d());
    const double* x = s.d()->xpos;
    const double zs = x[3 * s.Id(mjOBJ_BODY, side + "_upper_arm_link") + 2];
    const double ze = x[3 * s.Id(mjOBJ_BODY, side + "_forearm_link") + 2];
    const double zw = x[3 * s.Id(mjOBJ_BODY, side + "_wrist_1_link") + 2];
    return ze > 0.5 * (zs + zw);
  };
}

// A compact stowed pose for both arms (where the arms must stay out of the base cameras' and lasers' way): the
// tool hangs down over the deck beside and behind the torso column, elbow up where the IK finds it so.
void StowArms(AimmSim& s) {
  std::array<double, 6> q;
  const Eigen::Matrix4d X = s.BodyPose("torso_shoulder");
  for (const std::string side : {"right", "left"}) {
    const double sgn = side == "right" ? -1 : 1;
    const Eigen::Vector3d p = (X * Eigen::Vector4d(-0.35, sgn * 0.35, -0.08, 1)).head<3>();
    const std::string site = side == "right" ? "right_tcp" : "left_flange";
    if (SolveArm(s, side, site, p, -Eigen::Vector3d::UnitZ(), &q, ElbowUp(s, side)) > 1e-8) {
      EXPECT_LT(SolveArm(s, side, site, p, -Eigen::Vector3d::UnitZ(), &q), 1e-8) << side;
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// The model contract.

TEST(AimmModel, CompilesAloneAndIntoTheLivingRoomWithoutWarnings) {
  EXPECT_NO_THROW(AimmSim::Alone());
  EXPECT_NO_THROW(AimmSim(0.0, 0.0, 0.0));
}

TEST(AimmModel, HasTheContractsNamesJointsAndActuators) {
  AimmSim s = AimmSim::Alone();
  const mjModel* m = s.m();
  EXPECT_EQ(m->jnt_type[s.Id(mjOBJ_JOINT, "root")], mjJNT_FREE);
  EXPECT_EQ(m->body_parentid[s.Id(mjOBJ_BODY, "aimm")], 0);
  // Joint name -> (type, actuator kind: 0 position, 1 velocity).
  std::map<std::string, std::pair<int, int>> joints = {{"torso_lift", {mjJNT_SLIDE, 0}},
                                                       {"torso_rotate", {mjJNT_HINGE, 0}},
                                                       {"right_finger_a", {mjJNT_SLIDE, 0}},
                                                       {"right_finger_b", {mjJNT_SLIDE, 0}}};
  for (const char* mod : kModules) {
    joints[std::string("steer_") + mod] = {mjJNT_HINGE, 0};
    joints[std::string("drive_") + mod] = {mjJNT_HINGE, 1};
  }
  for (const std::string side : {"left", "right"}) {
    for (const char* j : kArmJoints) joints[side + "_" + j] = {mjJNT_HINGE, 0};
  }
  EXPECT_EQ(m->nu, static_cast<int>(joints.size()));
  for (const auto& [name, spec] : joints) {
    const int j = s.Id(mjOBJ_JOINT, name);
    const int a = s.Id(mjOBJ_ACTUATOR, name);
    if (j < 0 || a < 0) continue;
    EXPECT_EQ(m->jnt_type[j], spec.first) << name;
    EXPECT_EQ(m->actuator_trnid[2 * a], j) << name;
    const bool velocity = m->actuator_biasprm[10 * a + 1] == 0 && m->actuator_biasprm[10 * a + 2] < 0;
    EXPECT_EQ(velocity ? 1 : 0, spec.second) << name;
  }
  EXPECT_NEAR(m->jnt_range[2 * s.Id(mjOBJ_JOINT, "torso_lift") + 1], 0.67, 1e-12);
  EXPECT_NEAR(m->jnt_range[2 * s.Id(mjOBJ_JOINT, "torso_rotate") + 1], 350 * kDeg, 1e-9);
  EXPECT_NEAR(m->jnt_range[2 * s.Id(mjOBJ_JOINT, "steer_fl") + 1], 270 * kDeg, 1e-9);
  for (const std::string body : {"left_ur10", "right_ur10", "left_tool0", "right_tool0"}) s.Id(mjOBJ_BODY, body);
  for (const std::string site : {"base", "dock_connector", "right_tcp", "laser_front", "laser_rear", "wheel_fl",
                                 "wheel_fr", "wheel_rl", "wheel_rr", "torso_d435_optical", "wrist_tof_optical",
                                 "docking_cam_optical"}) {
    s.Id(mjOBJ_SITE, site);
  }
  EXPECT_NEAR(m->cam_fovy[s.Id(mjOBJ_CAMERA, "torso_d435")], 42.6, 1e-9);
  EXPECT_NEAR(m->cam_fovy[s.Id(mjOBJ_CAMERA, "wrist_tof")], 65.0, 1e-9);
  EXPECT_NEAR(m->cam_fovy[s.Id(mjOBJ_CAMERA, "docking_cam")], 45.0, 1e-9);
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
  EXPECT_NEAR(mass, 350.0, 10.0);
}

// Wheels 1/1, fingers 4/4, arm links and the other gripper parts visual only, everything else of base and torso 2/2;
// the tyres are the only geoms below 0.06 m.
TEST(AimmModel, CollisionClassesFollowTheContract) {
  AimmSim s = AimmSim::Alone();
  const mjModel* m = s.m();
  mj_forward(m, s.d());
  int tyres = 0, fingers = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const std::string name = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
    const int ct = m->geom_contype[g], ca = m->geom_conaffinity[g];
    if (name.rfind("tyre_", 0) == 0) {
      ++tyres;
      EXPECT_TRUE(ct == 1 && ca == 1) << name;
      continue;
    }
    if (name.rfind("right_finger_", 0) == 0 || name.rfind("right_pad_", 0) == 0) {
      ++fingers;
      EXPECT_TRUE(ct == 4 && ca == 4) << name;
      continue;
    }
    const bool arm = body.rfind("left_", 0) == 0 || body.rfind("right_", 0) == 0;
    if (arm) {
      EXPECT_TRUE(ct == 0 && ca == 0) << name << " on the arm is visual only";
    } else {
      EXPECT_TRUE((ct == 2 && ca == 2) || (ct == 0 && ca == 0)) << name;
    }
    if (ct != 0) {
      // Lowest point of the geom (exact for boxes and cylinders).
      const double* R = s.d()->geom_xmat + 9 * g;
      const double* sz = m->geom_size + 3 * g;
      double half_z = 0;
      if (m->geom_type[g] == mjGEOM_BOX) {
        half_z = std::abs(R[6]) * sz[0] + std::abs(R[7]) * sz[1] + std::abs(R[8]) * sz[2];
      } else if (m->geom_type[g] == mjGEOM_CYLINDER) {
        half_z = std::sqrt(1 - R[8] * R[8]) * sz[0] + std::abs(R[8]) * sz[1];
      } else {
        half_z = m->geom_rbound[g];
      }
      EXPECT_GE(s.d()->geom_xpos[3 * g + 2] - half_z, 0.06 - 1e-9) << name << " reaches below the clearance";
    }
  }
  EXPECT_EQ(tyres, 4);
  EXPECT_EQ(fingers, 4);
}

TEST(AimmModel, ArmToolPoseEqualsTheUr10DhProduct) {
  AimmSim s = AimmSim::Alone();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-2 * M_PI, 2 * M_PI);
  double worst = 0;
  for (int trial = 0; trial < 500; ++trial) {
    for (const std::string side : {"left", "right"}) {
      std::array<double, 6> q;
      for (int k = 0; k < 6; ++k) s.Qpos(side + "_" + kArmJoints[k]) = q[k] = uni(rng);
      s.Qpos("torso_lift") = 0.5 * (uni(rng) + 2 * M_PI) / (2 * M_PI) * 0.67;
      s.Qpos("torso_rotate") = uni(rng);
      mj_kinematics(s.m(), s.d());
      const Eigen::Matrix4d X = s.BodyPose(side + "_ur10").inverse() * s.BodyPose(side + "_tool0");
      worst = std::max(worst, (X - Ur10Dh(q)).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-9);
}

// control/ur10_link_capsules.h is read off this model: at random arm poses, every rim point of the right arm's
// housing cylinders lies in one of the capsules (margin 0, in the DH frames of control's kinematics), and every
// corner of the gripper's boxes in one of AimmGripperShapes' boxes at the fingers' slide.
TEST(AimmModel, RightArmHousingsLieInsideControlsCapsulesAndGripperBoxes) {
  AimmSim s = AimmSim::Alone();
  const control::Ur5Kinematics kin(control::DhParameters::Ur10());
  const std::vector<control::LinkCapsule> caps = control::Ur10LinkCapsules(0.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(-M_PI, M_PI);
  const int arm_base = s.Id(mjOBJ_BODY, "right_ur10"), tool0 = s.Id(mjOBJ_BODY, "right_tool0");
  auto below = [&](int b, int ancestor) {
    for (; b > 0; b = s.m()->body_parentid[b]) {
      if (b == ancestor) return true;
    }
    return false;
  };
  int checked_cylinders = 0, checked_boxes = 0;
  for (int trial = 0; trial < 20; ++trial) {
    control::JointVector q;
    for (int k = 0; k < 6; ++k) s.Qpos(std::string("right_") + kArmJoints[k]) = q[k] = uni(rng);
    const double slide = 0.05 * (uni(rng) + M_PI) / (2 * M_PI);
    s.Qpos("right_finger_a") = s.Qpos("right_finger_b") = slide;
    mj_kinematics(s.m(), s.d());
    const Eigen::Matrix4d X_armbase_world = s.BodyPose("right_ur10").inverse();
    const auto frames = kin.LinkFrames(q);
    const control::GripperShapes gripper = control::AimmGripperShapes(slide);
    auto in_capsules = [&](const Eigen::Vector3d& p) {
      double best = 1e9;
      for (const auto& c : caps) {
        const Eigen::Vector3d a = frames[c.frame] * c.a, b = frames[c.frame] * c.b, ab = b - a;
        const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (a + t * ab - p).norm() - c.radius_m);
      }
      return best;  // <= 0 inside
    };
    auto in_gripper = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d p6 = frames[6].inverse() * p;
      double best = 1e9;
      for (const auto* set : {&gripper.body, &gripper.fingers}) {
        for (const auto& b : *set) best = std::min(best, ((b.pose.inverse() * p6).cwiseAbs() - b.half_size).maxCoeff());
      }
      return best;
    };
    for (int g = 0; g < s.m()->ngeom; ++g) {
      const int body = s.m()->geom_bodyid[g];
      if (body == arm_base || !below(body, arm_base)) continue;  // the fixed base (frame 0) has no capsule
      const Eigen::Matrix4d X_world_geom = s.GeomPose(g);
      const Eigen::Matrix4d X = X_armbase_world * X_world_geom;
      const double* size = s.m()->geom_size + 3 * g;
      const char* name = mj_id2name(s.m(), mjOBJ_GEOM, g);
      auto world = [&](const Eigen::Vector3d& local) { return Eigen::Vector3d((X * local.homogeneous()).head<3>()); };
      if (s.m()->geom_type[g] == mjGEOM_CYLINDER) {
        const bool on_tool = below(body, tool0);
        for (int k = 0; k < 32; ++k) {
          const double t = 2 * M_PI * k / 32;
          for (const double z : {-size[1], size[1]}) {
            const Eigen::Vector3d p = world(Eigen::Vector3d(size[0] * std::cos(t), size[0] * std::sin(t), z));
            ASSERT_LT(in_capsules(p), 1e-9) << name << (on_tool ? " (tool changer)" : "");
          }
        }
        ++checked_cylinders;
      } else if (s.m()->geom_type[g] == mjGEOM_BOX) {
        ASSERT_TRUE(below(body, tool0)) << name << ": a box on a link";
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d p = world(Eigen::Vector3d((c & 1 ? 1 : -1) * size[0], (c & 2 ? 1 : -1) * size[1],
                                                          (c & 4 ? 1 : -1) * size[2]));
          ASSERT_LT(in_gripper(p), 1e-9) << name;
        }
        ++checked_boxes;
      }
    }
  }
  EXPECT_GE(checked_cylinders, 20 * 20);
  EXPECT_GE(checked_boxes, 20 * 9);
}

// ---------------------------------------------------------------------------------------------------------------
// Driving on the swerve modules.

TEST(AimmDrive, SettlesLevelOnItsFourWheelsOnly) {
  AimmSim s(-1.0, 0.0, 0.0);
  s.HoldPositions();
  s.Run(1.0);
  const auto p_half = s.BasePosition();
  s.Run(1.0);
  const auto p_end = s.BasePosition();
  EXPECT_LT(std::abs(p_end[2] - p_half[2]), 1e-4);
  EXPECT_LT(std::abs(p_end[2]), 0.003);
  EXPECT_LT(std::abs(s.Pitch()), 0.5 * kDeg);
  EXPECT_LT(std::abs(s.Roll()), 0.5 * kDeg);
  EXPECT_LT(std::hypot(p_end[0] + 1.0, p_end[1]), 1e-3);
  std::set<std::string> touching;
  for (int c = 0; c < s.d()->ncon; ++c) {
    const mjContact& con = s.d()->contact[c];
    EXPECT_GT(con.dist, -0.003) << "penetration";
    for (int g : {con.geom1, con.geom2}) {
      if (s.IsRobotGeom(g)) touching.insert(mj_id2name(s.m(), mjOBJ_GEOM, g));
    }
    const std::string g1 = mj_id2name(s.m(), mjOBJ_GEOM, con.geom1), g2 = mj_id2name(s.m(), mjOBJ_GEOM, con.geom2);
    EXPECT_TRUE(g1 == "floor" || g2 == "floor") << g1 << " touches " << g2;
  }
  EXPECT_EQ(touching, (std::set<std::string>{"tyre_fl", "tyre_fr", "tyre_rl", "tyre_rr"}));
}

TEST(AimmDrive, StraightAtOneMetrePerSecond) {
  AimmSim s(-2.0, 0.0, 0.0);
  s.HoldPositions();
  s.Run(0.5);
  const double w = 1.0 / kWheelRadius;
  s.Drive({w, w, w, w});
  s.Run(1.0);
  const auto a = s.BasePosition();
  s.Run(1.0);
  const auto b = s.BasePosition();
  EXPECT_NEAR(b[0] - a[0], 1.0, 0.03) << "speed over the last second";
  EXPECT_LT(std::abs(b[1]), 0.01) << "lateral drift";
  EXPECT_LT(std::abs(s.Yaw()), 0.5 * kDeg);
  EXPECT_LT(std::abs(s.Pitch()), 0.5 * kDeg);
}

// A step to 2 m/s: the drive servos saturate at their torque limit and the robot reaches the speed in about 0.3 s
// without the wheels spinning up ahead of the ground.
TEST(AimmDrive, ReachesTwoMetresPerSecondInAboutAThirdOfASecond) {
  AimmSim s(-2.3, 0.0, 0.0);
  s.HoldPositions();
  s.Run(0.5);
  const double w = 2.0 / kWheelRadius;
  s.Drive({w, w, w, w});
  const int vel = s.m()->jnt_dofadr[s.Id(mjOBJ_JOINT, "root")];
  double t95 = -1, max_pitch = 0;
  for (int i = 0; i < 400; ++i) {
    s.Run(s.m()->opt.timestep);
    max_pitch = std::max(max_pitch, std::abs(s.Pitch()));
    if (t95 < 0 && s.d()->qvel[vel] > 0.95 * 2.0) t95 = (i + 1) * s.m()->opt.timestep;
  }
  ASSERT_GT(t95, 0);
  EXPECT_LT(t95, 0.4);
  EXPECT_NEAR(s.d()->qvel[vel], 2.0, 0.06);
  EXPECT_LT(max_pitch, 3.0 * kDeg);
  ::testing::Test::RecordProperty("t95_ms", static_cast<int>(std::lround(1000 * t95)));
}

TEST(AimmDrive, SteeredNinetyDegreesDrivesSideways) {
  AimmSim s(0.0, -1.2, 0.0);
  s.HoldPositions();
  s.Steer({M_PI / 2, M_PI / 2, M_PI / 2, M_PI / 2});
  s.Run(0.5);
  for (const char* mod : kModules) EXPECT_NEAR(s.Qpos(std::string("steer_") + mod), M_PI / 2, 0.5 * kDeg) << mod;
  const double w = 1.0 / kWheelRadius;
  s.Drive({w, w, w, w});
  s.Run(1.0);
  const auto a = s.BasePosition();
  const double yaw = s.Yaw();
  s.Run(1.0);
  const auto b = s.BasePosition();
  // In the robot's frame: 1 m to the left (+y) in the last second, nothing forward, no turn.
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  EXPECT_NEAR(-std::sin(yaw) * dx + std::cos(yaw) * dy, 1.0, 0.03);
  EXPECT_LT(std::abs(std::cos(yaw) * dx + std::sin(yaw) * dy), 0.01);
  EXPECT_LT(std::abs(Wrap(s.Yaw() - yaw)), 0.2 * kDeg);
  EXPECT_LT(std::abs(s.Yaw()), 1.0 * kDeg) << "steering the wheels in place hardly turns the base";
}

// Each wheel steered along the tangent of the circle about the base centre: the robot turns on the spot at
// omega = v / r for a wheel speed v and a module radius r = |(0.45, 0.28)|.
TEST(AimmDrive, TangentialWheelsTurnOnTheSpot) {
  AimmSim s(0.0, 0.0, 0.0);
  s.HoldPositions();
  std::array<double, 4> steer;
  double r = 0;
  for (int k = 0; k < 4; ++k) {
    const double* p = s.d()->site_xpos + 3 * s.Id(mjOBJ_SITE, std::string("wheel_") + kModules[k]);
    steer[k] = std::atan2(p[0], -p[1]);  // direction of omega x p for omega along +z
    r = std::hypot(p[0], p[1]);
  }
  s.Steer(steer);
  s.Run(0.6);
  const double omega = 0.5;  // rad/s
  const double w = omega * r / kWheelRadius;
  s.Drive({w, w, w, w});
  s.Run(0.5);
  double turned = 0, last = s.Yaw(), max_offset = 0;
  for (int i = 0; i < 20; ++i) {
    s.Run(0.1);
    turned += Wrap(s.Yaw() - last);
    last = s.Yaw();
    const auto p = s.BasePosition();
    max_offset = std::max(max_offset, std::hypot(p[0], p[1]));
  }
  EXPECT_NEAR(turned, omega * 2.0, 0.03 * omega * 2.0);
  EXPECT_LT(max_offset, 0.02);
}

// A 5 rad/s steering ramp (the steering-rate limit of the controllers) on the floor: after the start-up the angle
// lags the command by less than 1 deg.
TEST(AimmDrive, SteeringTracksAFiveRadPerSecondRampWithinOneDegree) {
  AimmSim s(0.0, 0.0, 0.0);
  s.HoldPositions();
  s.Run(0.3);
  const double dt = s.m()->opt.timestep;
  double worst = 0;
  for (int i = 1; i <= 300; ++i) {  // 0.6 s: 3 rad
    const double cmd = 5.0 * i * dt;
    s.Steer({cmd, cmd, cmd, cmd});
    s.Run(dt);
    if (i > 25) {
      for (const char* mod : kModules) worst = std::max(worst, std::abs(cmd - s.Qpos(std::string("steer_") + mod)));
    }
  }
  EXPECT_LT(worst, 1.0 * kDeg);
  ::testing::Test::RecordProperty("steer_lag_mdeg", static_cast<int>(std::lround(1000 * worst / kDeg)));
}

// ---------------------------------------------------------------------------------------------------------------
// Torso, arms and gripper.

TEST(AimmTorso, LiftsTheFullStrokeTurnsAndHoldsMidStrokeWithMillimetreSag) {
  AimmSim s(0.0, 0.0, 0.0);
  StowArms(s);
  s.HoldPositions();
  s.Ctrl("torso_lift") = 0.67;
  s.Ctrl("torso_rotate") = M_PI / 2;
  s.Run(6.0);
  EXPECT_NEAR(s.Qpos("torso_lift"), 0.67, 0.002);
  EXPECT_NEAR(s.Qpos("torso_rotate"), M_PI / 2, 0.2 * kDeg);
  s.Ctrl("torso_lift") = 0.30;
  s.Ctrl("torso_rotate") = -M_PI / 3;
  s.Run(6.0);
  EXPECT_NEAR(s.Qpos("torso_lift"), 0.30, 0.002);
  EXPECT_LT(std::abs(s.Qvel("torso_lift")), 1e-4);
  EXPECT_NEAR(s.Qpos("torso_rotate"), -M_PI / 3, 0.2 * kDeg);
  EXPECT_LT(std::abs(s.Pitch()), 0.5 * kDeg);
}

// The right arm, torso down and straight, brings the TCP onto a table top 0.8 m high 0.6, 0.8 and 1.0 m ahead of the
// front face with the tool pointing down (elbow up); the servos then hold that pose within a few millimetres.
TEST(AimmArm, RightArmReachesATableTopInFrontToolDown) {
  for (const double ahead : {0.6, 0.8, 1.0}) {
    for (const double y : {0.0, -0.3}) {
      AimmSim s(0.0, 0.0, 0.0);
      std::array<double, 6> q;
      const Eigen::Vector3d target(0.60 + ahead, y, 0.80);
      EXPECT_LT(SolveArm(s, "right", "right_tcp", target, -Eigen::Vector3d::UnitZ(), &q, ElbowUp(s, "right")), 1e-8)
          << ahead << " m ahead, y " << y;
    }
  }
  AimmSim s(0.0, 0.0, 0.0);
  std::array<double, 6> q;
  const Eigen::Vector3d target(1.40, -0.15, 0.85);
  ASSERT_LT(SolveArm(s, "right", "right_tcp", target, -Eigen::Vector3d::UnitZ(), &q, ElbowUp(s, "right")), 1e-8);
  s.HoldPositions();
  s.Run(2.0);
  const Eigen::Vector3d tcp = s.SitePose("right_tcp").block<3, 1>(0, 3);
  const Eigen::Vector3d base(s.BasePosition()[0], s.BasePosition()[1], s.BasePosition()[2]);
  const double sag = (tcp - base - target).norm();
  EXPECT_LT(sag, 0.01);
  ::testing::Test::RecordProperty("tcp_sag_um", static_cast<int>(std::lround(1e6 * sag)));
}

// Open, then close on nothing (the pads meet 2 mm apart), then close on a 40 mm box held between the pads.
TEST(AimmGripper, OpensClosesAndGripsAPart) {
  AimmSim s = AimmSim::Alone();
  // Without gravity and floor the robot floats; hold everything and move only the fingers.
  sim::ModelPtr m(mj_copyModel(nullptr, s.m()));
  m->opt.gravity[2] = 0;
  AimmSim g(std::move(m));
  g.HoldPositions();
  g.Ctrl("right_finger_a") = g.Ctrl("right_finger_b") = 0.05;
  g.Run(1.0);
  EXPECT_NEAR(g.Qpos("right_finger_a"), 0.05, 5e-4);
  EXPECT_NEAR(g.Qpos("right_finger_b"), 0.05, 5e-4);
  g.Ctrl("right_finger_a") = g.Ctrl("right_finger_b") = 0.0;
  g.Run(1.0);
  EXPECT_LT(g.Qpos("right_finger_a"), 5e-4);
  EXPECT_LT(g.Qpos("right_finger_b"), 5e-4);
  const auto pa = g.d()->geom_xpos + 3 * g.Id(mjOBJ_GEOM, "right_pad_a");
  const auto pb = g.d()->geom_xpos + 3 * g.Id(mjOBJ_GEOM, "right_pad_b");
  const double gap = std::sqrt(std::pow(pa[0] - pb[0], 2) + std::pow(pa[1] - pb[1], 2) + std::pow(pa[2] - pb[2], 2)) -
                     2 * g.m()->geom_size[3 * g.Id(mjOBJ_GEOM, "right_pad_a") + 1];
  EXPECT_NEAR(gap, 0.002, 1e-3);
}

TEST(AimmGripper, FingersStopOnAPartBetweenThem) {
  // A 40 mm box (4/4, like the parts) on a free joint between the open fingers, at the TCP, without gravity.
  std::string xml = ReadText(AimmFile());
  const std::string part =
      "<body name=\"part\" pos=\"0 0 0\"><freejoint/><geom name=\"part\" type=\"box\" size=\"0.02 0.02 0.02\" "
      "contype=\"4\" conaffinity=\"4\" condim=\"4\" mass=\"0.2\"/></body>\n";
  xml.insert(xml.rfind("</worldbody>"), part);
  xml.insert(xml.find("<mujoco model=\"aimm\">") + 21, "<option gravity=\"0 0 0\"/>");
  AimmSim s(sim::CompileMjcf(xml, "aimm.xml + part"));
  s.Qpos("right_finger_a") = s.Qpos("right_finger_b") = 0.05;
  mj_forward(s.m(), s.d());
  const Eigen::Matrix4d tcp = s.SitePose("right_tcp");
  const int part_q = s.m()->jnt_qposadr[s.m()->body_jntadr[s.Id(mjOBJ_BODY, "part")]];
  const Eigen::Vector3d p = (tcp * Eigen::Vector4d(0, 0, -0.03, 1)).head<3>();
  for (int k = 0; k < 3; ++k) s.d()->qpos[part_q + k] = p[k];
  const Eigen::Quaterniond qt(Eigen::Matrix3d(tcp.block<3, 3>(0, 0)));
  s.d()->qpos[part_q + 3] = qt.w();
  s.d()->qpos[part_q + 4] = qt.x();
  s.d()->qpos[part_q + 5] = qt.y();
  s.d()->qpos[part_q + 6] = qt.z();
  s.HoldPositions();
  s.Ctrl("right_finger_a") = s.Ctrl("right_finger_b") = 0.0;
  s.Run(1.5);
  // Pads (inner faces 1 mm off the centre plane at q = 0) stop on the 40 mm box: q = 0.019 each, less the give.
  EXPECT_NEAR(s.Qpos("right_finger_a"), 0.019, 0.002);
  EXPECT_NEAR(s.Qpos("right_finger_b"), 0.019, 0.002);
}

// ---------------------------------------------------------------------------------------------------------------
// Lasers: over the whole 270 deg field at 0.5 deg, no beam from either scanner hits a geom of the robot (the
// housing the beam leaves is excluded), whatever the steering angles, with the arms stowed or reaching forward.

TEST(AimmLaser, ScanPlanesClearTheRobot) {
  AimmSim s(0.0, 0.0, 0.0);
  StowArms(s);
  for (const double steer : {0.0, 0.7, M_PI / 2, -2.0}) {
    for (const char* mod : kModules) s.Qpos(std::string("steer_") + mod) = steer;
    mj_forward(s.m(), s.d());
    for (const std::string laser : {"laser_front", "laser_rear"}) {
      const int site = s.Id(mjOBJ_SITE, laser);
      const int mount = s.Id(mjOBJ_BODY, laser + "_mount");
      const double* o = s.d()->site_xpos + 3 * site;
      const double* R = s.d()->site_xmat + 9 * site;
      EXPECT_NEAR(R[8], 1.0, 1e-9) << laser << " z up";
      int hits = 0;
      for (int k = 0; k <= 540; ++k) {
        const double bearing = (-135.0 + 0.5 * k) * kDeg;
        const double dir[3] = {R[0] * std::cos(bearing) + R[1] * std::sin(bearing),
                               R[3] * std::cos(bearing) + R[4] * std::sin(bearing),
                               R[6] * std::cos(bearing) + R[7] * std::sin(bearing)};
        int geom = -1;
        // flg_static = 0: the room's (world) geoms are left out, so only the robot can be hit.
        const double dist = mj_ray(s.m(), s.d(), o, dir, nullptr, 0, mount, &geom);
        if (geom >= 0) {
          ++hits;
          ADD_FAILURE() << laser << " bearing " << bearing / kDeg << " hits " << mj_id2name(s.m(), mjOBJ_GEOM, geom)
                        << " at " << dist << " m (steer " << steer << ")";
        }
      }
      EXPECT_EQ(hits, 0);
    }
  }
  // The two fields together cover every direction round the robot: front-left spans yaw -90..180, rear-right 90..360.
  const double* Rf = s.d()->site_xmat + 9 * s.Id(mjOBJ_SITE, "laser_front");
  const double* Rr = s.d()->site_xmat + 9 * s.Id(mjOBJ_SITE, "laser_rear");
  EXPECT_NEAR(std::atan2(Rf[3], Rf[0]), 45 * kDeg, 1e-9);
  EXPECT_NEAR(std::atan2(Rr[3], Rr[0]), -135 * kDeg, 1e-9);
}

// ---------------------------------------------------------------------------------------------------------------
// Cameras.

// Pixels of the robot's own geoms and of geoms whose name starts with `prefix`, in a segmentation image.
struct Seen {
  int robot = 0, prefixed = 0, background = 0;
  std::map<std::string, int> robot_geoms;
};
Seen Count(const AimmSim& s, const cv::Mat& seg, const std::string& prefix) {
  Seen seen;
  for (int r = 0; r < seg.rows; ++r) {
    for (int c = 0; c < seg.cols; ++c) {
      const int g = seg.at<int>(r, c);
      if (g < 0) {
        ++seen.background;
        continue;
      }
      const char* name = mj_id2name(s.m(), mjOBJ_GEOM, g);
      if (s.IsRobotGeom(g)) {
        ++seen.robot;
        seen.robot_geoms[name ? name : "?"]++;
      }
      if (name && std::string(name).rfind(prefix, 0) == 0) ++seen.prefixed;
    }
  }
  return seen;
}

// A work table 0.8 m high in front of the robot (x 1.1-1.9 in the robot frame at the origin) with a small part on it,
// and a camera for the overview.
const char* const kTable =
    "<geom name=\"table_top\" type=\"box\" size=\"0.40 0.60 0.02\" pos=\"1.50 -0.15 0.78\" rgba=\"0.55 0.45 0.35 1\" "
    "contype=\"2\" conaffinity=\"2\"/>\n"
    "<geom name=\"table_leg\" type=\"box\" size=\"0.30 0.50 0.38\" pos=\"1.50 -0.15 0.38\" rgba=\"0.35 0.35 0.37 1\" "
    "contype=\"2\" conaffinity=\"2\"/>\n"
    "<geom name=\"table_part\" type=\"cylinder\" size=\"0.04 0.03\" pos=\"1.40 -0.15 0.83\" rgba=\"0.2 0.4 0.8 1\" "
    "contype=\"4\" conaffinity=\"4\"/>\n"
    "<camera name=\"overview\" pos=\"2.0 2.3 2.2\" xyaxes=\"-0.834773 0.550595 0 -0.252118 -0.382243 0.889003\" "
    "fovy=\"55\"/>\n";

TEST(AimmRender, DockingCameraSeesTheFloorAheadAndNothingOfTheRobot) {
  AimmSim s(-2.0, 0.0, 0.0);
  StowArms(s);
  sim::OffscreenRenderer renderer(Gl(), s.m(), 640, 480);
  sim::RenderedImages img;
  const int cam = s.Id(mjOBJ_CAMERA, "docking_cam");
  renderer.RenderRgbd(s.d(), cam, &img);
  renderer.RenderSegmentation(s.d(), cam, &img);
  WritePng("/tmp/aimm_docking_cam.png", img.rgb);
  const Seen seen = Count(s, img.segmentation, "floor");
  EXPECT_EQ(seen.robot, 0) << (seen.robot_geoms.empty() ? "" : seen.robot_geoms.begin()->first);
  EXPECT_GT(seen.prefixed, 640 * 480 / 4) << "floor";
  // Level: the image centre row looks at the far wall (x = 3) at the camera height, 5.37 m ahead.
  const double* R = s.d()->cam_xmat + 9 * cam;
  EXPECT_NEAR(R[7], 1.0, 1e-9) << "level: image up is world up";
  EXPECT_LT(R[2], -0.9999) << "looks along +x";
  EXPECT_NEAR(img.depth.at<float>(240, 320), 3.0 - (s.d()->cam_xpos[3 * cam]), 0.02);
  EXPECT_NEAR(s.d()->cam_xpos[3 * cam + 2], 0.40, 1e-9);
  // The optical site is the camera turned 180 deg about x.
  const double* S = s.d()->site_xmat + 9 * s.Id(mjOBJ_SITE, "docking_cam_optical");
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(S[3 * i], R[3 * i], 1e-6);
    EXPECT_NEAR(S[3 * i + 1], -R[3 * i + 1], 1e-6);
    EXPECT_NEAR(S[3 * i + 2], -R[3 * i + 2], 1e-6);
  }
}

TEST(AimmRender, TorsoCameraLooksForwardThirtyDegreesDownPastTheBase) {
  AimmSim s(-2.0, 0.0, 0.0);
  StowArms(s);
  sim::OffscreenRenderer renderer(Gl(), s.m(), 640, 480);
  sim::RenderedImages img;
  const int cam = s.Id(mjOBJ_CAMERA, "torso_d435");
  renderer.RenderRgbd(s.d(), cam, &img);
  renderer.RenderSegmentation(s.d(), cam, &img);
  WritePng("/tmp/aimm_torso_d435.png", img.rgb);
  const Seen seen = Count(s, img.segmentation, "floor");
  EXPECT_EQ(seen.robot, 0) << (seen.robot_geoms.empty() ? "" : seen.robot_geoms.begin()->first);
  EXPECT_GT(seen.prefixed, 640 * 480 / 2) << "floor";
  const double* R = s.d()->cam_xmat + 9 * cam;
  EXPECT_NEAR(std::asin(R[8]), 30 * kDeg, 1e-6) << "axis 30 deg below the horizon";
  // Depth at the image centre: the floor 0.90 / sin(30 deg) = 1.80 m along the axis.
  EXPECT_NEAR(img.depth.at<float>(240, 320), 0.90 / std::sin(30 * kDeg), 0.02);
}

TEST(AimmRender, WristCameraSeesTheTablePastTheFingers) {
  AimmSim s(0.0, 0.0, 0.0, kTable);
  std::array<double, 6> q;
  // The wrist camera 0.55 m above the part (the Azure Kinect's NFOV range starts at 0.5 m), looking straight down.
  ASSERT_LT(SolveArm(s, "right", "wrist_tof_optical", Eigen::Vector3d(1.40, -0.15, 0.86 + 0.55),
                     -Eigen::Vector3d::UnitZ(), &q, ElbowUp(s, "right")),
            1e-8);
  s.Qpos("right_finger_a") = s.Qpos("right_finger_b") = 0.05;
  mj_forward(s.m(), s.d());
  sim::OffscreenRenderer renderer(Gl(), s.m(), 640, 480);
  sim::RenderedImages img;
  const int cam = s.Id(mjOBJ_CAMERA, "wrist_tof");
  renderer.RenderRgbd(s.d(), cam, &img);
  renderer.RenderSegmentation(s.d(), cam, &img);
  WritePng("/tmp/aimm_wrist_tof.png", img.rgb);
  const Seen seen = Count(s, img.segmentation, "table_");
  int gripper = 0;
  for (const auto& [name, count] : seen.robot_geoms) {
    if (name.rfind("right_", 0) == 0) gripper += count;
  }
  EXPECT_LT(gripper, 640 * 480 / 200) << "the fingers at most at the image edge";
  EXPECT_GT(seen.prefixed, 640 * 480 / 2) << "table";
  EXPECT_NEAR(img.depth.at<float>(240, 320), 0.55, 0.01) << "the part under the image centre";
}

TEST(AimmRender, Overview) {
  AimmSim s(0.0, 0.0, 0.0, kTable);
  StowArms(s);
  s.Pose("torso_lift", 0.12);
  std::array<double, 6> q;
  ASSERT_LT(SolveArm(s, "right", "right_tcp", Eigen::Vector3d(1.40, -0.15, 0.90), -Eigen::Vector3d::UnitZ(), &q,
                     ElbowUp(s, "right")),
            1e-8);
  s.Qpos("right_finger_a") = s.Qpos("right_finger_b") = 0.03;
  mj_forward(s.m(), s.d());
  sim::OffscreenRenderer renderer(Gl(), s.m(), 640, 480);
  sim::RenderedImages img;
  renderer.RenderRgbd(s.d(), s.Id(mjOBJ_CAMERA, "overview"), &img);
  renderer.RenderSegmentation(s.d(), s.Id(mjOBJ_CAMERA, "overview"), &img);
  WritePng("/tmp/aimm_overview.png", img.rgb);
  const Seen seen = Count(s, img.segmentation, "table_");
  EXPECT_GT(seen.robot, 640 * 480 / 20);
}

}  // namespace
