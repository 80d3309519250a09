#include "scenarios/dataset_cell/label_accuracy_page.h"
#include "scenarios/reporting/format.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "scenarios/reporting/html_page.h"
#include "scenarios/reporting/plot.h"
#include "scenarios/core/text_format.h"  // EscapeXml

namespace scenarios {
namespace {

using nlohmann::json;
using namespace report_format;
using namespace report_html;

constexpr const char* kDoc = "label accuracy JSON";
// Scatter plots draw at most this many images; more only adds page weight, not information.
constexpr std::size_t kMaxScatterPoints = 2000;

// ------------------------------------------------------------------------------------------------------------
// Numbers and files: scenarios/report_format.h, plus short labels for bars.




// Short labels on bars: three significant digits, never exponents for the magnitudes labels have.
std::string FormatShort(double v) {
  if (!std::isfinite(v)) return "n/a";
  const double a = std::abs(v);
  if (a >= 100.0) return FormatFixed(v, 0);
  if (a >= 10.0) return FormatFixed(v, 1);
  if (a >= 1.0) return FormatFixed(v, 2);
  if (a == 0.0) return "0";
  return a >= 0.001 ? FormatFixed(v, 3) : FormatSignificant(v, 2);
}


// "A2" before "A10": class names are usually a letter and a number.
bool NaturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      std::size_t ia = i, jb = j;  // skip leading zeros, then longer means larger
      while (ia + 1 < ie && a[ia] == '0') ++ia;
      while (jb + 1 < je && b[jb] == '0') ++jb;
      if (ie - ia != je - jb) return ie - ia < je - jb;
      const int c = a.compare(ia, ie - ia, b, jb, je - jb);
      if (c != 0) return c < 0;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i;
    ++j;
  }
  return a.size() - i < b.size() - j;
}

// ------------------------------------------------------------------------------------------------------------
// Reading the JSON (report_html.h: Num, Str, Bool, Field, Criteria and the required fields).

struct ImageRow {
  std::string part;
  double view = kNaN, polar_deg = kNaN, azimuth_deg = kNaN;
  double mask_iou = kNaN, bbox_iou = kNaN, trans_nominal_mm = kNaN, trans_refined_mm = kNaN, rot_deg = kNaN;
};

struct Thumbnail {
  std::string part, caption, png_base64;
  double view = kNaN;
};

struct CaseData {
  std::string name, description;
  std::optional<bool> passed;
  json settings, overall;
  std::vector<std::pair<std::string, json>> per_class;  // natural order of class names
  std::vector<CriterionRow> criteria;
  std::vector<ImageRow> images;
  std::vector<Thumbnail> thumbnails;

  // A criterion of this case judges `metric` / one of them failed.
  bool Judged(const std::string& metric) const {
    return std::any_of(criteria.begin(), criteria.end(), [&](const CriterionRow& c) { return c.metric == metric; });
  }
  bool Failed(const std::string& metric) const {
    return std::any_of(criteria.begin(), criteria.end(),
                       [&](const CriterionRow& c) { return c.metric == metric && c.passed == false; });
  }
  std::vector<double> Thresholds(const std::string& metric) const {
    std::vector<double> t;
    for (const CriterionRow& c : criteria)
      if (c.metric == metric && std::isfinite(c.threshold)) t.push_back(c.threshold);
    return t;
  }
};

struct ReportData {
  std::string scenario, scenario_file, description;
  std::optional<bool> passed;
  double wall_s = kNaN;
  std::vector<CaseData> cases;
};

ReportData Parse(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("label accuracy JSON: expected an object with 'scenario' and 'cases'");
  ReportData r;
  r.scenario = RequiredString(j, "scenario", "", kDoc);
  const json& cases = RequiredArray(j, "cases", "", kDoc);
  r.scenario_file = Str(j, "scenario_file");
  r.description = Str(j, "description");
  r.passed = Bool(j, "passed");
  r.wall_s = Num(j, "wall_s");

  for (std::size_t i = 0; i < cases.size(); ++i) {
    const json& c = cases[i];
    const std::string where = "cases[" + std::to_string(i) + "]";
    if (!c.is_object()) Missing(kDoc, where, "is not an object");
    CaseData d;
    d.name = RequiredString(c, "name", where, kDoc);
    d.description = Str(c, "description");
    d.passed = Bool(c, "passed");
    d.settings = Field(c, "settings").is_object() ? Field(c, "settings") : json::object();
    d.overall = Field(c, "overall").is_object() ? Field(c, "overall") : json::object();
    const json& per_class = Field(c, "per_class");
    if (per_class.is_object())
      for (const auto& [cls, metrics] : per_class.items())
        if (metrics.is_object()) d.per_class.emplace_back(cls, metrics);
    std::stable_sort(d.per_class.begin(), d.per_class.end(),
                     [](const auto& a, const auto& b) { return NaturalLess(a.first, b.first); });
    d.criteria = Criteria(c);
    const json& images = Field(c, "images");
    if (images.is_array())
      for (const json& im : images) {
        if (!im.is_object()) continue;
        d.images.push_back({Str(im, "part"), Num(im, "view"), Num(im, "polar_deg"), Num(im, "azimuth_deg"),
                            Num(im, "mask_iou"), Num(im, "bbox_iou"), Num(im, "trans_err_nominal_mm"),
                            Num(im, "trans_err_refined_mm"), Num(im, "rot_err_deg")});
      }
    const json& thumbs = Field(c, "thumbnails");
    if (thumbs.is_array())
      for (const json& t : thumbs) {
        if (!t.is_object()) continue;
        d.thumbnails.push_back({Str(t, "part"), Str(t, "caption"), Str(t, "png_base64"), Num(t, "view")});
      }
    if (!d.passed) d.passed = VerdictOf(d.criteria);
    r.cases.push_back(std::move(d));
  }
  if (!r.passed) r.passed = VerdictOf(r.cases);
  return r;
}

// The PNG signature, base64-encoded, starts with "iVBOR"; anything else is not put into a data: URL.
std::optional<std::string> CleanPngBase64(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/' || c == '=')) return std::nullopt;
    out += c;
  }
  if (out.size() < 8 || out.size() % 4 != 0 || out.compare(0, 5, "iVBOR") != 0) return std::nullopt;
  return out;
}

// ------------------------------------------------------------------------------------------------------------
// SVG plots: report_html::Plot (scenarios/reporting/plot.h), with a categorical x axis for bar charts.


