// The scene seen from above, for report pages: every box geom standing above the floor as a rotated rectangle
// (its two most horizontal axes), ground truth from the compiled scene. sim/ only reads the model; pages draw it.
#pragma once

#include <string>
#include <vector>

#include "sim/world.h"

namespace sim {

struct TopViewBox {
  int geom = -1;
  std::string name;  // the geom's name, "" when unnamed
  double cx = 0.0, cy = 0.0;  // centre, world metres
  double sx = 0.0, sy = 0.0;  // full extents along the rectangle's axes
  double yaw_rad = 0.0;       // of the first axis
};

// Box geoms whose top is above 5 cm (rugs and floor tiles are left out), except those of the instance whose root
// body is `exclude_root_body` (e.g. the robot itself; -1 for none). At the world's current state.
std::vector<TopViewBox> TopViewBoxes(const World& world, int exclude_root_body);

}  // namespace sim
