#include "sim/occupancy_map_recorder.h"

#include <cmath>
#include <deque>
#include <limits>
#include <set>
#include <utility>

#include "sim/simulated_laser.h"

namespace sim {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// Walks the cells a beam crosses from (x0, y0) for `length` metres (Amanatides-Woo), calling on_free for each cell
// before the end and on_hit for the end cell when the beam ended on a surface.
template <typename Free, typename Hit>
void TraceBeam(const common::OccupancyGrid& g, double x0, double y0, double dx, double dy, double length, bool hit,
               Free on_free, Hit on_hit) {
  int ix = g.CellX(x0), iy = g.CellY(y0);
  const int end_x = g.CellX(x0 + dx * length), end_y = g.CellY(y0 + dy * length);
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double next_x = g.origin_x + (ix + (step_x > 0 ? 1 : 0)) * g.resolution;
  const double next_y = g.origin_y + (iy + (step_y > 0 ? 1 : 0)) * g.resolution;
  double t_max_x = dx != 0 ? (next_x - x0) / dx : inf, t_max_y = dy != 0 ? (next_y - y0) / dy : inf;
  const double t_delta_x = dx != 0 ? g.resolution / std::abs(dx) : inf;
  const double t_delta_y = dy != 0 ? g.resolution / std::abs(dy) : inf;
  while (g.Contains(ix, iy)) {
    if (ix == end_x && iy == end_y) {
      if (hit) on_hit(ix, iy);
      return;
    }
    on_free(ix, iy);
    if (t_max_x < t_max_y) {
      if (t_max_x > length) break;
      t_max_x += t_delta_x;
      ix += step_x;
    } else {
      if (t_max_y > length) break;
      t_max_y += t_delta_y;
      iy += step_y;
    }
  }
  if (hit && g.Contains(end_x, end_y)) on_hit(end_x, end_y);
}

}  // namespace

common::OccupancyGrid SurveyOccupancyMap(const World& world, const MapSurveyConfig& c,
                                         const std::vector<int>& ignored_geoms) {
  if (!(c.resolution_m > 0) || !(c.x_max > c.x_min) || !(c.y_max > c.y_min) || c.heights_m.empty() || c.beams < 8 ||
      !(c.viewpoint_spacing_m > 0)) {
    throw SceneError(world.label(), "map survey", "degenerate extent, resolution, heights or beam count");
  }
  common::OccupancyGrid grid;
  grid.resolution = c.resolution_m;
  grid.origin_x = c.x_min;
  grid.origin_y = c.y_min;
  grid.width = static_cast<int>(std::ceil((c.x_max - c.x_min) / c.resolution_m - 1e-9));
  grid.height = static_cast<int>(std::ceil((c.y_max - c.y_min) / c.resolution_m - 1e-9));
  grid.cells.assign(static_cast<size_t>(grid.width) * grid.height, common::OccupancyGrid::kUnknown);
  std::vector<int> hits(grid.cells.size(), 0), passes(grid.cells.size(), 0);

  std::vector<bool> ignored(world.model()->ngeom, false);
  for (int g : ignored_geoms) {
    if (g >= 0 && g < world.model()->ngeom) ignored[g] = true;
  }
  // A viewpoint is usable when beams at every height leave it for at least the clearance in all directions.
  auto clear_around = [&](double x, double y) {
    for (double h : c.heights_m) {
      for (int k = 0; k < 16; ++k) {
        const double a = kTwoPi * k / 16;
        const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0.0);
        if (FirstHitIgnoring(world, Eigen::Vector3d(x, y, h), dir, ignored, c.range_max_m) < c.viewpoint_clearance_m) {
          return false;
        }
      }
    }
    return true;
  };
  if (!clear_around(c.start_x, c.start_y)) {
    throw SceneError(world.label(), "map survey", "start point is not in free space");
  }

  // Flood fill over the viewpoint lattice: a neighbour is visited when the straight line to it is free at every height.
  std::set<std::pair<int, int>> seen = {{0, 0}};
  std::deque<std::pair<int, int>> open = {{0, 0}};
  const int neighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!open.empty()) {
    const auto [i, j] = open.front();
    open.pop_front();
    const double vx = c.start_x + i * c.viewpoint_spacing_m, vy = c.start_y + j * c.viewpoint_spacing_m;
    for (double h : c.heights_m) {
      for (int b = 0; b < c.beams; ++b) {
        const double a = kTwoPi * b / c.beams;
        const double dx = std::cos(a), dy = std::sin(a);
        const double r = FirstHitIgnoring(world, Eigen::Vector3d(vx, vy, h), Eigen::Vector3d(dx, dy, 0.0), ignored,
                                          c.range_max_m);
        const bool hit = std::isfinite(r);
        TraceBeam(
            // A hit ends a hair inside the surface, so the end cell is the one the surface bounds.
            grid, vx, vy, dx, dy, hit ? r + 1e-6 : c.range_max_m, hit,
            [&](int ix, int iy) { ++passes[static_cast<size_t>(iy) * grid.width + ix]; },
            [&](int ix, int iy) { ++hits[static_cast<size_t>(iy) * grid.width + ix]; });
      }
    }
    for (const auto& n : neighbours) {
      const std::pair<int, int> next{i + n[0], j + n[1]};
      if (seen.count(next)) continue;
      const double nx = c.start_x + next.first * c.viewpoint_spacing_m;
      const double ny = c.start_y + next.second * c.viewpoint_spacing_m;
      if (nx < c.x_min || nx > c.x_max || ny < c.y_min || ny > c.y_max) continue;
      bool line_free = true;
      for (double h : c.heights_m) {
        const Eigen::Vector3d dir(n[0], n[1], 0.0);
        if (FirstHitIgnoring(world, Eigen::Vector3d(vx, vy, h), dir, ignored, c.range_max_m) <
            c.viewpoint_spacing_m + c.viewpoint_clearance_m) {
          line_free = false;
        }
      }
      if (!line_free || !clear_around(nx, ny)) continue;
      seen.insert(next);
      open.push_back(next);
    }
  }
  // A cell is occupied when beams ended in it often enough against the beams that crossed it (grazing beams cross
  // wall cells too), free when only crossed.
  for (size_t k = 0; k < grid.cells.size(); ++k) {
    if (hits[k] > 0 && hits[k] * 4 >= passes[k]) {
      grid.cells[k] = common::OccupancyGrid::kOccupied;
    } else if (passes[k] > 0) {
      grid.cells[k] = common::OccupancyGrid::kFree;
    }
  }
  return grid;
}

}  // namespace sim
