#include "scenarios/core/metric_intervals.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "scenarios/core/statistics.h"

namespace scenarios {
namespace {

// FNV-1a: a bootstrap seed that depends on the metric's name only (std::hash may differ between libraries).
std::uint64_t NameSeed(const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::map<std::string, MetricSample> CollectMetricSamples(const MetricCatalogue& catalogue,
                                                         const std::vector<const RunRecord*>& runs) {
  std::map<std::string, MetricSample> out;
  // Which rate metrics any seed reported: the catalogue pools those over every seed (PoolSeedMetrics).
  for (const RunRecord* r : runs) {
    for (const auto& [name, v] : r->metrics) {
      const MetricSpec* spec = catalogue.Find(name);
      if (!spec || spec->wall_clock) continue;
      if (spec->pooling == Pooling::kRate) out[name].rate = true;
      if (spec->pooling == Pooling::kMean && r->completed && std::isfinite(v)) out[name].values.push_back(v);
    }
  }
  for (auto& [name, sample] : out) {
    if (!sample.rate) continue;
    for (const RunRecord* r : runs) {
      const auto it = r->metrics.find(name);
      sample.values.push_back(r->completed && it != r->metrics.end() && std::isfinite(it->second) ? it->second : 0.0);
    }
  }
  if (!runs.empty()) {
    MetricSample& completed = out["runs_completed"];
    completed.rate = true;
    for (const RunRecord* r : runs) completed.values.push_back(r->completed ? 1.0 : 0.0);
  }
  return out;
}

std::optional<MetricInterval> SampleInterval(const std::string& metric, const MetricSample& sample, double confidence) {
  const std::vector<double>& v = sample.values;
  if (v.empty()) return std::nullopt;
  MetricInterval m;
  m.confidence = confidence;
  m.n = static_cast<int>(v.size());
  double sum = 0.0;
  int ones = 0;
  bool binary = sample.rate;
  for (double x : v) {
    sum += x;
    if (x == 1.0) ++ones;
    else if (x != 0.0) binary = false;
  }
  m.mean = sum / m.n;
  double ss = 0.0;
  for (double x : v) ss += (x - m.mean) * (x - m.mean);
  m.sd = m.n >= 2 ? std::sqrt(ss / (m.n - 1)) : std::numeric_limits<double>::quiet_NaN();
  ConfidenceInterval i;
  if (binary) {
    m.method = "wilson";
    m.successes = ones;
    i = WilsonInterval(ones, m.n, confidence);
  } else {
    m.method = "bootstrap";
    i = BootstrapMeanInterval(v, confidence, 2000, NameSeed(metric));
  }
  m.low = i.low;
  m.high = i.high;
  return m;
}

std::map<std::string, MetricInterval> SampleIntervals(const std::map<std::string, MetricSample>& samples,
                                                      double confidence) {
  std::map<std::string, MetricInterval> out;
  for (const auto& [name, sample] : samples) {
    if (auto m = SampleInterval(name, sample, confidence)) out[name] = *m;
  }
  return out;
}

}  // namespace scenarios
