// A system's metrics as a catalogue: each metric's unit, what it measures, and how its per-seed values pool
// into the scenario's summary. Criteria are checked against it when a file is loaded, and `testbed systems`
// prints it. One catalogue per system (scenarios/<system>/), none of them known to the core.
#pragma once

#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "scenarios/core/run_record.h"

namespace scenarios {

enum class Pooling {
  kMean,    // mean of the completed seeds' finite values
  kMax,     // maximum of the completed seeds' finite values
  kSum,     // sum of the completed seeds' finite values
  kRate,    // a per-seed rate in [0, 1] over every seed: a failed seed, or one without a value, counts as 0
  kPooled,  // computed by the system from the seeds' raw records (e.g. precision over every frame of every seed)
};
const char* PoolingName(Pooling p);

struct MetricSpec {
  std::string name;  // exact, or a pattern with one '*' standing for any non-empty text ("timing_*_ms")
  std::string unit;  // "m", "deg", "s", "ms", "cm", "mm", "%", "1" (a ratio or rate), "count"
  Pooling pooling = Pooling::kMean;
  std::string description;
  bool wall_clock = false;  // measures the host's speed (timings, real-time factor): not a function of the seed
};

class MetricCatalogue {
 public:
  // Every catalogue starts with runs_completed, which the core computes for every scenario.
  MetricCatalogue();
  MetricCatalogue(std::initializer_list<MetricSpec> specs);
  // Throws std::logic_error on a duplicate name: two definitions of a metric are a bug.
  void Add(MetricSpec spec);
  // The exact entry, else the first pattern that matches; nullptr when none.
  const MetricSpec* Find(const std::string& name) const;
  const std::vector<MetricSpec>& specs() const { return specs_; }
  // Comma-separated names, for error messages.
  std::string NameList() const;

  // Pools the per-seed metrics of `runs` by each metric's Pooling; kPooled metrics are skipped (the system
  // computes them). A per-seed metric the catalogue does not know is a bug: std::logic_error.
  std::map<std::string, double> PoolSeedMetrics(const std::vector<const RunRecord*>& runs) const;

 private:
  std::vector<MetricSpec> specs_;
  std::map<std::string, size_t> exact_;
};

}  // namespace scenarios
