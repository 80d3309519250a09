#include "control/path_follower.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "config_checks.h"

namespace control {
namespace {

using common::AngleDiff;

// Closest point of segment ab to p: (parameter t in [0, 1], distance).
std::pair<double, double> ClosestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                           const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return {t, (a + t * ab - p).norm()};
}

}  // namespace

void PathFollowerConfig::Validate() const {
  RequirePositive("lookahead_m", lookahead_m);
  RequirePositive("max_speed_mps", max_speed_mps);
  RequirePositive("max_yaw_rate_radps", max_yaw_rate_radps);
  RequirePositive("max_accel_mps2", max_accel_mps2);
  RequirePositive("max_yaw_accel_radps2", max_yaw_accel_radps2);
  RequirePositive("goal_decel_mps2", goal_decel_mps2);
  RequirePositive("kp_position_per_s", kp_position_per_s);
  RequirePositive("kp_yaw_per_s", kp_yaw_per_s);
  RequirePositive("position_tolerance_m", position_tolerance_m);
  RequirePositive("yaw_tolerance_rad", yaw_tolerance_rad);
  RequirePositive("final_yaw_distance_m", final_yaw_distance_m);
  RequirePositive("corridor_half_width_m", corridor_half_width_m);
  RequirePositive("check_distance_m", check_distance_m);
}

std::string StatusName(PathFollowerOutput::Status status) {
  switch (status) {
    case PathFollowerOutput::Status::kIdle:
      return "idle";
    case PathFollowerOutput::Status::kFollowing:
      return "following";
    case PathFollowerOutput::Status::kArrived:
      return "arrived";
    case PathFollowerOutput::Status::kBlocked:
      return "blocked";
  }
  return "unknown";
}

Eigen::Vector2d BaseToWorld(const common::PlanarPose& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  return {pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y()};
}