// Okabe-Ito, as in report.html (kPassColour, kFailColour: report_html.h).
constexpr const char* kMaskColour = "#0072B2";
constexpr const char* kBboxColour = "#E69F00";
constexpr const char* kNominalColour = "#D55E00";
constexpr const char* kRefinedColour = "#009E73";
constexpr const char* kBox3dColour = "#CC79A7";
constexpr const char* kCoverageColour = "#56B4E9";
constexpr const char* kCloudColour = "#999933";

struct BarSeries {
  std::string name, colour;
  std::vector<double> values;   // one per category; NaN draws "n/a"
  std::string whisker_name;     // empty: no whiskers
  std::vector<double> whiskers;
  std::vector<std::vector<double>> thresholds;  // per category: criterion thresholds on this series
  std::vector<bool> failed;                     // per category: a criterion on this series failed
};

struct BarChart {
  std::string css_class, title, x_label, y_label;
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
  bool unit_interval = false;          // y on [0, 1]; else from zero to the largest value
  std::vector<double> reference_lines;  // full-width dashed lines (a case criterion over per-class bars)
  std::string reference_name;
  double width = 460.0, height = 290.0;
};

std::string RenderBarChart(const BarChart& c, const std::string& id) {
  Plot p;
  p.id = id;
  p.css_class = c.css_class;
  p.title = c.title;
  p.x_label = c.x_label;
  p.y_label = c.y_label;
  p.width = c.width;
  p.height = c.height;
  p.categories = c.categories;
  p.empty_message = c.categories.empty() ? "no classes recorded" : "no values recorded";
  bool any = false, any_threshold = false, any_failed = false, any_whisker = false;
  Interval yr;
  yr.Add(0.0);
  for (const BarSeries& s : c.series) {
    for (double v : s.values) {
      yr.Add(v);
      any = any || std::isfinite(v);
    }
    for (double w : s.whiskers) yr.Add(w);
    for (const auto& ts : s.thresholds)
      for (double t : ts) yr.Add(t);
  }
  for (double t : c.reference_lines) yr.Add(t);
  if (c.unit_interval) {
    p.y_view = {0.0, std::max(1.08, yr.hi * 1.04)};
    p.y_tick_max = std::max(1.0, yr.hi);
  } else {
    p.y_view = {0.0, yr.hi > 0.0 ? yr.hi * 1.14 : 1.0};
  }
  for (const BarSeries& s : c.series) p.legend.push_back({s.name, s.colour, Symbol::kSwatch});
  p.Layout();

  const std::size_t n = std::max<std::size_t>(1, c.series.size());
  const double group = p.SlotWidth() * (c.series.size() > 1 ? 0.8 : 0.6);
  const double bw = std::min(group / static_cast<double>(n), 90.0);
  const double y0 = p.Y(0.0);
  std::string whisker_name;
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const BarSeries& s = c.series[k];
    for (std::size_t i = 0; i < c.categories.size(); ++i) {
      const double x0 = p.SlotCentre(i) - bw * static_cast<double>(n) / 2.0 + bw * static_cast<double>(k);
      const double cx = x0 + bw / 2.0;
      const double v = i < s.values.size() ? s.values[i] : kNaN;
      const double w = i < s.whiskers.size() ? s.whiskers[i] : kNaN;
      const bool failed = i < s.failed.size() && s.failed[i];
      if (!std::isfinite(v)) {
        const bool fits = TextWidth("n/a", kValueFont) <= bw - 1.0;
        p.overlay += fits ? HaloText(cx, y0 - 4.0, "n/a", "middle", "#777")
                          : HaloText(cx, y0 - 3.0, "n/a", "start", "#777", false, kValueFont, /*vertical=*/true);
        continue;
      }
      const double yv = p.Y(v);
      p.data += "<rect class=\"bar\" x=\"" + Px(x0 + 0.75) + "\" y=\"" + Px(std::min(yv, y0)) + "\" width=\"" +
                Px(std::max(bw - 1.5, 0.8)) + "\" height=\"" + Px(std::max(std::abs(y0 - yv), 0.8)) + "\" fill=\"" +
                s.colour + "\"" +
                (failed ? std::string(" stroke=\"") + kFailColour + "\" stroke-width=\"2.2\"" : std::string()) +
                "><title>" + EscapeXml(c.categories[i] + ", " + s.name + ": " + FormatForTable(v)) + "</title></rect>\n";
      any_failed = any_failed || failed;
      double label_top = yv;
      if (std::isfinite(w)) {
        const double yw = p.Y(w), cap = std::min(bw * 0.45, 8.0);
        p.data += "<path class=\"whisker\" d=\"M" + Px(cx) + " " + Px(yv) + "V" + Px(yw) + "M" + Px(cx - cap / 2) + " " +
                  Px(yw) + "h" + Px(cap) + "\" stroke=\"#333\" stroke-width=\"1.3\" fill=\"none\"/>\n";
        label_top = std::min(label_top, yw);
        any_whisker = true;
        whisker_name = s.whisker_name;
      }
      if (i < s.thresholds.size())
        for (double t : s.thresholds[i]) {
          p.data += "<path class=\"threshold\" d=\"M" + Px(x0 - 2) + " " + Px(p.Y(t)) + "h" + Px(bw + 4) +
                    "\" stroke=\"#111\" stroke-width=\"1.8\" stroke-dasharray=\"4 2\" fill=\"none\"/>\n";
          any_threshold = true;
        }
      // Values above the bars where they fit; crowded charts (many classes) leave them to the tooltips and
      // the per-class table rather than stacking unreadable vertical labels.
      const std::string label = FormatShort(v);
      if (TextWidth(label, kValueFont) <= bw + 2.0) {
        std::vector<double> lines;  // pixel rows of dashed lines the label must not sit on
        if (i < s.thresholds.size())
          for (double t : s.thresholds[i]) lines.push_back(p.Y(t));
        for (double t : c.reference_lines) lines.push_back(p.Y(t));
        for (bool moved = true; moved;) {
          moved = false;
          for (double ly : lines) {
            const double baseline = label_top - 4.0;
            if (ly >= baseline - kValueFont - 1.0 && ly <= baseline + 3.0) {
              label_top = ly - 1.5;
              moved = true;
            }
          }
        }
        p.overlay += HaloText(cx, label_top - 4.0, label, "middle");
      }
    }
  }
  std::string refs;
  for (double t : c.reference_lines)
    refs += "M" + Px(p.Left()) + " " + Px(p.Y(t)) + "H" + Px(p.Right());
  if (!refs.empty())
    p.data += "<path class=\"reference\" d=\"" + refs + "\" stroke=\"#111\" stroke-width=\"1.4\" "
              "stroke-dasharray=\"6 3\" fill=\"none\"/>\n";
  if (any_whisker) p.legend.push_back({whisker_name, "#333", Symbol::kWhisker});
  if (any_threshold) p.legend.push_back({"criterion threshold", "#111", Symbol::kDashedLine});
  if (!refs.empty()) p.legend.push_back({c.reference_name, "#111", Symbol::kDashedLine});
  if (any_failed) p.legend.push_back({"criterion failed", kFailColour, Symbol::kFailOutline});
  p.Layout();  // the legend may have grown a row; the bars are placed the same (width unchanged)
  return p.Render(any);
}

