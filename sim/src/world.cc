#include "sim/world.h"

#include <algorithm>

#include <array>
#include <cstring>

namespace sim {

namespace {

// MuJoCo's messages span several lines; the CLI promises one.
std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::string out;
  for (char c : s) {
    if (!(c == ' ' && !out.empty() && out.back() == ' ')) out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace

ModelPtr CompileMjcf(const std::string& xml, const std::string& label) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "composed_scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0) {
    throw SceneError(label, "scene", "MuJoCo VFS refused the composed scene");
  }
  const int idx = mj_findFileVFS(&vfs, name);
  std::memcpy(vfs.filedata[idx], xml.data(), xml.size());
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(name, &vfs, err.data(), static_cast<int>(err.size()));
  mj_deleteVFS(&vfs);
  if (!m) throw SceneError(label, "MJCF", "MuJoCo cannot compile it: " + OneLine(err.data()));
  if (err[0] != '\0') {
    std::string w = err.data();
    mj_deleteModel(m);
    throw SceneError(label, "MJCF", "MuJoCo compiled it with a warning: " + OneLine(w));
  }
  return ModelPtr(m);
}

World::World(const SceneSpec& spec) : label_(spec.scene_file) {
  const std::string xml = ComposeScene(spec);  // its errors already name the right file
  try {
    model_ = CompileMjcf(xml, spec.scene_file);
  } catch (const SceneError&) {
    // The composed document's line numbers mean nothing to the user: find the source file that MuJoCo
    // rejects on its own and report it with its own line numbers.
    std::vector<std::string> files = {spec.scene_file};
    for (const auto& s : spec.static_objects) files.push_back(s.model_file);
    for (const auto& r : spec.robots) {
      files.push_back(r.model_file);
      if (!r.carried_model_file.empty()) files.push_back(r.carried_model_file);
    }
    for (const auto& a : spec.articulated) {
      files.push_back(a.model_file);
      if (!a.tool_model_file.empty()) files.push_back(a.tool_model_file);
    }
    for (const auto& f : files) {
      std::array<char, 1024> err{};
      mjModel* m = mj_loadXML(f.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
      if (!m) throw SceneError(f, "MJCF", "MuJoCo cannot compile it: " + OneLine(err.data()));
      mj_deleteModel(m);
    }
    throw;
  }
  data_ = DataPtr(mj_makeData(model_.get()));
  instance_of_body_.resize(model_->nbody, -1);
  std::vector<bool> is_robot(model_->nbody, false);
  for (const auto& r : spec.robots) is_robot[BodyId(r.name)] = true;
  for (int b = 1; b < model_->nbody; ++b) {
    const int parent = model_->body_parentid[b];
    if (parent == 0) {
      instance_of_body_[b] = b;
    } else if (is_robot[parent] && model_->body_parentid[parent] == 0) {
      instance_of_body_[b] = b;  // carried furniture is its own instance, not part of the robot
    } else {
      instance_of_body_[b] = instance_of_body_[parent];
    }
  }
  Reset();
}

void World::Reset() {
  mj_resetData(model_.get(), data_.get());
  mj_forward(model_.get(), data_.get());
}

void World::Forward() { mj_forward(model_.get(), data_.get()); }

int World::BodyId(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_BODY, name.c_str());
  if (id < 0) throw SceneError(label_, "body", "no body named '" + name + "'");
  return id;
}

void World::SetStaticPose(const std::string& instance, const common::PlanarPose& pose) {
  const int b = BodyId(instance);
  const int mocap = model_->body_mocapid[b];
  if (mocap < 0) throw SceneError(label_, instance, "is not static (mocap) furniture");
  data_->mocap_pos[3 * mocap + 0] = pose.x;
  data_->mocap_pos[3 * mocap + 1] = pose.y;
  data_->mocap_pos[3 * mocap + 2] = 0.0;
  data_->mocap_quat[4 * mocap + 0] = std::cos(pose.yaw / 2);
  data_->mocap_quat[4 * mocap + 1] = 0.0;
  data_->mocap_quat[4 * mocap + 2] = 0.0;
  data_->mocap_quat[4 * mocap + 3] = std::sin(pose.yaw / 2);
}

void World::SetStaticPose(const std::string& instance, const Eigen::Isometry3d& X) {
  const int b = BodyId(instance);
  const int mocap = model_->body_mocapid[b];
  if (mocap < 0) throw SceneError(label_, instance, "is not a static (mocap) instance");
  const Eigen::Quaterniond q(X.linear());
  for (int i = 0; i < 3; ++i) data_->mocap_pos[3 * mocap + i] = X.translation()[i];
  data_->mocap_quat[4 * mocap + 0] = q.w();
  data_->mocap_quat[4 * mocap + 1] = q.x();
  data_->mocap_quat[4 * mocap + 2] = q.y();
  data_->mocap_quat[4 * mocap + 3] = q.z();
}

World::ArmHandles World::Arm(const std::string& name) const {
  ArmHandles h;
  h.base_body = BodyId(name);
  h.flange_body = BodyId(name + "/tool0");
  // Joints in body order follow the chain from the base to the flange (MJCF bodies are depth-first).
  for (int j = 0; j < model_->njnt; ++j) {
    if (model_->jnt_type[j] != mjJNT_HINGE) continue;
    if (InstanceOfBody(model_->jnt_bodyid[j]) != h.base_body) continue;
    const char* jn = mj_id2name(model_.get(), mjOBJ_JOINT, j);
    const int a = jn ? mj_name2id(model_.get(), mjOBJ_ACTUATOR, jn) : -1;
    if (a < 0) throw SceneError(label_, name, std::string("arm joint ") + (jn ? jn : "?") + " has no actuator of the same name");
    h.joint.push_back(j);
    h.qpos_adr.push_back(model_->jnt_qposadr[j]);
    h.dof_adr.push_back(model_->jnt_dofadr[j]);
    h.actuator.push_back(a);
  }
  if (h.joint.empty()) throw SceneError(label_, name, "is not an arm (no hinge joints)");
  return h;
}

World::ArmHandles World::ArmChain(const std::string& base_body, const std::string& flange_body) const {
  ArmHandles h;
  h.base_body = BodyId(base_body);
  h.flange_body = BodyId(flange_body);
  std::vector<int> path;  // bodies from the flange up to (not including) the base
  int b = h.flange_body;
  for (; b > 0 && b != h.base_body; b = model_->body_parentid[b]) path.push_back(b);
  if (b != h.base_body) {
    throw SceneError(label_, flange_body, "does not hang under body '" + base_body + "' (not an arm chain)");
  }
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    for (int k = 0; k < model_->body_jntnum[*it]; ++k) {
      const int j = model_->body_jntadr[*it] + k;
      if (model_->jnt_type[j] != mjJNT_HINGE) continue;
      const char* jn = mj_id2name(model_.get(), mjOBJ_JOINT, j);
      const int a = jn ? mj_name2id(model_.get(), mjOBJ_ACTUATOR, jn) : -1;
      if (a < 0) {
        throw SceneError(label_, flange_body,
                         std::string("arm joint ") + (jn ? jn : "?") + " has no actuator of the same name");
      }
      h.joint.push_back(j);
      h.qpos_adr.push_back(model_->jnt_qposadr[j]);
      h.dof_adr.push_back(model_->jnt_dofadr[j]);
      h.actuator.push_back(a);
    }
  }
  if (h.joint.empty()) {
    throw SceneError(label_, flange_body, "no hinge joints between it and body '" + base_body + "' (not an arm)");
  }
  return h;
}

