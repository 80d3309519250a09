#include "scenarios/furniture/report_page.h"


#include <algorithm>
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

#include "scenarios/core/text_format.h"
#include "scenarios/reporting/format.h"
#include "scenarios/reporting/html_page.h"

namespace scenarios {
namespace {

using namespace report_format;
using namespace report_html;

using nlohmann::json;

bool Finite(const common::PlanarPose& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

void CheckTrajectory(const ObjectTrajectory& o, int seed) {
  const auto n = o.t.size();
  const auto complain = [&](const char* what, std::size_t m) {
    throw std::invalid_argument("trajectory of object '" + o.object_name + "' (seed " + std::to_string(seed) +
                                "): t has " + std::to_string(n) + " samples but " + what + " has " +
                                std::to_string(m));
  };
  if (o.ground_truth.size() != n) complain("ground_truth", o.ground_truth.size());
  if (o.estimate.size() != n) complain("estimate", o.estimate.size());
  if (o.estimate_valid.size() != n) complain("estimate_valid", o.estimate_valid.size());
}

// "0–4, 7, 9–10": a hundred seeds stay one line in the header.
std::string CompactSeedList(const std::vector<int>& seeds, const std::string& dash) {
  std::string out;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(seeds[i]);
    if (j > i) out += (j == i + 1 ? ", " : dash) + std::to_string(seeds[j]);
    i = j + 1;
  }
  return out;
}

}  // namespace

// ------------------------------------------------------------------------------------------------------------
// A small SVG plotter: line series with gaps, pose markers, shaded rectangles, axes with 1-2-5 ticks, legend.

namespace {

// Fonts and Px: report_html.h.

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};
using Polyline = std::vector<Vec2>;

enum class LegendSymbol { kLine, kWideFadedLine, kDashedLine, kSwatch, kCircle, kCross };
struct LegendEntry {
  std::string label;
  std::string colour;
  LegendSymbol symbol = LegendSymbol::kLine;
};

struct LineSeries {
  std::string colour;
  bool dashed = false;
  double width_px = 1.6;
  double opacity = 1.0;
  double min_step_px = 1.2;      // samples closer than this to the last drawn one are skipped
  std::string css_class;         // names the role (gt, est, err) for readers and tests
  std::vector<Polyline> pieces;  // separate paths, so that gaps in the data stay gaps in the plot
};

enum class MarkerShape { kCircle, kCross };
struct PoseMarker {
  Vec2 at;
  std::optional<double> heading_rad;
  MarkerShape shape = MarkerShape::kCircle;
  std::string colour;
  std::string css_class;
};

struct DataRect {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  bool full_height = false;  // spans the plot vertically whatever the y range (time intervals)
  std::string fill;
  double opacity = 1.0;
  std::string css_class;
};

struct DataText {
  Vec2 at;
  double dx_px = 0.0;
  std::string text;
};


struct PlotSpec {
  std::string id;  // unique in the page: clip-path ids are global to the HTML document
  std::string css_class;
  double width_px = 440.0;
  double height_px = 300.0;  // the legend adds its rows below
  std::string title, x_label, y_label;
  bool equal_aspect = false;
  bool x_from_zero = false, y_from_zero = false;
  double x_pad = 0.05, y_pad = 0.05;  // fraction of the data span added on both sides
  std::optional<std::pair<double, double>> x_limits, y_limits;
  std::vector<Tick> y_ticks;  // categorical axis when given; no horizontal grid then
  std::string background_fragment;
  std::vector<DataRect> rects;
  std::vector<LineSeries> lines;
  std::vector<PoseMarker> markers;
  std::vector<DataText> texts;
  std::vector<LegendEntry> legend;
  std::string empty_message = "no samples";
};





Interval PaddedRange(Interval r, double pad, bool from_zero) {
  if (r.Empty()) r = {0.0, 1.0};
  if (from_zero) r.lo = std::min(r.lo, 0.0);
  if (r.Span() < 1e-12) {
    const double d = std::abs(r.hi) > 1e-12 ? 0.1 * std::abs(r.hi) : 0.5;
    if (!(from_zero && r.lo == 0.0)) r.lo -= d;
    r.hi += d;
  }
  const double span = r.Span();
  if (!(from_zero && r.lo >= 0.0)) r.lo -= pad * span;
  r.hi += pad * span;
  return r;
}

std::string LegendSymbolSvg(const LegendEntry& e, double x, double y_mid) {
  const std::string c = e.colour;
  switch (e.symbol) {
    case LegendSymbol::kLine:
    case LegendSymbol::kWideFadedLine:
    case LegendSymbol::kDashedLine:
      return "<line x1=\"" + Px(x) + "\" y1=\"" + Px(y_mid) + "\" x2=\"" + Px(x + 22) + "\" y2=\"" + Px(y_mid) +
             "\" stroke=\"" + c + "\"" +
             (e.symbol == LegendSymbol::kWideFadedLine ? " stroke-width=\"3.5\" stroke-opacity=\"0.4\""
                                                       : " stroke-width=\"2\"") +
             (e.symbol == LegendSymbol::kDashedLine ? " stroke-dasharray=\"5 3\"" : "") + "/>";
    case LegendSymbol::kSwatch:
      return "<rect x=\"" + Px(x + 3) + "\" y=\"" + Px(y_mid - 5) + "\" width=\"16\" height=\"10\" fill=\"" + c +
             "\" fill-opacity=\"0.3\" stroke=\"" + c + "\" stroke-opacity=\"0.6\"/>";
    case LegendSymbol::kCircle:
      return "<circle cx=\"" + Px(x + 11) + "\" cy=\"" + Px(y_mid) + "\" r=\"4\" fill=\"#fff\" stroke=\"" + c +
             "\" stroke-width=\"1.8\"/>";
    case LegendSymbol::kCross:
      return "<path d=\"M" + Px(x + 7) + " " + Px(y_mid - 4) + "l8 8M" + Px(x + 15) + " " + Px(y_mid - 4) +
             "l-8 8\" stroke=\"" + c + "\" stroke-width=\"2\" fill=\"none\"/>";
  }
  return "";
}

std::string RenderPlot(const PlotSpec& p) {
  // Data extents.
  Interval xr, yr;
  bool any_data = false;
  for (const LineSeries& l : p.lines)
    for (const Polyline& piece : l.pieces)
      for (const Vec2& v : piece) {
        xr.Add(v.x);
        yr.Add(v.y);
        any_data = true;
      }
  for (const PoseMarker& m : p.markers) {
    xr.Add(m.at.x);
    yr.Add(m.at.y);
    any_data = true;
  }
  for (const DataRect& r : p.rects) {
    xr.Add(r.x0);
    xr.Add(r.x1);
    if (!r.full_height) {
      yr.Add(r.y0);
      yr.Add(r.y1);
    }
    any_data = true;
  }
  for (const DataText& t : p.texts) {
    xr.Add(t.at.x);
    yr.Add(t.at.y);
    any_data = true;
  }
  for (const Tick& t : p.y_ticks) yr.Add(t.value);

  // Legend rows, flowed left to right across the whole width.
  const double row_h = 17.0;
  struct PlacedEntry {
    const LegendEntry* entry;
    double x;
    int row;
  };
  std::vector<PlacedEntry> placed;
  {
    double x = 12.0;
    int row = 0;
    for (const LegendEntry& e : p.legend) {
      const double w = 26.0 + TextWidth(e.label, kLegendFont) + 14.0;
      if (x > 12.0 && x + w > p.width_px - 8.0) {
        x = 12.0;
        ++row;
      }
      placed.push_back({&e, x, row});
      x += w;
    }
  }
  const double legend_h = placed.empty() ? 0.0 : (placed.back().row + 1) * row_h + 4.0;

  const double top = p.title.empty() ? 10.0 : 28.0;
  const double right = 16.0;
  const double bottom = 10.0 + kTickFont + (p.x_label.empty() ? 0.0 : kLabelFont + 8.0) + 6.0;
  const double plot_h = p.height_px - top - bottom;
  const double total_h = p.height_px + legend_h;

  // The left margin depends on the y tick labels, which (with equal aspect) depend on the plot width:
  // a refinement or two settles it.
  double left = 12.0 + (p.y_label.empty() ? 0.0 : kLabelFont + 6.0) + 4.0 * kCharWidthEm * kTickFont + 6.0;
  Interval xv, yv;
  std::vector<Tick> xticks, yticks;
  double plot_w = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    plot_w = p.width_px - left - right;
    xv = p.x_limits ? Interval{p.x_limits->first, p.x_limits->second} : PaddedRange(xr, p.x_pad, p.x_from_zero);
    yv = p.y_limits ? Interval{p.y_limits->first, p.y_limits->second} : PaddedRange(yr, p.y_pad, p.y_from_zero);
    if (xv.Span() <= 0.0) xv = PaddedRange(xv, 0.0, false);
    if (yv.Span() <= 0.0) yv = PaddedRange(yv, 0.0, p.y_from_zero);
    const double x_target = std::max(2.0, plot_w / 80.0);
    const double y_target = std::max(2.0, plot_h / 45.0);
    if (p.equal_aspect) {
      // Same metres per pixel on both axes, centred on the data; same tick step, so the grid is square.
      const double s = std::max(xv.Span() / plot_w, yv.Span() / plot_h);
      const double cx = 0.5 * (xv.lo + xv.hi), cy = 0.5 * (yv.lo + yv.hi);
      xv = {cx - 0.5 * s * plot_w, cx + 0.5 * s * plot_w};
      yv = {cy - 0.5 * s * plot_h, cy + 0.5 * s * plot_h};
      const double step = NiceStep(std::max(xv.Span() / x_target, yv.Span() / y_target));
      xticks = TicksFor(xv, step);
      yticks = TicksFor(yv, step);
    } else {
      xticks = TicksFor(xv, NiceStep(xv.Span() / x_target));
      yticks = p.y_ticks.empty() ? TicksFor(yv, NiceStep(yv.Span() / y_target)) : p.y_ticks;
    }
    double widest = 0.0;
    for (const Tick& t : yticks) widest = std::max(widest, TextWidth(t.label, kTickFont));
    const double needed = 12.0 + (p.y_label.empty() ? 0.0 : kLabelFont + 6.0) + widest + 8.0;
    if (std::abs(needed - left) < 1.0 || pass == 2) break;
    left = pass == 0 ? needed : std::max(left, needed);
  }

