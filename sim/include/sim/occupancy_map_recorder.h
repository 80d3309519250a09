// The recorded map of a scene (paper 002, Sec. 2.1.1: a SLAM run records a 2D occupancy map once; AMCL and the global
// planner then use it). In simulation the mapping run is a laser survey with exact poses: horizontal ray fans cast
// from viewpoints that spread by flood fill through the free space reachable from a start point, each beam marking
// the cells it crosses free and the cell it ends in occupied, as an occupancy-grid mapper does. Cells no beam reached
// stay unknown (behind walls, inside racks). Whatever is to be absent from the map (the robot, per-seed obstacles,
// parts) is passed as ignored geoms.
#pragma once

#include <vector>

#include "common/occupancy_grid.h"
#include "sim/world.h"

namespace sim {

struct MapSurveyConfig {
  double x_min = -10.0, y_min = -7.5, x_max = 10.0, y_max = 7.5;  // m, the grid's extent
  double resolution_m = 0.05;
  // Scan heights (m): one for what a 2D laser sees; several for a map that also holds what a 3D sensor sees
  // (the paper projects the torso D435's 3D obstacles into the navigation costmap).
  std::vector<double> heights_m = {0.20};
  double start_x = 0.0, start_y = 0.0;  // m: a free point the survey starts from
  double viewpoint_spacing_m = 1.0;     // lattice of survey viewpoints
  double viewpoint_clearance_m = 0.3;   // a viewpoint needs this much free space around it
  int beams = 720;                      // per fan, over 360 deg
  double range_max_m = 30.0;
};

// Throws SceneError when the start point is not free or the config is degenerate.
common::OccupancyGrid SurveyOccupancyMap(const World& world, const MapSurveyConfig& config,
                                         const std::vector<int>& ignored_geoms);

}  // namespace sim
