#include "scenarios/core/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "scenarios/core/result_files.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/text_format.h"
#include "scenarios/core/yaml_fields.h"

namespace scenarios {
namespace fs = std::filesystem;
using nlohmann::json;
using yaml_detail::Fields;

std::string SweepPoint::Dir() const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "points/%03d", index);
  return buf;
}

std::string SweepConfig::FieldOf(int index, const std::string& path) const {
  if (from_grid) return path.empty() ? "grid" : "grid." + path;
  const std::string p = "points[" + std::to_string(index) + "]";
  return path.empty() ? p : p + "." + path;
}

bool IsSweepFile(const std::string& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file);
    return root.IsMap() && root["kind"].IsScalar() && root["kind"].Scalar() == "sweep";
  } catch (const YAML::Exception&) {
    return false;  // not YAML: the scenario loader says why
  }
}

namespace {

// A swept value must be something a scenario field can hold: a scalar, a list or a mapping, not null.
YAML::Node SweptValue(const std::string& file, const std::string& field, const YAML::Node& v) {
  if (!v.IsDefined() || v.IsNull()) throw ScenarioError(file, field, "a swept value must not be null");
  return YAML::Clone(v);
}

}  // namespace

SweepConfig LoadSweep(const std::string& file) {
  const YAML::Node root = yaml_detail::LoadScenarioFile(file);
  Fields f(file, "", root, {"kind", "name", "description", "scenario", "seeds", "ci_seeds", "grid", "points", "objectives"});
  SweepConfig s;
  s.file = file;
  const std::string kind = f.Required<std::string>("kind");
  if (kind != "sweep") f.Fail("kind", "expected 'sweep', got '" + kind + "'");
  s.name = f.Required<std::string>("name");
  f.Optional("description", &s.description);
  s.scenario_file = (fs::path(file).parent_path() / f.Required<std::string>("scenario")).lexically_normal().string();
  if (!yaml_detail::IsRegularFile(s.scenario_file)) f.Fail("scenario", "no such file: " + s.scenario_file);
  if (f.Has("seeds")) {
    s.seeds = f.Required<int>("seeds");
    if (*s.seeds < 1) f.Fail("seeds", "must be >= 1");
  }
  if (f.Has("ci_seeds")) {
    s.ci_seeds = f.Required<int>("ci_seeds");
    if (*s.ci_seeds < 1) f.Fail("ci_seeds", "must be >= 1");
    if (s.seeds && *s.ci_seeds > *s.seeds) f.Fail("ci_seeds", "must be within 1..seeds");
  }
  const bool grid = f.Has("grid"), points = f.Has("points");
  if (grid == points) f.Fail(grid ? "points" : "grid", "give exactly one of grid (every combination) and points (a list)");
  s.from_grid = grid;
  if (grid) {
    const YAML::Node g = f.Node("grid");
    if (!g.IsMap() || g.size() == 0) f.Fail("grid", "expected a non-empty mapping of field path -> list of values");
    std::vector<std::vector<YAML::Node>> values;
    for (const auto& kv : g) {
      const std::string path = yaml_detail::KeyName(file, "grid", kv.first);
      const std::string field = "grid." + path;
      CheckOverridePath(file, field, path);
      if (!kv.second.IsSequence() || kv.second.size() == 0) f.Fail(field, "expected a non-empty list of values");
      s.parameters.push_back(path);
      values.emplace_back();
      for (size_t i = 0; i < kv.second.size(); ++i) {
        values.back().push_back(SweptValue(file, field + "[" + std::to_string(i) + "]", kv.second[i]));
      }
    }
    // Every combination, the last parameter varying fastest.
    std::vector<size_t> at(values.size(), 0);
    while (true) {
      SweepPoint p;
      p.index = static_cast<int>(s.points.size());
      for (size_t k = 0; k < values.size(); ++k) p.overrides.push_back({s.parameters[k], values[k][at[k]]});
      s.points.push_back(std::move(p));
      if (s.points.size() > 100000) f.Fail("grid", "more than 100000 points");
      size_t k = values.size();
      while (k > 0 && ++at[k - 1] == values[k - 1].size()) at[--k] = 0;
      if (k == 0) break;
    }
  } else {
    const YAML::Node list = f.Node("points");
    if (!list.IsSequence() || list.size() == 0) f.Fail("points", "expected a non-empty list of mappings (field path: value)");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string field = "points[" + std::to_string(i) + "]";
      if (!list[i].IsMap() || list[i].size() == 0) f.Fail(field, "expected a non-empty mapping of field path -> value");
      SweepPoint p;
      p.index = static_cast<int>(i);
      std::vector<std::string> paths;
      for (const auto& kv : list[i]) {
        const std::string path = yaml_detail::KeyName(file, field, kv.first);
        CheckOverridePath(file, field + "." + path, path);
        paths.push_back(path);
        p.overrides.push_back({path, SweptValue(file, field + "." + path, kv.second)});
      }
      if (i == 0) {
        s.parameters = paths;
      } else if (std::set<std::string>(paths.begin(), paths.end()) !=
                 std::set<std::string>(s.parameters.begin(), s.parameters.end())) {
        f.Fail(field, "sets other fields than points[0]: every point must set the same fields");
      }
      // The sweep's parameter order.
      std::vector<FieldOverride> ordered;
      for (const std::string& path : s.parameters) {
        for (const FieldOverride& o : p.overrides)
          if (o.path == path) ordered.push_back(o);
      }
      p.overrides = ordered;
      s.points.push_back(std::move(p));
    }
  }
  if (f.Has("objectives")) {
    const YAML::Node list = f.Node("objectives");
    if (!list.IsSequence()) f.Fail("objectives", "expected a list of {metric, better: higher|lower}");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string field = "objectives[" + std::to_string(i) + "]";
      Fields o(file, field, list[i], {"metric", "better"});
      SweepObjective obj;
      obj.metric = o.Required<std::string>("metric");
      const std::string better = o.Required<std::string>("better");
      if (better != "higher" && better != "lower") o.Fail(field + ".better", "expected higher or lower, got '" + better + "'");
      obj.higher_is_better = better == "higher";
      s.objectives.push_back(obj);
    }
  }
  return s;
}