// Hue wheel for azimuth: neighbouring directions get neighbouring hues, 0 deg and 360 deg meet.
std::string HslHex(double h_deg, double s, double l) {
  const double c = (1.0 - std::abs(2.0 * l - 1.0)) * s;
  const double hp = std::fmod(h_deg, 360.0) / 60.0;
  const double x = c * (1.0 - std::abs(std::fmod(hp, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  if (hp < 1) r = c, g = x;
  else if (hp < 2) r = x, g = c;
  else if (hp < 3) g = c, b = x;
  else if (hp < 4) g = x, b = c;
  else if (hp < 5) r = x, b = c;
  else r = c, b = x;
  const double m = l - c / 2.0;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::lround((r + m) * 255)),
                static_cast<int>(std::lround((g + m) * 255)), static_cast<int>(std::lround((b + m) * 255)));
  return buf;
}

std::string Degrees(double v) { return FormatForTable(v) + "\u00b0"; }

// Up to 8 distinct azimuths get a colour each; more are binned into eight 45-degree sectors.
struct AzimuthColours {
  std::vector<double> values;  // distinct azimuths (when few)
  bool binned = false;

  explicit AzimuthColours(const std::vector<ImageRow>& images) {
    std::set<double> distinct;
    for (const ImageRow& im : images)
      if (std::isfinite(im.azimuth_deg)) distinct.insert(std::round(Wrap(im.azimuth_deg) * 1000.0) / 1000.0);
    binned = distinct.size() > 8;
    if (!binned) values.assign(distinct.begin(), distinct.end());
  }
  static double Wrap(double a) {
    const double w = std::fmod(a, 360.0);
    return w < 0.0 ? w + 360.0 : w;
  }
  std::size_t Count() const { return binned ? 8 : values.size(); }
  std::size_t Index(double az) const {
    const double a = Wrap(az);
    if (binned) return std::min<std::size_t>(7, static_cast<std::size_t>(a / 45.0));
    std::size_t best = 0;
    for (std::size_t i = 1; i < values.size(); ++i)
      if (std::abs(values[i] - a) < std::abs(values[best] - a)) best = i;
    return best;
  }
  std::string Colour(std::size_t i) const {
    const double hue = binned ? 45.0 * static_cast<double>(i) + 22.5
                              : (values.empty() ? 0.0 : values[i]);
    return HslHex(hue, 0.72, 0.44);
  }
  std::string Label(std::size_t i) const {
    if (binned) return "azimuth " + FormatForTable(45.0 * i) + "\u2013" + Degrees(45.0 * (i + 1));
    return "azimuth " + Degrees(values[i]);
  }
};

// ------------------------------------------------------------------------------------------------------------
// Metric names for people.

struct MetricInfo {
  const char* key;
  const char* label;
};

const MetricInfo kMainMetrics[] = {
    {"images", "images"},
    {"label_yield", "label yield (fraction of images labelled)"},
    {"mask_iou_mean", "mask IoU, mean"},
    {"mask_iou_p05", "mask IoU, 5th percentile"},
    {"bbox_iou_mean", "2D box IoU, mean"},
    {"bbox_iou_p05", "2D box IoU, 5th percentile"},
    {"trans_err_nominal_mm_mean", "translation error, nominal pose (mm), mean"},
    {"trans_err_nominal_mm_p95", "translation error, nominal pose (mm), 95th percentile"},
    {"trans_err_refined_mm_mean", "translation error, refined pose (mm), mean"},
    {"trans_err_refined_mm_p95", "translation error, refined pose (mm), 95th percentile"},
    {"rot_err_deg_mean", "rotation error (deg), mean"},
    {"rot_err_deg_max", "rotation error (deg), max"},
    {"box3d_iou_mean", "3D box IoU, mean"},
    {"box3d_iou_min", "3D box IoU, min"},
    {"cloud_to_model_mm_mean", "object cloud to model distance (mm), mean"},
    {"cloud_to_model_mm_p95", "object cloud to model distance (mm), 95th percentile"},
    {"cloud_coverage_mean", "object cloud coverage of the model (fraction), mean"},
    {"acquisition_s_per_sample", "acquisition time per sample (s)"},
    {"render_ms_per_sample", "render time per sample (ms)"},
    {"annotation_ms_per_sample", "annotation time per sample (ms)"},
    {"storage_ms_per_sample", "storage time per sample (ms)"},
};

bool IsMainMetric(const std::string& key) {
  return std::any_of(std::begin(kMainMetrics), std::end(kMainMetrics),
                     [&](const MetricInfo& m) { return key == m.key; });
}

// Settings rows in the order a reader thinks of them: viewpoints, annotation, then the injected faults.
int SettingRank(const std::string& key) {
  static const char* const kOrder[] = {"viewpoints", "radius_mm", "azimuth_step_deg", "polar_step_deg", "use_depth",
                                       "chroma_gray", "depth_threshold_mm", "faults.hand_eye_translation_mm",
                                       "faults.hand_eye_rotation_deg", "faults.joint_offset_deg",
                                       "faults.placement_translation_mm", "faults.placement_rotation_deg",
                                       "faults.light_scale"};
  for (std::size_t i = 0; i < sizeof kOrder / sizeof kOrder[0]; ++i)
    if (key == kOrder[i]) return static_cast<int>(i);
  return key.rfind("faults.", 0) == 0 ? 1000 : 500;
}

std::string SettingText(const json& v) {
  if (v.is_null()) return "n/a";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number()) return FormatForTable(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + SettingText(v[i]);
    return s + "]";
  }
  return v.dump(-1, ' ', false, json::error_handler_t::replace);
}

void FlattenSettings(const json& j, const std::string& prefix, std::map<std::string, std::string>* out) {
  for (const auto& [key, value] : j.items()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) FlattenSettings(value, path, out);
    else (*out)[path] = SettingText(value);
  }
}