Eigen::Vector2d WorldToBase(const common::PlanarPose& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double dx = p.x() - pose.x, dy = p.y() - pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

PathFollower::PathFollower(PathFollowerConfig config) : config_(config) { config_.Validate(); }

void PathFollower::SetPath(std::vector<Eigen::Vector2d> path, std::optional<double> final_yaw) {
  if (path.empty()) throw std::invalid_argument("PathFollower::SetPath: the path is empty");
  for (const Eigen::Vector2d& p : path)
    if (!p.allFinite()) throw std::invalid_argument("PathFollower::SetPath: path points must be finite");
  if (final_yaw && !std::isfinite(*final_yaw))
    throw std::invalid_argument("PathFollower::SetPath: final_yaw must be finite");
  path_ = std::move(path);
  arc_.assign(path_.size(), 0.0);
  for (size_t k = 1; k < path_.size(); ++k) arc_[k] = arc_[k - 1] + (path_[k] - path_[k - 1]).norm();
  final_yaw_ = final_yaw;
  if (final_yaw_) final_yaw_ = common::WrapAngle(*final_yaw_);
  progress_m_ = 0.0;
  arrived_ = false;
}

void PathFollower::ClearPath() {
  path_.clear();
  arc_.clear();
  final_yaw_.reset();
  progress_m_ = 0.0;
  arrived_ = false;
}

void PathFollower::Reset() {
  ClearPath();
  last_twist_ = {};
}

Eigen::Vector2d PathFollower::PointAt(double s) const {
  if (s <= 0.0 || path_.size() == 1) return path_.front();
  if (s >= arc_.back()) return path_.back();
  const size_t k = static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
  const double len = arc_[k] - arc_[k - 1];
  const double t = len > 0.0 ? (s - arc_[k - 1]) / len : 0.0;
  return path_[k - 1] + t * (path_[k] - path_[k - 1]);
}

double PathFollower::TangentYawAt(double s) const {
  // The direction of the segment at s (the last non-degenerate one at the end).
  size_t k = static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
  k = std::clamp<size_t>(k, 1, path_.size() - 1);
  for (size_t j = k; j >= 1; --j) {
    const Eigen::Vector2d d = path_[j] - path_[j - 1];
    if (d.squaredNorm() > 1e-12) return std::atan2(d.y(), d.x());
  }
  return 0.0;
}

PathFollowerOutput PathFollower::Update(const common::PlanarPose& pose, const std::vector<Eigen::Vector2d>& obstacles,
                                        double dt) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw))
    throw std::invalid_argument("PathFollower::Update: pose must be finite");
  if (!(dt >= 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("PathFollower::Update: dt must be finite and >= 0, got " + std::to_string(dt));
  PathFollowerOutput out;
  if (path_.empty()) {
    last_twist_ = {};
    return out;
  }
  const Eigen::Vector2d p(pose.x, pose.y);
  const double total = arc_.back();

  // Progress: the closest point within a window around the last one, so a path passing near itself (a U-turn round
  // a rack) does not make the base jump ahead.
  const double window_back = config_.lookahead_m, window_ahead = 2.0 * config_.lookahead_m + 1.0;
  double best_d = std::numeric_limits<double>::infinity(), best_s = progress_m_;
  if (path_.size() == 1) {
    best_d = (path_.front() - p).norm();
    best_s = 0.0;
  }
  for (size_t k = 1; k < path_.size(); ++k) {
    if (arc_[k] < progress_m_ - window_back || arc_[k - 1] > progress_m_ + window_ahead) continue;
    const auto [t, d] = ClosestOnSegment(path_[k - 1], path_[k], p);
    if (d < best_d) {
      best_d = d;
      best_s = arc_[k - 1] + t * (arc_[k] - arc_[k - 1]);
    }
  }
  progress_m_ = best_s;
  out.cross_track_m = best_d;
  const double remaining_along = total - progress_m_;
  const Eigen::Vector2d goal = path_.back();
  const double goal_distance = (goal - p).norm();
  out.distance_to_goal_m = remaining_along + best_d;

  // Desired heading: the final yaw near the end (when given), else along the path.
  const bool final_phase = final_yaw_.has_value() && remaining_along <= config_.final_yaw_distance_m;
  const double desired_yaw =
      final_phase ? *final_yaw_ : TangentYawAt(std::min(progress_m_ + config_.lookahead_m, total));
  out.yaw_error_rad = AngleDiff(desired_yaw, pose.yaw);

  // Arrival, with hysteresis so noise on the estimate does not restart the base.
  const double band = arrived_ ? 2.0 : 1.0;
  const bool at_end = remaining_along <= config_.lookahead_m;
  const bool yaw_ok = !final_yaw_ || std::abs(AngleDiff(*final_yaw_, pose.yaw)) <= band * config_.yaw_tolerance_rad;
  arrived_ = at_end && goal_distance <= band * config_.position_tolerance_m && yaw_ok;
  if (arrived_) {
    out.status = PathFollowerOutput::Status::kArrived;
    last_twist_ = {};
    return out;
  }

  // Blocked: an obstacle point within the corridor along the path ahead (from the base to the path, then along it).
  std::vector<Eigen::Vector2d> corridor{p, PointAt(progress_m_)};
  const double check_end = std::min(progress_m_ + config_.check_distance_m, total);
  for (size_t k = 0; k < path_.size(); ++k)
    if (arc_[k] > progress_m_ && arc_[k] < check_end) corridor.push_back(path_[k]);
  corridor.push_back(PointAt(check_end));
  double first_block = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& q_base : obstacles) {
    if (!q_base.allFinite()) continue;  // an invalid return, not an obstacle
    const Eigen::Vector2d q = BaseToWorld(pose, q_base);
    double along = 0.0;
    bool first = true;
    for (size_t k = 1; k < corridor.size(); ++k) {
      const double seg = (corridor[k] - corridor[k - 1]).norm();
      if (seg < 1e-9) continue;
      const auto [t, d] = ClosestOnSegment(corridor[k - 1], corridor[k], q);
      // Behind the base is not ahead: skip points whose closest corridor point is where the corridor starts.
      const bool behind = first && t <= 0.0;
      first = false;
      if (d < config_.corridor_half_width_m && !behind) {
        out.blocking_points_world.push_back(q);
        first_block = std::min(first_block, along + t * seg);
        break;
      }
      if (behind && d < config_.corridor_half_width_m) break;  // beside or behind the base: not on the way
      along += seg;
    }
  }
  if (!out.blocking_points_world.empty()) {
    out.status = PathFollowerOutput::Status::kBlocked;
    out.blocked_at_m = first_block;
    last_twist_ = {};
    return out;
  }

  // Translation toward the lookahead point, braking for the goal.
  const Eigen::Vector2d carrot = PointAt(progress_m_ + config_.lookahead_m);
  Eigen::Vector2d to_carrot = carrot - p;
  double speed = std::min({config_.max_speed_mps, std::sqrt(2.0 * config_.goal_decel_mps2 * out.distance_to_goal_m),
                           config_.kp_position_per_s * (at_end ? goal_distance : out.distance_to_goal_m)});
  if (config_.drive_where_looking && !final_phase) speed *= std::max(0.0, std::cos(out.yaw_error_rad));
  Eigen::Vector2d v_world = Eigen::Vector2d::Zero();
  if (to_carrot.norm() > 1e-9) v_world = speed * to_carrot.normalized();
  // Never overshoot the goal within one tick.
  if (at_end && dt > 0.0 && v_world.norm() * dt > goal_distance) v_world *= goal_distance / (v_world.norm() * dt);
  const double wz = std::clamp(config_.kp_yaw_per_s * out.yaw_error_rad, -config_.max_yaw_rate_radps,
                               config_.max_yaw_rate_radps);

  common::BodyTwist target;
  const Eigen::Vector2d v_base = WorldToBase({0.0, 0.0, pose.yaw}, v_world);
  target.vx = v_base.x();
  target.vy = v_base.y();
  target.wz = wz;
  // Acceleration limit relative to the last command.
  Eigen::Vector2d dv(target.vx - last_twist_.vx, target.vy - last_twist_.vy);
  const double max_dv = config_.max_accel_mps2 * dt;
  if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
  const double dw = std::clamp(target.wz - last_twist_.wz, -config_.max_yaw_accel_radps2 * dt,
                               config_.max_yaw_accel_radps2 * dt);
  out.twist = {last_twist_.vx + dv.x(), last_twist_.vy + dv.y(), last_twist_.wz + dw};
  out.status = PathFollowerOutput::Status::kFollowing;
  last_twist_ = out.twist;
  return out;
}

