#include "scenarios/core/result_files.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "scenarios/core/text_format.h"

namespace scenarios {
namespace {

using nlohmann::json;

json NumberOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json MetricsJson(const std::map<std::string, double>& metrics) {
  json j = json::object();
  for (const auto& [name, value] : metrics) j[name] = NumberOrNull(value);
  return j;
}

// Replace rather than throw on invalid UTF-8: a garbled failure reason must not cost the whole record.
std::string Dump(const json& j, int indent) { return j.dump(indent, ' ', false, json::error_handler_t::replace); }

// JUnit readers reject "nan" in a time attribute.
std::string FormatSeconds(double s) { return std::isfinite(s) && s >= 0.0 ? FormatFixed(s, 3) : "0.000"; }

double NumberOr(const json& j, const char* key, double fallback) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return fallback;
  if (!it->is_number()) throw std::invalid_argument(std::string("run record: '") + key + "' is not a number");
  return it->get<double>();
}

// An int member (a seed, a count); out of int's range is malformed, not wrapped round.
int IntOr(const json& j, const char* key, int fallback) {
  const auto it = j.find(key);
  if (it == j.end()) return fallback;
  const bool in_range = it->is_number_unsigned()  ? it->get<std::uint64_t>() <= std::numeric_limits<int>::max()
                        : it->is_number_integer() ? it->get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                                        it->get<std::int64_t>() <= std::numeric_limits<int>::max()
                                                  : false;
  if (!in_range) throw std::invalid_argument(std::string("run record: '") + key + "' is not an integer in int's range");
  return it->get<int>();
}

}  // namespace

json RunRecordToJson(const RunRecord& run) {
  json timings = json::array();
  for (const StageTiming& s : run.timings) {
    timings.push_back({{"stage", s.stage},
                       {"count", s.count},
                       {"mean_ms", NumberOrNull(s.mean_ms)},
                       {"p95_ms", NumberOrNull(s.p95_ms)},
                       {"max_ms", NumberOrNull(s.max_ms)}});
  }
  return {{"seed", run.seed},
          {"completed", run.completed},
          {"failure_reason", run.failure_reason},
          {"sim_duration_s", NumberOrNull(run.sim_duration_s)},
          {"wall_s", NumberOrNull(run.wall_s)},
          {"metrics", MetricsJson(run.metrics)},
          {"timings", timings},
          {"frames_hash", run.frames_hash}};
}

RunRecord RunRecordFromJson(const json& j) {
  if (!j.is_object() || !j.contains("seed") || !j["seed"].is_number_integer() || !j.contains("completed")) {
    throw std::invalid_argument("run record: expected an object with an integer 'seed' and 'completed'");
  }
  RunRecord r;
  r.seed = IntOr(j, "seed", 0);
  if (!j["completed"].is_boolean()) throw std::invalid_argument("run record: 'completed' is not true or false");
  r.completed = j["completed"].get<bool>();
  if (j.contains("failure_reason") && j["failure_reason"].is_string()) r.failure_reason = j["failure_reason"];
  if (j.contains("frames_hash") && j["frames_hash"].is_string()) r.frames_hash = j["frames_hash"];
  const double nan = std::nan("");
  r.sim_duration_s = NumberOr(j, "sim_duration_s", nan);
  r.wall_s = NumberOr(j, "wall_s", nan);
  if (j.contains("metrics")) {
    if (!j["metrics"].is_object()) throw std::invalid_argument("run record: 'metrics' is not an object");
    for (const auto& [k, v] : j["metrics"].items()) r.metrics[k] = v.is_number() ? v.get<double>() : nan;
  }
  if (j.contains("timings")) {
    if (!j["timings"].is_array()) throw std::invalid_argument("run record: 'timings' is not a list");
    for (const auto& t : j["timings"]) {
      if (!t.is_object()) throw std::invalid_argument("run record: a 'timings' entry is not an object");
      const auto stage = t.find("stage");
      if (stage != t.end() && !stage->is_string()) throw std::invalid_argument("run record: 'stage' is not a string");
      r.timings.push_back({stage == t.end() ? "" : stage->get<std::string>(), IntOr(t, "count", 0),
                           NumberOr(t, "mean_ms", nan), NumberOr(t, "p95_ms", nan), NumberOr(t, "max_ms", nan)});
    }
  }
  return r;
}