  const double kx = plot_w / xv.Span(), ky = plot_h / yv.Span();
  const auto X = [&](double x) { return left + (x - xv.lo) * kx; };
  const auto Y = [&](double y) { return top + (yv.hi - y) * ky; };
  const std::string clip = p.id + "-clip";

  std::string s;
  s += "<svg class=\"plot " + p.css_class + "\" id=\"" + p.id + "\" width=\"" + Px(p.width_px) + "\" height=\"" +
       Px(total_h) + "\" viewBox=\"0 0 " + Px(p.width_px) + " " + Px(total_h) + "\" role=\"img\" aria-label=\"" +
       EscapeXml(p.title) + "\">\n";
  s += "<defs><clipPath id=\"" + clip + "\"><rect x=\"" + Px(left) + "\" y=\"" + Px(top) + "\" width=\"" +
       Px(plot_w) + "\" height=\"" + Px(plot_h) + "\"/></clipPath></defs>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  s += "<rect x=\"" + Px(left) + "\" y=\"" + Px(top) + "\" width=\"" + Px(plot_w) + "\" height=\"" + Px(plot_h) +
       "\" fill=\"#fbfbfc\"/>\n";

  if (!p.background_fragment.empty()) {
    // Maps world metres (y up) to pixels (y down), so the fragment is written in the poses' own frame.
    s += "<g clip-path=\"url(#" + clip + ")\"><g class=\"scene-background\" transform=\"matrix(" +
         FormatSignificant(kx, 8) + " 0 0 " + FormatSignificant(-ky, 8) + " " +
         FormatSignificant(left - xv.lo * kx, 8) + " " + FormatSignificant(top + yv.hi * ky, 8) + ")\">\n" +
         p.background_fragment + "\n</g></g>\n";
  }
  // Grid over the scene background, so coordinates can be read off the room too.
  std::string grid;
  for (const Tick& t : xticks) grid += "M" + Px(X(t.value)) + " " + Px(top) + "V" + Px(top + plot_h);
  if (p.y_ticks.empty())
    for (const Tick& t : yticks) grid += "M" + Px(left) + " " + Px(Y(t.value)) + "H" + Px(left + plot_w);
  if (!grid.empty()) s += "<path d=\"" + grid + "\" stroke=\"#e2e4e8\" stroke-width=\"1\" fill=\"none\"/>\n";

