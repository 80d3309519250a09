#include "scenarios/core/metric_catalogue.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace scenarios {
namespace {

bool Matches(const std::string& pattern, const std::string& name) {
  const size_t star = pattern.find('*');
  if (star == std::string::npos) return pattern == name;
  const std::string head = pattern.substr(0, star), tail = pattern.substr(star + 1);
  return name.size() > head.size() + tail.size() && name.compare(0, head.size(), head) == 0 &&
         name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

const char* PoolingName(Pooling p) {
  switch (p) {
    case Pooling::kMean: return "mean over seeds";
    case Pooling::kMax: return "max over seeds";
    case Pooling::kSum: return "sum over seeds";
    case Pooling::kRate: return "rate over seeds (failed = 0)";
    case Pooling::kPooled: return "pooled from every seed's records";
  }
  return "?";
}

MetricCatalogue::MetricCatalogue() {
  Add({"runs_completed", "1", Pooling::kPooled, "share of the seeds that ran to their end (computed by the core)"});
}

MetricCatalogue::MetricCatalogue(std::initializer_list<MetricSpec> specs) : MetricCatalogue() {
  for (const auto& s : specs) Add(s);
}

void MetricCatalogue::Add(MetricSpec spec) {
  for (const auto& s : specs_) {
    if (s.name == spec.name) throw std::logic_error("metric catalogue: '" + spec.name + "' declared twice");
  }
  if (spec.name.find('*') == std::string::npos) exact_[spec.name] = specs_.size();
  specs_.push_back(std::move(spec));
}

const MetricSpec* MetricCatalogue::Find(const std::string& name) const {
  if (const auto it = exact_.find(name); it != exact_.end()) return &specs_[it->second];
  for (const auto& s : specs_) {
    if (s.name.find('*') != std::string::npos && Matches(s.name, name)) return &s;
  }
  return nullptr;
}

std::string MetricCatalogue::NameList() const {
  std::string out;
  for (const auto& s : specs_) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

std::map<std::string, double> MetricCatalogue::PoolSeedMetrics(const std::vector<const RunRecord*>& runs) const {
  std::map<std::string, std::vector<double>> completed;  // finite values of completed seeds
  std::map<std::string, double> rate_sums;
  for (const RunRecord* r : runs) {
    for (const auto& [name, v] : r->metrics) {
      const MetricSpec* spec = Find(name);
      if (!spec) throw std::logic_error("metric '" + name + "' of seed " + std::to_string(r->seed) + " is not in the catalogue");
      if (spec->pooling == Pooling::kPooled) continue;
      if (spec->pooling == Pooling::kRate) {
        rate_sums[name] += r->completed && std::isfinite(v) ? v : 0.0;
        continue;
      }
      if (r->completed && std::isfinite(v)) completed[name].push_back(v);
    }
  }
  std::map<std::string, double> out;
  for (const auto& [name, sum] : rate_sums) out[name] = runs.empty() ? 0.0 : sum / runs.size();
  for (const auto& [name, v] : completed) {
    const Pooling p = Find(name)->pooling;
    if (p == Pooling::kMax) {
      out[name] = *std::max_element(v.begin(), v.end());
    } else {
      double s = 0;
      for (double x : v) s += x;
      out[name] = p == Pooling::kSum ? s : s / v.size();
    }
  }
  return out;
}

}  // namespace scenarios
