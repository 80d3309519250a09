#include "control/dijkstra_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

#include "config_checks.h"

namespace control {
namespace {

void RequireNonNegative(const char* key, double value) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw ControllerConfigError(key, std::string(key) + " must be a finite number >= 0, got " + std::to_string(value));
}

struct Cell {
  int x, y;
};

}  // namespace

void DijkstraPlannerConfig::Validate() const {
  RequireNonNegative("cost_factor", cost_factor);
  RequireNonNegative("start_escape_radius_m", start_escape_radius_m);
}

std::string StatusName(PlanResult::Status status) {
  switch (status) {
    case PlanResult::Status::kSuccess:
      return "success";
    case PlanResult::Status::kStartInObstacle:
      return "start_in_obstacle";
    case PlanResult::Status::kGoalInObstacle:
      return "goal_in_obstacle";
    case PlanResult::Status::kNoPath:
      return "no_path";
  }
  return "unknown";
}

DijkstraPlanner::DijkstraPlanner(DijkstraPlannerConfig config) : config_(config) { config_.Validate(); }

PlanResult DijkstraPlanner::Plan(const CostMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const {
  if (!start.allFinite() || !goal.allFinite())
    throw std::invalid_argument("DijkstraPlanner::Plan: start and goal must be finite");
  const size_t n = static_cast<size_t>(std::max(map.width, 0)) * static_cast<size_t>(std::max(map.height, 0));
  if (map.cost.size() != n || !(map.resolution > 0.0))
    throw std::invalid_argument("DijkstraPlanner::Plan: costmap sizes do not match width * height");

  PlanResult result;
  const Cell s{map.CellX(start.x()), map.CellY(start.y())};
  const Cell g{map.CellX(goal.x()), map.CellY(goal.y())};
  if (!map.Contains(s.x, s.y) || map.At(s.x, s.y) == CostMap::kLethal ||
      (map.At(s.x, s.y) == CostMap::kInscribed && config_.start_escape_radius_m <= 0.0)) {
    result.status = PlanResult::Status::kStartInObstacle;
    result.message = map.Contains(s.x, s.y) ? "start lies on an obstacle of the costmap" : "start lies off the map";
    return result;
  }
  if (map.IsBlocked(g.x, g.y)) {
    result.status = PlanResult::Status::kGoalInObstacle;
    result.message = map.Contains(g.x, g.y) ? "goal lies within the inscribed radius of an obstacle"
                                            : "goal lies off the map";
    return result;
  }

  const double escape2 = config_.start_escape_radius_m * config_.start_escape_radius_m;
  auto passable = [&](int x, int y) {
    if (!map.Contains(x, y)) return false;
    const uint8_t c = map.At(x, y);
    if (c < CostMap::kInscribed) return true;
    if (c != CostMap::kInscribed) return false;
    const double dx = map.CenterX(x) - start.x(), dy = map.CenterY(y) - start.y();
    return dx * dx + dy * dy <= escape2;
  };
  auto index = [&](int x, int y) { return static_cast<size_t>(y) * map.width + x; };
  auto step_cost = [&](int x, int y, double length) {
    const double c = std::min<double>(map.At(x, y), CostMap::kMaxInflated);
    return length * (1.0 + config_.cost_factor * c / CostMap::kMaxInflated);
  };

  // Dijkstra from the start; stops when the goal is settled.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<bool> settled(n, false);
  using Entry = std::pair<double, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  dist[index(s.x, s.y)] = 0.0;
  open.push({0.0, index(s.x, s.y)});
  const size_t goal_index = index(g.x, g.y);
  const double diag = std::sqrt(2.0) * map.resolution;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (settled[i]) continue;
    settled[i] = true;
    ++result.expanded_cells;
    if (i == goal_index) break;
    const int x = static_cast<int>(i % map.width), y = static_cast<int>(i / map.width);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (!passable(nx, ny)) continue;
        // A diagonal step squeezes between its two side cells: both must be passable.
        if (dx != 0 && dy != 0 && (!passable(x + dx, y) || !passable(x, y + dy))) continue;
        const size_t j = index(nx, ny);
        if (settled[j]) continue;
        const double nd = d + step_cost(nx, ny, dx != 0 && dy != 0 ? diag : map.resolution);
        if (nd < dist[j]) {
          dist[j] = nd;
          parent[j] = static_cast<int>(i);
          open.push({nd, j});
        }
      }
    }
  }
  if (!settled[goal_index]) {
    result.status = PlanResult::Status::kNoPath;
    result.message = "the goal is not connected to the start on the costmap";
    return result;
  }
  result.cost = dist[goal_index];

  std::vector<Cell> cells;
  for (int i = static_cast<int>(goal_index); i >= 0; i = parent[static_cast<size_t>(i)])
    cells.push_back({i % map.width, i / map.width});
  std::reverse(cells.begin(), cells.end());
  // Waypoints: the exact start, the inner cell centres, the exact goal.
  std::vector<Eigen::Vector2d> points;
  points.push_back(start);
  for (size_t k = 1; k + 1 < cells.size(); ++k) points.emplace_back(map.CenterX(cells[k].x), map.CenterY(cells[k].y));
  points.push_back(goal);

  if (config_.simplify && points.size() > 2) {
    // Sampling a tenth of a cell apart visits every cell a segment crosses but for corner clips, which the
    // inflation margin absorbs.
    auto line_ok = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, uint8_t max_cost) {
      const int samples = static_cast<int>(std::ceil((b - a).norm() / (0.1 * map.resolution))) + 1;
      for (int k = 0; k <= samples; ++k) {
        const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / samples);
        const int x = map.CellX(p.x()), y = map.CellY(p.y());
        if (!passable(x, y) || map.At(x, y) > max_cost) return false;
      }
      return true;
    };
    std::vector<Eigen::Vector2d> simple{points.front()};
    size_t anchor = 0;
    while (anchor + 1 < points.size()) {
      size_t best = anchor + 1;
      uint8_t route_max = std::max(map.At(cells[anchor].x, cells[anchor].y), map.At(cells[best].x, cells[best].y));
      for (size_t j = anchor + 2; j < points.size(); ++j) {
        route_max = std::max(route_max, map.At(cells[j].x, cells[j].y));
        if (!line_ok(points[anchor], points[j], route_max)) break;
        best = j;
      }
      simple.push_back(points[best]);
      anchor = best;
    }
    points = std::move(simple);
  }
  result.path = std::move(points);
  for (size_t k = 1; k < result.path.size(); ++k) result.length_m += (result.path[k] - result.path[k - 1]).norm();
  result.status = PlanResult::Status::kSuccess;
  result.message = "path found";
  return result;
}

}  // namespace control