// ------------------------------------------------------------------------------------------------------------
// The page.

class LabelAccuracyPage {
 public:
  explicit LabelAccuracyPage(ReportData data) : r_(std::move(data)) {
    for (const CaseData& c : r_.cases) {
      std::map<std::string, std::string> flat;
      FlattenSettings(c.settings, "", &flat);
      settings_.push_back(std::move(flat));
    }
  }

  std::string Render() {
    std::string h =
        PageStart(EscapeXml(r_.scenario) + " \u2013 label accuracy \u2013 " + VerdictText(r_.passed), Css());
    h += Header();
    h += CriteriaSection();
    h += SideBySideSection();
    h += SettingsEffectSection();
    for (std::size_t i = 0; i < r_.cases.size(); ++i) h += CaseSection(i);
    return h + kPageEnd;
  }

 private:
  static std::string Css() {
    return CssResultPage() +
           "td.failcell{background:#fdecea;color:" + std::string(kFailColour) + ";font-weight:700;"
           "box-shadow:inset 0 0 0 2px " + kFailColour + "}\n"
           "td.judged{font-weight:700}\n"
           "td.diff{background:#fff3c4}\n"
           "td .key{display:block;color:#777;font-size:11.5px;font-family:ui-monospace,'DejaVu Sans Mono',monospace}\n"
           ".note{color:#666;font-size:12.5px;margin:6px 0 0}\n"
           ".charts{display:flex;flex-wrap:wrap;gap:10px 18px;align-items:flex-start}\n"
           "ul.changes{margin:4px 0 8px;padding-left:20px}ul.changes li{margin:2px 0}\n"
           "details{margin:8px 0}summary{cursor:pointer;color:#0b57a4}\n"
           ".thumbs{display:grid;grid-template-columns:repeat(auto-fill,minmax(170px,1fr));gap:10px}\n"
           "figure{margin:0;border:1px solid #dcdfe4;border-radius:4px;padding:4px;background:#fafafa}\n"
           "figure img{display:block;width:100%;height:auto;background:#eee;image-rendering:auto}\n"
           "figure .bad{padding:30px 4px;text-align:center;color:#888;background:#eee;font-size:12px}\n"
           "figcaption{font-size:12px;color:#333;margin-top:3px;word-break:break-word}\n" +
           CssPlots();
  }

  std::string NextId(const std::string& kind) { return "lp-" + kind + "-" + std::to_string(next_id_++); }
  static std::string CaseAnchor(std::size_t i) { return "case-" + std::to_string(i); }

  std::string Header() const {
    std::size_t images = 0, criteria = 0, failed = 0;
    for (const CaseData& c : r_.cases) {
      images += c.images.size();
      criteria += c.criteria.size();
      for (const CriterionRow& k : c.criteria) failed += k.passed == false;
    }
    std::string h = "<header>\n<h1>" + EscapeXml(r_.scenario) + " \u2013 label accuracy</h1>\n";
    h += VerdictBadge(r_.passed) + "\n<div class=\"meta\">";
    if (!r_.scenario_file.empty()) h += "<span>file: <code>" + EscapeXml(r_.scenario_file) + "</code></span>";
    h += "<span>cases: " + std::to_string(r_.cases.size()) + "</span>";
    h += "<span>image records: " + std::to_string(images) + "</span>";
    h += "<span>wall time: " + FormatForTable(r_.wall_s) + " s</span>";
    h += "<span>criteria failed: " + std::to_string(failed) + " / " + std::to_string(criteria) + "</span>";
    h += "</div>\n";
    if (!r_.description.empty()) h += "<p class=\"desc\">" + EscapeXml(r_.description) + "</p>\n";
    h += "</header>\n<p class=\"note\">Automatic labels (chroma-key mask, 2D box, kinematic 6DoF pose, 3D box, "
         "object point cloud) compared with the simulator's exact ground truth.</p>\n";
    h += "<nav><a href=\"#criteria\">criteria</a><a href=\"#side-by-side\">cases side by side</a>"
         "<a href=\"#settings-effect\">how the settings move the labels</a>";
    for (std::size_t i = 0; i < r_.cases.size(); ++i)
      h += "<a href=\"#" + CaseAnchor(i) + "\">" + EscapeXml(r_.cases[i].name) + "</a>";
    return h + "</nav>\n";
  }

  std::string CriteriaSection() const {
    std::string h = "<section id=\"criteria\">\n<h2>Pass criteria</h2>\n";
    std::string rows;
    for (const CaseData& c : r_.cases)
      for (const CriterionRow& k : c.criteria) {
        const std::string result = YesNoCell(k.passed, "pass", "FAIL");
        rows += std::string("<tr") + (k.passed == false ? " class=\"failrow\"" : "") + "><td>" + EscapeXml(c.name) +
                "</td><td>" + EscapeXml(k.name) + "</td><td><code>" + EscapeXml(k.metric) + "</code></td><td>" +
                EscapeXml(k.op) + "</td><td class=\"num\">" + FormatForTable(k.threshold) +
                "</td><td class=\"num\">" + FormatForTable(k.value) + "</td>" + result + "<td>" +
                EscapeXml(k.reference) + "</td></tr>\n";
      }
    if (rows.empty()) return h + "<p class=\"note\">No case has pass criteria.</p>\n</section>\n";
    h += "<div class=\"scroll\"><table>\n<tr><th>case</th><th>criterion</th><th>metric</th><th>op</th>"
         "<th>threshold</th><th>value</th><th>result</th><th>reference</th></tr>\n";
    return h + rows + "</table></div>\n</section>\n";
  }