  s += "<g clip-path=\"url(#" + clip + ")\">\n";
  for (const DataRect& r : p.rects) {
    const double x0 = X(std::min(r.x0, r.x1)), x1 = X(std::max(r.x0, r.x1));
    const double y0 = r.full_height ? top : Y(std::max(r.y0, r.y1));
    const double y1 = r.full_height ? top + plot_h : Y(std::min(r.y0, r.y1));
    s += "<rect class=\"" + r.css_class + "\" x=\"" + Px(x0) + "\" y=\"" + Px(y0) + "\" width=\"" +
         Px(std::max(x1 - x0, 0.5)) + "\" height=\"" + Px(std::max(y1 - y0, 0.5)) + "\" fill=\"" + r.fill +
         "\" fill-opacity=\"" + FormatFixed(r.opacity, 2) + "\"/>\n";
  }
  for (const LineSeries& l : p.lines) {
    for (const Polyline& piece : l.pieces) {
      std::string d;
      double last_x = 0.0, last_y = 0.0;
      bool open = false;
      for (std::size_t i = 0; i < piece.size(); ++i) {
        if (!std::isfinite(piece[i].x) || !std::isfinite(piece[i].y)) {
          open = false;
          continue;
        }
        const double px = X(piece[i].x), py = Y(piece[i].y);
        if (!open) {
          d += "M" + Px(px) + " " + Px(py) + "l0 0";  // a lone sample still shows as a dot (round caps)
          open = true;
        } else if (std::hypot(px - last_x, py - last_y) >= l.min_step_px || i + 1 == piece.size()) {
          // Samples about a pixel apart are invisible; dropping them keeps many-seed pages light.
          d += "L" + Px(px) + " " + Px(py);
        } else {
          continue;
        }
        last_x = px;
        last_y = py;
      }
      if (d.empty()) continue;
      s += "<path class=\"" + l.css_class + "\" d=\"" + d + "\" fill=\"none\" stroke=\"" + l.colour +
           "\" stroke-width=\"" + FormatFixed(l.width_px, 1) + "\"" +
           (l.opacity < 1.0 ? " stroke-opacity=\"" + FormatFixed(l.opacity, 2) + "\"" : std::string()) +
           " stroke-linejoin=\"round\" stroke-linecap=\"round\"" +
           (l.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
    }
  }
  for (const PoseMarker& m : p.markers) {
    if (!std::isfinite(m.at.x) || !std::isfinite(m.at.y)) continue;
    const double cx = X(m.at.x), cy = Y(m.at.y);
    s += "<g class=\"" + m.css_class + "\">";
    if (m.heading_rad && std::isfinite(*m.heading_rad)) {
      // Direction taken in pixel space, so the tick has a fixed length whatever the axis scales.
      double hx = std::cos(*m.heading_rad) * kx, hy = -std::sin(*m.heading_rad) * ky;
      const double n = std::hypot(hx, hy);
      if (n > 0.0) {
        hx *= 14.0 / n;
        hy *= 14.0 / n;
        const std::string seg = "x1=\"" + Px(cx) + "\" y1=\"" + Px(cy) + "\" x2=\"" + Px(cx + hx) + "\" y2=\"" +
                                Px(cy + hy) + "\" stroke-linecap=\"round\"";
        s += "<line " + seg + " stroke=\"#fff\" stroke-width=\"4.5\"/><line " + seg + " stroke=\"" + m.colour +
             "\" stroke-width=\"2\"/>";
      }
    }
    if (m.shape == MarkerShape::kCircle) {
      s += "<circle cx=\"" + Px(cx) + "\" cy=\"" + Px(cy) + "\" r=\"4.5\" fill=\"#fff\" stroke=\"" + m.colour +
           "\" stroke-width=\"2\"/>";
    } else {
      const std::string d = "M" + Px(cx - 6) + " " + Px(cy - 6) + "l12 12M" + Px(cx + 6) + " " + Px(cy - 6) + "l-12 12";
      s += "<path d=\"" + d + "\" stroke=\"#fff\" stroke-width=\"5\" fill=\"none\"/><path d=\"" + d +
           "\" stroke=\"" + m.colour + "\" stroke-width=\"2.5\" fill=\"none\"/>";
    }
    s += "</g>\n";
  }
  s += "</g>\n";
  for (const DataText& t : p.texts) {
    s += "<text x=\"" + Px(X(t.at.x) + t.dx_px) + "\" y=\"" + Px(Y(t.at.y) + 4) + "\" font-size=\"" +
         FormatFixed(kTickFont, 0) + "\" fill=\"#333\">" + EscapeXml(t.text) + "</text>\n";
  }
  if (!any_data) {
    s += "<text x=\"" + Px(left + plot_w / 2) + "\" y=\"" + Px(top + plot_h / 2) + "\" font-size=\"" +
         FormatFixed(kLabelFont, 0) + "\" fill=\"#888\" text-anchor=\"middle\">" + EscapeXml(p.empty_message) +
         "</text>\n";
  }

  // Frame, ticks and labels.
  s += "<rect x=\"" + Px(left) + "\" y=\"" + Px(top) + "\" width=\"" + Px(plot_w) + "\" height=\"" + Px(plot_h) +
       "\" fill=\"none\" stroke=\"#555\" stroke-width=\"1\"/>\n";
  std::string tick_marks;
  std::string labels = "<g font-size=\"" + FormatFixed(kTickFont, 0) + "\" fill=\"#333\">";
  for (const Tick& t : xticks) {
    const double x = X(t.value);
    tick_marks += "M" + Px(x) + " " + Px(top + plot_h) + "v4";
    labels += "<text x=\"" + Px(x) + "\" y=\"" + Px(top + plot_h + 6 + kTickFont) + "\" text-anchor=\"middle\">" +
              EscapeXml(t.label) + "</text>";
  }
  for (const Tick& t : yticks) {
    const double y = Y(t.value);
    tick_marks += "M" + Px(left) + " " + Px(y) + "h-4";
    labels += "<text x=\"" + Px(left - 7) + "\" y=\"" + Px(y + 0.35 * kTickFont) + "\" text-anchor=\"end\">" +
              EscapeXml(t.label) + "</text>";
  }
  labels += "</g>\n";
  s += "<path d=\"" + tick_marks + "\" stroke=\"#555\" fill=\"none\"/>\n" + labels;
  if (!p.x_label.empty()) {
    s += "<text x=\"" + Px(left + plot_w / 2) + "\" y=\"" + Px(top + plot_h + 10 + kTickFont + kLabelFont + 2) +
         "\" font-size=\"" + FormatFixed(kLabelFont, 0) + "\" fill=\"#222\" text-anchor=\"middle\">" +
         EscapeXml(p.x_label) + "</text>\n";
  }
  if (!p.y_label.empty()) {
    const double x = 12.0 + kLabelFont * 0.8, y = top + plot_h / 2;
    s += "<text transform=\"translate(" + Px(x) + " " + Px(y) + ") rotate(-90)\" font-size=\"" +
         FormatFixed(kLabelFont, 0) + "\" fill=\"#222\" text-anchor=\"middle\">" + EscapeXml(p.y_label) +
         "</text>\n";
  }
  if (!p.title.empty()) {
    s += "<text x=\"" + Px(left) + "\" y=\"" + Px(top - 9) + "\" font-size=\"" + FormatFixed(kTitleFont, 0) +
         "\" font-weight=\"600\" fill=\"#111\">" + EscapeXml(p.title) + "</text>\n";
  }
  if (!placed.empty()) {
    s += "<g class=\"legend\" font-size=\"" + FormatFixed(kLegendFont, 1) + "\" fill=\"#222\">";
    for (const PlacedEntry& e : placed) {
      const double y_mid = p.height_px + e.row * row_h + row_h / 2;
      s += LegendSymbolSvg(*e.entry, e.x, y_mid);
      s += "<text x=\"" + Px(e.x + 26) + "\" y=\"" + Px(y_mid + 0.35 * kLegendFont) + "\">" +
           EscapeXml(e.entry->label) + "</text>";
    }
    s += "</g>\n";
  }
  s += "</svg>\n";
  return s;
}

// ------------------------------------------------------------------------------------------------------------
// The report page.

// Okabe-Ito, reordered so the first objects get the most distinct hues; safe for colour-blind readers.
const char* const kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#999933"};

// Lost-track intervals [t at the first invalid sample, t at the next valid one (or the last sample)].
std::vector<std::pair<double, double>> LostIntervals(const ObjectTrajectory& o) {
  std::vector<std::pair<double, double>> out;
  const std::size_t n = o.t.size();
  for (std::size_t i = 0; i < n;) {
    if (o.estimate_valid[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && !o.estimate_valid[j]) ++j;
    out.emplace_back(o.t[i], o.t[std::min(j, n - 1)]);
    i = j;
  }
  return out;
}

// Splits samples into pieces wherever keep(i) is false or the value is not finite.
template <typename KeepFn, typename PointFn>
std::vector<Polyline> Pieces(std::size_t n, KeepFn keep, PointFn point) {
  std::vector<Polyline> pieces;
  Polyline current;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 v = keep(i) ? point(i) : Vec2{std::nan(""), std::nan("")};
    if (std::isfinite(v.x) && std::isfinite(v.y)) {
      current.push_back(v);
    } else if (!current.empty()) {
      pieces.push_back(std::move(current));
      current.clear();
    }
  }
  if (!current.empty()) pieces.push_back(std::move(current));
  return pieces;
}

class ReportPage {
 public:
  ReportPage(const ScenarioSummary& summary, const std::vector<FurnitureRun>& runs, const std::string& background)
      : summary_(summary), runs_(runs), background_(background) {
    for (const FurnitureRun& r : runs_)
      for (const ObjectTrajectory& o : r.objects) {
        CheckTrajectory(o, r.seed);
        colour_index_.emplace(o.object_name, colour_index_.size());
      }
  }

