// Unmapped obstacles of the navigation (paper 002, Sec. 2.1.1: the AIMM avoids obstacles its sensors see that the
// recorded map does not hold): the scenario's placement of them on each seed's route (ground truth, the scenario
// generator), the torso D435 frames that see them (the robot's side: rendered depth -> stereo noise -> obstacle
// points -> those the map does not explain), and the ground-truth clearance that scores the avoidance.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include <spdlog/spdlog.h>

#include "control/dijkstra_planner.h"
#include "control/occupancy_grid_io.h"
#include "control/path_follower.h"
#include "perception/stage_timer.h"
#include "runner_impl.h"
#include "sim/depth_sensor_model.h"

namespace scenarios {
namespace {

constexpr int kObstaclePlacementStream = 14;

// A footprint rectangle in the world: a frame, the rectangle's centre and half extents in that frame.
struct Rect {
  PlanarPose pose;
  Eigen::Vector2d center, half;
  std::array<Eigen::Vector2d, 4> Corners() const {
    const Eigen::Rotation2Dd R(pose.yaw);
    std::array<Eigen::Vector2d, 4> c;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d local = center + Eigen::Vector2d((i == 0 || i == 3) ? half.x() : -half.x(),
                                                             (i < 2) ? half.y() : -half.y());
      c[i] = Eigen::Vector2d(pose.x, pose.y) + R * local;
    }
    return c;
  }
  bool Contains(const Eigen::Vector2d& p, double margin = 0.0) const {
    const Eigen::Vector2d local = Eigen::Rotation2Dd(-pose.yaw) * (p - Eigen::Vector2d(pose.x, pose.y)) - center;
    return std::abs(local.x()) <= half.x() + margin && std::abs(local.y()) <= half.y() + margin;
  }
};

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Separating-axis test on the two rectangles' edge normals, then the smallest vertex-to-edge distance.
double RectDistance(const Rect& a, const Rect& b) {
  const auto ca = a.Corners(), cb = b.Corners();
  bool separated = false;
  for (const auto* r : {&a, &b}) {
    for (const double yaw : {r->pose.yaw, r->pose.yaw + M_PI / 2}) {
      const Eigen::Vector2d axis(std::cos(yaw), std::sin(yaw));
      double amin = 1e18, amax = -1e18, bmin = 1e18, bmax = -1e18;
      for (const auto& p : ca) amin = std::min(amin, p.dot(axis)), amax = std::max(amax, p.dot(axis));
      for (const auto& p : cb) bmin = std::min(bmin, p.dot(axis)), bmax = std::max(bmax, p.dot(axis));
      separated |= amax < bmin || bmax < amin;
    }
  }
  if (!separated) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, SegmentDistance(ca[i], cb[j], cb[(j + 1) % 4]));
      d = std::min(d, SegmentDistance(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return d;
}

Rect ObstacleRect(const MobileManipulatorSeedResult::PlacedObstacle& o) { return {o.pose, o.center, o.half_extents}; }

// Cells of `grid` whose centre lies in the rectangle (grown by half a cell, so that thin parts are not missed).
std::vector<std::pair<int, int>> CellsUnder(const common::OccupancyGrid& grid, const Rect& r) {
  Eigen::AlignedBox2d box;
  for (const auto& c : r.Corners()) box.extend(c);
  std::vector<std::pair<int, int>> cells;
  const int x0 = grid.CellX(box.min().x()), x1 = grid.CellX(box.max().x());
  const int y0 = grid.CellY(box.min().y()), y1 = grid.CellY(box.max().y());
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      if (!grid.Contains(ix, iy)) continue;
      if (r.Contains(Eigen::Vector2d(grid.CenterX(ix), grid.CenterY(iy)), 0.5 * grid.resolution)) cells.emplace_back(ix, iy);
    }
  }
  return cells;
}

}  // namespace

