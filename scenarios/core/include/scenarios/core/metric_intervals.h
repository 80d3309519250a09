// Confidence intervals of a scenario's pooled metrics over its seeds (issue 12, item 5): a rate whose seeds score 0
// or 1 gets a Wilson interval, a mean (or a rate with fractional seeds) a percentile bootstrap interval, each taken
// over the per-seed values exactly as the metric catalogue pools them. Wall-clock metrics get none.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/core/metric_catalogue.h"
#include "scenarios/core/run_record.h"

namespace scenarios {

// The per-seed values behind one pooled metric, as its Pooling counts them.
struct MetricSample {
  bool rate = false;           // kRate (and runs_completed): every seed, a failed one or one without a value as 0
  std::vector<double> values;  // kMean: the completed seeds' finite values
};

// The samples of every kRate and kMean metric of `runs` that is not wall-clock, and runs_completed (each seed 1 when
// it completed), in the same seeds the catalogue pools. A metric without any value has no sample.
std::map<std::string, MetricSample> CollectMetricSamples(const MetricCatalogue& catalogue,
                                                         const std::vector<const RunRecord*>& runs);

// The sample's interval at `confidence`: Wilson when every value is 0 or 1 and it is a rate, else the percentile
// bootstrap of the mean (2000 resamples, seeded by the metric's name so the same run gives the same interval).
// nullopt for an empty sample.
std::optional<MetricInterval> SampleInterval(const std::string& metric, const MetricSample& sample, double confidence);

// SampleInterval of every sample.
std::map<std::string, MetricInterval> SampleIntervals(const std::map<std::string, MetricSample>& samples,
                                                      double confidence = 0.95);

}  // namespace scenarios
