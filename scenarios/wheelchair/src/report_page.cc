#include "scenarios/wheelchair/report_page.h"
#include "scenarios/reporting/format.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/reporting/html_page.h"
#include "scenarios/core/text_format.h"  // EscapeXml

namespace scenarios {
namespace {

using nlohmann::json;
using namespace report_format;
using namespace report_html;

constexpr const char* kDoc = "wheelchair JSON";
constexpr double kPi = 3.14159265358979323846;
// The depth scatter draws at most this many points; more only adds page weight, not information.
constexpr std::size_t kMaxScatterPoints = 3000;
// Top-down maps are drawn for this many seeds; the rest keep their metrics line and summary row.
constexpr std::size_t kMaxMaps = 12;
// Paths longer than this are thinned (every k-th pose, the last one kept) before drawing.
constexpr std::size_t kMaxPathPoints = 4000;

// ------------------------------------------------------------------------------------------------------------
// Reading the JSON (report_html.h: Num, Str, Bool, Field, Criteria and the required fields).

double NumAt(const json& arr, std::size_t i) {
  if (!arr.is_array() || i >= arr.size() || !arr[i].is_number()) return kNaN;
  return arr[i].get<double>();
}

struct Pt {
  double x = kNaN, y = kNaN;
};

struct Pose {
  double x = kNaN, y = kNaN, yaw = kNaN;
  bool Valid() const { return std::isfinite(x) && std::isfinite(y); }
};

struct SceneRect {
  std::string name, cls;
  double cx = kNaN, cy = kNaN, sx = kNaN, sy = kNaN, yaw_deg = 0.0;
  bool Valid() const {
    return std::isfinite(cx) && std::isfinite(cy) && std::isfinite(sx) && std::isfinite(sy) && sx >= 0 && sy >= 0;
  }
  std::vector<Pt> Corners() const {
    const double yaw = (std::isfinite(yaw_deg) ? yaw_deg : 0.0) * kPi / 180.0;
    const double c = std::cos(yaw), s = std::sin(yaw);
    std::vector<Pt> out;
    const double hx = sx / 2.0, hy = sy / 2.0;
    for (const auto& [u, v] : {std::pair{-hx, -hy}, std::pair{hx, -hy}, std::pair{hx, hy}, std::pair{-hx, hy}})
      out.push_back({cx + c * u - s * v, cy + s * u + c * v});
    return out;
  }
};

struct TruthObject {
  std::string name, cls;
  double x = kNaN, y = kNaN;
  bool expected = true;
};

struct MapEntry {
  std::string id, cls, matched;
  bool phantom = false;  // "matched" is null
  double x = kNaN, y = kNaN, observations = kNaN, error_m = kNaN;
};

struct Approach {
  std::string target, state;
  std::optional<bool> success, handle_found;
  Pose stop, final_pose;
  double position_error_m = kNaN, heading_error_deg = kNaN, time_to_arrive_s = kNaN, handle_error_m = kNaN;
};

struct SeedData {
  long long seed = 0;
  std::optional<bool> completed;
  std::string failure_reason;
  double wall_s = kNaN, sim_duration_s = kNaN;
  json metrics = json::object();
  std::vector<SceneRect> scene;
  std::vector<Pt> truth_path, odom_path, wheel_path;  // NaN points break the line
  std::vector<TruthObject> truth;
  std::vector<MapEntry> entries;
  std::optional<Approach> approach;

