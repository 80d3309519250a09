// A 2D occupancy grid: the recorded map of a workshop (paper 002, Sec. 2.1.1: hector_mapping records it once, AMCL
// localises on it, the global planner plans on it). Same layout and meaning as ROS map_server's map (a PGM image and
// a YAML file with resolution, origin and thresholds), so maps move between this testbed and ROS tools unchanged.
// Plain data, header-only: the localiser (perception/) and the planners (control/) share it.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace common {

struct OccupancyGrid {
  // Cell states, as map_server's trinary mode reads them.
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;
  static constexpr int8_t kUnknown = -1;

  int width = 0;             // cells along x
  int height = 0;            // cells along y
  double resolution = 0.05;  // m per cell
  double origin_x = 0.0;     // m: world position of cell (0, 0)'s outer corner (the map's lower-left corner)
  double origin_y = 0.0;
  std::vector<int8_t> cells;  // row-major from the lower-left corner: index = iy * width + ix

  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  int8_t At(int ix, int iy) const { return cells[static_cast<size_t>(iy) * width + ix]; }
  int8_t& At(int ix, int iy) { return cells[static_cast<size_t>(iy) * width + ix]; }
  // The cell containing world point (x, y); may lie outside the grid (check with Contains).
  int CellX(double x) const { return static_cast<int>(std::floor((x - origin_x) / resolution)); }
  int CellY(double y) const { return static_cast<int>(std::floor((y - origin_y) / resolution)); }
  double CenterX(int ix) const { return origin_x + (ix + 0.5) * resolution; }
  double CenterY(int iy) const { return origin_y + (iy + 0.5) * resolution; }
  // Outside the grid counts as occupied: nothing plans or localises off the map.
  bool IsOccupied(int ix, int iy) const { return !Contains(ix, iy) || At(ix, iy) == kOccupied; }
};

}  // namespace common
