// Local planner of the AIMM's navigation (paper 002, Sec. 2.1.1): follows the global planner's path with the
// holonomic swerve base and stops when an obstacle that is not in the map (seen by the lasers or the torso D435)
// blocks the path ahead, so the caller replans on the grid with the obstacle marked.
//
// Why not TEB: the paper uses teb_local_planner, which optimises a time-parameterised band of poses against
// obstacle distance, time and kinodynamic costs and deforms the path around new obstacles on its own. This follower
// is a pure-pursuit-like tracker instead: a lookahead point on the path, a speed profile that brakes for the goal,
// heading along the path (so the forward-looking D435 sees where the base goes) and the final yaw at the end. It
// leaves avoidance to the global planner: blocked -> mark -> replan. Deterministic and without the band's local
// minima or tuning, at the price of a stop before each replan instead of a smooth swerve round the obstacle.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/occupancy_grid.h"
#include "common/planar_pose.h"
#include "control/occupancy_grid_io.h"

namespace control {

struct PathFollowerConfig {
  double lookahead_m = 0.6;         // the carrot's distance along the path ahead of the closest point
  double max_speed_mps = 0.8;       // cruise, below the base's 2 m/s software limit
  double max_yaw_rate_radps = 0.8;
  double max_accel_mps2 = 0.5;      // rate limit on the body velocity (both axes together)
  double max_yaw_accel_radps2 = 1.5;
  double goal_decel_mps2 = 0.3;     // speed <= sqrt(2 a d) with d the distance left along the path
  double kp_position_per_s = 1.2;   // speed <= kp * distance to the goal: the final, exponential approach
  double kp_yaw_per_s = 1.5;
  double position_tolerance_m = 0.05;
  double yaw_tolerance_rad = 0.05;
  double final_yaw_distance_m = 1.0;  // within this of the goal (along the path) the base turns to the final yaw
  // Translation slows with cos(heading error) while the base turns toward the path tangent, and waits for the turn
  // beyond 90 deg: the base drives where its forward camera looks.
  bool drive_where_looking = true;
  // Obstacle check: a point closer than corridor_half_width_m to the path within check_distance_m ahead blocks it.
  // The half width is the base's half width plus a margin; keep it at most the planner's inscribed radius, or walls
  // beside a planned path block it (pass only unmapped points, see FilterMappedObstacles).
  double corridor_half_width_m = 0.45;
  double check_distance_m = 2.5;

  // Throws ControllerConfigError (field = the member name) on a non-positive or non-finite value.
  void Validate() const;
};

struct PathFollowerOutput {
  enum class Status { kIdle, kFollowing, kArrived, kBlocked };
  Status status = Status::kIdle;
  common::BodyTwist twist;         // base frame; zero when idle, arrived or blocked
  double distance_to_goal_m = 0.0;  // along the path from the closest point, plus the distance to it
  double cross_track_m = 0.0;       // distance from the base to the path
  double yaw_error_rad = 0.0;       // desired - current yaw
  // When blocked: the obstacle points (world frame) inside the corridor, for the caller to mark on the grid, and
  // the distance along the path from the base to the first of them.
  std::vector<Eigen::Vector2d> blocking_points_world;
  double blocked_at_m = 0.0;
};

std::string StatusName(PathFollowerOutput::Status status);  // "idle", "following", "arrived", "blocked"

class PathFollower {
 public:
  // Throws ControllerConfigError for an invalid config.
  explicit PathFollower(PathFollowerConfig config = {});

  // A new path (world waypoints from the global planner, start first), optionally with the yaw to end at; clears
  // progress and the arrived state but keeps the last command for the acceleration limit. Throws
  // std::invalid_argument on an empty path, non-finite points or yaw.
  void SetPath(std::vector<Eigen::Vector2d> path_world, std::optional<double> final_yaw = std::nullopt);
  void ClearPath();  // back to kIdle
  void Reset();      // no path, base taken to be at rest

  // One control tick: pose of the base in the map frame (localisation), obstacle points in the base frame (lasers,
  // D435 projected to the ground plane; pass only those absent from the map), dt since the last tick. While
  // following, the twist stays within the speed and acceleration limits; blocked, arrived and idle command zero at
  // once (a stop, not a ramp). Throws std::invalid_argument on a non-finite pose or a negative/non-finite dt.
  PathFollowerOutput Update(const common::PlanarPose& pose_world, const std::vector<Eigen::Vector2d>& obstacles_base,
                            double dt);

  bool has_path() const { return !path_.empty(); }
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  const PathFollowerConfig& config() const { return config_; }

 private:
  Eigen::Vector2d PointAt(double s) const;  // point at arc length s along the path, clamped to its ends
  double TangentYawAt(double s) const;

  PathFollowerConfig config_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> arc_;  // cumulative arc length at each waypoint
  std::optional<double> final_yaw_;
  double progress_m_ = 0.0;  // arc length of the closest point, never decreasing by more than the search window
  bool arrived_ = false;
  common::BodyTwist last_twist_;
};

// Obstacle points (base frame) that are not explained by the map: those farther than match_radius_m from every
// occupied cell of `grid`, for a base at pose_world. What the follower and the replanner should react to.
std::vector<Eigen::Vector2d> FilterMappedObstacles(const common::OccupancyGrid& grid,
                                                   const common::PlanarPose& pose_world,
                                                   const std::vector<Eigen::Vector2d>& points_base,
                                                   double match_radius_m = 0.15);

// Marks the cells containing the given world points occupied (points off the grid are skipped): the obstacle the
// follower reported, entered into a copy of the map before re-inflating and replanning. Returns how many cells were
// not occupied before (0: nothing new, no need to inflate again).
// With padding_m > 0 every cell whose centre lies within padding_m of a point is marked: a sensor that sees only the
// faces turned toward it, with range noise, leaves the rest of an obstacle's extent unmarked otherwise.
int MarkObstacles(common::OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& points_world, double padding_m = 0.0);

// Whether the rest of `path` (world waypoints) is still passable on `costmap`: sampled at the costmap's resolution
// from the path point closest to `from_world`, skipping the first skip_m of it (where the robot already stands: an
// obstacle marked beside the base puts its own cell in the inscribed zone, and replanning cannot help there). Returns
// the arc length (from that closest point) of the first sample on an inscribed or lethal cell or off the map, or
// nothing when the path is clear. What a global planner's "replan when the path is blocked" checks after new
// obstacles were marked. Throws std::invalid_argument on an empty path.
std::optional<double> FirstBlockedOnPath(const CostMap& costmap, const std::vector<Eigen::Vector2d>& path,
                                         const Eigen::Vector2d& from_world, double skip_m);

// Body-frame point -> world for a base at `pose_world`, and back.
Eigen::Vector2d BaseToWorld(const common::PlanarPose& pose_world, const Eigen::Vector2d& p_base);
Eigen::Vector2d WorldToBase(const common::PlanarPose& pose_world, const Eigen::Vector2d& p_world);

}  // namespace control