  bool HasGeometry() const {
    return !scene.empty() || !truth_path.empty() || !odom_path.empty() || !wheel_path.empty() || !truth.empty() ||
           !entries.empty() || (approach && (approach->stop.Valid() || approach->final_pose.Valid()));
  }
};

struct ReportData {
  std::string scenario, scenario_file, description, mode;
  std::optional<bool> passed;
  double wall_s = kNaN;
  std::vector<CriterionRow> criteria;
  json metrics, reference_table, detection, depth, mot;  // null when missing or of the wrong type
  std::vector<SeedData> seeds;
};

std::vector<Pt> ParsePath(const json& j) {
  std::vector<Pt> out;
  if (!j.is_array()) return out;
  for (const json& row : j) out.push_back({NumAt(row, 1), NumAt(row, 2)});
  if (out.size() > kMaxPathPoints) {
    const std::size_t k = (out.size() + kMaxPathPoints - 1) / kMaxPathPoints;
    std::vector<Pt> thin;
    for (std::size_t i = 0; i < out.size(); i += k) thin.push_back(out[i]);
    if ((out.size() - 1) % k != 0) thin.push_back(out.back());
    out = std::move(thin);
  }
  return out;
}

Pose ParsePose(const json& j) { return {NumAt(j, 0), NumAt(j, 1), NumAt(j, 2)}; }

const json& ObjectOrNull(const json& obj, const char* key) {
  static const json kNull;
  const json& f = Field(obj, key);
  return f.is_object() ? f : kNull;
}

SeedData ParseSeed(const json& s, const std::string& where) {
  if (!s.is_object()) Missing(kDoc, where, "is not an object");
  const auto seed = s.find("seed");
  if (seed == s.end() || seed->is_null()) Missing(kDoc, where + ".seed", "is missing");
  if (!seed->is_number_integer()) Missing(kDoc, where + ".seed", "is not an integer");
  SeedData d;
  d.seed = seed->is_number_unsigned() ? static_cast<long long>(seed->get<unsigned long long>()) : seed->get<long long>();
  d.completed = Bool(s, "completed");
  d.failure_reason = Str(s, "failure_reason");
  d.wall_s = Num(s, "wall_s");
  d.sim_duration_s = Num(s, "sim_duration_s");
  if (Field(s, "metrics").is_object()) d.metrics = Field(s, "metrics");
  if (const json& scene = Field(s, "scene"); scene.is_array())
    for (const json& r : scene) {
      if (!r.is_object()) continue;
      SceneRect rect{Str(r, "name"), Str(r, "class"), Num(r, "cx"), Num(r, "cy"), Num(r, "sx"), Num(r, "sy"),
                     Num(r, "yaw_deg")};
      if (rect.Valid()) d.scene.push_back(std::move(rect));
    }
  d.truth_path = ParsePath(Field(s, "truth_path"));
  d.odom_path = ParsePath(Field(s, "odom_path"));
  d.wheel_path = ParsePath(Field(s, "wheel_odom_path"));
  if (const json& truth = Field(s, "map_truth"); truth.is_array())
    for (const json& t : truth) {
      if (!t.is_object()) continue;
      TruthObject o{Str(t, "name"), Str(t, "class"), Num(t, "x"), Num(t, "y"), Bool(t, "expected").value_or(true)};
      if (std::isfinite(o.x) && std::isfinite(o.y)) d.truth.push_back(std::move(o));
    }
  if (const json& entries = Field(s, "map_entries"); entries.is_array())
    for (const json& e : entries) {
      if (!e.is_object()) continue;
      MapEntry m;
      m.id = Str(e, "id");
      m.cls = Str(e, "class");
      m.x = Num(e, "x");
      m.y = Num(e, "y");
      m.observations = Num(e, "observations");
      m.error_m = Num(e, "error_m");
      const auto matched = e.find("matched");
      // Only an explicit null is a phantom; a missing field says nothing about the entry.
      m.phantom = matched != e.end() && matched->is_null();
      m.matched = Str(e, "matched");
      if (std::isfinite(m.x) && std::isfinite(m.y)) d.entries.push_back(std::move(m));
    }
  if (const json& a = Field(s, "approach"); a.is_object()) {
    Approach ap;
    ap.target = Str(a, "target");
    ap.state = Str(a, "state");
    ap.success = Bool(a, "success");
    ap.handle_found = Bool(a, "handle_found");
    ap.stop = ParsePose(Field(a, "stop_pose"));
    ap.final_pose = ParsePose(Field(a, "final_pose"));
    ap.position_error_m = Num(a, "position_error_m");
    ap.heading_error_deg = Num(a, "heading_error_deg");
    ap.time_to_arrive_s = Num(a, "time_to_arrive_s");
    ap.handle_error_m = Num(a, "handle_error_m");
    d.approach = std::move(ap);
  }
  return d;
}

ReportData Parse(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("wheelchair JSON: expected an object with 'scenario' and 'seeds'");
  ReportData r;
  r.scenario = RequiredString(j, "scenario", "", kDoc);
  const json& seeds = RequiredArray(j, "seeds", "", kDoc);
  r.scenario_file = Str(j, "scenario_file");
  r.description = Str(j, "description");
  r.mode = Str(j, "mode");
  r.passed = Bool(j, "passed");
  r.wall_s = Num(j, "wall_s");
  r.criteria = Criteria(j);
  r.metrics = ObjectOrNull(j, "metrics");
  if (Field(j, "reference_table").is_array()) r.reference_table = Field(j, "reference_table");
  r.detection = ObjectOrNull(j, "detection");
  r.depth = ObjectOrNull(j, "depth");
  r.mot = ObjectOrNull(j, "mot");
  for (std::size_t i = 0; i < seeds.size(); ++i) r.seeds.push_back(ParseSeed(seeds[i], "seeds[" + std::to_string(i) + "]"));
  if (!r.passed) r.passed = VerdictOf(r.criteria);
  return r;
}

// Class keys in reading order: door, handle, then the others alphabetically ("all" first where present).
std::vector<std::string> ClassOrder(const json& obj) {
  std::vector<std::string> out;
  if (!obj.is_object()) return out;
  for (const char* k : {"all", "door", "handle"})
    if (obj.contains(k) && obj[k].is_object()) out.emplace_back(k);
  for (const auto& [k, v] : obj.items())
    if (v.is_object() && k != "all" && k != "door" && k != "handle") out.push_back(k);
  return out;
}

// ------------------------------------------------------------------------------------------------------------
// SVG pieces (fonts, Px, the plot frame: report_html.h).

// Okabe-Ito, as in report.html (kPassColour, kFailColour: report_html.h).
constexpr const char* kMedianColour = "#0072B2";
constexpr const char* kCentreColour = "#D55E00";
constexpr const char* kOtherMethodColour = "#009E73";
constexpr const char* kOdomColour = "#0072B2";
constexpr const char* kWheelColour = "#E69F00";
constexpr const char* kEntryColour = "#0072B2";
constexpr const char* kUnexpectedColour = "#9a9a9a";
constexpr const char* kHistColour = "#56B4E9";

// Marker outlines as path data, so that a whole series is one <path>.
enum class Shape { kCircle, kTriangle, kSquare };

std::string MarkerPath(Shape shape, double x, double y, double r) {
  switch (shape) {
    case Shape::kCircle:
      return "M" + Px(x - r) + " " + Px(y) + "a" + Px(r) + " " + Px(r) + " 0 1 0 " + Px(2 * r) + " 0a" + Px(r) + " " +
             Px(r) + " 0 1 0 " + Px(-2 * r) + " 0Z";
    case Shape::kTriangle:
      return "M" + Px(x) + " " + Px(y - 1.2 * r) + "L" + Px(x + 1.1 * r) + " " + Px(y + 0.75 * r) + "H" +
             Px(x - 1.1 * r) + "Z";
    case Shape::kSquare:
      return "M" + Px(x - r) + " " + Px(y - r) + "h" + Px(2 * r) + "v" + Px(2 * r) + "h" + Px(-2 * r) + "Z";
  }
  return "";
}

std::string CrossPath(double x, double y, double r) {
  return "M" + Px(x - r) + " " + Px(y - r) + "l" + Px(2 * r) + " " + Px(2 * r) + "M" + Px(x - r) + " " + Px(y + r) +
         "l" + Px(2 * r) + " " + Px(-2 * r);
}

// An arrow of `len` pixels from (x, y) along `yaw` (radians, world frame: counter-clockwise from +x, y up).
std::string ArrowSvg(double x, double y, double yaw, double len, const std::string& colour) {
  const double dx = std::cos(yaw), dy = -std::sin(yaw);  // pixel y points down
  const double tx = x + dx * len, ty = y + dy * len;
  const double head = std::min(9.0, len * 0.45), half = head * 0.5;
  const double bx = tx - dx * head, by = ty - dy * head;
  std::string s = "<circle cx=\"" + Px(x) + "\" cy=\"" + Px(y) + "\" r=\"2.6\" fill=\"" + colour + "\"/>";
  s += "<path d=\"M" + Px(x) + " " + Px(y) + "L" + Px(bx) + " " + Px(by) + "\" stroke=\"" + colour +
       "\" stroke-width=\"2.2\" fill=\"none\"/>";
  s += "<path d=\"M" + Px(tx) + " " + Px(ty) + "L" + Px(bx - dy * half) + " " + Px(by + dx * half) + "L" +
       Px(bx + dy * half) + " " + Px(by - dx * half) + "Z\" fill=\"" + colour + "\"/>";
  return s;
}

// Legend glyphs: drawn in a 22 x 12 px box whose left middle is (0, 0).
std::string SwatchGlyph(const std::string& fill, const std::string& stroke) {
  return "<rect x=\"3\" y=\"-5\" width=\"16\" height=\"10\" fill=\"" + fill + "\" stroke=\"" + stroke + "\"/>";
}
std::string LineGlyph(const std::string& colour, const std::string& dash, double width = 1.8) {
  return "<line x1=\"0\" y1=\"0\" x2=\"22\" y2=\"0\" stroke=\"" + colour + "\" stroke-width=\"" + Px(width) + "\"" +
         (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\" stroke-linecap=\"round\"") + "/>";
}
std::string MarkerGlyph(Shape shape, double r, const std::string& fill, const std::string& stroke,
                        double opacity = 1.0) {
  return "<path d=\"" + MarkerPath(shape, 11, 0, r) + "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\"" +
         (opacity < 1.0 ? " fill-opacity=\"" + FormatFixed(opacity, 2) + "\"" : std::string()) + "/>";
}

struct LegendEntry {
  std::string label, glyph;
};

// One plot, in the manner of label_accuracy_report.cc's: the caller sets the axes, calls Layout(), draws into
// `data` (clipped to the plot area) and `overlay` (not clipped) with X() / Y(), then calls Render().
// With plot_w / plot_h set (the top-down map), the plot area has that size and the frame grows around it.
class Plot : public PlotFrame {
 public:
  double width = 560.0, height = 330.0;  // without the legend, which adds its rows below
  double plot_w = 0.0, plot_h = 0.0;     // > 0: fixed plot area (width and height follow)
  double min_width = 0.0;
  double x_step = 0.0, y_step = 0.0;  // > 0: fixed tick steps
  double x_tick_max = std::numeric_limits<double>::infinity();
  std::vector<LegendEntry> legend;

  void Layout() {
    top_ = title.empty() ? 10.0 : 30.0;
    const double right = 18.0;
    bottom_ = 8.0 + kTickFont + (x_label.empty() ? 0.0 : kLabelFont + 8.0) + 8.0;
    const bool fixed = plot_w > 0.0 && plot_h > 0.0;
    plot_h_ = fixed ? plot_h : std::max(40.0, height - top_ - bottom_);
    LayoutYAxis(y_step);
    if (fixed) {
      plot_w_ = plot_w;
      width = std::max(min_width, left_ + plot_w_ + right);
      height = top_ + plot_h_ + bottom_;
    } else {
      plot_w_ = std::max(40.0, width - left_ - right);
    }
    const double xs = x_step > 0.0 ? x_step : NiceStep(x_view.Span() / std::max(2.0, plot_w_ / 80.0));
    x_ticks_.clear();
    for (const Tick& t : TicksFor(x_view, xs))
      if (t.value <= x_tick_max + 1e-9) x_ticks_.push_back(t);

    std::vector<std::string> labels;
    for (const LegendEntry& e : legend) labels.push_back(e.label);
    PlaceLegend(labels, 28.0, width);
  }

