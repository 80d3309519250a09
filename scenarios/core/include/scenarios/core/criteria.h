// Pass criteria as a small library (CARLA scenario_runner's criteria, reduced to what the testbed needs): a
// scenario file states `metric op threshold` with the reference the threshold comes from; after the seeds
// ran, each is evaluated against the summary's metrics. One name format for every system. With `confidence`, a
// criterion holds only when the metric's confidence interval over seeds clears the threshold, not only its mean.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/core/statistics.h"

namespace scenarios {

class MetricCatalogue;

// One criterion as the scenario file states it.
struct CriterionConfig {
  std::string metric;  // a summary metric of the scenario's system (its MetricCatalogue)
  std::string op;      // "<=" or ">="
  double threshold = 0.0;
  std::string reference;  // where the threshold comes from, e.g. "reference Sec. V-B3: mean ATE x 0.042 m"
  // 0: the pooled value must clear the threshold. In (0.5, 1): the interval at this confidence must (">=": its low
  // bound, "<=": its high bound); only for metrics pooled as a rate or a mean (CheckCriteriaMetrics).
  double confidence = 0.0;
};

// One criterion as evaluated.
struct Criterion {
  std::string name;       // "metric op threshold", e.g. "ate_mean_x_m <= 0.042"
  std::string metric;
  std::string op;
  double threshold = 0.0;
  std::string reference;
  double value = 0.0;     // measured; NaN when the metric is missing or not finite
  bool passed = false;    // a NaN value fails
  double confidence = 0.0;  // as configured; 0: plain
  double bound = 0.0;       // with confidence: the interval bound compared with the threshold (NaN when none)
};

// "metric op threshold" with the threshold in at most 6 significant digits ("0.3", not "0.300000"), and
// " (95% interval)" for a criterion with confidence 0.95.
std::string CriterionName(const CriterionConfig& criterion);

// A metric's interval at a confidence; nullopt when the metric has none (no values, or not a rate or mean).
using IntervalSource = std::function<std::optional<ConfidenceInterval>(const std::string& metric, double confidence)>;

// Criteria with a confidence read their bound from `intervals` (none given: every such criterion fails).
std::vector<Criterion> EvaluateCriteria(const std::vector<CriterionConfig>& criteria,
                                        const std::map<std::string, double>& metrics,
                                        const IntervalSource& intervals = {});

// Every criterion names a metric of the catalogue; otherwise ScenarioError(file, "<field>[i].metric", "unknown
// metric 'x' (known: ...)"). A criterion with a confidence needs a metric with an interval (pooled as a rate or a
// mean, not wall-clock): otherwise ScenarioError(file, "<field>[i].confidence", ...).
void CheckCriteriaMetrics(const std::string& file, const std::string& field, const std::vector<CriterionConfig>& criteria,
                          const MetricCatalogue& catalogue);

// The criterion every scenario has: each seed ran to its end (no physics instability, no failed seed).
CriterionConfig RunsCompletedCriterion();

}  // namespace scenarios