  std::string SideBySideSection() const {
    std::string h = "<section id=\"side-by-side\">\n<h2>Cases side by side</h2>\n";
    if (r_.cases.empty()) return h + "<p class=\"note\">No cases recorded.</p>\n</section>\n";
    std::string head = "<tr><th></th>";
    for (std::size_t i = 0; i < r_.cases.size(); ++i)
      head += "<th><a href=\"#" + CaseAnchor(i) + "\">" + EscapeXml(r_.cases[i].name) + "</a> " +
              SmallBadge(r_.cases[i].passed) + "</th>";
    head += "</tr>\n";

    // Settings: cells that differ from the first case are what that case is about.
    std::vector<std::string> keys;
    for (const auto& flat : settings_)
      for (const auto& kv : flat)
        if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
    std::stable_sort(keys.begin(), keys.end(), [](const std::string& a, const std::string& b) {
      const int ra = SettingRank(a), rb = SettingRank(b);
      return ra != rb ? ra < rb : a < b;
    });
    h += "<h3>Settings</h3>\n";
    if (keys.empty()) {
      h += "<p class=\"note\">No settings recorded.</p>\n";
    } else {
      h += "<div class=\"scroll\"><table class=\"settings\">\n" + head;
      for (const std::string& k : keys) {
        h += "<tr><td><code>" + EscapeXml(k) + "</code></td>";
        const std::string first = SettingOf(0, k);
        for (std::size_t i = 0; i < r_.cases.size(); ++i) {
          const std::string v = SettingOf(i, k);
          h += std::string("<td class=\"num") + (i > 0 && v != first ? " diff" : "") + "\">" + EscapeXml(v) + "</td>";
        }
        h += "</tr>\n";
      }
      h += "</table></div>\n";
      if (r_.cases.size() > 1)
        h += "<p class=\"note\">Yellow: differs from the first case (" + EscapeXml(r_.cases[0].name) + ").</p>\n";
    }

    // Metrics: the main ones in a fixed order, then whatever else the runner recorded.
    std::vector<std::pair<std::string, std::string>> rows;
    for (const MetricInfo& m : kMainMetrics) {
      bool present = false;
      for (const CaseData& c : r_.cases) present = present || c.overall.contains(m.key) || c.Judged(m.key);
      if (present) rows.emplace_back(m.key, m.label);
    }
    std::set<std::string> others;
    for (const CaseData& c : r_.cases)
      for (const auto& [k, v] : c.overall.items())
        if (!IsMainMetric(k) && (v.is_number() || v.is_null())) others.insert(k);
    for (const std::string& k : others) rows.emplace_back(k, "");
    h += "<h3>Label accuracy (all classes)</h3>\n";
    if (rows.empty()) return h + "<p class=\"note\">No metrics recorded.</p>\n</section>\n";
    h += "<div class=\"scroll\"><table class=\"metrics\">\n" + head;
    for (const auto& [key, label] : rows) {
      h += "<tr><td>" + (label.empty() ? "<code>" + EscapeXml(key) + "</code>"
                                      : EscapeXml(label) + "<span class=\"key\">" + EscapeXml(key) + "</span>") +
           "</td>";
      for (const CaseData& c : r_.cases) {
        std::string cls = "num";
        if (c.Failed(key)) cls += " failcell";
        else if (c.Judged(key)) cls += " judged";
        h += "<td class=\"" + cls + "\">" + FormatForTable(Num(c.overall, key.c_str())) + "</td>";
      }
      h += "</tr>\n";
    }
    h += "</table></div>\n<p class=\"note\">Bold: judged by a criterion of that case; red: that criterion failed. "
         "IoU and fractions on [0, 1]; means and percentiles over the case's labelled images.</p>\n";
    return h + "</section>\n";
  }

  std::string SettingOf(std::size_t c, const std::string& key) const {
    const auto it = settings_[c].find(key);
    return it == settings_[c].end() ? "\u2013" : it->second;
  }

  // One bar per case for the metric (and optional tail statistic as whisker), criteria of each case marked.
  BarSeries CaseSeries(const std::string& name, const std::string& colour, const std::string& metric,
                       const std::string& whisker_metric, const std::string& whisker_name) const {
    BarSeries s;
    s.name = name;
    s.colour = colour;
    s.whisker_name = whisker_name;
    for (const CaseData& c : r_.cases) {
      s.values.push_back(Num(c.overall, metric.c_str()));
      s.whiskers.push_back(whisker_metric.empty() ? kNaN : Num(c.overall, whisker_metric.c_str()));
      std::vector<double> t = c.Thresholds(metric);
      if (!whisker_metric.empty()) {
        const std::vector<double> tw = c.Thresholds(whisker_metric);
        t.insert(t.end(), tw.begin(), tw.end());
      }
      s.thresholds.push_back(t);
      s.failed.push_back(c.Failed(metric) || (!whisker_metric.empty() && c.Failed(whisker_metric)));
    }
    return s;
  }

  std::string SettingsEffectSection() {
    std::string h = "<section id=\"settings-effect\">\n<h2>How the settings move the labels</h2>\n";
    if (r_.cases.size() < 2)
      return h + "<p class=\"note\">Only " + std::to_string(r_.cases.size()) +
             " case; comparing settings needs at least two.</p>\n</section>\n";
    h += "<ul class=\"changes\">\n";
    for (std::size_t i = 0; i < r_.cases.size(); ++i) {
      h += "<li><b>" + EscapeXml(r_.cases[i].name) + "</b>: ";
      if (i == 0) {
        h += "reference for the differences below";
      } else {
        std::string diffs;
        std::set<std::string> keys;
        for (const auto& kv : settings_[0]) keys.insert(kv.first);
        for (const auto& kv : settings_[i]) keys.insert(kv.first);
        std::vector<std::string> sorted(keys.begin(), keys.end());
        std::stable_sort(sorted.begin(), sorted.end(), [](const std::string& a, const std::string& b) {
          const int ra = SettingRank(a), rb = SettingRank(b);
          return ra != rb ? ra < rb : a < b;
        });
        for (const std::string& k : sorted) {
          const std::string a = SettingOf(0, k), b = SettingOf(i, k);
          if (a == b) continue;
          diffs += (diffs.empty() ? "" : "; ") + std::string("<code>") + EscapeXml(k) + "</code> " + EscapeXml(a) +
                   " \u2192 " + EscapeXml(b);
        }
        h += diffs.empty() ? std::string("same settings as ") + EscapeXml(r_.cases[0].name) : diffs;
      }
      if (!r_.cases[i].description.empty()) h += " <span class=\"note\">(" + EscapeXml(r_.cases[i].description) + ")</span>";
      h += "</li>\n";
    }
    h += "</ul>\n<div class=\"charts\">\n";
    std::vector<std::string> names;
    for (const CaseData& c : r_.cases) names.push_back(c.name);
    const double width = std::clamp(130.0 + 150.0 * static_cast<double>(names.size()), 460.0, 1300.0);
    const auto chart = [&](const std::string& css, const std::string& title, const std::string& y_label,
                           bool unit, std::vector<BarSeries> series) {
      BarChart b;
      b.css_class = "cmp " + css;
      b.title = title;
      b.y_label = y_label;
      b.x_label = "case";
      b.categories = names;
      b.series = std::move(series);
      b.unit_interval = unit;
      b.width = std::min(1300.0, width * (b.series.size() > 1 ? 1.25 : 1.0));
      return RenderBarChart(b, NextId("cmp"));
    };
    h += chart("mask-iou", "mask IoU by case", "mask IoU", true,
               {CaseSeries("mask IoU, mean", kMaskColour, "mask_iou_mean", "mask_iou_p05", "5th percentile")});
    h += chart("bbox-iou", "2D box IoU by case", "2D box IoU", true,
               {CaseSeries("2D box IoU, mean", kBboxColour, "bbox_iou_mean", "bbox_iou_p05", "5th percentile")});
    h += chart("trans-err", "translation error by case: nominal vs refined pose", "translation error (mm)", false,
               {CaseSeries("nominal pose, mean", kNominalColour, "trans_err_nominal_mm_mean",
                           "trans_err_nominal_mm_p95", "95th percentile"),
                CaseSeries("refined pose, mean", kRefinedColour, "trans_err_refined_mm_mean",
                           "trans_err_refined_mm_p95", "95th percentile")});
    h += chart("box3d-iou", "3D box IoU by case", "3D box IoU", true,
               {CaseSeries("3D box IoU, mean", kBox3dColour, "box3d_iou_mean", "box3d_iou_min", "minimum")});
    h += chart("coverage", "object cloud coverage by case", "coverage of the model (fraction)", true,
               {CaseSeries("coverage, mean", kCoverageColour, "cloud_coverage_mean", "", "")});
    h += chart("cloud-dist", "object cloud to model distance by case", "distance (mm)", false,
               {CaseSeries("distance, mean", kCloudColour, "cloud_to_model_mm_mean", "cloud_to_model_mm_p95",
                           "95th percentile")});
    h += "</div>\n<p class=\"note\">Bars: mean over the case's images; whiskers: the tail statistic named in the "
         "legend; dashed marks: thresholds of that case's criteria on the bar's metric or its whisker.</p>\n";
    return h + "</section>\n";
  }