  std::string Render() {
    std::string h =
        PageStart(EscapeXml(summary_.scenario_name) + " \u2013 " + (summary_.passed ? "PASSED" : "FAILED"), Css());
    h += Header();
    h += CriteriaSection();
    h += MetricsSection();
    h += RunsTableSection();
    h += TimingsSection();
    h += PerRunPlotsSection();
    return h + kPageEnd;
  }

 private:
  static std::string Css() {
    return CssFrame() + "h3{font-size:15px;margin:0;display:inline}\n" + CssBadge() +
           ".badge.pass{background:" + kPassColour + "}.badge.fail{background:" + kFailColour + "}\n"
           ".meta{color:#444;width:100%}.meta span{margin-right:18px}\n"
           "nav{margin:4px 0 0;font-size:13px}nav a{margin-right:14px;color:#0b57a4}\n" +
           CssTables() +
           "td.pass{color:" + std::string(kPassColour) + ";font-weight:700}td.fail{color:" + kFailColour +
           ";font-weight:700}\n"
           "tr.failrow td{background:#fdecea}\n"
           "td.reason{color:" + std::string(kFailColour) + "}\n"
           ".note{color:#666;font-size:12.5px;margin:6px 0 0}\n"
           ".grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(420px,1fr));gap:12px}\n"
           ".card{border:1px solid #dcdfe4;border-radius:6px;padding:8px 8px 4px;background:#fff}\n"
           ".card.aborted{border-color:" + std::string(kFailColour) + "}\n"
           ".card .status{font-size:12.5px;margin-left:8px;font-weight:600}\n"
           ".card .status.ok{color:" + std::string(kPassColour) + "}.card .status.bad{color:" + kFailColour + "}\n"
           ".card p.reason{color:" + std::string(kFailColour) + ";margin:4px 0;font-size:13px}\n" +
           CssPlots();
  }