void AppendRunJsonl(const std::string& path, const RunRecord& run) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  if (!out) throw std::runtime_error("cannot open '" + path + "' for appending: " + std::strerror(errno));
  out << Dump(RunRecordToJson(run), -1) << '\n';
  out.flush();
  if (!out) throw std::runtime_error("failed appending to '" + path + "'");
}

json SummaryToJson(const ScenarioSummary& summary) {
  json criteria = json::array();
  for (const Criterion& c : summary.criteria) {
    criteria.push_back({{"name", c.name},
                        {"metric", c.metric},
                        {"op", c.op},
                        {"threshold", NumberOrNull(c.threshold)},
                        {"value", NumberOrNull(c.value)},
                        {"passed", c.passed},
                        {"reference", c.reference}});
    if (c.confidence > 0.0) {
      criteria.back()["confidence"] = c.confidence;
      criteria.back()["bound"] = NumberOrNull(c.bound);
    }
  }
  json intervals = json::object();
  for (const auto& [name, m] : summary.intervals) {
    json& i = intervals[name];
    i = {{"method", m.method},
         {"confidence", m.confidence},
         {"low", NumberOrNull(m.low)},
         {"high", NumberOrNull(m.high)},
         {"n", m.n},
         {"mean", NumberOrNull(m.mean)},
         {"sd", NumberOrNull(m.sd)}};
    if (m.method == "wilson") i["successes"] = m.successes;
  }
  std::map<std::string, double> metrics, timings;
  for (const auto& [name, value] : summary.metrics) {
    (summary.wall_clock_metrics.count(name) ? timings : metrics)[name] = value;
  }
  json j = {{"kind", summary.kind},
            {"scenario", summary.scenario_name},
            {"scenario_file", summary.scenario_file},
            {"seeds", summary.seeds},
            {"metrics", MetricsJson(metrics)},
            {"timings", MetricsJson(timings)},
            {"criteria", criteria},
            {"passed", summary.passed},
            {"wall_s", NumberOrNull(summary.wall_s)},
            {"revision", summary.revision},
            {"command", summary.command},
            {"intervals", intervals},
            {"flaky", summary.flaky ? json(*summary.flaky) : json(nullptr)},
            {"flaky_criteria", summary.flaky_criteria}};
  if (summary.baseline) {
    json metrics = json::object();
    for (const auto& [name, v] : summary.baseline->metrics) {
      metrics[name] = {{"verdict", v.verdict},
                       {"p_value", NumberOrNull(v.p_value)},
                       {"baseline_value", NumberOrNull(v.baseline_value)},
                       {"value", NumberOrNull(v.value)}};
    }
    j["baseline"] = {{"file", summary.baseline->file},
                     {"metrics", metrics},
                     {"regressions", summary.baseline->Regressions()}};
  }
  return j;
}

void WriteSummaryJson(const std::string& path, const ScenarioSummary& summary) {
  WriteFileAtomically(path, Dump(SummaryToJson(summary), 2) + "\n");
}

