// The simulated world: a compiled MuJoCo model (read-only, compiled once per scenario) and its
// mutable state, following MuJoCo's own mjModel / mjData split. Poses are set per seed without
// recompiling: static furniture is mocap, robots have planar joints (see scene_composer.h).
// Ground truth lives here and is read only by sim/ and the scorers.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/planar_pose.h"
#include "perception/types.h"
#include "sim/scene_composer.h"

namespace sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text. `label` names the source in errors. Throws SceneError with MuJoCo's message.
ModelPtr CompileMjcf(const std::string& xml, const std::string& label);

class World {
 public:
  explicit World(const SceneSpec& spec);

  const mjModel* model() const { return model_.get(); }
  // For appearance only (sim/appearance_randomiser.h: colours, lights, camera placement of a rendered dataset);
  // nothing may change the physics through it.
  mjModel* mutable_model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  // Back to the model's initial state (time 0, zero velocities), then forward kinematics.
  void Reset();
  void SetStaticPose(const std::string& instance, const common::PlanarPose& pose);
  void SetRobotPose(const std::string& robot, const common::PlanarPose& pose);
  // Full 6D pose of a static (mocap) instance, e.g. a part on the dataset cell's rack.
  void SetStaticPose(const std::string& instance, const Eigen::Isometry3d& X_world_instance);
  // A free-base robot (scene_composer.h ArticulatedSpec with a free joint, e.g. the wheelchair): puts its origin on the
  // floor at (x, y), turned by yaw, upright, and zeroes the velocities of all its joints. Throws SceneError when the
  // instance has no free joint.
  void SetFreeBodyPose(const std::string& instance, const common::PlanarPose& pose);
  int FreeJointOf(const std::string& instance) const;  // its free joint id; throws SceneError when none
  // Recomputes derived quantities (positions, camera poses) after poses were set.
  void Forward();
  // One physics step. Returns the instability, if MuJoCo reported one (bad qpos/qvel/qacc, a full
  // contact buffer): MuJoCo would otherwise reset itself silently and the run would look fine.
  std::optional<std::string> Step();

  // Ground truth.
  int BodyId(const std::string& name) const;  // throws SceneError when absent
  Eigen::Isometry3d BodyPose(int body) const;
  common::PlanarPose BodyPlanarPose(int body) const;
  // Root instance body of every body (the child of the world it hangs under, or the carried
  // furniture itself when carried by a robot), for segmentation -> instance.
  int InstanceOfBody(int body) const { return instance_of_body_[body]; }

  // Keypoint sites (named "<instance>/kp_*") of an instance, in file order, and the class's
  // benchmark keypoint set in the object frame.
  std::vector<int> KeypointSites(const std::string& instance) const;
  perception::KeypointModel KeypointModelOf(const std::string& instance, const std::string& class_name) const;
  Eigen::Vector3d SitePosition(int site) const;

  // Footprint of an instance on the floor: the bounding rectangle of its geoms in its own frame,
  // (min x, min y, max x, max y) in metres. For top-view plots.
  Eigen::Vector4d FootprintOf(const std::string& instance) const;

  // Robot joint and actuator indices (x, y, yaw).
  struct RobotHandles {
    int qpos_adr[3];
    int dof_adr[3];
    int actuator[3];
    int body;
  };
  RobotHandles Robot(const std::string& name) const;

  // A fixed-base arm (scene_composer.h ArticulatedSpec): its hinge joints in kinematic-chain order and the
  // position actuator of each (named "<arm>/<joint>"), its base and flange ("<arm>/tool0") bodies.
  struct ArmHandles {
    std::vector<int> joint;  // joint ids
    std::vector<int> qpos_adr, dof_adr, actuator;
    int base_body = -1;
    int flange_body = -1;
  };
  ArmHandles Arm(const std::string& name) const;
  // A sub-chain of an instance, for robots with more than one arm (the AIMM's "aimm/right_ur10" to
  // "aimm/right_tool0"): the hinge joints on the body path from flange_body up to base_body, base first, each with
  // a position actuator of the same name. Throws SceneError naming the body when either body is absent or
  // flange_body does not hang under base_body, and naming the joint when it has no actuator.
  ArmHandles ArmChain(const std::string& base_body, const std::string& flange_body) const;

  int CameraId(const std::string& name) const;  // throws SceneError when absent
  // Ids by name, -1 when absent: for callers that report a missing name as their own user's field.
  int FindCamera(const std::string& name) const;
  int FindSite(const std::string& name) const;
  int FindJoint(const std::string& name) const;
  int FindActuator(const std::string& name) const;
  Eigen::Isometry3d SitePose(int site) const;
  Eigen::Vector3d CameraPosition(int camera) const;
  // The scene's offscreen framebuffer (<visual><global offwidth/offheight>): the largest image it renders.
  int offscreen_width() const { return model_->vis.global.offwidth; }
  int offscreen_height() const { return model_->vis.global.offheight; }
  // The most negative contact distance after Forward() (0 without contacts): how deep two bodies interpenetrate.
  double DeepestPenetration() const;
  // Contacts (after Forward() or a step) between one of `geoms` and a geom that is neither one of them nor one of
  // `allowed` (e.g. the robot's geoms against anything but the floor): a collision, for scoring.
  int ContactsAgainst(const std::vector<int>& geoms, const std::vector<int>& allowed) const;
  // The plane geoms fixed to the world (the floor): what wheels are allowed to touch.
  std::vector<int> GroundPlanes() const;
  // The angle of a hinge joint (its qpos), e.g. a wheel's.
  double JointAngle(int joint) const;
  // Sets an actuator's control input, e.g. a velocity servo's target.
  void SetControl(int actuator, double value);
  const std::string& label() const { return label_; }
  // Geoms belonging to an instance (its bodies and the bodies under them).
  std::vector<int> GeomsOf(const std::string& instance) const;

 private:
  std::string label_;
  ModelPtr model_;
  DataPtr data_;
  std::vector<int> instance_of_body_;
};

}  // namespace sim
