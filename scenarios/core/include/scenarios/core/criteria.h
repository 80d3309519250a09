// Pass criteria as a small library (CARLA scenario_runner's criteria, reduced to what the testbed needs): a
// scenario file states `metric op threshold` with the reference the threshold comes from; after the seeds
// ran, each is evaluated against the summary's metrics. One name format for every system.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace scenarios {

class MetricCatalogue;

// One criterion as the scenario file states it.
struct CriterionConfig {
  std::string metric;  // a summary metric of the scenario's system (its MetricCatalogue)
  std::string op;      // "<=" or ">="
  double threshold = 0.0;
  std::string reference;  // where the threshold comes from, e.g. "reference Sec. V-B3: mean ATE x 0.042 m"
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
};

// "metric op threshold" with the threshold in at most 6 significant digits ("0.3", not "0.300000").
std::string CriterionName(const CriterionConfig& criterion);

std::vector<Criterion> EvaluateCriteria(const std::vector<CriterionConfig>& criteria,
                                        const std::map<std::string, double>& metrics);

// Every criterion names a metric of the catalogue; otherwise ScenarioError(file, "<field>[i].metric", "unknown
// metric 'x' (known: ...)").
void CheckCriteriaMetrics(const std::string& file, const std::string& field, const std::vector<CriterionConfig>& criteria,
                          const MetricCatalogue& catalogue);

// The criterion every scenario has: each seed ran to its end (no physics instability, no failed seed).
CriterionConfig RunsCompletedCriterion();

}  // namespace scenarios