Eigen::AlignedBox2d detail_mm::BaseFootprint(const sim::World& world, const std::string& robot, int base_site) {
  const sim::InstanceGeometry geometry(world, robot);
  const Eigen::Isometry3d X_base_body = world.SitePose(base_site).inverse() * world.BodyPose(world.BodyId(robot));
  Eigen::AlignedBox2d footprint;
  for (const auto& q : geometry.Primitives()) {
    Eigen::Vector3d half = q.half_size;
    if (q.type != common::PrimitiveType::kBox) {
      const double hz = q.half_length_m + (q.type == common::PrimitiveType::kCapsule ? q.radius_m : 0.0);
      half = q.type == common::PrimitiveType::kSphere ? Eigen::Vector3d::Constant(q.radius_m)
                                                      : Eigen::Vector3d(q.radius_m, q.radius_m, hz);
    }
    Eigen::AlignedBox3d box;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                   (i & 4) ? half.z() : -half.z());
      box.extend(X_base_body * q.pose * corner);
    }
    // The base: what reaches below 0.6 m (chassis, wheels, bumpers, lasers, the column). The arms in their rest pose
    // reach out sideways above it (to |y| 0.94 m at 0.9-1.4 m); the model makes them visual only (contype 0).
    if (box.min().z() > 0.6) continue;
    footprint.extend(box.min().head<2>());
    footprint.extend(box.max().head<2>());
  }
  return footprint;
}

void MobileManipulatorRunner::ParkObstacles() {
  auto& I = *impl_;
  for (size_t i = 0; i < I.obstacle_instances.size(); ++i) {
    Eigen::Isometry3d& X = I.obstacle_instances[i].X_world;
    X.setIdentity();
    X.translation() = Eigen::Vector3d(0.0, 0.0, -10.0 - 2.0 * static_cast<double>(i));  // under the floor, unseen
  }
  I.ApplyObstaclePoses();
  I.placed.clear();
  I.world->Forward();
}