std::vector<Eigen::Vector2d> FilterMappedObstacles(const common::OccupancyGrid& grid, const common::PlanarPose& pose,
                                                   const std::vector<Eigen::Vector2d>& points_base,
                                                   double match_radius_m) {
  if (!(match_radius_m >= 0.0) || !std::isfinite(match_radius_m))
    throw std::invalid_argument("FilterMappedObstacles: match_radius_m must be finite and >= 0");
  std::vector<Eigen::Vector2d> unmapped;
  const int r = static_cast<int>(std::ceil(match_radius_m / grid.resolution));
  for (const Eigen::Vector2d& q_base : points_base) {
    if (!q_base.allFinite()) continue;
    const Eigen::Vector2d q = BaseToWorld(pose, q_base);
    const int cx = grid.CellX(q.x()), cy = grid.CellY(q.y());
    bool mapped = false;
    for (int dy = -r; dy <= r && !mapped; ++dy) {
      for (int dx = -r; dx <= r && !mapped; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (!grid.Contains(x, y) || grid.At(x, y) != common::OccupancyGrid::kOccupied) continue;
        // Distance from the point to the cell's square, not its centre: a wall's surface is half a cell nearer.
        const double ex = std::max(0.0, std::abs(q.x() - grid.CenterX(x)) - 0.5 * grid.resolution);
        const double ey = std::max(0.0, std::abs(q.y() - grid.CenterY(y)) - 0.5 * grid.resolution);
        mapped = std::hypot(ex, ey) <= match_radius_m;
      }
    }
    if (!mapped) unmapped.push_back(q_base);
  }
  return unmapped;
}

int MarkObstacles(common::OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& points_world, double padding_m) {
  if (!(padding_m >= 0.0) || !std::isfinite(padding_m)) throw std::invalid_argument("MarkObstacles: padding_m must be >= 0");
  int added = 0;
  auto mark = [&](int x, int y) {
    if (!grid.Contains(x, y) || grid.At(x, y) == common::OccupancyGrid::kOccupied) return;
    grid.At(x, y) = common::OccupancyGrid::kOccupied;
    ++added;
  };
  const int r = static_cast<int>(std::ceil(padding_m / grid.resolution));
  for (const Eigen::Vector2d& q : points_world) {
    if (!q.allFinite()) continue;
    const int x = grid.CellX(q.x()), y = grid.CellY(q.y());
    mark(x, y);  // the point's own cell, always
    for (int dy = -r; dy <= r && padding_m > 0.0; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::hypot(grid.CenterX(x + dx) - q.x(), grid.CenterY(y + dy) - q.y()) <= padding_m) mark(x + dx, y + dy);
      }
    }
  }
  return added;
}

std::optional<double> FirstBlockedOnPath(const CostMap& costmap, const std::vector<Eigen::Vector2d>& path,
                                         const Eigen::Vector2d& from_world, double skip_m) {
  if (path.empty()) throw std::invalid_argument("FirstBlockedOnPath: empty path");
  // The closest point of the path to from_world: segment index and the point on it.
  size_t seg = 0;
  Eigen::Vector2d closest = path.front();
  double best = (path.front() - from_world).norm();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path[i], ab = path[i + 1] - a;
    const double t = ab.squaredNorm() > 1e-12 ? std::clamp((from_world - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = a + t * ab;
    if ((q - from_world).norm() < best) {
      best = (q - from_world).norm();
      seg = i;
      closest = q;
    }
  }
  const double step = 0.5 * costmap.resolution;
  double s = 0.0;
  Eigen::Vector2d a = closest;
  for (size_t i = seg + 1; i <= path.size(); ++i) {
    const Eigen::Vector2d b = i < path.size() ? path[i] : path.back();
    const double len = (b - a).norm();
    for (double d = 0.0; d <= len; d += step) {
      if (s + d >= skip_m) {
        const Eigen::Vector2d q = a + (len > 1e-12 ? d / len : 0.0) * (b - a);
        if (costmap.IsBlocked(costmap.CellX(q.x()), costmap.CellY(q.y()))) return s + d;
      }
    }
    s += len;
    a = b;
    if (i == path.size()) break;
  }
  return std::nullopt;
}

}  // namespace control