  std::string ColourOf(const std::string& object_name) const {
    const auto it = colour_index_.find(object_name);
    const std::size_t i = it == colour_index_.end() ? 0 : it->second;
    return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
  }

  std::string NextId(const std::string& kind) { return "plot-" + kind + "-" + std::to_string(next_id_++); }

  std::string Header() const {
    std::size_t completed = 0;
    for (const FurnitureRun& r : runs_) completed += r.completed;
    std::string h = "<header>\n<h1>" + EscapeXml(summary_.scenario_name) + "</h1>\n";
    h += summary_.passed ? "<span class=\"badge pass\">PASSED</span>\n" : "<span class=\"badge fail\">FAILED</span>\n";
    h += "<div class=\"meta\">";
    if (!summary_.scenario_file.empty()) h += "<span>file: <code>" + EscapeXml(summary_.scenario_file) + "</code></span>";
    h += "<span>seeds: " +
         (summary_.seeds.empty() ? std::string("none")
                                 : CompactSeedList(summary_.seeds, "&ndash;") + " (" +
                                       std::to_string(summary_.seeds.size()) + ")") +
         "</span>";
    h += "<span>runs completed: " + std::to_string(completed) + " / " + std::to_string(runs_.size()) + "</span>";
    h += "<span>wall time: " + FormatForTable(summary_.wall_s) + " s</span>";
    const auto failed = std::count_if(summary_.criteria.begin(), summary_.criteria.end(),
                                      [](const Criterion& c) { return !c.passed; });
    h += "<span>criteria failed: " + std::to_string(failed) + " / " + std::to_string(summary_.criteria.size()) +
         "</span>";
    h += "</div>\n</header>\n";
    h += "<nav><a href=\"#criteria\">criteria</a><a href=\"#metrics\">metrics</a><a href=\"#runs\">runs</a>"
         "<a href=\"#timings\">timings</a><a href=\"#plots\">plots per seed</a></nav>\n";
    return h;
  }