int World::CameraId(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_CAMERA, name.c_str());
  if (id < 0) throw SceneError(label_, "camera", "no camera named '" + name + "'");
  return id;
}

int World::FindCamera(const std::string& name) const { return mj_name2id(model_.get(), mjOBJ_CAMERA, name.c_str()); }
int World::FindSite(const std::string& name) const { return mj_name2id(model_.get(), mjOBJ_SITE, name.c_str()); }
int World::FindJoint(const std::string& name) const { return mj_name2id(model_.get(), mjOBJ_JOINT, name.c_str()); }
int World::FindActuator(const std::string& name) const {
  return mj_name2id(model_.get(), mjOBJ_ACTUATOR, name.c_str());
}

Eigen::Isometry3d World::SitePose(int site) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = data_->site_xmat[9 * site + 3 * r + c];
    X.translation()[r] = data_->site_xpos[3 * site + r];
  }
  return X;
}

Eigen::Vector3d World::CameraPosition(int camera) const {
  const mjtNum* p = data_->cam_xpos + 3 * camera;
  return {p[0], p[1], p[2]};
}

double World::DeepestPenetration() const {
  double deepest = 0.0;
  for (int i = 0; i < data_->ncon; ++i) deepest = std::min(deepest, static_cast<double>(data_->contact[i].dist));
  return deepest;
}