  std::string Render(bool any_data) const {
    return RenderFrame(any_data, width, height, "", "", [this](std::size_t i, double x, double y) {
      return "<g transform=\"translate(" + Px(x) + " " + Px(y) + ")\">" + legend[i].glyph + "</g>";
    });
  }

 private:
  double bottom_ = 0.0;
};

// ------------------------------------------------------------------------------------------------------------
// Table cells.

std::string NumCell(double v) {
  return std::string("<td class=\"num") + (std::isfinite(v) ? "" : " na") + "\">" + FormatForTable(v) + "</td>";
}

std::string PoseText(const Pose& p) {
  if (!p.Valid()) return "n/a";
  return "(" + FormatFixed(p.x, 2) + ", " + FormatFixed(p.y, 2) + ") m, " +
         (std::isfinite(p.yaw) ? FormatFixed(p.yaw * 180.0 / kPi, 1) + "\u00b0" : std::string("yaw n/a"));
}

std::string MethodName(const std::string& m) {
  if (m == "median") return "median over the box";
  if (m == "centre_pixel") return "centre pixel";
  return m;
}

std::string MethodColour(const std::string& m) {
  if (m == "median") return kMedianColour;
  if (m == "centre_pixel") return kCentreColour;
  return kOtherMethodColour;
}

Shape ClassShape(const std::string& cls) {
  if (cls == "door") return Shape::kCircle;
  if (cls == "handle") return Shape::kTriangle;
  return Shape::kSquare;
}

// ------------------------------------------------------------------------------------------------------------
// The page.

class WheelchairPage {
 public:
  explicit WheelchairPage(ReportData data) : r_(std::move(data)) {}

  std::string Render() {
    std::string h = PageStart(EscapeXml(r_.scenario) + " \u2013 wheelchair \u2013 " + VerdictText(r_.passed), Css());
    h += Header();
    h += CriteriaSection();
    h += ReferenceSection();
    h += MetricsSection();
    h += DetectionSection();
    h += DepthSection();
    h += MotSection();
    for (std::size_t i = 0; i < r_.seeds.size(); ++i) h += SeedSection(i);
    h += SummarySection();
    return h + kPageEnd;
  }

 private:
  static std::string Css() {
    return CssResultPage() +
           "td.reason{min-width:14em;max-width:32em}\n"
           ".note{color:#666;font-size:12.5px;margin:6px 0 0}\n"
           ".tables{display:flex;flex-wrap:wrap;gap:10px 18px;align-items:flex-start}\n"
           ".charts{display:flex;flex-wrap:wrap;gap:10px 18px;align-items:flex-start}\n"
           "p.seedline{margin:2px 0 8px;display:flex;flex-wrap:wrap;gap:4px 16px}\n"
           "p.seedline .ok{color:" + std::string(kPassColour) + ";font-weight:700}\n"
           ".failure{color:" + std::string(kFailColour) + ";font-weight:700}\n"
           "p.metrics{margin:2px 0 8px;font-size:12.5px;color:#333;display:flex;flex-wrap:wrap;gap:2px 14px}\n"
           "p.metrics code{color:#555}\n" +
           CssPlots();
  }

  std::string NextId(const std::string& kind) { return "wr-" + kind + "-" + std::to_string(next_id_++); }
  static std::string SeedAnchor(std::size_t i) { return "seed-" + std::to_string(i); }

  bool HasDepth() const { return Field(r_.depth, "methods").is_object() || Field(r_.depth, "bands").is_array() ||
                                 Field(r_.depth, "samples").is_array() || Field(r_.depth, "sliding").is_object(); }

  std::string Header() const {
    std::size_t completed = 0, failed = 0;
    for (const SeedData& s : r_.seeds) completed += s.completed == true;
    for (const CriterionRow& k : r_.criteria) failed += k.passed == false;
    std::string h = "<header>\n<h1>" + EscapeXml(r_.scenario) + "</h1>\n";
    h += VerdictBadge(r_.passed) + "\n<div class=\"meta\">";
    if (!r_.scenario_file.empty()) h += "<span>file: <code>" + EscapeXml(r_.scenario_file) + "</code></span>";
    if (!r_.mode.empty()) h += "<span>mode: " + EscapeXml(r_.mode) + "</span>";
    h += "<span>seeds: " + std::to_string(r_.seeds.size()) + " (" + std::to_string(completed) + " completed)</span>";
    h += "<span>wall time: " + FormatForTable(r_.wall_s) + " s</span>";
    if (!r_.criteria.empty())
      h += "<span>criteria failed: " + std::to_string(failed) + " / " + std::to_string(r_.criteria.size()) + "</span>";
    h += "</div>\n";
    if (!r_.description.empty()) h += "<p class=\"desc\">" + EscapeXml(r_.description) + "</p>\n";
    h += "</header>\n<nav>";
    if (!r_.criteria.empty()) h += "<a href=\"#criteria\">criteria</a>";
    if (!r_.reference_table.empty()) h += "<a href=\"#reference\">beside the reference</a>";
    if (!r_.metrics.is_null()) h += "<a href=\"#metrics\">metrics</a>";
    if (!r_.detection.is_null()) h += "<a href=\"#detection\">detection</a>";
    if (HasDepth()) h += "<a href=\"#depth\">depth</a>";
    if (!r_.mot.is_null()) h += "<a href=\"#tracking\">tracking</a>";
    if (!r_.seeds.empty()) h += "<a href=\"#" + SeedAnchor(0) + "\">seeds</a>";
    h += "<a href=\"#summary\">per-seed summary</a>";
    return h + "</nav>\n";
  }

  std::string CriteriaSection() const {
    if (r_.criteria.empty()) return "";
    std::string h = "<section id=\"criteria\">\n<h2>Pass criteria</h2>\n<div class=\"scroll\"><table>\n"
                    "<tr><th>criterion</th><th>metric</th><th>value</th><th>op</th><th>threshold</th><th>result</th>"
                    "<th>reference</th></tr>\n";
    for (const CriterionRow& k : r_.criteria) {
      const std::string result = YesNoCell(k.passed, "pass", "FAIL");
      h += std::string("<tr") + (k.passed == false ? " class=\"failrow\"" : "") + "><td>" + EscapeXml(k.name) +
           "</td><td><code>" + EscapeXml(k.metric) + "</code></td>" + NumCell(k.value) + "<td>" + EscapeXml(k.op) +
           "</td>" + NumCell(k.threshold) + result + "<td>" + EscapeXml(k.reference) + "</td></tr>\n";
    }
    return h + "</table></div>\n</section>\n";
  }

  std::string ReferenceSection() const {
    if (r_.reference_table.empty()) return "";
    std::string h = "<section id=\"reference\">\n<h2>Beside the reference</h2>\n<div class=\"scroll\"><table>\n"
                    "<tr><th>quantity</th><th>reference</th><th>measured</th><th>measured \u2212 reference</th>"
                    "<th>unit</th></tr>\n";
    for (const json& row : r_.reference_table) {
      if (!row.is_object()) continue;
      const double ref = Num(row, "reference"), meas = Num(row, "measured");
      h += "<tr><td>" + EscapeXml(Str(row, "quantity")) + "</td>" + NumCell(ref) + NumCell(meas) +
           NumCell(meas - ref) + "<td>" + EscapeXml(Str(row, "unit")) + "</td></tr>\n";
    }
    return h + "</table></div>\n<p class=\"note\">Reference: the figures reported by the paper the scenario "
               "reproduces; measured: this run, pooled over its seeds.</p>\n</section>\n";
  }