  std::string CriteriaSection() const {
    std::string h = "<section id=\"criteria\">\n<h2>Pass criteria</h2>\n";
    if (summary_.criteria.empty()) return h + "<p class=\"note\">This scenario has no pass criteria.</p>\n</section>\n";
    h += "<div class=\"scroll\"><table>\n<tr><th>criterion</th><th>metric</th><th>value</th><th>op</th>"
         "<th>threshold</th><th>result</th><th>reference</th></tr>\n";
    for (const Criterion& c : summary_.criteria) {
      h += std::string("<tr") + (c.passed ? "" : " class=\"failrow\"") + "><td>" + EscapeXml(c.name) + "</td><td><code>" +
           EscapeXml(c.metric) + "</code></td><td class=\"num\">" + FormatForTable(c.value) + "</td><td>" +
           EscapeXml(c.op) + "</td><td class=\"num\">" + FormatForTable(c.threshold) + "</td>" +
           (c.passed ? "<td class=\"pass\">pass</td>" : "<td class=\"fail\">FAIL</td>") + "<td>" +
           EscapeXml(c.reference) + "</td></tr>\n";
    }
    return h + "</table></div>\n</section>\n";
  }

  std::string MetricsSection() const {
    std::string h = "<section id=\"metrics\">\n<h2>Metrics (aggregated over seeds)</h2>\n";
    if (summary_.metrics.empty()) return h + "<p class=\"note\">No metrics recorded.</p>\n</section>\n";
    std::set<std::string> judged;
    for (const Criterion& c : summary_.criteria) judged.insert(c.metric);
    h += "<table>\n<tr><th>metric</th><th>value</th></tr>\n";
    for (const auto& [name, value] : summary_.metrics) {
      const bool j = judged.count(name) > 0;
      h += "<tr><td>" + std::string(j ? "<b>" : "") + EscapeXml(name) + (j ? "</b>" : "") + "</td><td class=\"num\">" +
           FormatForTable(value) + "</td></tr>\n";
    }
    h += "</table>\n<p class=\"note\">Bold: metrics judged by a pass criterion. Units are in the names.</p>\n";
    return h + "</section>\n";
  }

  std::string RunsTableSection() const {
    std::string h = "<section id=\"runs\">\n<h2>Runs</h2>\n";
    if (runs_.empty()) return h + "<p class=\"note\">No runs recorded.</p>\n</section>\n";
    std::set<std::string> names;
    for (const FurnitureRun& r : runs_)
      for (const auto& m : r.metrics) names.insert(m.first);
    h += "<div class=\"scroll\"><table>\n<tr><th>seed</th><th>status</th><th>sim time (s)</th><th>wall time (s)</th>";
    for (const std::string& n : names) h += "<th>" + EscapeXml(n) + "</th>";
    h += "<th>failure reason</th></tr>\n";
    for (const FurnitureRun& r : runs_) {
      h += std::string("<tr") + (r.completed ? "" : " class=\"failrow\"") + "><td class=\"num\">" +
           std::to_string(r.seed) + "</td>" +
           (r.completed ? "<td class=\"pass\">completed</td>" : "<td class=\"fail\">aborted</td>") +
           "<td class=\"num\">" + FormatForTable(r.sim_duration_s) + "</td><td class=\"num\">" +
           FormatForTable(r.wall_s) + "</td>";
      for (const std::string& n : names) {
        const auto it = r.metrics.find(n);
        h += "<td class=\"num\">" + (it == r.metrics.end() ? std::string("&ndash;") : FormatForTable(it->second)) +
             "</td>";
      }
      h += "<td class=\"reason\">" + EscapeXml(r.failure_reason) + "</td></tr>\n";
    }
    return h + "</table></div>\n</section>\n";
  }

