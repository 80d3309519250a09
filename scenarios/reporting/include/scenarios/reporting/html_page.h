// Pieces shared by the self-contained HTML report pages: furniture/src/report_page.cc (report.html),
// dataset_cell/src/label_accuracy_page.cc (label_accuracy.html) and wheelchair/src/report_page.cc. Used by
// the system packages: the style sheet they have in common, the page head, badges and cells, reading
// the JSON the two result pages are made from, and the SVG plot frame of those two pages. Numbers, files and
// axis ticks are in scenarios/reporting/format.h, escaping in scenarios/core/text_format.h (EscapeXml).
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/reporting/format.h"

namespace scenarios::report_html {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Okabe-Ito, as in report.html.
constexpr const char* kPassColour = "#1a7f37";
constexpr const char* kFailColour = "#c62828";

// Font sizes of the SVG plots, px.
constexpr double kTickFont = 11.0;
constexpr double kLabelFont = 12.0;
constexpr double kTitleFont = 13.0;
constexpr double kLegendFont = 11.5;
constexpr double kValueFont = 10.0;

// Coordinates in pixels, one decimal: finer is invisible and only makes the page heavier.
std::string Px(double v);

// ------------------------------------------------------------------------------------------------------------
// The page.

// Style sheet rules of every page: body, header, h1, h2.
std::string CssFrame();
// The verdict badge (.badge; each page adds its colours).
std::string CssBadge();
// Sections and tables: section, .scroll, table, th, td, td.num.
std::string CssTables();
// Inline SVG plots.
std::string CssPlots();
// label_accuracy.html and wheelchair.html: CssFrame(), h3, badges (also small and unknown), .meta, .desc, nav,
// CssTables(), pass / fail / n/a cells and failed rows. report.html differs in h3, badges and nav.
std::string CssResultPage();

// From <!DOCTYPE html> to <body>, with the title (already escaped) and the style sheet.
std::string PageStart(const std::string& title_html, const std::string& css);
constexpr const char* kPageEnd = "</body>\n</html>\n";

// "PASS", "FAIL" or "UNKNOWN", and the page header's badge with it.
std::string VerdictText(const std::optional<bool>& passed);
std::string VerdictBadge(const std::optional<bool>& passed);
// A small badge (headings of cases and seeds): `yes`, `no`, or "n/a" when not known.
std::string SmallBadge(const std::optional<bool>& passed, const char* yes = "PASS", const char* no = "FAIL");
// A table cell: `yes` in pass colour, `no` in fail colour, or "n/a".
std::string YesNoCell(const std::optional<bool>& b, const char* yes = "yes", const char* no = "no");

std::string Plural(std::size_t n, const std::string& noun);

// Text with a white halo: readable over bars, paths, markers and grid alike. `vertical`: turned to read
// upwards about (x, y).
std::string HaloText(double x, double y, const std::string& text, const std::string& anchor,
                     const std::string& fill = "#222", bool bold = false, double font = kValueFont,
                     bool vertical = false);

// ------------------------------------------------------------------------------------------------------------
// Reading the JSON. Only the fields the header names as required throw; anything else of the wrong type
// reads as missing.

double Num(const nlohmann::json& obj, const char* key);
std::string Str(const nlohmann::json& obj, const char* key);
std::optional<bool> Bool(const nlohmann::json& obj, const char* key);
const nlohmann::json& Field(const nlohmann::json& obj, const char* key);

// Throws std::invalid_argument("<doc>: required field '<field>' <what>"), e.g. doc "wheelchair JSON".
[[noreturn]] void Missing(const char* doc, const std::string& field, const char* what);
// obj[key], which must be there (not null) and a string / an array; `where` is the path of obj in the
// document ("" at the top), for the message.
std::string RequiredString(const nlohmann::json& obj, const char* key, const std::string& where, const char* doc);
const nlohmann::json& RequiredArray(const nlohmann::json& obj, const char* key, const std::string& where,
                                    const char* doc);

struct CriterionRow {
  std::string name, metric, op, reference;
  double threshold = kNaN, value = kNaN;
  std::optional<bool> passed;
};
// The objects of obj["criteria"] (when it is an array), in order.
std::vector<CriterionRow> Criteria(const nlohmann::json& obj);

// The verdict of a whole from its parts' (each with an optional<bool> `passed`), for JSON that states none:
// failed when a part failed, passed when every part passed, unknown otherwise and when there are no parts.
template <typename Parts>
std::optional<bool> VerdictOf(const Parts& parts) {
  if (parts.empty()) return std::nullopt;
  bool all = true, known = true;
  for (const auto& p : parts) {
    if (!p.passed) known = false;
    else all = all && *p.passed;
  }
  if (!all) return false;
  if (known) return true;
  return std::nullopt;
}

// ------------------------------------------------------------------------------------------------------------
// The plot frame of label_accuracy.html and wheelchair.html. A derived plot lays out its axes (the protected
// geometry, with LayoutYAxis() and PlaceLegend()), the caller draws into `data` (clipped to the plot area) and
// `overlay` (not clipped) with X() / Y(), and the derived plot's Render() calls RenderFrame().

class PlotFrame {
 public:
  std::string id, css_class, title, x_label, y_label, empty_message = "no data";
  report_format::Interval x_view{0.0, 1.0}, y_view{0.0, 1.0};
  double y_tick_max = std::numeric_limits<double>::infinity();  // no tick labels above (IoU 1.0)
  bool integer_y = false;                                       // counts: no fractional ticks
  std::string data, overlay;

  double X(double v) const { return left_ + (v - x_view.lo) * plot_w_ / x_view.Span(); }
  double Y(double v) const { return top_ + (y_view.hi - v) * plot_h_ / y_view.Span(); }
  double Left() const { return left_; }
  double Right() const { return left_ + plot_w_; }
  double Top() const { return top_; }
  double Bottom() const { return top_ + plot_h_; }

 protected:
  // The y ticks, every `step` (<= 0: about one per 45 px of plot_h_) up to y_tick_max, and left_ to fit them.
  void LayoutYAxis(double step);
  // Legend rows below the plot, flowed left to right across `width`: per entry a symbol `symbol_w` px wide,
  // then its label. Sets legend_h_.
  void PlaceLegend(const std::vector<std::string>& labels, double symbol_w, double width);
  // The SVG of a plot `width` x `height` px plus the legend rows. Tick marks and labels: x ticks, then
  // `extra_marks` / `extra_labels` (a categorical axis), then y ticks. symbol(i, x, y_mid) draws the symbol of
  // legend entry i with its box's left middle at (x, y_mid).
  std::string RenderFrame(bool any_data, double width, double height, const std::string& extra_marks,
                          const std::string& extra_labels,
                          const std::function<std::string(std::size_t, double, double)>& symbol) const;

  double left_ = 0.0, top_ = 0.0, plot_w_ = 0.0, plot_h_ = 0.0, legend_h_ = 0.0;
  std::vector<report_format::Tick> x_ticks_, y_ticks_;

 private:
  static constexpr double kRowH = 17.0;
  struct Placed {
    std::size_t entry;
    std::string label;
    double x;
    int row;
  };
  std::vector<Placed> placed_;
  double symbol_w_ = 0.0;
};

}  // namespace scenarios::report_html