  // A flat {name: number} object as key / value tables of at most 16 rows each, side by side.
  static std::string FlatTables(const json& metrics) {
    std::vector<std::pair<std::string, double>> rows;
    for (const auto& [k, v] : metrics.items())
      if (v.is_number() || v.is_null() || v.is_boolean())
        rows.emplace_back(k, v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.is_number() ? v.get<double>() : kNaN);
    if (rows.empty()) return "<p class=\"note\">No metrics recorded.</p>\n";
    constexpr std::size_t kRows = 16;
    const std::size_t tables = (rows.size() + kRows - 1) / kRows;
    const std::size_t per = (rows.size() + tables - 1) / tables;
    std::string h = "<div class=\"tables\">\n";
    for (std::size_t t = 0; t < tables; ++t) {
      h += "<table class=\"metrics\">\n<tr><th>metric</th><th>value</th></tr>\n";
      for (std::size_t i = t * per; i < std::min(rows.size(), (t + 1) * per); ++i)
        h += "<tr><td><code>" + EscapeXml(rows[i].first) + "</code></td>" + NumCell(rows[i].second) + "</tr>\n";
      h += "</table>\n";
    }
    return h + "</div>\n";
  }

  std::string MetricsSection() const {
    if (r_.metrics.is_null()) return "";
    return "<section id=\"metrics\">\n<h2>Metrics (pooled over the seeds)</h2>\n" + FlatTables(r_.metrics) +
           "</section>\n";
  }

  // ---------------------------------------------------------------------------------------------------------
  // Detection.

  std::string DetectionSection() {
    if (r_.detection.is_null()) return "";
    const std::vector<std::string> classes = ClassOrder(r_.detection);
    std::string h = "<section id=\"detection\">\n<h2>Detection</h2>\n";
    if (classes.empty()) return h + "<p class=\"note\">No detection statistics recorded.</p>\n</section>\n";
    h += "<div class=\"scroll\"><table>\n<tr><th>class</th><th>precision</th><th>recall</th><th>IoU mean</th>"
         "<th>IoU median</th><th>IoU std</th><th>share best IoU &gt; 0.5</th><th>TP</th><th>FP</th><th>FN</th>"
         "<th>detections</th><th>truths</th></tr>\n";
    for (const std::string& c : classes) {
      const json& d = r_.detection[c];
      h += "<tr><td>" + EscapeXml(c) + "</td>" + NumCell(Num(d, "precision")) + NumCell(Num(d, "recall")) +
           NumCell(Num(d, "iou_mean")) + NumCell(Num(d, "iou_median")) + NumCell(Num(d, "iou_std")) +
           NumCell(Num(d, "share_best_iou_above_half")) + NumCell(Num(d, "tp")) + NumCell(Num(d, "fp")) +
           NumCell(Num(d, "fn")) + NumCell(Num(d, "detections")) + NumCell(Num(d, "truths")) + "</tr>\n";
    }
    h += "</table></div>\n<p class=\"note\">Precision = TP / detections, recall = TP / truths; IoU statistics over "
         "the matched (TP) pairs; share best IoU &gt; 0.5: truths whose best-overlapping detection has IoU above "
         "0.5.</p>\n";
    std::string charts;
    for (const std::string& c : classes)
      if (Field(r_.detection[c], "matched_ious").is_array()) charts += IouHistogram(c, r_.detection[c]["matched_ious"]);
    if (!charts.empty()) h += "<div class=\"charts\">\n" + charts + "</div>\n";
    return h + "</section>\n";
  }