std::vector<SweepObjective> SweepDirections(const SweepConfig& sweep, const std::vector<SweepPointResult>& results) {
  std::map<std::string, bool> higher;
  std::vector<std::string> order;
  const auto add = [&](const std::string& metric, bool h) {
    if (!higher.count(metric)) order.push_back(metric);
    higher[metric] = h;
  };
  if (!results.empty()) {
    const json criteria = results.front().summary.value("criteria", json::array());
    for (const json& c : criteria) {
      if (!c.is_object()) continue;
      const std::string metric = c.value("metric", ""), op = c.value("op", "");
      if (!metric.empty() && metric != "runs_completed" && (op == ">=" || op == "<=")) add(metric, op == ">=");
    }
  }
  for (const SweepObjective& o : sweep.objectives) add(o.metric, o.higher_is_better);
  std::vector<SweepObjective> out;
  for (const std::string& m : order) out.push_back({m, higher[m]});
  return out;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double NumberAt(const json& obj, const std::string& key) {
  if (!obj.is_object()) return kNaN;
  const auto it = obj.find(key);
  return it != obj.end() && it->is_number() ? it->get<double>() : kNaN;
}

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

bool SweepPointResult::passed() const { return summary.value("passed", false); }

double SweepPointResult::Metric(const std::string& name) const {
  // summary.json keeps the seeded metrics and the wall-clock ones apart; a metric is in one of them.
  const double v = NumberAt(summary.value("metrics", json::object()), name);
  return std::isfinite(v) ? v : NumberAt(summary.value("timings", json::object()), name);
}

std::pair<double, double> SweepPointResult::Interval(const std::string& name) const {
  const json intervals = summary.value("intervals", json::object());
  if (!intervals.is_object() || !intervals.contains(name)) return {kNaN, kNaN};
  return {NumberAt(intervals[name], "low"), NumberAt(intervals[name], "high")};
}

std::vector<SweepBest> BestPoints(const SweepConfig& sweep, const std::vector<SweepPointResult>& results) {
  std::vector<SweepBest> out;
  for (const SweepObjective& d : SweepDirections(sweep, results)) {
    SweepBest b;
    b.metric = d.metric;
    b.higher_is_better = d.higher_is_better;
    for (size_t i = 0; i < results.size(); ++i) {
      const double v = results[i].Metric(d.metric);
      if (!std::isfinite(v)) continue;
      if (b.point < 0 || (d.higher_is_better ? v > b.value : v < b.value)) {
        b.point = static_cast<int>(i);
        b.value = v;
      }
    }
    b.low = b.high = kNaN;
    if (b.point >= 0) {
      std::tie(b.low, b.high) = results[b.point].Interval(d.metric);
      for (size_t i = 0; i < results.size(); ++i) {
        if (static_cast<int>(i) == b.point) continue;
        const double v = results[i].Metric(d.metric);
        if (!std::isfinite(v)) continue;
        const auto [lo, hi] = results[i].Interval(d.metric);
        // Overlapping intervals, or equal values where there are none (a pooled metric, a max).
        const bool overlap = std::isfinite(lo) && std::isfinite(b.low) ? lo <= b.high && b.low <= hi : v == b.value;
        if (overlap) b.indistinguishable.push_back(static_cast<int>(i));
      }
    }
    out.push_back(b);
  }
  return out;
}

json SweepToJson(const SweepConfig& sweep, const std::vector<SweepPointResult>& results, bool ci,
                 const std::string& command, double wall_s) {
  json points = json::array();
  bool all = !results.empty();
  for (const SweepPointResult& r : results) {
    const json& summary = r.summary;
    json values = json::object();
    for (const FieldOverride& o : r.point.overrides) {
      // The value as JSON: numbers stay numbers, so plots and tools read them without parsing text.
      const std::string text = ValueText(o.value);
      json v = text;
      if (o.value.IsScalar() && !text.empty()) {
        try {
          size_t used = 0;
          const bool integral = text.find_first_not_of("+-0123456789") == std::string::npos;
          if (integral) {
            const long long n = std::stoll(text, &used);
            if (used == text.size()) v = n;
          } else {
            const double d = std::stod(text, &used);
            if (used == text.size() && std::isfinite(d)) v = d;
          }
        } catch (const std::exception&) {
        }
      }
      values[o.path] = v;
    }
    all = all && r.passed();
    points.push_back({{"index", r.point.index}, {"dir", r.point.Dir()}, {"label", r.point.Label()},
                      {"values", values}, {"command", r.command}, {"passed", r.passed()},
                      {"metrics", summary.value("metrics", json::object())},
                      {"timings", summary.value("timings", json::object())},
                      {"intervals", summary.value("intervals", json::object())},
                      {"criteria", summary.value("criteria", json::array())}});
  }
  json best = json::array();
  for (const SweepBest& b : BestPoints(sweep, results)) {
    best.push_back({{"metric", b.metric}, {"better", b.higher_is_better ? "higher" : "lower"},
                    {"point", b.point >= 0 ? json(b.point) : json(nullptr)}, {"value", b.point >= 0 ? Num(b.value) : json(nullptr)},
                    {"low", Num(b.low)}, {"high", Num(b.high)}, {"indistinguishable", b.indistinguishable}});
  }
  return {{"kind", "sweep"},
          {"sweep", sweep.name},
          {"sweep_file", sweep.file},
          {"scenario", results.empty() ? "" : results.front().summary.value("scenario", "")},
          {"scenario_file", sweep.scenario_file},
          {"parameters", sweep.parameters},
          {"seeds", results.empty() ? json::array() : results.front().summary.value("seeds", json::array())},
          {"ci", ci},
          {"revision", results.empty() ? "" : results.front().summary.value("revision", "")},
          {"command", command},
          {"wall_s", wall_s},
          {"passed", all},
          {"points", points},
          {"best", best}};
}

namespace {

std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string CsvNumber(double v) { return std::isfinite(v) ? FormatSignificant(v, 10) : ""; }

}  // namespace

std::string SweepCsv(const SweepConfig& sweep, const std::vector<SweepPointResult>& results) {
  std::set<std::string> metrics, with_interval;
  for (const SweepPointResult& r : results) {
    for (const char* section : {"metrics", "timings"}) {
      const json obj = r.summary.value(section, json::object());
      if (obj.is_object())
        for (const auto& [m, v] : obj.items()) metrics.insert(m);
    }
    const json intervals = r.summary.value("intervals", json::object());
    if (intervals.is_object())
      for (const auto& [m, v] : intervals.items()) with_interval.insert(m);
  }
  std::string out = "point";
  for (const std::string& p : sweep.parameters) out += "," + CsvCell(p);
  out += ",passed";
  for (const std::string& m : metrics) {
    out += "," + CsvCell(m);
    if (with_interval.count(m)) out += "," + CsvCell(m + "_low") + "," + CsvCell(m + "_high");
  }
  out += "\n";
  for (const SweepPointResult& r : results) {
    out += std::to_string(r.point.index);
    for (const FieldOverride& o : r.point.overrides) out += "," + CsvCell(ValueText(o.value));
    out += r.passed() ? ",true" : ",false";
    for (const std::string& m : metrics) {
      out += "," + CsvNumber(r.Metric(m));
      if (with_interval.count(m)) {
        const auto [lo, hi] = r.Interval(m);
        out += "," + CsvNumber(lo) + "," + CsvNumber(hi);
      }
    }
    out += "\n";
  }
  return out;
}

std::string SweepJUnit(const SweepConfig& sweep, const std::vector<SweepPointResult>& results, double wall_s) {
  int failures = 0;
  std::string cases;
  for (const SweepPointResult& r : results) {
    const std::string name = "point " + std::to_string(r.point.index) + ": " + r.point.Label();
    const double t = NumberAt(r.summary, "wall_s");
    cases += "    <testcase classname=\"" + EscapeXml(sweep.name) + "\" name=\"" + EscapeXml(name) + "\" time=\"" +
             FormatFixed(std::isfinite(t) ? t : 0.0, 3) + "\"";
    if (r.passed()) {
      cases += "/>\n";
      continue;
    }
    ++failures;
    std::string body;
    for (const json& c : r.summary.value("criteria", json::array())) {
      if (c.is_object() && !c.value("passed", false)) {
        body += c.value("name", std::string("?")) + ": value " + FormatSignificant(NumberAt(c, "value"), 6) + "\n";
      }
    }

    cases += ">\n      <failure message=\"" + EscapeXml("criteria failed at " + r.point.Label()) + "\">" +
             EscapeXml(body + "rerun: " + r.command) + "</failure>\n    </testcase>\n";
  }
  const std::string n = std::to_string(results.size()), f = std::to_string(failures), t = FormatFixed(wall_s, 3);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"" + EscapeXml(sweep.name) + "\" tests=\"" + n +
         "\" failures=\"" + f + "\" time=\"" + t + "\">\n  <testsuite name=\"" + EscapeXml(sweep.name) + "\" tests=\"" +
         n + "\" failures=\"" + f + "\" errors=\"0\" time=\"" + t + "\">\n" + cases + "  </testsuite>\n</testsuites>\n";
}

}  // namespace scenarios
