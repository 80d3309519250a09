#include "scenarios/reporting/sweep_page.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "scenarios/core/text_format.h"  // EscapeXml
#include "scenarios/reporting/format.h"
#include "scenarios/reporting/html_page.h"
#include "scenarios/reporting/plot.h"

namespace scenarios::report_html {
namespace {

using nlohmann::json;
using report_format::FormatForTable;
using report_format::Interval;

// Okabe-Ito, one per line of a plot (combinations of the other parameters).
constexpr const char* kSeries[] = {"#0072B2", "#E69F00", "#009E73", "#CC79A7", "#D55E00", "#56B4E9", "#999933", "#000000"};
constexpr std::size_t kSeriesCount = sizeof kSeries / sizeof kSeries[0];

struct PointView {
  int index = 0;
  std::string label, dir, command;
  std::map<std::string, json> values;
  std::optional<bool> passed;
  json summary;  // metrics, timings, intervals, criteria
};

double MetricOf(const PointView& p, const std::string& m) {
  double v = Num(Field(p.summary, "metrics"), m.c_str());
  return std::isfinite(v) ? v : Num(Field(p.summary, "timings"), m.c_str());
}

std::pair<double, double> IntervalOf(const PointView& p, const std::string& m) {
  const json& iv = Field(Field(p.summary, "intervals"), m.c_str());
  return {Num(iv, "low"), Num(iv, "high")};
}

std::string ValueLabel(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string NumCell(double v) {
  return std::string("<td class=\"num") + (std::isfinite(v) ? "" : " na") + "\">" + FormatForTable(v) + "</td>";
}

class SweepPage {
 public:
  explicit SweepPage(const json& s) : s_(s) {
    for (const json& p : RequiredArray(s, "parameters", "", "sweep JSON")) {
      if (p.is_string()) parameters_.push_back(p.get<std::string>());
    }
    for (const json& p : RequiredArray(s, "points", "", "sweep JSON")) {
      if (!p.is_object()) continue;
      PointView v;
      v.index = static_cast<int>(Num(p, "index"));
      v.label = Str(p, "label");
      v.dir = Str(p, "dir");
      v.command = Str(p, "command");
      v.passed = Bool(p, "passed");
      const json& values = Field(p, "values");
      if (values.is_object())
        for (const auto& [k, x] : values.items()) v.values[k] = x;
      v.summary = p;
      points_.push_back(std::move(v));
    }
    // The criteria of the first point (every point has the same ones): thresholds to draw.
    if (!points_.empty()) {
      for (const CriterionRow& c : Criteria(points_.front().summary)) thresholds_[c.metric].push_back(c.threshold);
    }
    const json& best = Field(s, "best");
    if (best.is_array())
      for (const json& b : best)
        if (b.is_object()) directed_.push_back(Str(b, "metric"));
  }

  std::string Render() {
    std::size_t passed = 0;
    for (const PointView& p : points_) passed += p.passed == true;
    const std::optional<bool> verdict = Bool(s_, "passed");
    std::string h = PageStart(EscapeXml(Str(s_, "sweep")) + " \u2013 sweep \u2013 " + VerdictText(verdict),
                              CssResultPage() + CssPlots() +
                                  ".charts{display:flex;flex-wrap:wrap;gap:10px 18px}\ncode{font-size:12px}\n"
                                  "td.reason{min-width:16em;max-width:36em}\npre.cmd{font-size:11.5px;white-space:pre-wrap;word-break:break-all}\n");
    h += "<header>\n<h1>" + EscapeXml(Str(s_, "sweep")) + "</h1>\n" + VerdictBadge(verdict) + "\n<div class=\"meta\">";
    h += "<span>scenario <b>" + EscapeXml(Str(s_, "scenario")) + "</b> (" + EscapeXml(Str(s_, "scenario_file")) + ")</span>";
    h += "<span>" + std::to_string(passed) + " of " + Plural(points_.size(), "point") + " passed</span>";
    const json& seeds = Field(s_, "seeds");
    h += "<span>" + Plural(seeds.is_array() ? seeds.size() : 0, "seed") + " a point" +
         (Bool(s_, "ci") == true ? " (CI form)" : "") + "</span>";
    h += "<span>wall " + FormatForTable(Num(s_, "wall_s")) + " s</span>";
    h += "<span>revision " + EscapeXml(Str(s_, "revision")) + "</span></div>\n";
    h += "<div class=\"meta\"><span>command <code>" + EscapeXml(Str(s_, "command")) + "</code></span></div>\n</header>\n";
    h += BestSection();
    h += PointsSection();
    h += PlotsSection();
    return h + kPageEnd;
  }

 private:
  std::string BestSection() const {
    const json& best = Field(s_, "best");
    std::string h = "<section>\n<h2>Best setting per metric</h2>\n";
    if (!best.is_array() || best.empty()) {
      return h + "<p>No metric has a direction (the scenario's criteria or the sweep's objectives give one).</p>\n</section>\n";
    }
    h += "<p class=\"desc\">Directions from the scenario's criteria (&ge;: higher is better, &le;: lower) and the sweep's "
         "objectives. <i>Indistinguishable</i>: other points whose 95 % interval overlaps the best one's: these seeds do "
         "not tell them apart.</p>\n<div class=\"scroll\"><table>\n<tr><th>metric</th><th>better</th><th>best point</th>"
         "<th>value</th><th>95 % low</th><th>95 % high</th><th>indistinguishable</th></tr>\n";
    for (const json& b : best) {
      if (!b.is_object()) continue;
      const double point = Num(b, "point");
      std::string label = "n/a";
      if (std::isfinite(point)) {
        for (const PointView& p : points_)
          if (p.index == static_cast<int>(point)) label = std::to_string(p.index) + ": " + p.label;
      }
      std::string same;
      const json& ind = Field(b, "indistinguishable");
      if (ind.is_array())
        for (const json& i : ind) same += (same.empty() ? "" : ", ") + i.dump();
      h += "<tr><td>" + EscapeXml(Str(b, "metric")) + "</td><td>" + EscapeXml(Str(b, "better")) + "</td><td>" +
           EscapeXml(label) + "</td>" + NumCell(Num(b, "value")) + NumCell(Num(b, "low")) + NumCell(Num(b, "high")) +
           "<td>" + (same.empty() ? "none" : "points " + EscapeXml(same)) + "</td></tr>\n";
    }
    return h + "</table></div>\n</section>\n";
  }

  std::string PointsSection() const {
    std::string h = "<section>\n<h2>Points</h2>\n<div class=\"scroll\"><table>\n<tr><th>point</th>";
    for (const std::string& p : parameters_) h += "<th>" + EscapeXml(p) + "</th>";
    h += "<th>result</th>";
    for (const std::string& m : directed_) h += "<th>" + EscapeXml(m) + "</th>";
    h += "<th>failed criteria</th><th>folder</th></tr>\n";
    for (const PointView& p : points_) {
      h += std::string("<tr") + (p.passed == false ? " class=\"failrow\"" : "") + "><td class=\"num\">" +
           std::to_string(p.index) + "</td>";
      for (const std::string& k : parameters_) {
        const auto it = p.values.find(k);
        h += "<td>" + (it == p.values.end() ? std::string("n/a") : EscapeXml(ValueLabel(it->second))) + "</td>";
      }
      h += YesNoCell(p.passed, "PASS", "FAIL");
      for (const std::string& m : directed_) h += NumCell(MetricOf(p, m));
      std::string failed;
      for (const CriterionRow& c : Criteria(p.summary))
        if (c.passed == false) failed += (failed.empty() ? "" : "; ") + c.name + " (" + FormatForTable(c.value) + ")";
      h += "<td class=\"reason\">" + (failed.empty() ? std::string("none") : EscapeXml(failed)) + "</td><td><a href=\"" +
           EscapeXml(p.dir) + "/summary.json\">" + EscapeXml(p.dir) + "</a></td></tr>\n";
    }
    h += "</table></div>\n<details><summary>Rerun one point alone (the same numbers)</summary><pre class=\"cmd\">";
    for (const PointView& p : points_) h += EscapeXml(p.command) + "\n";
    return h + "</pre></details>\n</section>\n";
  }

  // The metrics to plot: those with a direction first, then every other seeded metric that any point has, by name.
  std::vector<std::string> PlottedMetrics() const {
    std::vector<std::string> out = directed_;
    std::set<std::string> seen(out.begin(), out.end()), rest;
    for (const PointView& p : points_) {
      const json& m = Field(p.summary, "metrics");
      if (m.is_object())
        for (const auto& [k, v] : m.items())
          if (!seen.count(k) && v.is_number()) rest.insert(k);
    }
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
  }

  std::string PlotsSection() {
    std::string h = "<section>\n<h2>Metrics against the swept parameters</h2>\n<p class=\"desc\">Each point's value "
                    "with its 95 % interval (whiskers; a band where the parameter is a number); one line per combination "
                    "of the other parameters; a dashed line is a criterion's threshold.</p>\n";
    for (const std::string& param : parameters_) {
      std::set<std::string> distinct;
      for (const PointView& p : points_) {
        const auto it = p.values.find(param);
        if (it != p.values.end()) distinct.insert(ValueLabel(it->second));
      }
      if (distinct.size() < 2) {
        h += "<h3>against " + EscapeXml(param) + "</h3>\n<p>One value only (" +
             EscapeXml(distinct.empty() ? std::string("none") : *distinct.begin()) + "): nothing to plot.</p>\n";
        continue;
      }
      h += "<h3>against " + EscapeXml(param) + "</h3>\n<div class=\"charts\">\n";
      for (const std::string& m : PlottedMetrics()) h += MetricPlot(m, param);
      h += "</div>\n";
    }
    return h + "</section>\n";
  }

  std::string MetricPlot(const std::string& metric, const std::string& param) {
    // The x axis: numbers where every point's value is one, else the values as categories in first-seen order.
    bool numeric = true;
    std::vector<std::string> categories;
    for (const PointView& p : points_) {
      const auto it = p.values.find(param);
      if (it == p.values.end()) continue;
      numeric = numeric && it->second.is_number();
      const std::string c = ValueLabel(it->second);
      if (std::find(categories.begin(), categories.end(), c) == categories.end()) categories.push_back(c);
    }
    // Series: the other parameters' values.
    std::vector<std::string> series_names;
    std::map<std::string, std::vector<const PointView*>> series;
    for (const PointView& p : points_) {
      std::string key;
      for (const std::string& other : parameters_) {
        if (other == param) continue;
        const auto it = p.values.find(other);
        key += (key.empty() ? "" : ", ") + other + "=" + (it == p.values.end() ? "?" : ValueLabel(it->second));
      }
      if (!series.count(key)) series_names.push_back(key);
      series[key].push_back(&p);
    }
    const auto x_of = [&](const PointView& p) -> double {
      const auto it = p.values.find(param);
      if (it == p.values.end()) return kNaN;
      if (numeric) return it->second.get<double>();
      return static_cast<double>(std::find(categories.begin(), categories.end(), ValueLabel(it->second)) - categories.begin());
    };

    Plot plot;
    plot.id = "sw-" + std::to_string(next_id_++);
    plot.css_class = "plot";
    plot.title = metric;
    plot.x_label = param;
    plot.width = 430.0;
    plot.height = 260.0;
    Interval xs, ys;
    bool any = false;
    for (const PointView& p : points_) {
      xs.Add(x_of(p));
      const double v = MetricOf(p, metric);
      const auto [lo, hi] = IntervalOf(p, metric);
      ys.Add(v);
      ys.Add(lo);
      ys.Add(hi);
      any = any || std::isfinite(v);
    }
    const auto th = thresholds_.find(metric);
    if (th != thresholds_.end())
      for (double t : th->second) ys.Add(t);
    if (!numeric) {
      plot.categories = categories;
      plot.x_view = {-0.5, static_cast<double>(categories.size()) - 0.5};
    } else if (xs.Empty()) {
      plot.x_view = {0.0, 1.0};
    } else {
      const double pad = xs.Span() > 0.0 ? 0.06 * xs.Span() : std::max(0.5, 0.1 * std::abs(xs.lo));
      plot.x_view = {xs.lo - pad, xs.hi + pad};
    }
    if (ys.Empty()) {
      plot.y_view = {0.0, 1.0};
    } else {
      const double pad = ys.Span() > 0.0 ? 0.08 * ys.Span() : std::max(0.05, 0.1 * std::abs(ys.lo));
      plot.y_view = {ys.lo - pad, ys.hi + pad};
    }
    for (std::size_t k = 0; k < series_names.size() && series_names.size() > 1; ++k) {
      plot.legend.push_back({series_names[k], kSeries[k % kSeriesCount], Symbol::kLine});
    }
    if (th != thresholds_.end()) plot.legend.push_back({"criterion threshold", "#555", Symbol::kDashedLine});
    plot.Layout();
    const auto X = [&](double x) { return numeric ? plot.X(x) : plot.SlotCentre(static_cast<std::size_t>(x)); };

    for (std::size_t k = 0; k < series_names.size(); ++k) {
      const std::string colour = kSeries[k % kSeriesCount];
      std::vector<const PointView*> pts = series[series_names[k]];
      std::stable_sort(pts.begin(), pts.end(), [&](const PointView* a, const PointView* b) { return x_of(*a) < x_of(*b); });
      // The band (numeric x): the interval's upper edge forward, the lower one back.
      if (numeric) {
        std::string upper, lower;
        int n = 0;
        for (const PointView* p : pts) {
          const auto [lo, hi] = IntervalOf(*p, metric);
          if (!std::isfinite(lo) || !std::isfinite(hi)) continue;
          upper += (n ? "L" : "M") + Px(X(x_of(*p))) + " " + Px(plot.Y(hi));
          lower = "L" + Px(X(x_of(*p))) + " " + Px(plot.Y(lo)) + lower;
          ++n;
        }
        if (n >= 2) plot.data += "<path d=\"" + upper + lower + "Z\" fill=\"" + colour + "\" fill-opacity=\"0.15\"/>\n";
      }
      std::string line;
      int n = 0;
      for (const PointView* p : pts) {
        const double v = MetricOf(*p, metric);
        if (!std::isfinite(v)) continue;
        line += (n++ ? "L" : "M") + Px(X(x_of(*p))) + " " + Px(plot.Y(v));
      }
      if (n >= 2) plot.data += "<path d=\"" + line + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.8\"/>\n";
      for (const PointView* p : pts) {
        const double v = MetricOf(*p, metric);
        if (!std::isfinite(v)) continue;
        const double x = X(x_of(*p));
        const auto [lo, hi] = IntervalOf(*p, metric);
        if (std::isfinite(lo) && std::isfinite(hi)) {
          plot.data += "<path d=\"M" + Px(x) + " " + Px(plot.Y(lo)) + "V" + Px(plot.Y(hi)) + "M" + Px(x - 4) + " " +
                       Px(plot.Y(lo)) + "h8M" + Px(x - 4) + " " + Px(plot.Y(hi)) + "h8\" stroke=\"" + colour +
                       "\" stroke-width=\"1.2\" fill=\"none\"/>\n";
        }
        // A failed point is drawn hollow.
        const bool failed = p->passed == false;
        plot.data += "<circle cx=\"" + Px(x) + "\" cy=\"" + Px(plot.Y(v)) + "\" r=\"3.6\" fill=\"" +
                     (failed ? std::string("#fff") : colour) + "\" stroke=\"" + colour + "\" stroke-width=\"1.5\"><title>" +
                     EscapeXml("point " + std::to_string(p->index) + ": " + p->label + "\n" + metric + " " +
                               FormatForTable(v) + (failed ? " (point failed)" : "")) +
                     "</title></circle>\n";
      }
    }
    if (th != thresholds_.end()) {
      for (double t : th->second) {
        if (!std::isfinite(t)) continue;
        plot.data += "<line x1=\"" + Px(plot.Left()) + "\" x2=\"" + Px(plot.Right()) + "\" y1=\"" + Px(plot.Y(t)) +
                     "\" y2=\"" + Px(plot.Y(t)) + "\" stroke=\"#555\" stroke-dasharray=\"5 3\" stroke-width=\"1.2\"/>\n";
      }
    }
    return plot.Render(any) + "\n";
  }

  const json& s_;
  std::vector<std::string> parameters_, directed_;
  std::vector<PointView> points_;
  std::map<std::string, std::vector<double>> thresholds_;
  int next_id_ = 0;
};

}  // namespace

std::string SweepPageHtml(const nlohmann::json& sweep) { return SweepPage(sweep).Render(); }

}  // namespace scenarios::report_html
