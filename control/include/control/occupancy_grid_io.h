// The recorded map on disk and the costmap the global planner plans on (paper 002, Sec. 2.1.1: hector_mapping
// records a 2D occupancy map, ROS global_planner plans on it). Files are ROS map_server's (PGM P5 + YAML, trinary
// mode); the inflation follows costmap_2d's inflation layer (lethal, inscribed, exponentially decaying cost).
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/occupancy_grid.h"

namespace control {

// A map file that cannot be read or is malformed: names the file and the field (a YAML key, or "header" / "pixels"
// of the image), so the CLI can report it as bad user input.
class MapFileError : public std::runtime_error {
 public:
  MapFileError(std::string file, std::string field, const std::string& what)
      : std::runtime_error(file + ": " + field + ": " + what), file_(std::move(file)), field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_, field_;
};

// The YAML fields of a map_server map, with map_saver's defaults.
struct MapFileMetadata {
  std::string image;  // as written in the YAML: relative paths are relative to the YAML file's folder
  double resolution = 0.05;
  double origin_x = 0.0, origin_y = 0.0, origin_yaw = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;  // just below map_saver's unknown grey 205 = (255 - 205) / 255 = 0.19608
  std::string mode = "trinary";
};

// Reads a map_server map: the YAML (required: image, resolution, origin, negate, occupied_thresh, free_thresh;
// optional: mode, which must be "trinary") and its binary PGM. As map_server: occupancy p = (255 - v) / 255 of
// the pixel v (v inverted first when negate), occupied when p > occupied_thresh, free when p < free_thresh,
// unknown otherwise. PGM row 0 is the map's top (largest y), so rows are flipped into the grid's lower-left
// layout. Unknown YAML keys are errors (a typo must not fall back to a default). origin yaw must be 0:
// common::OccupancyGrid is axis-aligned. Throws MapFileError naming the YAML or image file and the field.
common::OccupancyGrid ReadOccupancyGrid(const std::string& yaml_path, MapFileMetadata* metadata_out = nullptr);

// Writes `grid` as map_saver does: a PGM with free 254, occupied 0 and unknown 205, and a YAML next to it naming
// it by file name (`image_file_name`, default: the YAML's stem + ".pgm"), with map_saver's thresholds and
// mode: trinary. Each file is written to "<path>.tmp" and renamed into place. Throws std::invalid_argument for a
// grid whose cells do not match width * height or whose resolution is not positive, MapFileError naming the file
// when it cannot be written.
void WriteOccupancyGrid(const common::OccupancyGrid& grid, const std::string& yaml_path,
                        const std::string& image_file_name = "");

// costmap_2d's cost values.
struct CostMap {
  static constexpr uint8_t kFree = 0;
  static constexpr uint8_t kMaxInflated = 252;  // the largest decaying cost, just outside the inscribed radius
  static constexpr uint8_t kInscribed = 253;    // the robot's centre here puts its footprint on an obstacle
  static constexpr uint8_t kLethal = 254;       // an obstacle cell of the map

  int width = 0, height = 0;  // same geometry as the grid it was made from
  double resolution = 0.05;
  double origin_x = 0.0, origin_y = 0.0;
  std::vector<uint8_t> cost;         // row-major from the lower-left corner, as common::OccupancyGrid
  std::vector<float> obstacle_distance_m;  // centre-to-centre distance to the nearest obstacle cell (inf: none)

  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  uint8_t At(int ix, int iy) const { return cost[static_cast<size_t>(iy) * width + ix]; }
  float DistanceAt(int ix, int iy) const { return obstacle_distance_m[static_cast<size_t>(iy) * width + ix]; }
  int CellX(double x) const { return static_cast<int>(std::floor((x - origin_x) / resolution)); }
  int CellY(double y) const { return static_cast<int>(std::floor((y - origin_y) / resolution)); }
  double CenterX(int ix) const { return origin_x + (ix + 0.5) * resolution; }
  double CenterY(int iy) const { return origin_y + (iy + 0.5) * resolution; }
  // Inscribed or lethal, or off the map: the robot's centre must not be there.
  bool IsBlocked(int ix, int iy) const { return !Contains(ix, iy) || At(ix, iy) >= kInscribed; }
};

struct InflationConfig {
  // Cells whose centre lies within this of an obstacle cell's centre become kInscribed. For a rectangular base,
  // the radius of the circle the footprint inscribes is the optimistic choice (costmap_2d's), the circumscribed
  // one the safe choice; the AIMM's 1.20 x 0.80 m base has 0.40 and 0.72 m.
  double inscribed_radius_m = 0.45;
  // Beyond the inscribed radius, up to this distance, the cost decays as
  // kMaxInflated * exp(-cost_scaling_factor * (d - inscribed_radius_m)), as costmap_2d's inflation layer; 0 beyond.
  double inflation_radius_m = 1.0;
  double cost_scaling_factor = 5.0;  // 1/m
  bool unknown_is_obstacle = true;   // unknown cells count as obstacles (lethal and inflated)

  // Throws ControllerConfigError (field = the member name) on non-positive or non-finite values or
  // inflation_radius_m < inscribed_radius_m.
  void Validate() const;
};

// Obstacle cells (occupied, and unknown when so configured) become kLethal; other cells get their cost from the
// exact Euclidean distance to the nearest obstacle cell. Throws ControllerConfigError for an invalid config,
// std::invalid_argument for a grid whose cells do not match width * height.
CostMap InflateObstacles(const common::OccupancyGrid& grid, const InflationConfig& config = {});

}  // namespace control