  BarSeries ClassSeries(const CaseData& c, const std::string& name, const std::string& colour,
                        const std::string& metric, const std::string& whisker_metric,
                        const std::string& whisker_name) const {
    BarSeries s;
    s.name = name;
    s.colour = colour;
    s.whisker_name = whisker_name;
    for (const auto& [cls, m] : c.per_class) {
      s.values.push_back(Num(m, metric.c_str()));
      s.whiskers.push_back(whisker_metric.empty() ? kNaN : Num(m, whisker_metric.c_str()));
    }
    return s;
  }

  std::string ClassChart(const CaseData& c, const std::string& css, const std::string& title,
                         const std::string& y_label, bool unit, std::vector<BarSeries> series,
                         const std::string& reference_metric, const std::string& reference_name) {
    BarChart b;
    b.css_class = "per-class " + css;
    b.title = title;
    b.y_label = y_label;
    b.x_label = "class";
    for (const auto& kv : c.per_class) b.categories.push_back(kv.first);
    b.series = std::move(series);
    b.unit_interval = unit;
    b.width = std::clamp(90.0 + static_cast<double>(b.categories.size()) * (16.0 + 15.0 * b.series.size()), 460.0,
                         1320.0);
    b.reference_lines = c.Thresholds(reference_metric);
    b.reference_name = reference_name;
    return RenderBarChart(b, NextId("class"));
  }

  std::string CaseSection(std::size_t index) {
    const CaseData& c = r_.cases[index];
    std::size_t failed = 0;
    for (const CriterionRow& k : c.criteria) failed += k.passed == false;
    std::string h = "<section class=\"case\" id=\"" + CaseAnchor(index) + "\">\n<h2>Case: " + EscapeXml(c.name) +
                    SmallBadge(c.passed) + "</h2>\n";
    if (!c.description.empty()) h += "<p class=\"desc\">" + EscapeXml(c.description) + "</p>\n";
    h += "<p class=\"note\">" + std::to_string(c.images.size()) + " image records, " +
         std::to_string(c.per_class.size()) + " classes, label yield " + FormatForTable(Num(c.overall, "label_yield")) +
         ", criteria failed " + std::to_string(failed) + " / " + std::to_string(c.criteria.size()) + ".</p>\n";

    h += "<h3>Per class</h3>\n<div class=\"charts\">\n";
    h += ClassChart(c, "iou2d", "mask and 2D box IoU per class", "IoU", true,
                    {ClassSeries(c, "mask IoU, mean", kMaskColour, "mask_iou_mean", "mask_iou_p05", "5th percentile"),
                     ClassSeries(c, "2D box IoU, mean", kBboxColour, "bbox_iou_mean", "bbox_iou_p05",
                                 "5th percentile")},
                    "mask_iou_mean", "case criterion on mask IoU, mean");
    h += ClassChart(c, "trans", "translation error per class: nominal vs refined pose", "translation error (mm)",
                    false,
                    {ClassSeries(c, "nominal pose, mean", kNominalColour, "trans_err_nominal_mm_mean",
                                 "trans_err_nominal_mm_p95", "95th percentile"),
                     ClassSeries(c, "refined pose, mean", kRefinedColour, "trans_err_refined_mm_mean",
                                 "trans_err_refined_mm_p95", "95th percentile")},
                    "trans_err_refined_mm_mean", "case criterion on refined error, mean");
    h += ClassChart(c, "iou3d", "3D box IoU and object cloud coverage per class", "IoU / fraction", true,
                    {ClassSeries(c, "3D box IoU, mean", kBox3dColour, "box3d_iou_mean", "box3d_iou_min", "minimum"),
                     ClassSeries(c, "cloud coverage, mean", kCoverageColour, "cloud_coverage_mean", "", "")},
                    "box3d_iou_mean", "case criterion on 3D box IoU, mean");
    h += "</div>\n<p class=\"note\">Bars: class means; whiskers: the tail statistic named in the legend; "
         "dashed line: the case's criterion threshold, which applies to all classes together. Exact values: the "
         "per-class table below, or hover a bar.</p>\n";
    h += ClassTable(c);

    h += "<h3>Per image</h3>\n<div class=\"charts\">\n";
    h += ScatterVsPolar(c, true);
    h += ScatterVsPolar(c, false);
    h += RefinedHistogram(c);
    h += "</div>\n";
    h += ScatterNote(c);
    h += Thumbnails(c);
    return h + "</section>\n";
  }