void MobileManipulatorRunner::PlaceUnmappedObstacles(int seed, const PlanarPose& start, const PlanarPose& goal,
                                                     MobileManipulatorSeedResult* res) {
  const auto& n = config_.navigation;
  const auto& o = n.obstacles;
  auto& I = *impl_;
  ParkObstacles();
  res->obstacles.clear();
  res->obstacle_route.clear();
  if (o.per_seed == 0) return;
  const control::DijkstraPlanner planner(n.planner);
  const control::PlanResult route = planner.Plan(I.costmap, {start.x, start.y}, {goal.x, goal.y});
  if (!route.ok()) return;  // the navigation finds and reports the same
  res->obstacle_route = route.path;
  std::vector<double> arc{0.0};
  for (size_t i = 1; i < route.path.size(); ++i) arc.push_back(arc.back() + (route.path[i] - route.path[i - 1]).norm());
  const double length = arc.back();
  auto at = [&](double s, Eigen::Vector2d* tangent) {
    const size_t i = std::min<size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin(), arc.size() - 1);
    const size_t a = i == 0 ? 0 : i - 1;
    const Eigen::Vector2d d = route.path[i] - route.path[a];
    *tangent = d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(1.0, 0.0);
    const double t = arc[i] > arc[a] ? (s - arc[a]) / (arc[i] - arc[a]) : 0.0;
    return Eigen::Vector2d(route.path[a] + std::clamp(t, 0.0, 1.0) * d);
  };
  std::mt19937_64 rng(StreamSeed(seed, 0, kObstaclePlacementStream));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<size_t> order(I.obstacle_instances.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  // The base turns in place at its start (to face its route) and at its goal: the circle its footprint sweeps there,
  // plus a margin, stays clear.
  const double sweep = (0.5 * I.robot_footprint.sizes()).norm() + I.robot_footprint.center().norm() + 0.3;
  common::OccupancyGrid with_placed = I.planning_map;
  std::vector<double> used;
  for (int k = 0; k < o.per_seed; ++k) {
    const auto& inst = I.obstacle_instances[order[k]];
    const double s_lo = o.min_from_start_m, s_hi = length - o.min_from_goal_m;
    if (s_hi <= s_lo) break;  // a short route: nothing fits on it
    for (int attempt = 0; attempt < 40; ++attempt) {
      const double s = s_lo + (s_hi - s_lo) * u01(rng);
      const double lateral = o.max_lateral_offset_m * (2.0 * u01(rng) - 1.0);
      const double yaw = common::WrapAngle(2.0 * M_PI * u01(rng));
      if (std::any_of(used.begin(), used.end(), [&](double u) { return std::abs(u - s) < o.min_separation_m; })) continue;
      // The route's point first, then its normal: the operands of one expression are unsequenced.
      Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();
      const Eigen::Vector2d on_route = at(s, &tangent);
      const Eigen::Vector2d centre = on_route + lateral * Eigen::Vector2d(-tangent.y(), tangent.x());
      MobileManipulatorSeedResult::PlacedObstacle placed;
      placed.model = inst.model;
      placed.center = inst.footprint.center();
      placed.half_extents = 0.5 * inst.footprint.sizes();
      const Eigen::Vector2d origin = centre - Eigen::Rotation2Dd(yaw) * placed.center;
      placed.pose = {origin.x(), origin.y(), yaw};
      const Rect rect = ObstacleRect(placed);
      placed.corners_world = rect.Corners();
      // On known free floor, clear of the robot at its start and at its goal.
      const auto cells = CellsUnder(I.planning_map, rect);
      if (cells.empty()) continue;
      const bool on_free_floor = std::all_of(cells.begin(), cells.end(), [&](const auto& c) {
        return I.planning_map.At(c.first, c.second) == common::OccupancyGrid::kFree;
      });
      // min_from_start/goal hold in a straight line too, not only along the route: a route that doubles back must not
      // put an obstacle in the camera's blind zone at the start (the floor comes into view 1.2 m ahead of the base).
      const Rect at_start{start, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
      const Rect at_goal{goal, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
      if (!on_free_floor || RectDistance(rect, at_start) < std::max(sweep, o.min_from_start_m) ||
          RectDistance(rect, at_goal) < std::max(sweep, o.min_from_goal_m)) {
        continue;
      }
      // A route must remain with it (and the ones before it) in the map.
      common::OccupancyGrid trial = with_placed;
      for (const auto& c : cells) trial.At(c.first, c.second) = common::OccupancyGrid::kOccupied;
      if (!planner.Plan(control::InflateObstacles(trial, n.inflation), {start.x, start.y}, {goal.x, goal.y}).ok()) continue;
      with_placed = std::move(trial);
      used.push_back(s);
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      X.translation() = Eigen::Vector3d(origin.x(), origin.y(), 0.0);
      I.obstacle_instances[order[k]].X_world = X;
      I.world->SetStaticPose(inst.instance, X);
      I.placed.push_back(placed);
      res->obstacles.push_back(placed);
      break;
    }
  }
  I.world->Forward();
  spdlog::debug("seed {}: {} of {} unmapped obstacles placed on a {:.1f} m route", seed, I.placed.size(), o.per_seed, length);
}

std::vector<Eigen::Vector2d> MobileManipulatorRunner::SenseObstacles(const PlanarPose& est,
                                                                     const common::OccupancyGrid& memory,
                                                                     uint64_t noise_seed, perception::StageTimer* timer) {
  const auto& oc = config_.navigation.obstacle_camera;
  auto& I = *impl_;
  sim::RenderedImages img;
  {
    perception::StageTimer::ScopedStage s(timer, "obstacle_render");
    I.obstacle_renderer->RenderDepth(*I.world, I.obstacle_camera, &img);  // depth is all the points read
  }
  I.HashFrame(img.depth);
  cv::Mat depth;
  {
    perception::StageTimer::ScopedStage s(timer, "obstacle_depth_noise");
    depth = sim::ApplyDepthNoise(img.depth, oc.noise, I.obstacle_intrinsics.fx, noise_seed);
  }
  perception::StageTimer::ScopedStage s(timer, "obstacle_points");
  const perception::DepthObstacleResult seen =
      perception::ObstaclePointsFromDepth(depth, I.obstacle_intrinsics, I.X_base_obstacle_camera, I.obstacle_detection);
  const std::vector<Eigen::Vector2d> unmapped =
      control::FilterMappedObstacles(memory, est, seen.points_base, oc.map_match_radius_m);
  std::vector<Eigen::Vector2d> world;
  world.reserve(unmapped.size());
  for (const auto& p : unmapped) world.push_back(control::BaseToWorld(est, p));
  return world;
}

double MobileManipulatorRunner::UnmappedObstacleClearance() const {
  const auto& I = *impl_;
  const Rect robot{I.TrueBase(), I.robot_footprint.center(), 0.5 * I.robot_footprint.sizes()};
  double d = std::numeric_limits<double>::infinity();
  for (const auto& o : I.placed) d = std::min(d, RectDistance(robot, ObstacleRect(o)));
  return d;
}

}  // namespace scenarios