void WriteJUnit(const std::string& path, const ScenarioSummary& summary, const std::vector<RunRecord>& runs) {
  const auto failed_criteria =
      std::count_if(summary.criteria.begin(), summary.criteria.end(), [](const Criterion& c) { return !c.passed; });
  const auto failed_runs = std::count_if(runs.begin(), runs.end(), [](const RunRecord& r) { return !r.completed; });
  const std::vector<std::string> regressions =
      summary.baseline ? summary.baseline->Regressions() : std::vector<std::string>{};
  const std::string tests = std::to_string(summary.criteria.size() + runs.size() + regressions.size());
  const std::string failures = std::to_string(failed_criteria + failed_runs + regressions.size());
  const std::string suite = EscapeXml(summary.scenario_name);
  const std::string time = FormatSeconds(summary.wall_s);

  std::string seeds;
  for (int s : summary.seeds) seeds += (seeds.empty() ? "" : ",") + std::to_string(s);

  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"" + suite + "\" tests=\"" + tests + "\" failures=\"" + failures +
       "\" errors=\"0\" time=\"" + time + "\">\n";
  x += "  <testsuite name=\"" + suite + "\" tests=\"" + tests + "\" failures=\"" + failures +
       "\" errors=\"0\" skipped=\"0\" time=\"" + time + "\">\n";
  x += "    <properties>\n";
  x += "      <property name=\"kind\" value=\"" + EscapeXml(summary.kind) + "\"/>\n";
  x += "      <property name=\"scenario_file\" value=\"" + EscapeXml(summary.scenario_file) + "\"/>\n";
  x += "      <property name=\"seeds\" value=\"" + seeds + "\"/>\n";
  x += "      <property name=\"revision\" value=\"" + EscapeXml(summary.revision) + "\"/>\n";
  x += "      <property name=\"command\" value=\"" + EscapeXml(summary.command) + "\"/>\n";
  x += "    </properties>\n";
  for (const RunRecord& r : runs) {
    x += "    <testcase classname=\"" + suite + "\" name=\"seed_" + std::to_string(r.seed) + "\" time=\"" +
         FormatSeconds(r.wall_s) + "\"";
    if (r.completed) {
      x += "/>\n";
      continue;
    }
    const std::string reason = r.failure_reason.empty() ? "no reason recorded" : r.failure_reason;
    const std::string body = "seed " + std::to_string(r.seed) + " stopped after " +
                             FormatSignificant(r.sim_duration_s, 6) + " s of simulation: " + reason;
    x += ">\n      <failure message=\"" + EscapeXml("run aborted: " + reason) + "\" type=\"RunAborted\">" +
         EscapeXml(body) + "</failure>\n    </testcase>\n";
  }
  for (const Criterion& c : summary.criteria) {
    x += "    <testcase classname=\"" + suite + "\" name=\"" + EscapeXml(c.name) + "\" time=\"0.000\"";
    if (c.passed) {
      x += "/>\n";
      continue;
    }
    std::string message, body;
    if (c.confidence > 0.0) {
      const std::string side = c.op == "<=" ? "high" : "low";
      const std::string level = FormatSignificant(100.0 * c.confidence, 6) + "% interval";
      message = FormatSignificant(c.bound, 6) + " (" + level + " " + side + ") " + c.op + " " +
                FormatSignificant(c.threshold, 6) + " failed";
      body = "metric " + c.metric + " = " + FormatSignificant(c.value, 9) + ", its " + level + " " + side + " bound " +
             FormatSignificant(c.bound, 9) + ", required " + c.op + " " + FormatSignificant(c.threshold, 9);
    } else {
      message = FormatSignificant(c.value, 6) + " " + c.op + " " + FormatSignificant(c.threshold, 6) + " failed";
      body = "metric " + c.metric + " = " + FormatSignificant(c.value, 9) + ", required " + c.op + " " +
             FormatSignificant(c.threshold, 9);
    }
    if (!c.reference.empty()) body += " (" + c.reference + ")";
    x += ">\n      <failure message=\"" + EscapeXml(message) + "\" type=\"CriterionFailed\">" + EscapeXml(body) +
         "</failure>\n    </testcase>\n";
  }
  for (const std::string& metric : regressions) {
    const BaselineVerdict& v = summary.baseline->metrics.at(metric);
    x += "    <testcase classname=\"" + suite + "\" name=\"" + EscapeXml("regression: " + metric) + "\" time=\"0.000\">\n";
    const std::string message = metric + " " + FormatSignificant(v.value, 6) + " vs baseline " +
                                FormatSignificant(v.baseline_value, 6) + ": worse (p = " + FormatSignificant(v.p_value, 3) + ")";
    const std::string body = "metric " + metric + " = " + FormatSignificant(v.value, 9) + ", baseline " +
                             FormatSignificant(v.baseline_value, 9) + " (" + summary.baseline->file +
                             "): a significant change (two-sided p = " + FormatSignificant(v.p_value, 3) +
                             " < 0.05) against the direction of its criterion";
    x += "      <failure message=\"" + EscapeXml(message) + "\" type=\"Regression\">" + EscapeXml(body) +
         "</failure>\n    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  WriteFileAtomically(path, x);
}

}  // namespace scenarios
