#include "sim/appearance_randomiser.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Geometry>

namespace sim {
namespace {

// HSV (h in [0, 1)) to RGB.
Eigen::Vector3f Hsv(double h, double s, double v) {
  const double i = std::floor(h * 6.0), f = h * 6.0 - i;
  const double p = v * (1 - s), q = v * (1 - f * s), t = v * (1 - (1 - f) * s);
  switch (static_cast<int>(i) % 6) {
    case 0: return Eigen::Vector3d(v, t, p).cast<float>();
    case 1: return Eigen::Vector3d(q, v, p).cast<float>();
    case 2: return Eigen::Vector3d(p, v, t).cast<float>();
    case 3: return Eigen::Vector3d(p, q, v).cast<float>();
    case 4: return Eigen::Vector3d(t, p, v).cast<float>();
    default: return Eigen::Vector3d(v, p, q).cast<float>();
  }
}

}  // namespace

AppearanceRandomiser::AppearanceRandomiser(World* world, int camera, std::vector<std::string> instances,
                                           AppearanceRandomisationConfig config)
    : world_(world), camera_(camera), config_(config) {
  const mjModel* m = world->model();
  if (camera < 0 || camera >= m->ncam) throw std::invalid_argument("AppearanceRandomiser: no camera " + std::to_string(camera));
  if (m->cam_bodyid[camera] != 0) {
    throw std::invalid_argument(std::string("AppearanceRandomiser: camera '") + mj_id2name(m, mjOBJ_CAMERA, camera) +
                                "' is not fixed to the world");
  }
  for (const auto& name : instances) instance_geoms_.push_back(world->GeomsOf(name));
  geom_rgba_.assign(m->geom_rgba, m->geom_rgba + 4 * m->ngeom);
  geom_matid_.assign(m->geom_matid, m->geom_matid + m->ngeom);
  light_diffuse_.assign(m->light_diffuse, m->light_diffuse + 3 * m->nlight);
  light_dir_.assign(m->light_dir, m->light_dir + 3 * m->nlight);
  std::copy(m->vis.headlight.ambient, m->vis.headlight.ambient + 3, headlight_ambient_);
  std::copy(m->vis.headlight.diffuse, m->vis.headlight.diffuse + 3, headlight_diffuse_);
  std::copy(m->cam_pos + 3 * camera, m->cam_pos + 3 * camera + 3, cam_pos_);
  std::copy(m->cam_quat + 4 * camera, m->cam_quat + 4 * camera + 4, cam_quat_);
}

void AppearanceRandomiser::Restore() {
  mjModel* m = world_->mutable_model();
  std::copy(geom_rgba_.begin(), geom_rgba_.end(), m->geom_rgba);
  std::copy(geom_matid_.begin(), geom_matid_.end(), m->geom_matid);
  std::copy(light_diffuse_.begin(), light_diffuse_.end(), m->light_diffuse);
  std::copy(light_dir_.begin(), light_dir_.end(), m->light_dir);
  std::copy(headlight_ambient_, headlight_ambient_ + 3, m->vis.headlight.ambient);
  std::copy(headlight_diffuse_, headlight_diffuse_ + 3, m->vis.headlight.diffuse);
  std::copy(cam_pos_, cam_pos_ + 3, m->cam_pos + 3 * camera_);
  std::copy(cam_quat_, cam_quat_ + 4, m->cam_quat + 4 * camera_);
}

void AppearanceRandomiser::Draw(uint64_t seed) {
  Restore();
  mjModel* m = world_->mutable_model();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto sym = [&](double a) { return a * (2.0 * uni(rng) - 1.0); };

  // Colours: two per recoloured instance (a frame and a cushion, say), each geom taking one of them.
  for (const auto& geoms : instance_geoms_) {
    if (uni(rng) >= config_.recolour_rate) continue;
    const Eigen::Vector3f a = Hsv(uni(rng), 0.8 * uni(rng), 0.12 + 0.83 * uni(rng));
    const Eigen::Vector3f b = Hsv(uni(rng), 0.8 * uni(rng), 0.12 + 0.83 * uni(rng));
    for (int g : geoms) {
      if (m->geom_rgba[4 * g + 3] == 0.0f) continue;  // invisible geoms stay invisible
      const Eigen::Vector3f& c = uni(rng) < 0.7 ? a : b;
      for (int i = 0; i < 3; ++i) m->geom_rgba[4 * g + i] = c[i];
      m->geom_rgba[4 * g + 3] = 1.0f;
      m->geom_matid[g] = -1;
    }
  }

  // Lights: one strength for the room, each directional light tilted.
  const double scale = config_.light_scale_min + (config_.light_scale_max - config_.light_scale_min) * uni(rng);
  for (int l = 0; l < m->nlight; ++l) {
    for (int i = 0; i < 3; ++i) m->light_diffuse[3 * l + i] = static_cast<float>(light_diffuse_[3 * l + i] * scale);
    Eigen::Vector3d dir(light_dir_.data() + 3 * l);
    const Eigen::AngleAxisd tilt(sym(config_.light_direction_jitter_rad),
                                 Eigen::Vector3d(sym(1.0), sym(1.0), sym(1.0)).normalized());
    dir = (tilt * dir).normalized();
    for (int i = 0; i < 3; ++i) m->light_dir[3 * l + i] = dir[i];
  }
  for (int i = 0; i < 3; ++i) {
    m->vis.headlight.ambient[i] = static_cast<float>(headlight_ambient_[i] * scale);
    m->vis.headlight.diffuse[i] = static_cast<float>(headlight_diffuse_[i] * scale);
  }

  // The camera: moved and turned about its own axes (MuJoCo's camera frame; a small turn reads the same either way).
  for (int i = 0; i < 3; ++i) m->cam_pos[3 * camera_ + i] = cam_pos_[i] + sym(config_.camera_position_jitter_m);
  const Eigen::Quaterniond q0(cam_quat_[0], cam_quat_[1], cam_quat_[2], cam_quat_[3]);
  const double a = config_.camera_angle_jitter_rad;
  const Eigen::Quaterniond turn = Eigen::AngleAxisd(sym(a), Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(sym(a), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(sym(a), Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond q = (q0 * turn).normalized();
  m->cam_quat[4 * camera_ + 0] = q.w();
  m->cam_quat[4 * camera_ + 1] = q.x();
  m->cam_quat[4 * camera_ + 2] = q.y();
  m->cam_quat[4 * camera_ + 3] = q.z();
}

}  // namespace sim
