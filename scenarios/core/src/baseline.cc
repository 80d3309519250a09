#include "scenarios/core/baseline.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scenarios/core/scenario_error.h"
#include "scenarios/core/statistics.h"

namespace scenarios {
namespace {

using nlohmann::json;

const json& Member(const std::string& file, const json& j, const std::string& path, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) throw ScenarioError(file, path + key, "missing");
  return j.at(key);
}

std::string String(const std::string& file, const json& j, const std::string& path, const std::string& key) {
  const json& v = Member(file, j, path, key);
  if (!v.is_string()) throw ScenarioError(file, path + key, "expected a string");
  return v.get<std::string>();
}

// A number; JSON null (how summary.json writes NaN) when `nullable`.
double Number(const std::string& file, const json& j, const std::string& path, const std::string& key, bool nullable) {
  const json& v = Member(file, j, path, key);
  if (nullable && v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) throw ScenarioError(file, path + key, nullable ? "expected a number or null" : "expected a number");
  return v.get<double>();
}

int Count(const std::string& file, const json& j, const std::string& path, const std::string& key) {
  const json& v = Member(file, j, path, key);
  // An unsigned JSON number above LLONG_MAX reads back negative through get<long long>: compare as unsigned.
  const bool count = v.is_number_unsigned() ? v.get<std::uint64_t>() <= std::numeric_limits<int>::max()
                                            : v.is_number_integer() && v.get<long long>() >= 0 &&
                                                  v.get<long long>() <= std::numeric_limits<int>::max();
  if (!count) throw ScenarioError(file, path + key, "expected a count >= 0 (within int's range)");
  return v.get<int>();
}

// The direction the scenario's criteria give a metric: +1 higher is better, -1 lower is better, 0 none (no criterion,
// or criteria that disagree).
int Direction(const ScenarioSummary& s, const std::string& metric) {
  int dir = 0;
  for (const Criterion& c : s.criteria) {
    if (c.metric != metric) continue;
    const int d = c.op == ">=" ? 1 : -1;
    if (dir != 0 && dir != d) return 0;
    dir = d;
  }
  return dir;
}

}  // namespace

BaselineSummary ReadBaselineSummary(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file, "file", "cannot be read (--baseline expects a summary.json of an earlier run)");
  std::stringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::exception& e) {
    throw ScenarioError(file, "file", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw ScenarioError(file, "file", "expected a JSON object (a summary.json)");
  BaselineSummary b;
  b.file = file;
  b.kind = String(file, j, "", "kind");
  b.scenario = String(file, j, "", "scenario");
  if (!j.contains("intervals")) {
    throw ScenarioError(file, "intervals", "missing: not a summary.json of this testbed, or one written before intervals");
  }
  const json& intervals = j.at("intervals");
  if (!intervals.is_object()) throw ScenarioError(file, "intervals", "expected an object (metric -> interval)");
  for (const auto& [name, v] : intervals.items()) {
    const std::string p = "intervals." + name + ".";
    MetricInterval m;
    m.method = String(file, v, p, "method");
    if (m.method != "wilson" && m.method != "bootstrap") {
      throw ScenarioError(file, p + "method", "expected \"wilson\" or \"bootstrap\", got \"" + m.method + "\"");
    }
    m.confidence = Number(file, v, p, "confidence", false);
    m.low = Number(file, v, p, "low", true);
    m.high = Number(file, v, p, "high", true);
    m.n = Count(file, v, p, "n");
    m.mean = Number(file, v, p, "mean", true);
    m.sd = Number(file, v, p, "sd", true);
    if (m.method == "wilson") {
      m.successes = Count(file, v, p, "successes");
      if (m.successes > m.n) throw ScenarioError(file, p + "successes", "more successes than seeds (n)");
    }
    b.intervals[name] = m;
  }
  return b;
}

void CheckBaselineIsOf(const BaselineSummary& baseline, const std::string& kind, const std::string& scenario) {
  if (baseline.kind != kind) {
    throw ScenarioError(baseline.file, "kind", "the baseline is of kind '" + baseline.kind + "', this run is '" + kind + "'");
  }
  if (baseline.scenario != scenario) {
    throw ScenarioError(baseline.file, "scenario",
                        "the baseline is of scenario '" + baseline.scenario + "', this run is '" + scenario + "'");
  }
}

BaselineComparison CompareWithBaseline(const BaselineSummary& baseline, const ScenarioSummary& current, double alpha) {
  BaselineComparison out;
  out.file = baseline.file;
  for (const auto& [name, now] : current.intervals) {
    const auto it = baseline.intervals.find(name);
    if (it == baseline.intervals.end()) continue;
    const MetricInterval& before = it->second;
    BaselineVerdict v;
    v.baseline_value = before.mean;
    v.value = now.mean;
    if (before.method == "wilson" && now.method == "wilson") {
      v.p_value = FisherExactTwoSided(before.successes, before.n - before.successes, now.successes, now.n - now.successes);
    } else {
      // A rate whose seeds were fractional on one side is compared as a mean; n < 2 on a side gives p = 1.
      const auto sd = [](double s) { return std::isfinite(s) ? s : 0.0; };
      v.p_value = WelchTTest(before.n, before.mean, sd(before.sd), now.n, now.mean, sd(now.sd)).p_value;
    }
    const bool significant = v.p_value < alpha && std::isfinite(v.value) && std::isfinite(v.baseline_value);
    const int dir = Direction(current, name);
    if (!significant) {
      v.verdict = "unchanged";
    } else if (dir == 0) {
      v.verdict = "changed";
    } else {
      v.verdict = (v.value > v.baseline_value) == (dir > 0) ? "better" : "worse";
    }
    out.metrics[name] = v;
  }
  return out;
}

}  // namespace scenarios
