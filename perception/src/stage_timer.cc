#include "perception/stage_timer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace perception {

std::map<std::string, StageTimer::StageStats> StageTimer::Stats() const {
  std::map<std::string, StageStats> stats;
  for (const auto& [stage, samples] : samples_ms_) {
    if (samples.empty()) continue;
    std::vector<double> sorted = samples;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    const size_t rank = static_cast<size_t>(std::ceil(0.95 * static_cast<double>(n)));
    StageStats& s = stats[stage];
    s.count = static_cast<int>(n);
    s.mean_ms = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(n);
    s.p95_ms = sorted[std::max<size_t>(rank, 1) - 1];
    s.max_ms = sorted.back();
  }
  return stats;
}

}  // namespace perception
