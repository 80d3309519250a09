// A plot on report_html's plot frame (fonts, ticks, legend; html_page.h) with a numeric or a categorical x axis
// and legend symbols for swatches, markers, lines and whiskers: label_accuracy.html's bar charts and sweep.html's
// metric-against-parameter plots. The caller sets the axes, calls Layout(), draws into `data` (clipped to the plot
// area) and `overlay` (not clipped) with X() / Y() / SlotCentre(), then calls Render().
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "scenarios/core/text_format.h"  // EscapeXml
#include "scenarios/reporting/format.h"
#include "scenarios/reporting/html_page.h"

namespace scenarios::report_html {

using report_format::NiceStep;
using report_format::TextWidth;
using report_format::Tick;
using report_format::TicksFor;

enum class Symbol { kSwatch, kCircle, kLine, kDashedLine, kWhisker, kFailOutline };
struct LegendEntry {
  std::string label;
  std::string colour;
  Symbol symbol = Symbol::kSwatch;
};

inline std::string LegendSymbolSvg(const LegendEntry& e, double x, double y) {
  const std::string& c = e.colour;
  switch (e.symbol) {
    case Symbol::kSwatch:
      return "<rect x=\"" + Px(x + 4) + "\" y=\"" + Px(y - 5) + "\" width=\"15\" height=\"10\" fill=\"" + c + "\"/>";
    case Symbol::kFailOutline:
      return "<rect x=\"" + Px(x + 4) + "\" y=\"" + Px(y - 5) + "\" width=\"15\" height=\"10\" fill=\"#fff\" stroke=\"" +
             c + "\" stroke-width=\"2\"/>";
    case Symbol::kCircle:
      return "<circle cx=\"" + Px(x + 11) + "\" cy=\"" + Px(y) + "\" r=\"3.5\" fill=\"" + c + "\"/>";
    case Symbol::kLine:
    case Symbol::kDashedLine:
      return "<line x1=\"" + Px(x) + "\" y1=\"" + Px(y) + "\" x2=\"" + Px(x + 22) + "\" y2=\"" + Px(y) + "\" stroke=\"" +
             c + "\" stroke-width=\"1.8\"" + (e.symbol == Symbol::kDashedLine ? " stroke-dasharray=\"4 2\"" : "") + "/>";
    case Symbol::kWhisker:
      return "<path d=\"M" + Px(x + 11) + " " + Px(y - 6) + "v12M" + Px(x + 7) + " " + Px(y - 6) + "h8M" + Px(x + 7) +
             " " + Px(y + 6) + "h8\" stroke=\"" + c + "\" stroke-width=\"1.3\" fill=\"none\"/>";
  }
  return "";
}

// One plot: the caller sets the axes, calls Layout(), draws into `data` (clipped to the plot area) and
// `overlay` (not clipped) with X()/Y()/SlotCentre(), then calls Render().
class Plot : public PlotFrame {
 public:
  double width = 460.0, height = 300.0;  // the legend adds its rows below
  std::vector<std::string> categories;   // categorical x axis when not empty
  std::vector<Tick> x_ticks;             // numeric axis: fixed ticks instead of automatic ones
  std::vector<LegendEntry> legend;

  void Layout() {
    std::vector<std::string> labels;
    for (const LegendEntry& e : legend) labels.push_back(e.label);
    PlaceLegend(labels, 26.0, width);

    top_ = title.empty() ? 10.0 : 30.0;
    const double right = 16.0;
    double widest_cat = 0.0;
    for (const std::string& c : categories) widest_cat = std::max(widest_cat, TextWidth(AxisLabel(c), kTickFont));
    rotate_ = false;
    for (int pass = 0; pass < 3; ++pass) {
      const double band = rotate_ ? widest_cat * kSin + kTickFont * kCos + 4.0 : kTickFont;
      bottom_ = 8.0 + band + (x_label.empty() ? 0.0 : kLabelFont + 8.0) + 8.0;
      plot_h_ = std::max(40.0, height - top_ - bottom_);
      LayoutYAxis(0.0);
      plot_w_ = std::max(40.0, width - left_ - right);
      if (!categories.empty()) {
        if (rotate_) left_ = std::max(left_, widest_cat * kCos - SlotWidth() / 2.0 + 6.0);
        plot_w_ = std::max(40.0, width - left_ - right);
        if (!rotate_ && widest_cat > SlotWidth() - 6.0) {
          rotate_ = true;
          continue;
        }
      }
      if (pass > 0 || !rotate_) break;
    }
    if (categories.empty()) {
      x_ticks_.clear();
      if (!x_ticks.empty()) {
        for (const Tick& t : x_ticks)
          if (t.value >= x_view.lo - 1e-9 && t.value <= x_view.hi + 1e-9) x_ticks_.push_back(t);
      } else {
        x_ticks_ = TicksFor(x_view, NiceStep(x_view.Span() / std::max(2.0, plot_w_ / 80.0)));
      }
    }
  }

  double SlotWidth() const { return plot_w_ / static_cast<double>(std::max<std::size_t>(1, categories.size())); }
  double SlotCentre(std::size_t i) const { return left_ + (static_cast<double>(i) + 0.5) * SlotWidth(); }

  std::string Render(bool any_data) const {
    // The categorical axis: its labels cut to 24 glyphs (the whole name in a tooltip), turned when crowded.
    std::string marks, labels;
    const double base = Bottom();
    for (std::size_t i = 0; i < categories.size(); ++i) {
      const double x = SlotCentre(i);
      marks += "M" + Px(x) + " " + Px(base) + "v4";
      const std::string full = EscapeXml(categories[i]);
      const std::string shown = EscapeXml(AxisLabel(categories[i]));
      if (rotate_) {
        const double y = base + 8.0 + kTickFont * 0.5;
        labels += "<text x=\"" + Px(x + 3) + "\" y=\"" + Px(y) + "\" text-anchor=\"end\" transform=\"rotate(-35 " +
                  Px(x + 3) + " " + Px(y) + ")\"><title>" + full + "</title>" + shown + "</text>";
      } else {
        labels += "<text x=\"" + Px(x) + "\" y=\"" + Px(base + 6 + kTickFont) + "\" text-anchor=\"middle\"><title>" +
                  full + "</title>" + shown + "</text>";
      }
    }
    return RenderFrame(any_data, width, height, marks, labels,
                       [this](std::size_t i, double x, double y) { return LegendSymbolSvg(legend[i], x, y); });
  }

 private:
  static constexpr double kSin = 0.573576;  // sin 35 deg
  static constexpr double kCos = 0.819152;

  static std::string AxisLabel(const std::string& s) {
    std::size_t glyphs = 0, cut = std::string::npos;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if ((static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) continue;
      if (++glyphs == 24) cut = i;
    }
    return glyphs <= 24 ? s : s.substr(0, cut) + "\u2026";
  }

  double bottom_ = 0.0;
  bool rotate_ = false;
};

}  // namespace scenarios::report_html