  std::string TimingsSection() {
    struct StageAggregate {
      std::string stage;
      long long count = 0;
      double weighted_sum_ms = 0.0;  // sum of count * mean
      double mean_of_means_ms = 0.0;
      int runs = 0;
      double p95_ms = -std::numeric_limits<double>::infinity();
      double max_ms = -std::numeric_limits<double>::infinity();
    };
    std::vector<StageAggregate> stages;
    for (const FurnitureRun& r : runs_) {
      for (const StageTiming& t : r.timings) {
        auto it = std::find_if(stages.begin(), stages.end(), [&](const StageAggregate& a) { return a.stage == t.stage; });
        if (it == stages.end()) {
          stages.push_back({t.stage});
          it = stages.end() - 1;
        }
        if (std::isfinite(t.mean_ms)) {
          it->count += t.count;
          it->weighted_sum_ms += t.count * t.mean_ms;
          it->mean_of_means_ms += t.mean_ms;
          ++it->runs;
        }
        if (std::isfinite(t.p95_ms)) it->p95_ms = std::max(it->p95_ms, t.p95_ms);
        if (std::isfinite(t.max_ms)) it->max_ms = std::max(it->max_ms, t.max_ms);
      }
    }
    std::string h = "<section id=\"timings\">\n<h2>Stage timings (all runs)</h2>\n";
    if (stages.empty()) return h + "<p class=\"note\">No stage timings recorded.</p>\n</section>\n";
    const auto mean_of = [](const StageAggregate& a) {
      if (a.count > 0) return a.weighted_sum_ms / static_cast<double>(a.count);
      return a.runs > 0 ? a.mean_of_means_ms / a.runs : std::nan("");
    };

    PlotSpec p;
    p.id = NextId("timings");
    p.css_class = "timings";
    const double n = static_cast<double>(stages.size());
    p.width_px = 760.0;
    p.height_px = 28.0 + 26.0 * n + 48.0;
    p.title = "mean per call (bar) and p95 (whisker)";
    p.x_label = "time per call (ms)";
    p.x_from_zero = true;
    p.x_pad = 0.22;  // room for the value labels right of the whiskers
    p.y_limits = std::make_pair(-0.6, n - 0.4);
    LineSeries whiskers;
    whiskers.colour = "#333";
    whiskers.width_px = 1.6;
    whiskers.css_class = "whisker";
    for (std::size_t i = 0; i < stages.size(); ++i) {
      const StageAggregate& a = stages[i];
      const double y = n - 1.0 - static_cast<double>(i);  // first stage on top, as in the table
      const double mean = mean_of(a);
      p.y_ticks.push_back({y, a.stage});
      if (std::isfinite(mean)) p.rects.push_back({0.0, mean, y - 0.32, y + 0.32, false, "#5b8fc9", 1.0, "bar"});
      double label_x = std::isfinite(mean) ? mean : 0.0;
      if (std::isfinite(a.p95_ms)) {
        whiskers.pieces.push_back({{std::isfinite(mean) ? mean : 0.0, y}, {a.p95_ms, y}});
        whiskers.pieces.push_back({{a.p95_ms, y - 0.2}, {a.p95_ms, y + 0.2}});
        label_x = std::max(label_x, a.p95_ms);
      }
      const auto ms = [](double v) { return std::isfinite(v) ? FormatSignificant(v, 3) : std::string("n/a"); };
      p.texts.push_back({{label_x, y}, 6.0, ms(mean) + " / " + ms(a.p95_ms) + " ms"});
    }
    p.lines.push_back(std::move(whiskers));
    p.legend = {{"mean", "#5b8fc9", LegendSymbol::kSwatch}, {"p95 (worst run)", "#333", LegendSymbol::kLine}};
    h += RenderPlot(p);

    h += "<table>\n<tr><th>stage</th><th>calls</th><th>mean ms</th><th>p95 ms (worst run)</th><th>max ms</th></tr>\n";
    for (const StageAggregate& a : stages) {
      h += "<tr><td>" + EscapeXml(a.stage) + "</td><td class=\"num\">" + std::to_string(a.count) +
           "</td><td class=\"num\">" + FormatForTable(mean_of(a)) + "</td><td class=\"num\">" +
           FormatForTable(a.p95_ms) + "</td><td class=\"num\">" + FormatForTable(a.max_ms) + "</td></tr>\n";
    }
    h += "</table>\n<p class=\"note\">Mean weighted by calls over all runs. Per-run p95 values cannot be pooled; "
         "their maximum is shown, which bounds the p95 of all calls from above.</p>\n";
    return h + "</section>\n";
  }

  std::string PerRunPlotsSection() {
    std::string h = "<section id=\"plots\">\n<h2>Per seed: top view and tracking error</h2>\n";
    if (runs_.empty()) return h + "<p class=\"note\">No runs recorded.</p>\n</section>\n";
    h += "<p class=\"note\">Top view: ground truth solid, estimate dashed (gaps: no track). Error plots: shaded "
         "spans are lost-track intervals.</p>\n<div class=\"grid\">\n";
    for (const FurnitureRun& r : runs_) h += RunCard(r);
    return h + "</div>\n</section>\n";
  }

  std::string RunCard(const FurnitureRun& r) {
    std::string h = std::string("<div class=\"card") + (r.completed ? "" : " aborted") + "\" id=\"seed-" +
                    std::to_string(r.seed) + "\">\n<h3>seed " + std::to_string(r.seed) + "</h3>" +
                    (r.completed ? "<span class=\"status ok\">completed</span>"
                                 : "<span class=\"status bad\">aborted</span>") +
                    "<span class=\"status\" style=\"color:#555;font-weight:400\">" + FormatForTable(r.sim_duration_s) +
                    " s simulated</span>\n";
    if (!r.completed)
      h += "<p class=\"reason\">" + EscapeXml(r.failure_reason.empty() ? "no reason recorded" : r.failure_reason) +
           "</p>\n";
    h += TopView(r);
    h += ErrorPlot(r, false);
    h += ErrorPlot(r, true);
    return h + "</div>\n";
  }

  std::vector<LegendEntry> ObjectLegend(const FurnitureRun& r) const {
    std::vector<LegendEntry> legend;
    for (const ObjectTrajectory& o : r.objects) legend.push_back({o.object_name, ColourOf(o.object_name)});
    return legend;
  }

