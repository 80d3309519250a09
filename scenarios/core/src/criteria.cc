#include "scenarios/core/criteria.h"

#include <cmath>
#include <limits>

#include "scenarios/core/metric_catalogue.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/text_format.h"

namespace scenarios {

std::string CriterionName(const CriterionConfig& c) {
  std::string name = c.metric + " " + c.op + " " + FormatSignificant(c.threshold, 6);
  if (c.confidence > 0.0) name += " (" + FormatSignificant(100.0 * c.confidence, 6) + "% interval)";
  return name;
}

std::vector<Criterion> EvaluateCriteria(const std::vector<CriterionConfig>& criteria,
                                        const std::map<std::string, double>& metrics, const IntervalSource& intervals) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<Criterion> out;
  for (const auto& c : criteria) {
    Criterion k;
    k.name = CriterionName(c);
    k.metric = c.metric;
    k.op = c.op;
    k.threshold = c.threshold;
    k.reference = c.reference;
    const auto it = metrics.find(c.metric);
    k.value = it == metrics.end() ? kNaN : it->second;
    k.confidence = c.confidence;
    // The number compared: the pooled value, or with a confidence the bound on the side the threshold guards.
    double compared = k.value;
    if (c.confidence > 0.0) {
      const std::optional<ConfidenceInterval> interval = intervals ? intervals(c.metric, c.confidence) : std::nullopt;
      k.bound = !interval ? kNaN : (c.op == "<=" ? interval->high : interval->low);
      compared = k.bound;
    } else {
      k.bound = kNaN;
    }
    k.passed = std::isfinite(compared) && (c.op == "<=" ? compared <= c.threshold : compared >= c.threshold);
    out.push_back(k);
  }
  return out;
}

void CheckCriteriaMetrics(const std::string& file, const std::string& field, const std::vector<CriterionConfig>& criteria,
                          const MetricCatalogue& catalogue) {
  for (size_t i = 0; i < criteria.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    const MetricSpec* spec = catalogue.Find(criteria[i].metric);
    if (!spec) {
      throw ScenarioError(file, at + ".metric",
                          "unknown metric '" + criteria[i].metric + "' (known: " + catalogue.NameList() + ")");
    }
    if (criteria[i].confidence <= 0.0) continue;
    // Only a rate or a mean over seeds has an interval (core/metric_intervals.h); a timing is no function of the seed.
    if (spec->pooling != Pooling::kRate && spec->pooling != Pooling::kMean) {
      throw ScenarioError(file, at + ".confidence",
                          "needs a metric pooled as a rate or a mean over seeds; '" + criteria[i].metric +
                              "' is pooled as " + PoolingName(spec->pooling) + " and has no interval");
    }
    if (spec->wall_clock) {
      throw ScenarioError(file, at + ".confidence",
                          "'" + criteria[i].metric + "' measures the host's speed (wall clock) and has no interval");
    }
  }
}

CriterionConfig RunsCompletedCriterion() {
  return {"runs_completed", ">=", 1.0, "every seed must run to its end (no physics instability, no failure)"};
}

}  // namespace scenarios