  std::string ClassTable(const CaseData& c) const {
    if (c.per_class.empty()) return "";
    static const MetricInfo kCols[] = {
        {"images", "images"}, {"label_yield", "yield"}, {"mask_iou_mean", "mask IoU"},
        {"bbox_iou_mean", "2D box IoU"}, {"trans_err_nominal_mm_mean", "nominal err (mm)"},
        {"trans_err_refined_mm_mean", "refined err (mm)"}, {"rot_err_deg_mean", "rot err (deg)"},
        {"box3d_iou_mean", "3D box IoU"}, {"cloud_to_model_mm_mean", "cloud dist (mm)"},
        {"cloud_coverage_mean", "coverage"}};
    std::string h = "<details><summary>per-class numbers (" + std::to_string(c.per_class.size()) +
                    " classes, means)</summary>\n<div class=\"scroll\"><table class=\"per-class\">\n<tr><th>class</th>";
    for (const MetricInfo& m : kCols) h += "<th>" + EscapeXml(m.label) + "</th>";
    h += "</tr>\n";
    for (const auto& [cls, m] : c.per_class) {
      h += "<tr><td>" + EscapeXml(cls) + "</td>";
      for (const MetricInfo& k : kCols) h += "<td class=\"num\">" + FormatForTable(Num(m, k.key)) + "</td>";
      h += "</tr>\n";
    }
    return h + "</table></div>\n</details>\n";
  }

  // Every k-th of the images with finite values, at most kMaxScatterPoints of them, in record order.
  static std::vector<std::size_t> Subsample(const std::vector<std::size_t>& valid) {
    if (valid.size() <= kMaxScatterPoints) return valid;
    std::vector<std::size_t> out;
    out.reserve(kMaxScatterPoints);
    for (std::size_t i = 0; i < kMaxScatterPoints; ++i) out.push_back(valid[i * valid.size() / kMaxScatterPoints]);
    return out;
  }

  std::string ScatterVsPolar(const CaseData& c, bool mask) {
    const auto value = [mask](const ImageRow& im) { return mask ? im.mask_iou : im.trans_refined_mm; };
    std::vector<std::size_t> valid;
    std::set<double> polars;
    Interval yr;
    for (std::size_t i = 0; i < c.images.size(); ++i) {
      const ImageRow& im = c.images[i];
      if (!std::isfinite(im.polar_deg) || !std::isfinite(value(im))) continue;
      valid.push_back(i);
      polars.insert(im.polar_deg);
      yr.Add(value(im));
    }
    Plot p;
    p.id = NextId(mask ? "mask-polar" : "trans-polar");
    p.css_class = std::string("scatter ") + (mask ? "mask-polar" : "trans-polar");
    p.title = mask ? "mask IoU per image vs polar angle" : "refined translation error per image vs polar angle";
    p.x_label = "polar angle of the viewpoint (deg, 0 = top view)";
    p.y_label = mask ? "mask IoU" : "translation error, refined (mm)";
    p.width = 560.0;
    p.height = 330.0;
    p.empty_message = "no per-image records";

    double gap = 10.0;
    if (polars.size() >= 2) {
      gap = std::numeric_limits<double>::infinity();
      for (auto it = std::next(polars.begin()); it != polars.end(); ++it) gap = std::min(gap, *it - *std::prev(it));
      p.x_view = {*polars.begin() - gap * 0.6, *polars.rbegin() + gap * 0.6};
    } else if (polars.size() == 1) {
      p.x_view = {*polars.begin() - 10.0, *polars.begin() + 10.0};
    } else {
      p.x_view = {0.0, 90.0};
    }
    if (polars.size() <= 12)
      for (double v : polars) p.x_ticks.push_back({v, FormatForTable(v)});
    if (mask) {
      const double lo = yr.Empty() ? 0.0 : yr.lo;
      const double span = std::max(1.0 - lo, 0.05);
      p.y_view = {std::max(0.0, lo - 0.06 * span), 1.0 + 0.04 * span};
      p.y_tick_max = 1.0;
    } else {
      p.y_view = {0.0, yr.Empty() || !(yr.hi > 0.0) ? 1.0 : yr.hi * 1.06};
    }
    const AzimuthColours az(c.images);
    for (std::size_t i = 0; i < az.Count(); ++i) p.legend.push_back({az.Label(i), az.Colour(i), Symbol::kCircle});
    bool any_unknown_az = false;
    if (!valid.empty()) p.legend.push_back({"mean per polar angle", "#111", Symbol::kLine});
    p.Layout();

    // Horizontal jitter (deterministic) separates the images that share a polar angle.
    const double jitter = 0.3 * gap;
    std::string dots;
    for (std::size_t i : Subsample(valid)) {
      const ImageRow& im = c.images[i];
      const double u = static_cast<double>((i * 2654435761u) % 1000u) / 500.0 - 1.0;
      const std::string colour = std::isfinite(im.azimuth_deg) ? az.Colour(az.Index(im.azimuth_deg)) : "#888888";
      any_unknown_az = any_unknown_az || !std::isfinite(im.azimuth_deg);
      dots += "<circle cx=\"" + Px(p.X(im.polar_deg + u * jitter)) + "\" cy=\"" + Px(p.Y(value(im))) +
              "\" r=\"2.2\" fill=\"" + colour + "\"/>";
    }
    if (!dots.empty()) p.data += "<g class=\"points\" fill-opacity=\"0.6\">" + dots + "</g>\n";
    // Means over all valid images, not only the drawn ones.
    std::map<double, std::pair<double, std::size_t>> by_polar;
    for (std::size_t i : valid) {
      auto& acc = by_polar[c.images[i].polar_deg];
      acc.first += value(c.images[i]);
      ++acc.second;
    }
    std::string line;
    for (const auto& [polar, acc] : by_polar) {
      const double m = acc.first / static_cast<double>(acc.second);
      line += (line.empty() ? "M" : "L") + Px(p.X(polar)) + " " + Px(p.Y(m));
      p.data += "<circle class=\"mean\" cx=\"" + Px(p.X(polar)) + "\" cy=\"" + Px(p.Y(m)) +
                "\" r=\"3.5\" fill=\"#111\" stroke=\"#fff\" stroke-width=\"1.2\"/>\n";
    }
    if (!line.empty())
      p.data += "<path class=\"mean-line\" d=\"" + line + "\" stroke=\"#111\" stroke-width=\"1.8\" fill=\"none\"/>\n";
    if (any_unknown_az) {
      p.legend.push_back({"azimuth n/a", "#888888", Symbol::kCircle});
      p.Layout();
    }
    return p.Render(!valid.empty());
  }