  std::string TopView(const FurnitureRun& r) {
    PlotSpec p;
    p.id = NextId("xy");
    p.css_class = "xy";
    p.width_px = 420.0;
    p.height_px = 360.0;
    p.title = "top view";
    p.x_label = "x (m)";
    p.y_label = "y (m)";
    p.equal_aspect = true;
    p.background_fragment = r.scene_svg.empty() ? background_ : r.scene_svg;
    p.empty_message = "no trajectory recorded";
    bool any_goal = false;
    for (const ObjectTrajectory& o : r.objects) {
      const std::string c = ColourOf(o.object_name);
      const std::size_t n = o.t.size();
      LineSeries gt;
      // Wide and faded under a thin dashed estimate: both stay visible where they coincide.
      gt.colour = c;
      gt.width_px = 3.5;
      gt.opacity = 0.4;
      gt.css_class = "gt";
      gt.pieces = Pieces(n, [](std::size_t) { return true; },
                         [&](std::size_t i) { return Vec2{o.ground_truth[i].x, o.ground_truth[i].y}; });
      LineSeries est;
      est.colour = c;
      est.width_px = 1.5;
      est.dashed = true;
      // Frame-rate noise zigzags a pixel or so per sample, which fills the gaps of the dash pattern and makes
      // the estimate look solid; a few pixels between drawn samples keeps it visibly dashed.
      est.min_step_px = 3.5;
      est.css_class = "est";
      est.pieces = Pieces(n, [&](std::size_t i) { return static_cast<bool>(o.estimate_valid[i]); },
                          [&](std::size_t i) { return Vec2{o.estimate[i].x, o.estimate[i].y}; });
      p.lines.push_back(std::move(gt));
      p.lines.push_back(std::move(est));
      for (std::size_t i = 0; i < n; ++i) {
        if (Finite(o.ground_truth[i])) {
          p.markers.push_back({{o.ground_truth[i].x, o.ground_truth[i].y}, o.ground_truth[i].yaw,
                               MarkerShape::kCircle, c, "start"});
          break;
        }
      }
      if (o.goal) {
        p.markers.push_back({{o.goal->x, o.goal->y}, o.goal->yaw, MarkerShape::kCross, c, "goal"});
        any_goal = true;
      }
    }
    p.legend = ObjectLegend(r);
    if (!r.objects.empty()) {
      p.legend.push_back({"ground truth", "#444", LegendSymbol::kWideFadedLine});
      p.legend.push_back({"estimate", "#444", LegendSymbol::kDashedLine});
      p.legend.push_back({"start", "#444", LegendSymbol::kCircle});
      if (any_goal) p.legend.push_back({"goal", "#444", LegendSymbol::kCross});
    }
    return RenderPlot(p);
  }

  std::string ErrorPlot(const FurnitureRun& r, bool yaw) {
    PlotSpec p;
    p.id = NextId(yaw ? "yaw-err" : "pos-err");
    p.css_class = yaw ? "yaw-err" : "pos-err";
    p.width_px = 420.0;
    p.height_px = 170.0;
    p.title = yaw ? "yaw error |est \u2212 gt|" : "position error |est \u2212 gt|";
    p.x_label = "t (s)";
    p.y_label = yaw ? "error (deg)" : "error (m)";
    p.y_from_zero = true;
    p.x_pad = 0.0;
    p.y_pad = 0.08;
    p.empty_message = "no estimate recorded";
    Interval t_range;
    bool any_lost = false;
    for (const ObjectTrajectory& o : r.objects) {
      const std::string c = ColourOf(o.object_name);
      for (double t : o.t) t_range.Add(t);
      for (const auto& [t0, t1] : LostIntervals(o)) {
        p.rects.push_back({t0, t1, 0.0, 0.0, true, c, 0.22, "lost"});
        any_lost = true;
      }
      LineSeries err;
      err.colour = c;
      err.width_px = 1.1;
      err.css_class = "err";
      err.pieces = Pieces(
          o.t.size(), [&](std::size_t i) { return static_cast<bool>(o.estimate_valid[i]); },
          [&](std::size_t i) {
            const common::PlanarPose& e = o.estimate[i];
            const common::PlanarPose& g = o.ground_truth[i];
            const double v = yaw ? std::abs(common::RadToDeg(common::AngleDiff(e.yaw, g.yaw)))
                                 : std::hypot(e.x - g.x, e.y - g.y);
            return Vec2{o.t[i], v};
          });
      p.lines.push_back(std::move(err));
    }
    if (!t_range.Empty()) p.x_limits = std::make_pair(t_range.lo, t_range.hi);
    if (r.objects.size() > 1) p.legend = ObjectLegend(r);
    if (any_lost) p.legend.push_back({"lost track", "#777", LegendSymbol::kSwatch});
    return RenderPlot(p);
  }

  const ScenarioSummary& summary_;
  const std::vector<FurnitureRun>& runs_;
  const std::string& background_;
  std::map<std::string, std::size_t> colour_index_;  // first appearance order, same colour in every run
  int next_id_ = 0;
};

}  // namespace

void WriteFurnitureReportHtml(const std::string& path, const ScenarioSummary& summary,
                              const std::vector<FurnitureRun>& runs, const std::string& scene_svg_background) {
  ReportPage page(summary, runs, scene_svg_background);
  WriteFileAtomically(path, page.Render());
}

}  // namespace scenarios
