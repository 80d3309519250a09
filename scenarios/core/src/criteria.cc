#include "scenarios/core/criteria.h"

#include <cmath>
#include <limits>

#include "scenarios/core/metric_catalogue.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/text_format.h"

namespace scenarios {

std::string CriterionName(const CriterionConfig& c) {
  return c.metric + " " + c.op + " " + FormatSignificant(c.threshold, 6);
}

std::vector<Criterion> EvaluateCriteria(const std::vector<CriterionConfig>& criteria,
                                        const std::map<std::string, double>& metrics) {
  std::vector<Criterion> out;
  for (const auto& c : criteria) {
    Criterion k;
    k.name = CriterionName(c);
    k.metric = c.metric;
    k.op = c.op;
    k.threshold = c.threshold;
    k.reference = c.reference;
    const auto it = metrics.find(c.metric);
    k.value = it == metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
    k.passed = std::isfinite(k.value) && (c.op == "<=" ? k.value <= c.threshold : k.value >= c.threshold);
    out.push_back(k);
  }
  return out;
}

void CheckCriteriaMetrics(const std::string& file, const std::string& field, const std::vector<CriterionConfig>& criteria,
                          const MetricCatalogue& catalogue) {
  for (size_t i = 0; i < criteria.size(); ++i) {
    if (catalogue.Find(criteria[i].metric)) continue;
    throw ScenarioError(file, field + "[" + std::to_string(i) + "].metric",
                        "unknown metric '" + criteria[i].metric + "' (known: " + catalogue.NameList() + ")");
  }
}

CriterionConfig RunsCompletedCriterion() {
  return {"runs_completed", ">=", 1.0, "every seed must run to its end (no physics instability, no failure)"};
}

}  // namespace scenarios