  std::string ScatterNote(const CaseData& c) const {
    std::size_t mask_valid = 0, trans_valid = 0;
    for (const ImageRow& im : c.images) {
      mask_valid += std::isfinite(im.polar_deg) && std::isfinite(im.mask_iou);
      trans_valid += std::isfinite(im.polar_deg) && std::isfinite(im.trans_refined_mm);
    }
    std::string s = "<p class=\"note\">Scatter: one dot per image, spread sideways (deterministically) around its "
                    "polar angle so that images of the same ring do not hide each other; colour is the azimuth.";
    const auto part = [&](const char* what, std::size_t n) {
      std::string t;
      if (n > kMaxScatterPoints)
        t += " " + std::string(what) + ": " + std::to_string(kMaxScatterPoints) + " of " + std::to_string(n) +
             " images drawn (evenly spaced in record order), the mean uses all.";
      if (n < c.images.size())
        t += " " + std::string(what) + ": " + Plural(c.images.size() - n, "image") + " without a value (n/a).";
      return t;
    };
    s += part("mask IoU", mask_valid) + part("refined error", trans_valid);
    return s + "</p>\n";
  }

  std::string RefinedHistogram(const CaseData& c) {
    std::vector<double> v;
    for (const ImageRow& im : c.images)
      if (std::isfinite(im.trans_refined_mm)) v.push_back(im.trans_refined_mm);
    std::sort(v.begin(), v.end());
    Plot p;
    p.id = NextId("hist");
    p.css_class = "hist trans-hist";
    p.title = "refined translation error per image";
    p.x_label = "translation error, refined (mm)";
    p.y_label = "images";
    p.width = 560.0;
    p.height = 330.0;
    p.integer_y = true;
    p.empty_message = "no per-image records";
    if (v.empty()) {
      p.Layout();
      return p.Render(false);
    }
    const auto quantile = [&](double q) { return v[static_cast<std::size_t>(std::floor(q * (v.size() - 1)))]; };
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    const double p95 = quantile(0.95), p99 = quantile(0.99);
    const double lo = std::min(0.0, v.front());
    double hi = v.back();
    // A few wild outliers would squash the histogram into one bin: cut the axis above the 99th percentile.
    if (p99 > lo && hi - lo > 3.0 * (p99 - lo)) hi = lo + 1.1 * (p99 - lo);
    const double bw = NiceStep(std::max(hi - lo, 1e-9) / 25.0);
    const double start = std::floor(lo / bw) * bw;
    const std::size_t nbins = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((hi - start) / bw - 1e-9)));
    const double end = start + bw * static_cast<double>(nbins);
    std::vector<std::size_t> counts(nbins, 0);
    std::size_t overflow = 0;
    for (double x : v) {
      if (x > end + 1e-12) {
        ++overflow;
        continue;
      }
      counts[std::min(nbins - 1, static_cast<std::size_t>(std::max(0.0, (x - start) / bw)))]++;
    }
    const std::size_t max_count = *std::max_element(counts.begin(), counts.end());
    p.x_view = {start, end};
    p.y_view = {0.0, std::max(1.0, max_count * 1.12)};
    p.legend = {{"images per " + FormatForTable(bw) + " mm bin", kRefinedColour, Symbol::kSwatch},
                {"mean " + FormatShort(mean) + " mm", "#111", Symbol::kLine},
                {"95th percentile " + FormatShort(p95) + " mm", "#111", Symbol::kDashedLine}};
    p.Layout();
    for (std::size_t b = 0; b < nbins; ++b) {
      if (counts[b] == 0) continue;
      const double x0 = p.X(start + bw * b), x1 = p.X(start + bw * (b + 1));
      const double y = p.Y(static_cast<double>(counts[b]));
      p.data += "<rect class=\"bin\" x=\"" + Px(x0 + 0.5) + "\" y=\"" + Px(y) + "\" width=\"" +
                Px(std::max(x1 - x0 - 1.0, 0.8)) + "\" height=\"" + Px(p.Bottom() - y) + "\" fill=\"" +
                kRefinedColour + "\" fill-opacity=\"0.8\"><title>" +
                EscapeXml(FormatForTable(start + bw * b) + "\u2013" + FormatForTable(start + bw * (b + 1)) +
                          " mm: " + std::to_string(counts[b]) + " images") +
                "</title></rect>\n";
    }
    p.data += "<path class=\"mean\" d=\"M" + Px(p.X(mean)) + " " + Px(p.Top()) + "V" + Px(p.Bottom()) +
              "\" stroke=\"#111\" stroke-width=\"1.8\" fill=\"none\"/>\n";
    p.data += "<path class=\"p95\" d=\"M" + Px(p.X(p95)) + " " + Px(p.Top()) + "V" + Px(p.Bottom()) +
              "\" stroke=\"#111\" stroke-width=\"1.8\" stroke-dasharray=\"4 2\" fill=\"none\"/>\n";
    if (overflow > 0)
      p.overlay += HaloText(p.Right() - 6.0, p.Top() + 14.0,
                            Plural(overflow, "image") + " above " +
                                FormatShort(end) + " mm not shown (max " + FormatShort(v.back()) + " mm)",
                            "end");
    return p.Render(true);
  }

  std::string Thumbnails(const CaseData& c) const {
    std::string h = "<h3>Thumbnails</h3>\n";
    if (c.thumbnails.empty()) return h + "<p class=\"note\">No thumbnails recorded.</p>\n";
    h += "<div class=\"thumbs\">\n";
    for (const Thumbnail& t : c.thumbnails) {
      std::string caption = t.caption;
      if (caption.empty()) {
        caption = t.part.empty() ? "image" : t.part;
        if (std::isfinite(t.view)) caption += ", view " + FormatForTable(t.view);
      }
      const std::string alt = EscapeXml((t.part.empty() ? std::string("thumbnail") : t.part) +
                                        (std::isfinite(t.view) ? " view " + FormatForTable(t.view) : ""));
      h += "<figure>";
      if (const auto b64 = CleanPngBase64(t.png_base64))
        h += "<img src=\"data:image/png;base64," + *b64 + "\" alt=\"" + alt + "\">";
      else
        h += "<div class=\"bad\">no valid PNG</div>";
      h += "<figcaption>" + EscapeXml(caption) + "</figcaption></figure>\n";
    }
    return h + "</div>\n";
  }

  ReportData r_;
  std::vector<std::map<std::string, std::string>> settings_;  // flattened, per case
  int next_id_ = 0;
};

}  // namespace

void WriteLabelAccuracyHtml(const std::string& path, const nlohmann::json& label_accuracy) {
  LabelAccuracyPage page(Parse(label_accuracy));
  WriteFileAtomically(path, page.Render());
}

}  // namespace scenarios