int World::ContactsAgainst(const std::vector<int>& geoms, const std::vector<int>& allowed) const {
  std::vector<char> mine(model_->ngeom, 0), ok(model_->ngeom, 0);
  for (int g : geoms) mine.at(g) = 1;
  for (int g : allowed) ok.at(g) = 1;
  int n = 0;
  for (int i = 0; i < data_->ncon; ++i) {
    const int a = data_->contact[i].geom1, b = data_->contact[i].geom2;
    if ((mine[a] && !mine[b] && !ok[b]) || (mine[b] && !mine[a] && !ok[a])) ++n;
  }
  return n;
}

std::vector<int> World::GroundPlanes() const {
  std::vector<int> planes;
  for (int g = 0; g < model_->ngeom; ++g) {
    if (model_->geom_type[g] == mjGEOM_PLANE && model_->geom_bodyid[g] == 0) planes.push_back(g);
  }
  return planes;
}

double World::JointAngle(int joint) const { return data_->qpos[model_->jnt_qposadr[joint]]; }

void World::SetControl(int actuator, double value) { data_->ctrl[actuator] = value; }

std::vector<int> World::GeomsOf(const std::string& instance) const {
  const int body = BodyId(instance);
  std::vector<int> geoms;
  for (int g = 0; g < model_->ngeom; ++g) {
    int b = model_->geom_bodyid[g];
    while (b > 0 && b != body) b = model_->body_parentid[b];
    if (b == body) geoms.push_back(g);
  }
  return geoms;
}

World::RobotHandles World::Robot(const std::string& name) const {
  RobotHandles h{};
  h.body = BodyId(name);
  const char* axes[3] = {"x", "y", "yaw"};
  for (int i = 0; i < 3; ++i) {
    const std::string jn = name + "/" + axes[i];
    const int j = mj_name2id(model_.get(), mjOBJ_JOINT, jn.c_str());
    const std::string an = name + "/v" + axes[i];
    const int a = mj_name2id(model_.get(), mjOBJ_ACTUATOR, an.c_str());
    if (j < 0 || a < 0) throw SceneError(label_, name, "is not a robot (no planar joint " + jn + ")");
    h.qpos_adr[i] = model_->jnt_qposadr[j];
    h.dof_adr[i] = model_->jnt_dofadr[j];
    h.actuator[i] = a;
  }
  return h;
}

void World::SetRobotPose(const std::string& robot, const common::PlanarPose& pose) {
  const RobotHandles h = Robot(robot);
  const double q[3] = {pose.x, pose.y, pose.yaw};
  for (int i = 0; i < 3; ++i) {
    data_->qpos[h.qpos_adr[i]] = q[i];
    data_->qvel[h.dof_adr[i]] = 0.0;
  }
}

int World::FreeJointOf(const std::string& instance) const {
  const int body = BodyId(instance);
  for (int j = 0; j < model_->njnt; ++j) {
    if (model_->jnt_type[j] == mjJNT_FREE && model_->jnt_bodyid[j] == body) return j;
  }
  throw SceneError(label_, instance, "has no free joint (not a free-base robot)");
}

void World::SetFreeBodyPose(const std::string& instance, const common::PlanarPose& pose) {
  const int j = FreeJointOf(instance);
  double* q = data_->qpos + model_->jnt_qposadr[j];
  q[0] = pose.x;
  q[1] = pose.y;
  q[2] = 0.0;  // models put their origin on the floor (models/README.md)
  q[3] = std::cos(pose.yaw / 2);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(pose.yaw / 2);
  // At rest, the rest of the robot's joints too: a seed must not inherit the previous seed's wheel spin.
  for (int k = 0; k < model_->njnt; ++k) {
    if (InstanceOfBody(model_->jnt_bodyid[k]) != InstanceOfBody(model_->jnt_bodyid[j])) continue;
    const int dofs = model_->jnt_type[k] == mjJNT_FREE ? 6 : (model_->jnt_type[k] == mjJNT_BALL ? 3 : 1);
    for (int d = 0; d < dofs; ++d) data_->qvel[model_->jnt_dofadr[k] + d] = 0.0;
  }
}

