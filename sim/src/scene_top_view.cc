#include "sim/scene_top_view.h"

#include <cmath>

namespace sim {

std::vector<TopViewBox> TopViewBoxes(const World& world, int exclude_root_body) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  std::vector<TopViewBox> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_BOX) continue;
    int top = m->geom_bodyid[g];
    while (top > 0 && m->body_parentid[top] != 0) top = m->body_parentid[top];
    if (top == exclude_root_body) continue;
    const double* size = m->geom_size + 3 * g;
    const double* xm = d->geom_xmat + 9 * g;
    const double* xp = d->geom_xpos + 3 * g;
    // Horizontal extent of the box: project its axes on the floor; skip thin floor-like slabs (rugs, floor tiles).
    const double z_half = std::abs(xm[6]) * size[0] + std::abs(xm[7]) * size[1] + std::abs(xm[8]) * size[2];
    if (xp[2] + z_half < 0.05) continue;
    // The box axis nearest vertical is the one whose z component is largest; the other two span the rectangle.
    int up = 0;
    for (int k = 1; k < 3; ++k) {
      if (std::abs(xm[6 + k]) > std::abs(xm[6 + up])) up = k;
    }
    const int a0 = up == 0 ? 1 : 0, a1 = up == 2 ? 1 : 2;
    TopViewBox b;
    b.geom = g;
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    b.name = name ? name : "";
    b.cx = xp[0];
    b.cy = xp[1];
    b.sx = 2 * size[a0];
    b.sy = 2 * size[a1];
    b.yaw_rad = std::atan2(xm[3 + a0], xm[a0]);
    out.push_back(b);
  }
  return out;
}

}  // namespace sim
