// Minimum-cost rectangular assignment for the tracking scorers, computed the way py-motmetrics gets it: SciPy's
// linear_sum_assignment (Crouse 2016, "On implementing 2D rectangular assignment algorithms", Sec. III: shortest
// augmenting paths, Jonker-Volgenant without initialisation), reproduced step for step so that ties break as SciPy
// breaks them, behind the do-not-pair handling of motmetrics.lap (py-motmetrics >= 1.2, lsa_solve_scipy).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace scenarios {

// scipy.optimize.linear_sum_assignment(cost): min(rows, cols) (row, column) pairs of least total cost, sorted by row.
// A tall matrix is solved transposed, as SciPy does, so the same tie-breaks hold. Throws std::invalid_argument on a
// non-finite entry (SciPy rejects NaN and -inf; +inf is do-not-pair only through MotMetricsAssignment here).
std::vector<std::pair<int, int>> LinearSumAssignment(const Eigen::MatrixXd& cost);

// motmetrics.lap.linear_sum_assignment with the SciPy solver: NaN and infinite entries mark do-not-pair pairs. They
// are replaced by 2 r c + 1 (r = min(rows, cols), c = max |finite entry| + 1), large enough that trading a valid pair
// for one of them never lowers the total; all entries 0 when none is finite. After solving, pairs on do-not-pair
// entries are dropped. So among assignments that use valid pairs only it returns one with the most pairs, then the
// least total cost. Sorted by row; empty for an empty matrix.
std::vector<std::pair<int, int>> MotMetricsAssignment(const Eigen::MatrixXd& cost);

}  // namespace scenarios