std::optional<std::string> World::Step() {
  mj_step(model_.get(), data_.get());
  static const std::pair<int, const char*> kFatal[] = {
      {mjWARN_BADQPOS, "bad qpos (NaN or huge)"}, {mjWARN_BADQVEL, "bad qvel (NaN or huge)"},
      {mjWARN_BADQACC, "bad qacc (MuJoCo auto-reset)"}, {mjWARN_BADCTRL, "bad ctrl"},
      {mjWARN_CONTACTFULL, "contact buffer full"}, {mjWARN_CNSTRFULL, "constraint buffer full"}};
  for (const auto& [w, what] : kFatal) {
    if (data_->warning[w].number > 0) {
      return std::string("physics instability at t=") + std::to_string(data_->time) + " s: " + what;
    }
  }
  return std::nullopt;
}

Eigen::Isometry3d World::BodyPose(int body) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const mjtNum* p = data_->xpos + 3 * body;
  const mjtNum* R = data_->xmat + 9 * body;
  X.translation() << p[0], p[1], p[2];
  X.linear() << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  return X;
}

common::PlanarPose World::BodyPlanarPose(int body) const {
  const mjtNum* p = data_->xpos + 3 * body;
  const mjtNum* R = data_->xmat + 9 * body;
  return {p[0], p[1], common::WrapAngle(std::atan2(R[3], R[0]))};
}

std::vector<int> World::KeypointSites(const std::string& instance) const {
  const std::string prefix = instance + "/kp_";
  std::vector<int> sites;
  for (int s = 0; s < model_->nsite; ++s) {
    const char* n = mj_id2name(model_.get(), mjOBJ_SITE, s);
    if (n && std::strncmp(n, prefix.c_str(), prefix.size()) == 0) sites.push_back(s);
  }
  return sites;  // site ids follow file order, which is the keypoint id order
}

perception::KeypointModel World::KeypointModelOf(const std::string& instance, const std::string& class_name) const {
  perception::KeypointModel km;
  km.class_name = class_name;
  const int body = BodyId(instance);
  const Eigen::Isometry3d X_object_world = BodyPose(body).inverse();
  for (int s : KeypointSites(instance)) {
    km.keypoint_names.push_back(mj_id2name(model_.get(), mjOBJ_SITE, s) + instance.size() + 1);
    km.points_object.push_back(X_object_world * SitePosition(s));
  }
  return km;
}

Eigen::Vector4d World::FootprintOf(const std::string& instance) const {
  const int body = BodyId(instance);
  const Eigen::Isometry3d X_object_world = BodyPose(body).inverse();
  Eigen::Vector4d f(1e9, 1e9, -1e9, -1e9);
  for (int g = 0; g < model_->ngeom; ++g) {
    if (InstanceOfBody(model_->geom_bodyid[g]) != body) continue;
    Eigen::Isometry3d X_world_geom = Eigen::Isometry3d::Identity();
    const mjtNum* p = data_->geom_xpos + 3 * g;
    const mjtNum* R = data_->geom_xmat + 9 * g;
    X_world_geom.translation() << p[0], p[1], p[2];
    X_world_geom.linear() << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    const Eigen::Isometry3d X_object_geom = X_object_world * X_world_geom;
    const mjtNum* size = model_->geom_size + 3 * g;
    std::vector<Eigen::Vector3d> corners;
    if (model_->geom_type[g] == mjGEOM_BOX) {
      for (int i = 0; i < 8; ++i) {
        corners.push_back(X_object_geom * Eigen::Vector3d((i & 1 ? 1 : -1) * size[0], (i & 2 ? 1 : -1) * size[1],
                                                          (i & 4 ? 1 : -1) * size[2]));
      }
    } else {  // bounding sphere: generous for thin geoms, exact enough for a plot
      const Eigen::Vector3d c = X_object_geom.translation();
      const double r = model_->geom_rbound[g];
      corners = {c + Eigen::Vector3d(r, r, 0), c - Eigen::Vector3d(r, r, 0)};
    }
    for (const auto& c : corners) {
      f = Eigen::Vector4d(std::min(f[0], c.x()), std::min(f[1], c.y()), std::max(f[2], c.x()), std::max(f[3], c.y()));
    }
  }
  return f;
}

Eigen::Vector3d World::SitePosition(int site) const {
  const mjtNum* p = data_->site_xpos + 3 * site;
  return {p[0], p[1], p[2]};
}

}  // namespace sim