  std::string IouHistogram(const std::string& cls, const json& ious) {
    std::vector<double> v;
    for (const json& x : ious)
      if (x.is_number() && std::isfinite(x.get<double>())) v.push_back(x.get<double>());
    constexpr int kBins = 20;  // 0.05 wide, 0 to 1
    std::vector<std::size_t> counts(kBins, 0);
    double mean = 0.0;
    for (double x : v) {
      counts[static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor(x / 0.05 + 1e-9)), 0, kBins - 1))]++;
      mean += x;
    }
    if (!v.empty()) mean /= static_cast<double>(v.size());
    const std::size_t max_count = v.empty() ? 1 : *std::max_element(counts.begin(), counts.end());
    Plot p;
    p.id = NextId("iou");
    p.css_class = "hist iou-hist";
    p.title = "IoU of the matched " + cls + " detections";
    p.x_label = "IoU with the true box";
    p.y_label = "matched detections";
    p.width = 460.0;
    p.height = 290.0;
    p.x_view = {0.0, 1.0};
    p.x_step = 0.1;
    p.y_view = {0.0, std::max(1.0, static_cast<double>(max_count) * 1.12)};
    p.integer_y = true;
    p.empty_message = "no matched detections";
    if (!v.empty()) {
      p.legend = {{"matches per 0.05 bin (" + std::to_string(v.size()) + " in all)", SwatchGlyph(kHistColour, "none")},
                  {"mean " + FormatFixed(mean, 3), LineGlyph("#111", "")},
                  {"IoU 0.5", LineGlyph("#111", "4 2")}};
    }
    p.Layout();
    for (int b = 0; b < kBins; ++b) {
      if (counts[b] == 0) continue;
      const double x0 = p.X(0.05 * b), x1 = p.X(0.05 * (b + 1)), y = p.Y(static_cast<double>(counts[b]));
      p.data += "<rect class=\"bin\" x=\"" + Px(x0 + 0.5) + "\" y=\"" + Px(y) + "\" width=\"" +
                Px(std::max(x1 - x0 - 1.0, 0.8)) + "\" height=\"" + Px(p.Bottom() - y) + "\" fill=\"" + kHistColour +
                "\"><title>" +
                EscapeXml(FormatFixed(0.05 * b, 2) + "\u2013" + FormatFixed(0.05 * (b + 1), 2) + ": " +
                          std::to_string(counts[b])) +
                "</title></rect>\n";
    }
    if (!v.empty()) {
      p.data += "<path d=\"M" + Px(p.X(mean)) + " " + Px(p.Top()) + "V" + Px(p.Bottom()) +
                "\" stroke=\"#111\" stroke-width=\"1.8\" fill=\"none\"/>\n";
      p.data += "<path d=\"M" + Px(p.X(0.5)) + " " + Px(p.Top()) + "V" + Px(p.Bottom()) +
                "\" stroke=\"#111\" stroke-width=\"1.4\" stroke-dasharray=\"4 2\" fill=\"none\"/>\n";
    }
    return p.Render(!v.empty());
  }

  // ---------------------------------------------------------------------------------------------------------
  // Depth.

  static std::string StatCells(const json& s) {
    std::string h;
    for (const char* k : {"n", "median_cm", "mean_cm", "std_cm", "median_pct", "mean_pct", "std_pct", "mean_true_m",
                          "signed_mean_cm"})
      h += NumCell(Num(s, k));
    return h;
  }
  static constexpr const char* kStatHeads =
      "<th>n</th><th>median (cm)</th><th>mean (cm)</th><th>std (cm)</th><th>median (%)</th><th>mean (%)</th>"
      "<th>std (%)</th><th>mean true distance (m)</th><th>bias: signed mean (cm)</th>";

  std::string DepthSection() {
    if (!HasDepth()) return "";
    std::string h = "<section id=\"depth\">\n<h2>Depth</h2>\n";
    const json& methods = Field(r_.depth, "methods");
    if (methods.is_object()) {
      std::vector<std::string> names;
      for (const char* m : {"median", "centre_pixel"})
        if (methods.contains(m)) names.emplace_back(m);
      for (const auto& [m, v] : methods.items())
        if (m != "median" && m != "centre_pixel") names.push_back(m);
      std::string rows;
      for (const std::string& m : names)
        for (const std::string& c : ClassOrder(methods[m]))
          rows += "<tr><td>" + EscapeXml(MethodName(m)) + "</td><td>" + EscapeXml(c) + "</td>" +
                  StatCells(methods[m][c]) + "</tr>\n";
      if (!rows.empty())
        h += "<h3>Error by method and class</h3>\n<div class=\"scroll\"><table>\n<tr><th>method</th><th>class</th>" +
             std::string(kStatHeads) + "</tr>\n" + rows + "</table></div>\n";
    }
    const json& bands = Field(r_.depth, "bands");
    if (bands.is_array() && !bands.empty()) {
      h += "<h3>Error by distance band</h3>\n<div class=\"scroll\"><table>\n<tr><th>band</th><th>class</th>"
           "<th>method</th>" + std::string(kStatHeads) + "</tr>\n";
      for (const json& b : bands) {
        if (!b.is_object()) continue;
        h += "<tr><td>" + EscapeXml(Str(b, "band")) + "</td><td>" + EscapeXml(Str(b, "class")) + "</td><td>" +
             EscapeXml(MethodName(Str(b, "method"))) + "</td>" + StatCells(b) + "</tr>\n";
      }
      h += "</table></div>\n";
    }
    h += "<p class=\"note\">Absolute error |measured \u2212 true| in cm, relative error in % of the true distance; "
         "bias: mean of measured \u2212 true (negative: the method reads too near).</p>\n";
    if (Field(r_.depth, "samples").is_array() || Field(r_.depth, "sliding").is_object()) h += ErrorVsDistance();
    return h + "</section>\n";
  }

  std::string ErrorVsDistance() {
    const json& samples = Field(r_.depth, "samples");
    const json& sliding = Field(r_.depth, "sliding");
    // Points: (sample index, method 0 = median / 1 = centre pixel, true m, pct).
    struct Point {
      std::size_t sample;  // index among the samples of its class that have points
      int method;
      double x, pct;
      std::string cls;
    };
    std::vector<Point> points;
    std::map<std::string, std::size_t> per_class;
    if (samples.is_array())
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const json& s = samples[i];
        const double t = Num(s, "true_m");
        if (!(t > 0.0) || !std::isfinite(t)) continue;
        const std::string cls = Str(s, "class");
        bool any = false;
        for (int m = 0; m < 2; ++m) {
          const double v = Num(s, m == 0 ? "median_m" : "centre_m");
          if (!std::isfinite(v)) continue;
          points.push_back({per_class[cls], m, t, 100.0 * std::abs(v - t) / t, cls});
          any = true;
        }
        per_class[cls] += any;
      }
    // Every k-th sample of each class (both of its points together, so that the two methods stay comparable;
    // counted per class, so that interleaved door and handle samples do not alias one class away).
    const std::size_t total = points.size();
    std::size_t k = 1;
    if (total > kMaxScatterPoints) k = (total + kMaxScatterPoints - 1) / kMaxScatterPoints;
    std::vector<Point> drawn;
    for (const Point& pt : points)
      if (pt.sample % k == 0 && drawn.size() < kMaxScatterPoints) drawn.push_back(pt);

    std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> lines;
    if (sliding.is_object()) {
      std::vector<std::string> names;
      for (const char* m : {"median", "centre_pixel"})
        if (sliding.contains(m)) names.emplace_back(m);
      for (const auto& [m, v] : sliding.items())
        if (m != "median" && m != "centre_pixel") names.push_back(m);
      for (const std::string& m : names) {
        if (!sliding[m].is_array()) continue;
        std::vector<std::pair<double, double>> pts;
        for (const json& row : sliding[m]) pts.emplace_back(NumAt(row, 0), NumAt(row, 1));
        std::stable_sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        lines.emplace_back(m, std::move(pts));
      }
    }

    Interval xr, yr;
    std::vector<double> pcts;
    for (const Point& pt : drawn) {
      xr.Add(pt.x);
      pcts.push_back(pt.pct);
    }
    double line_max = 0.0;
    for (const auto& [m, pts] : lines)
      for (const auto& [x, y] : pts)
        if (std::isfinite(x) && std::isfinite(y)) {
          xr.Add(x);
          line_max = std::max(line_max, y);
        }
    std::sort(pcts.begin(), pcts.end());
    double y_hi = line_max;
    if (!pcts.empty()) y_hi = std::max(y_hi, pcts.back());
    // A few wild readings (a centre pixel on the wall behind a handle) would flatten everything else: cut
    // the axis above the 99th percentile of the scatter and say how many points are above it.
    double cut = std::numeric_limits<double>::infinity();
    if (!pcts.empty()) {
      const double p99 = pcts[static_cast<std::size_t>(std::floor(0.99 * static_cast<double>(pcts.size() - 1)))];
      if (p99 > 0.0 && pcts.back() > 3.0 * p99) {
        cut = std::max(p99 * 1.25, line_max * 1.05);
        y_hi = cut;
      }
    }
    Plot p;
    p.id = NextId("depth");
    p.css_class = "scatter depth-error";
    p.title = "Relative depth error versus true distance";
    p.x_label = "true distance (m)";
    p.y_label = "relative error (%)";
    p.width = 760.0;
    p.height = 400.0;
    p.empty_message = "no depth samples";
    if (xr.Empty()) {
      p.x_view = {0.0, 5.0};
    } else {
      const double pad = std::max(0.1, 0.04 * xr.Span());
      p.x_view = {std::max(0.0, xr.lo - pad), xr.hi + pad};
    }
    p.y_view = {0.0, y_hi > 0.0 ? y_hi * 1.06 : 10.0};

    // Legend: methods x classes actually drawn, then the lines.
    std::vector<std::pair<int, std::string>> series;  // (method, class) in order of first appearance, sorted
    for (const Point& pt : drawn)
      if (std::find(series.begin(), series.end(), std::pair{pt.method, pt.cls}) == series.end())
        series.emplace_back(pt.method, pt.cls);
    std::stable_sort(series.begin(), series.end(), [](const auto& a, const auto& b) {
      const auto rank = [](const std::string& c) { return c == "door" ? 0 : c == "handle" ? 1 : 2; };
      return a.first != b.first ? a.first < b.first : rank(a.second) != rank(b.second) ? rank(a.second) < rank(b.second)
                                                                                        : a.second < b.second;
    });
    for (const auto& [m, cls] : series) {
      const std::string colour = MethodColour(m == 0 ? "median" : "centre_pixel");
      p.legend.push_back({MethodName(m == 0 ? "median" : "centre_pixel") + ", " + (cls.empty() ? "n/a" : cls),
                          MarkerGlyph(ClassShape(cls), 3.6, colour, "none", 0.55)});
    }
    for (const auto& [m, pts] : lines)
      p.legend.push_back({MethodName(m) + ", sliding average", LineGlyph(MethodColour(m), "", 2.4)});
    p.Layout();

    std::string dots;
    for (const auto& [m, cls] : series) {
      std::string d;
      for (const Point& pt : drawn)
        if (pt.method == m && pt.cls == cls && pt.pct <= cut) d += MarkerPath(ClassShape(cls), p.X(pt.x), p.Y(pt.pct), 2.6);
      dots += "<path class=\"samples\" d=\"" + d + "\" fill=\"" + MethodColour(m == 0 ? "median" : "centre_pixel") +
              "\" fill-opacity=\"0.28\"/>\n";
    }
    p.data += dots;
    for (const auto& [m, pts] : lines) {
      std::string d;
      bool pen = false;
      for (const auto& [x, y] : pts) {
        if (!std::isfinite(x) || !std::isfinite(y)) {
          pen = false;
          continue;
        }
        d += (pen ? "L" : "M") + Px(p.X(x)) + " " + Px(p.Y(y));
        pen = true;
      }
      if (d.empty()) continue;
      p.data += "<path d=\"" + d + "\" stroke=\"#fff\" stroke-width=\"5\" stroke-opacity=\"0.8\" fill=\"none\" "
                "stroke-linejoin=\"round\"/>\n";
      p.data += "<path class=\"sliding\" d=\"" + d + "\" stroke=\"" + MethodColour(m) +
                "\" stroke-width=\"2.4\" fill=\"none\" stroke-linejoin=\"round\"/>\n";
    }
    std::size_t above = 0;
    for (const Point& pt : drawn) above += pt.pct > cut;
    if (above > 0)
      p.overlay += HaloText(p.Right() - 6.0, p.Top() + 14.0,
                            Plural(above, "point") + " above " + FormatFixed(cut, 0) + " % not shown (max " +
                                FormatFixed(pcts.back(), 0) + " %)",
                            "end");
    std::string h = "<h3>Error versus distance</h3>\n" + p.Render(!drawn.empty() || line_max > 0.0);
    h += "<p class=\"note\">One marker per sample and method: |measured \u2212 true| / true; circles: doors, "
         "triangles: handles, squares: other classes. Lines: the sliding average over neighbouring distances "
         "(as ref 001 Fig. 11), computed from all samples.";
    if (k > 1)
      h += " " + std::to_string(drawn.size()) + " of " + std::to_string(total) + " points drawn (one sample in every " +
           std::to_string(k) + ").";
    return h + "</p>\n";
  }

  // ---------------------------------------------------------------------------------------------------------
  // Tracking.

  std::string MotSection() const {
    if (r_.mot.is_null()) return "";
    const std::vector<std::string> classes = ClassOrder(r_.mot);
    std::string h = "<section id=\"tracking\">\n<h2>Tracking (CLEAR MOT)</h2>\n";
    if (classes.empty()) return h + "<p class=\"note\">No tracking statistics recorded.</p>\n</section>\n";
    h += "<div class=\"scroll\"><table>\n<tr><th>class</th><th>MOTA</th><th>MOTP (IoU)</th><th>frames</th>"
         "<th>truths</th><th>matches</th><th>false positives</th><th>misses</th><th>ID switches</th>"
         "<th>fragmentations</th><th>truth objects</th><th>track IDs</th><th>mostly tracked</th>"
         "<th>mostly lost</th></tr>\n";
    for (const std::string& c : classes) {
      const json& m = r_.mot[c];
      h += "<tr><td>" + EscapeXml(c) + "</td>";
      for (const char* k : {"mota", "motp_iou", "frames", "truths", "matches", "false_positives", "misses",
                            "id_switches", "fragmentations", "truth_objects", "track_ids", "mostly_tracked",
                            "mostly_lost"})
        h += NumCell(Num(m, k));
      h += "</tr>\n";
    }
    return h + "</table></div>\n<p class=\"note\">MOTA = 1 \u2212 (misses + false positives + ID switches) / "
               "truths; MOTP: mean IoU of the matched pairs (Bernardin &amp; Stiefelhagen 2008).</p>\n</section>\n";
  }

  // ---------------------------------------------------------------------------------------------------------
  // Seeds.

  std::string SeedSection(std::size_t index) {
    const SeedData& s = r_.seeds[index];
    std::string h = "<section class=\"seed\" id=\"" + SeedAnchor(index) + "\">\n<h2>Seed " + std::to_string(s.seed) +
                    SmallBadge(s.completed, "completed", "FAILED") + "</h2>\n<p class=\"seedline\">";
    if (s.completed == true) h += "<span class=\"ok\">completed</span>";
    else if (s.completed == false)
      h += "<span class=\"failure\">failed" + (s.failure_reason.empty() ? std::string() : ": " + EscapeXml(s.failure_reason)) +
           "</span>";
    else h += "<span>completion n/a</span>";
    if (s.completed != false && !s.failure_reason.empty())
      h += "<span class=\"failure\">" + EscapeXml(s.failure_reason) + "</span>";
    h += "<span>wall time " + FormatForTable(s.wall_s) + " s</span><span>simulated " + FormatForTable(s.sim_duration_s) +
         " s</span></p>\n";
    if (!s.metrics.empty()) {
      h += "<p class=\"metrics\">";
      for (const auto& [k, v] : s.metrics.items()) {
        if (!(v.is_number() || v.is_null() || v.is_boolean())) continue;
        const std::string text = v.is_boolean() ? (v.get<bool>() ? "true" : "false")
                                                : FormatForTable(v.is_number() ? v.get<double>() : kNaN);
        h += "<span><code>" + EscapeXml(k) + "</code> " + text + "</span>";
      }
      h += "</p>\n";
    }
    if (s.approach) {
      const Approach& a = *s.approach;
      h += "<div class=\"scroll\"><table class=\"approach\">\n<tr><th>target</th><th>success</th><th>state</th>"
           "<th>position error (m)</th><th>heading error (deg)</th><th>time to arrive (s)</th><th>handle found</th>"
           "<th>handle error (m)</th><th>stop pose</th><th>final pose</th></tr>\n<tr><td>" +
           EscapeXml(a.target) + "</td>" + YesNoCell(a.success) + "<td>" + EscapeXml(a.state) + "</td>" +
           NumCell(a.position_error_m) + NumCell(a.heading_error_deg) + NumCell(a.time_to_arrive_s) +
           YesNoCell(a.handle_found) + NumCell(a.handle_error_m) + "<td class=\"num\">" + EscapeXml(PoseText(a.stop)) +
           "</td><td class=\"num\">" + EscapeXml(PoseText(a.final_pose)) + "</td></tr>\n</table></div>\n";
    }
    if (index < kMaxMaps) {
      if (s.HasGeometry()) h += TopDownMap(s);
      else h += "<p class=\"note\">No scene, path or map recorded for this seed.</p>\n";
    } else if (index == kMaxMaps) {
      h += "<p class=\"note\">Top-down maps are drawn for the first " + std::to_string(kMaxMaps) + " of " +
           std::to_string(r_.seeds.size()) + " seeds only.</p>\n";
    }
    return h + "</section>\n";
  }

  struct Box {
    double x0, y0, x1, y1;
    double Overlap(const Box& o) const {
      const double w = std::min(x1, o.x1) - std::max(x0, o.x0), h = std::min(y1, o.y1) - std::max(y0, o.y0);
      return w > 0 && h > 0 ? w * h : 0.0;
    }
  };

  std::string TopDownMap(const SeedData& s) {
    // Extent: everything drawn, plus a margin.
    Interval xr, yr;
    const auto add = [&](double x, double y) {
      if (std::isfinite(x) && std::isfinite(y)) {
        xr.Add(x);
        yr.Add(y);
      }
    };
    for (const SceneRect& r : s.scene)
      for (const Pt& c : r.Corners()) add(c.x, c.y);
    for (const auto* path : {&s.truth_path, &s.odom_path, &s.wheel_path})
      for (const Pt& q : *path) add(q.x, q.y);
    for (const TruthObject& t : s.truth) add(t.x, t.y);
    for (const MapEntry& e : s.entries) add(e.x, e.y);
    if (s.approach) {
      add(s.approach->stop.x, s.approach->stop.y);
      add(s.approach->final_pose.x, s.approach->final_pose.y);
    }
    if (xr.Empty()) return "<p class=\"note\">No finite positions to draw.</p>\n";
    double span_x = std::max(xr.Span(), 1.0), span_y = std::max(yr.Span(), 1.0);
    // Corridors: keep the map at most 3:1 so that it stays readable (the view grows, the scale stays equal).
    span_x = std::max(span_x, span_y / 3.0);
    span_y = std::max(span_y, span_x / 3.0);
    const double margin = std::max(0.3, 0.05 * std::max(span_x, span_y));
    const double mx = (xr.lo + xr.hi) / 2.0, my = (yr.lo + yr.hi) / 2.0;
    const double hx = span_x / 2.0 + margin, hy = span_y / 2.0 + margin;
    constexpr double kMaxW = 820.0, kMaxH = 600.0;
    const double scale = std::min(kMaxW / (2 * hx), kMaxH / (2 * hy));  // px per metre, both axes

    Plot p;
    p.id = NextId("map");
    p.css_class = "topdown";
    p.title = "Top-down map, seed " + std::to_string(s.seed);
    p.x_label = "x (m)";
    p.y_label = "y (m)";
    p.x_view = {mx - hx, mx + hx};
    p.y_view = {my - hy, my + hy};  // Plot::Y flips: y up on the page
    p.plot_w = 2 * hx * scale;
    p.plot_h = 2 * hy * scale;
    p.min_width = 560.0;
    double step = NiceStep(std::max(2 * hx, 2 * hy) / 10.0);
    while (step * scale < 45.0) step = NiceStep(step * 2.0);
    p.x_step = p.y_step = step;

    // Legend entries for what is present.
    const auto has_class = [&](const char* c) {
      return std::any_of(s.scene.begin(), s.scene.end(), [&](const SceneRect& r) { return r.cls == c; });
    };
    const bool has_other = std::any_of(s.scene.begin(), s.scene.end(), [](const SceneRect& r) {
      return r.cls != "wall" && r.cls != "door" && r.cls != "handle";
    });
    if (has_class("wall")) p.legend.push_back({"wall", SwatchGlyph("#9e9e9e", "#7a7a7a")});
    if (has_class("door")) p.legend.push_back({"door", SwatchGlyph("#dcc19a", "#9c7a4c")});
    if (has_class("handle")) p.legend.push_back({"handle", SwatchGlyph("#333", "#111")});
    if (has_other) p.legend.push_back({"other object", SwatchGlyph("#e4e4e4", "#bdbdbd")});
    if (!s.truth_path.empty()) p.legend.push_back({"true path", LineGlyph("#111", "")});
    if (!s.odom_path.empty()) p.legend.push_back({"T265 odometry", LineGlyph(kOdomColour, "6 4")});
    if (!s.wheel_path.empty()) p.legend.push_back({"wheel odometry", LineGlyph(kWheelColour, "1 3.5", 2.4)});
    const auto truth_has = [&](const char* c) {
      return std::any_of(s.truth.begin(), s.truth.end(), [&](const TruthObject& t) { return t.cls == c; });
    };
    if (truth_has("door")) p.legend.push_back({"true door", MarkerGlyph(Shape::kSquare, 4.5, "none", "#111")});
    if (truth_has("handle")) p.legend.push_back({"true handle", MarkerGlyph(Shape::kCircle, 3.2, "none", "#111")});
    if (std::any_of(s.truth.begin(), s.truth.end(), [](const TruthObject& t) { return !t.expected; }))
      p.legend.push_back({"not expected in the map", MarkerGlyph(Shape::kSquare, 4.5, "none", kUnexpectedColour)});
    bool entry_door = false, entry_handle = false, phantom = false, matched_line = false;
    for (const MapEntry& e : s.entries) {
      if (e.phantom) phantom = true;
      else if (e.cls == "handle") entry_handle = true;
      else entry_door = true;
      matched_line = matched_line || (!e.matched.empty() && !e.phantom);
    }
    if (entry_door) p.legend.push_back({"map entry, door", MarkerGlyph(Shape::kSquare, 3.8, kEntryColour, "#fff")});
    if (entry_handle) p.legend.push_back({"map entry, handle", MarkerGlyph(Shape::kCircle, 3.2, kEntryColour, "#fff")});
    if (phantom)
      p.legend.push_back({"phantom entry (no true object)",
                          MarkerGlyph(Shape::kSquare, 3.4, kFailColour, "none") + "<path d=\"" + CrossPath(11, 0, 5.5) +
                              "\" stroke=\"" + kFailColour + "\" stroke-width=\"1.6\"/>"});
    if (matched_line) p.legend.push_back({"entry \u2192 its true object", LineGlyph("#555", "", 1.0)});
    if (s.approach && s.approach->stop.Valid())
      p.legend.push_back({"stop pose", ArrowSvg(2, 0, 0.0, 20, kPassColour)});
    if (s.approach && s.approach->final_pose.Valid())
      p.legend.push_back({"final pose", ArrowSvg(2, 0, 0.0, 20, "#111")});
    p.Layout();

    // Scene rectangles: walls and other objects under doors, handles on top.
    std::string scene;
    for (int layer = 0; layer < 3; ++layer)
      for (const SceneRect& r : s.scene) {
        const int l = r.cls == "door" ? 1 : r.cls == "handle" ? 2 : 0;
        if (l != layer) continue;
        std::string fill = "#e4e4e4", stroke = "#bdbdbd";
        if (r.cls == "wall") fill = "#9e9e9e", stroke = "#7a7a7a";
        else if (r.cls == "door") fill = "#dcc19a", stroke = "#9c7a4c";
        else if (r.cls == "handle") fill = "#333", stroke = "#111";
        std::string d;
        for (const Pt& c : r.Corners()) d += (d.empty() ? "M" : "L") + Px(p.X(c.x)) + " " + Px(p.Y(c.y));
        scene += "<path d=\"" + d + "Z\" fill=\"" + fill + "\" stroke=\"" + stroke + "\" stroke-width=\"0.8\"><title>" +
                 EscapeXml(r.name + (r.cls.empty() ? "" : " (" + r.cls + ")")) + "</title></path>\n";
      }
    p.data += "<g class=\"scene\">\n" + scene + "</g>\n";

    const auto path_d = [&](const std::vector<Pt>& path) {
      std::string d;
      bool pen = false;
      for (const Pt& q : path) {
        if (!std::isfinite(q.x) || !std::isfinite(q.y)) {
          pen = false;
          continue;
        }
        d += (pen ? "L" : "M") + Px(p.X(q.x)) + " " + Px(p.Y(q.y));
        pen = true;
      }
      return d;
    };
    if (const std::string d = path_d(s.wheel_path); !d.empty())
      p.data += "<path class=\"wheel-odom\" d=\"" + d + "\" stroke=\"" + kWheelColour +
                "\" stroke-width=\"2.4\" stroke-dasharray=\"1 3.5\" stroke-linecap=\"round\" fill=\"none\"/>\n";
    if (const std::string d = path_d(s.odom_path); !d.empty())
      p.data += "<path class=\"odom\" d=\"" + d + "\" stroke=\"" + kOdomColour +
                "\" stroke-width=\"1.8\" stroke-dasharray=\"6 4\" fill=\"none\"/>\n";
    if (const std::string d = path_d(s.truth_path); !d.empty())
      p.data += "<path class=\"truth-path\" d=\"" + d + "\" stroke=\"#111\" stroke-width=\"1.8\" fill=\"none\" "
                "stroke-linejoin=\"round\"/>\n";

    // Lines from matched entries to their true objects.
    std::string links;
    for (const MapEntry& e : s.entries) {
      if (e.phantom || e.matched.empty()) continue;
      const auto t = std::find_if(s.truth.begin(), s.truth.end(), [&](const TruthObject& o) { return o.name == e.matched; });
      double tx = kNaN, ty = kNaN;
      if (t != s.truth.end()) tx = t->x, ty = t->y;
      else
        for (const SceneRect& r : s.scene)
          if (r.name == e.matched) tx = r.cx, ty = r.cy;
      if (!std::isfinite(tx)) continue;
      links += "M" + Px(p.X(e.x)) + " " + Px(p.Y(e.y)) + "L" + Px(p.X(tx)) + " " + Px(p.Y(ty));
    }
    if (!links.empty()) p.data += "<path class=\"links\" d=\"" + links + "\" stroke=\"#555\" stroke-width=\"1\" fill=\"none\"/>\n";

    // Markers; their boxes are obstacles for the labels.
    std::vector<Box> obstacles;
    std::string markers;
    for (const TruthObject& t : s.truth) {
      const double x = p.X(t.x), y = p.Y(t.y);
      const bool handle = t.cls == "handle";
      const double r = handle ? 3.2 : 4.5;
      const std::string colour = t.expected ? "#111" : kUnexpectedColour;
      const std::string d = MarkerPath(handle ? Shape::kCircle : Shape::kSquare, x, y, r);
      // A white halo keeps the hollow marker visible over the dark handle rectangles and the paths.
      markers += "<path d=\"" + d + "\" fill=\"none\" stroke=\"#fff\" stroke-width=\"3.5\" stroke-opacity=\"0.9\"/>";
      markers += "<path class=\"truth\" d=\"" + d + "\" fill=\"none\" stroke=\"" + colour +
                 "\" stroke-width=\"1.5\"><title>" +
                 EscapeXml(t.name + " (" + (t.cls.empty() ? "n/a" : t.cls) + ")" + (t.expected ? "" : ", not expected")) +
                 "</title></path>\n";
      obstacles.push_back({x - r - 1, y - r - 1, x + r + 1, y + r + 1});
    }
    for (const MapEntry& e : s.entries) {
      const double x = p.X(e.x), y = p.Y(e.y);
      const bool handle = e.cls == "handle";
      const double r = handle ? 3.2 : 3.8;
      const std::string colour = e.phantom ? kFailColour : kEntryColour;
      std::string tip = "map entry " + e.id + " (" + (e.cls.empty() ? "n/a" : e.cls) + "), " +
                        FormatForTable(e.observations) + " observations, ";
      tip += e.phantom ? std::string("phantom") : e.matched.empty() ? std::string("match n/a")
                                                                     : "matched " + e.matched + ", error " +
                                                                           FormatForTable(e.error_m) + " m";
      markers += "<path class=\"" + std::string(e.phantom ? "phantom" : "entry") + "\" d=\"" +
                 MarkerPath(handle ? Shape::kCircle : Shape::kSquare, x, y, r) + "\" fill=\"" + colour +
                 "\" stroke=\"#fff\" stroke-width=\"0.8\"><title>" + EscapeXml(tip) + "</title></path>\n";
      if (e.phantom)
        markers += "<path d=\"" + CrossPath(x, y, 5.5) + "\" stroke=\"" + kFailColour + "\" stroke-width=\"1.6\"/>\n";
      obstacles.push_back({x - 6, y - 6, x + 6, y + 6});
    }
    p.data += markers;
    if (s.approach) {
      // The final pose first and longer, so that the stop pose drawn over it leaves its tip visible when the
      // two nearly coincide (the usual case: the chair settles a few centimetres past where it stopped).
      const Approach& a = *s.approach;
      if (a.final_pose.Valid())
        p.data += "<g class=\"final-pose\">" +
                  ArrowSvg(p.X(a.final_pose.x), p.Y(a.final_pose.y),
                           std::isfinite(a.final_pose.yaw) ? a.final_pose.yaw : 0.0, 32, "#111") +
                  "</g>\n";
      if (a.stop.Valid())
        p.data += "<g class=\"stop-pose\">" +
                  ArrowSvg(p.X(a.stop.x), p.Y(a.stop.y), std::isfinite(a.stop.yaw) ? a.stop.yaw : 0.0, 22, kPassColour) +
                  "</g>\n";
    }

    // Names of the true objects, each at the first of eight places around its marker that hits nothing
    // (else the least crowded one), inside the plot.
    std::vector<Box> placed;
    const std::string target = s.approach ? s.approach->target : "";
    std::string labels;
    for (const TruthObject& t : s.truth) {
      if (t.name.empty()) continue;
      const double x = p.X(t.x), y = p.Y(t.y);
      const double w = TextWidth(t.name, kValueFont) + 2.0, hgt = kValueFont + 2.0;
      struct Cand {
        double bx, by;  // box top-left
      };
      const double o = 7.0;
      const Cand cands[] = {{x + o, y - hgt / 2},       {x - o - w, y - hgt / 2}, {x - w / 2, y - o - hgt},
                            {x - w / 2, y + o},         {x + o, y - o - hgt},     {x + o, y + o},
                            {x - o - w, y - o - hgt},   {x - o - w, y + o}};
      double best_score = std::numeric_limits<double>::infinity();
      Box best{};
      for (const Cand& c : cands) {
        const Box b{c.bx, c.by, c.bx + w, c.by + hgt};
        double score = 0.0;
        for (const Box& q : placed) score += 2.0 * b.Overlap(q);
        for (const Box& q : obstacles) score += b.Overlap(q);
        if (b.x0 < p.Left() || b.x1 > p.Right() || b.y0 < p.Top() || b.y1 > p.Bottom()) score += 1e6;
        if (score < best_score - 1e-9) {
          best_score = score;
          best = b;
        }
        if (score == 0.0) break;
      }
      placed.push_back(best);
      labels += HaloText(best.x0 + 1.0, best.y1 - 3.0, t.name, "start", t.expected ? "#222" : "#888",
                         !target.empty() && t.name == target);
    }
    p.overlay += labels;
    return p.Render(true);
  }

  // ---------------------------------------------------------------------------------------------------------
  // Summary.

  std::string SummarySection() const {
    static const std::pair<const char*, const char*> kKeys[] = {
        {"door_precision", "door precision"},
        {"door_recall", "door recall"},
        {"map_missed", "map: missed objects"},
        {"map_phantoms", "map: phantoms"},
        {"approach_success", "approach success"},
        {"approach_position_error_m", "approach position error (m)"},
        {"approach_heading_error_deg", "approach heading error (deg)"},
        {"t265_drift_pct", "T265 drift (%)"}};
    const auto value = [](const SeedData& s, const std::string& key) {
      double v = Num(s.metrics, key.c_str());
      if (Field(s.metrics, key.c_str()).is_boolean()) v = s.metrics[key].get<bool>() ? 1.0 : 0.0;
      if (!std::isfinite(v) && s.approach) {
        if (key == "approach_success" && s.approach->success) v = *s.approach->success ? 1.0 : 0.0;
        if (key == "approach_position_error_m") v = s.approach->position_error_m;
        if (key == "approach_heading_error_deg") v = s.approach->heading_error_deg;
      }
      return v;
    };
    const auto present = [&](const std::string& key) {
      return std::any_of(r_.seeds.begin(), r_.seeds.end(), [&](const SeedData& s) {
        return s.metrics.contains(key) || (key.rfind("approach_", 0) == 0 && s.approach.has_value());
      });
    };
    std::vector<std::pair<std::string, std::string>> cols;
    for (const auto& [k, label] : kKeys)
      if (present(k)) cols.emplace_back(k, label);
    const bool any_reason = std::any_of(r_.seeds.begin(), r_.seeds.end(),
                                        [](const SeedData& s) { return !s.failure_reason.empty(); });
    std::string h = "<section id=\"summary\">\n<h2>Per-seed summary</h2>\n";
    if (r_.seeds.empty()) return h + "<p class=\"note\">No seeds recorded.</p>\n</section>\n";
    h += "<div class=\"scroll\"><table>\n<tr><th>seed</th><th>completed</th>";
    if (any_reason) h += "<th>failure reason</th>";
    h += "<th>wall time (s)</th>";
    for (const auto& [key, label] : cols)
      h += "<th title=\"" + EscapeXml(key) + "\">" + EscapeXml(label) + "</th>";
    h += "</tr>\n";
    for (std::size_t i = 0; i < r_.seeds.size(); ++i) {
      const SeedData& s = r_.seeds[i];
      h += std::string("<tr") + (s.completed == false ? " class=\"failrow\"" : "") + "><td><a href=\"#" +
           SeedAnchor(i) + "\">" + std::to_string(s.seed) + "</a></td>" + YesNoCell(s.completed, "yes", "FAILED");
      if (any_reason) h += "<td class=\"reason\">" + EscapeXml(s.failure_reason) + "</td>";
      h += NumCell(s.wall_s);
      for (const auto& [c, label] : cols) {
        const double v = value(s, c);
        if (c == "approach_success" && (v == 0.0 || v == 1.0)) h += YesNoCell(v == 1.0);
        else h += NumCell(v);
      }
      h += "</tr>\n";
    }
    return h + "</table></div>\n</section>\n";
  }

  ReportData r_;
  int next_id_ = 0;
};

}  // namespace

void WriteWheelchairReportHtml(const std::string& path, const nlohmann::json& report) {
  WheelchairPage page(Parse(report));
  WriteFileAtomically(path, page.Render());
}

}  // namespace scenarios
