#include "scenarios/wheelchair/linear_sum_assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace scenarios {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Working state of the solver on an nr x nc matrix with nr <= nc (every row gets a column).
struct Solver {
  const Eigen::MatrixXd& cost;  // the wide matrix, indexed (row, column)
  bool transposed;              // cost(i, j) reads the caller's (j, i)
  int nr, nc;
  std::vector<double> u, v, shortest_path_costs;
  std::vector<int> path, col4row, row4col, remaining;
  std::vector<bool> sr, sc;

  double At(int i, int j) const { return transposed ? cost(j, i) : cost(i, j); }

  // Dijkstra-like search for the shortest augmenting path from row i; returns the free column it ends in and the
  // path's length in *min_val. The visiting order, the tie rule (among equal reduced costs prefer a free column) and
  // the reversed initial order of `remaining` are SciPy's: they decide which of several optimal assignments comes out.
  int AugmentingPath(int i, double* min_val) {
    double min_v = 0.0;
    int num_remaining = nc;
    for (int it = 0; it < nc; ++it) remaining[it] = nc - it - 1;
    std::fill(sr.begin(), sr.end(), false);
    std::fill(sc.begin(), sc.end(), false);
    std::fill(shortest_path_costs.begin(), shortest_path_costs.end(), kInf);
    int sink = -1;
    while (sink == -1) {
      int index = -1;
      double lowest = kInf;
      sr[i] = true;
      for (int it = 0; it < num_remaining; ++it) {
        const int j = remaining[it];
        const double r = min_v + At(i, j) - u[i] - v[j];
        if (r < shortest_path_costs[j]) {
          path[j] = i;
          shortest_path_costs[j] = r;
        }
        if (shortest_path_costs[j] < lowest || (shortest_path_costs[j] == lowest && row4col[j] == -1)) {
          lowest = shortest_path_costs[j];
          index = it;
        }
      }
      min_v = lowest;
      // Finite costs always leave a path; reaching here would mean the caller let a non-finite entry through.
      if (min_v == kInf || index < 0) throw std::logic_error("LinearSumAssignment: no augmenting path");
      const int j = remaining[index];
      if (row4col[j] == -1) {
        sink = j;
      } else {
        i = row4col[j];
      }
      sc[j] = true;
      remaining[index] = remaining[--num_remaining];
    }
    *min_val = min_v;
    return sink;
  }

  void Solve() {
    for (int cur_row = 0; cur_row < nr; ++cur_row) {
      double min_val = 0.0;
      const int sink = AugmentingPath(cur_row, &min_val);
      // Dual update.
      u[cur_row] += min_val;
      for (int i = 0; i < nr; ++i) {
        if (sr[i] && i != cur_row) u[i] += min_val - shortest_path_costs[col4row[i]];
      }
      for (int j = 0; j < nc; ++j) {
        if (sc[j]) v[j] -= min_val - shortest_path_costs[j];
      }
      // Augment along the path.
      int j = sink;
      while (true) {
        const int i = path[j];
        row4col[j] = i;
        std::swap(col4row[i], j);
        if (i == cur_row) break;
      }
    }
  }
};

}  // namespace

std::vector<std::pair<int, int>> LinearSumAssignment(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  std::vector<std::pair<int, int>> out;
  if (rows == 0 || cols == 0) return out;
  if (!cost.allFinite()) throw std::invalid_argument("LinearSumAssignment: every cost must be finite");
  const bool transposed = cols < rows;
  const int nr = transposed ? cols : rows, nc = transposed ? rows : cols;
  Solver s{cost,
           transposed,
           nr,
           nc,
           std::vector<double>(nr, 0.0),
           std::vector<double>(nc, 0.0),
           std::vector<double>(nc, kInf),
           std::vector<int>(nc, -1),
           std::vector<int>(nr, -1),
           std::vector<int>(nc, -1),
           std::vector<int>(nc, 0),
           std::vector<bool>(nr, false),
           std::vector<bool>(nc, false)};
  s.Solve();
  for (int i = 0; i < nr; ++i) {
    if (transposed) {
      out.emplace_back(s.col4row[i], i);
    } else {
      out.emplace_back(i, s.col4row[i]);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<int, int>> MotMetricsAssignment(const Eigen::MatrixXd& cost) {
  std::vector<std::pair<int, int>> out;
  if (cost.size() == 0) return out;
  const auto valid = cost.array().isFinite();
  Eigen::MatrixXd finite;
  if (valid.all()) {
    finite = cost;
  } else if (!valid.any()) {
    finite = Eigen::MatrixXd::Zero(cost.rows(), cost.cols());
  } else {
    const double r = static_cast<double>(std::min(cost.rows(), cost.cols()));
    double c = 0.0;
    for (Eigen::Index j = 0; j < cost.cols(); ++j) {
      for (Eigen::Index i = 0; i < cost.rows(); ++i) {
        if (valid(i, j)) c = std::max(c, std::abs(cost(i, j)));
      }
    }
    c += 1.0;
    const double large = 2.0 * r * c + 1.0;
    finite = valid.select(cost, Eigen::MatrixXd::Constant(cost.rows(), cost.cols(), large));
  }
  for (const auto& p : LinearSumAssignment(finite)) {
    if (valid(p.first, p.second)) out.push_back(p);
  }
  return out;
}

}  // namespace scenarios
