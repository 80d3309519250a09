// Domain randomisation of a scene's appearance for rendered training data: object colours, light strength and
// direction, and the camera's placement around its nominal pose, drawn per image from a seed and undone before
// the next draw, so that an image depends on its seed alone. Only what the renderer reads changes; physics and
// geometry never do. Follows the randomisation of the synthetic sets behind the reference detectors (paper 000
// Sec. III-A: synthetic furniture with varied appearance; paper 002: pose network trained on synthetic images).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/world.h"

namespace sim {

struct AppearanceRandomisationConfig {
  double recolour_rate = 0.7;                 // an instance gets random colours (its materials and textures dropped)
  double light_scale_min = 0.5;               // every light's diffuse and the headlight are scaled ...
  double light_scale_max = 1.4;               // ... by one factor drawn uniformly in [min, max]
  double light_direction_jitter_rad = 0.35;   // directional lights tilted by up to this much
  double camera_position_jitter_m = 0.0;      // the camera moved by up to this much along each world axis
  double camera_angle_jitter_rad = 0.0;       // and turned by up to this much about each of its axes
};

class AppearanceRandomiser {
 public:
  // `instances`: the objects that may be recoloured; `camera`: the camera to move (a child of the world body).
  // Remembers the scene's appearance as it is now. Throws std::invalid_argument for a camera on a moving body.
  AppearanceRandomiser(World* world, int camera, std::vector<std::string> instances,
                       AppearanceRandomisationConfig config);
  // Restores the remembered appearance, then draws a new one from `seed`; call World::Forward() before rendering.
  void Draw(uint64_t seed);
  // Restores the remembered appearance.
  void Restore();

 private:
  World* world_;
  int camera_;
  std::vector<std::vector<int>> instance_geoms_;
  AppearanceRandomisationConfig config_;
  std::vector<float> geom_rgba_, light_diffuse_;
  std::vector<int> geom_matid_;
  std::vector<double> light_dir_;
  float headlight_ambient_[3], headlight_diffuse_[3];
  double cam_pos_[3], cam_quat_[4];
};

}  // namespace sim
