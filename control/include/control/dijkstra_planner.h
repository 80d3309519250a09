// Global planner of the AIMM's navigation (paper 002, Sec. 2.1.1: Dijkstra's algorithm as in ROS global_planner):
// the cheapest 8-connected route over the inflated costmap (control/occupancy_grid_io.h) between two world points,
// where a step costs its length plus its length weighted by the inflation cost, so routes keep clear of walls.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/occupancy_grid_io.h"

namespace control {

struct DijkstraPlannerConfig {
  // A step of length l into a cell of cost c costs l * (1 + cost_factor * c / CostMap::kMaxInflated) (m): with 3
  // (global_planner's default cost_factor) a step next to the inscribed zone counts as 4 steps in the open.
  double cost_factor = 3.0;
  // A start inside the inscribed zone (not on an obstacle cell itself) happens after docking, or when localisation
  // puts the robot a little into a wall's inflation: the route may then cross inscribed cells within this distance
  // of the start to get out. 0 = fail with kStartInObstacle instead.
  double start_escape_radius_m = 0.6;
  // Drops waypoints whose neighbours see each other along a line of cells that is free of inscribed cells and no
  // costlier than the route it replaces (so simplification never trades clearance for length).
  bool simplify = true;

  // Throws ControllerConfigError (field = the member name) on a negative or non-finite value.
  void Validate() const;
};

struct PlanResult {
  enum class Status { kSuccess, kStartInObstacle, kGoalInObstacle, kNoPath };
  Status status = Status::kNoPath;
  std::string message;
  // World waypoints (m) from the start to the goal, both exact (not snapped to cell centres); empty unless kSuccess.
  std::vector<Eigen::Vector2d> path;
  double length_m = 0.0;   // of `path`
  double cost = 0.0;       // of the grid route before simplification (m, cost-weighted)
  int expanded_cells = 0;  // cells Dijkstra settled

  bool ok() const { return status == Status::kSuccess; }
};

std::string StatusName(PlanResult::Status status);  // "success", "start_in_obstacle", "goal_in_obstacle", "no_path"

class DijkstraPlanner {
 public:
  // Throws ControllerConfigError for an invalid config.
  explicit DijkstraPlanner(DijkstraPlannerConfig config = {});

  // A start off the map or on an obstacle cell is kStartInObstacle (on an inscribed cell it escapes, see config);
  // a goal off the map or inscribed/lethal is kGoalInObstacle (the robot cannot stand there); kNoPath when the goal
  // is not connected to the start. Diagonal steps need both side cells passable (no cutting obstacle corners).
  // Throws std::invalid_argument on non-finite points or a costmap whose sizes do not match.
  PlanResult Plan(const CostMap& costmap, const Eigen::Vector2d& start_world, const Eigen::Vector2d& goal_world) const;

  const DijkstraPlannerConfig& config() const { return config_; }

 private:
  DijkstraPlannerConfig config_;
};

}  // namespace control
