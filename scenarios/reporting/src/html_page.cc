#include "scenarios/reporting/html_page.h"

#include <algorithm>
#include <stdexcept>

#include "scenarios/core/text_format.h"  // EscapeXml

namespace scenarios::report_html {

using nlohmann::json;
using report_format::FormatFixed;
using report_format::NiceStep;
using report_format::TextWidth;
using report_format::Tick;
using report_format::TicksFor;

std::string Px(double v) { return FormatFixed(v, 1); }

// ------------------------------------------------------------------------------------------------------------
// The page.

std::string CssFrame() {
  return "body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,'DejaVu Sans','Liberation Sans',Arial,"
         "sans-serif;margin:20px 24px;color:#222;background:#f3f4f6;font-size:14px}\n"
         "header{display:flex;flex-wrap:wrap;align-items:center;gap:8px 14px;margin-bottom:6px}\n"
         "h1{font-size:22px;margin:0;word-break:break-all}\n"
         "h2{font-size:17px;margin:0 0 10px}\n";
}

std::string CssBadge() {
  return ".badge{display:inline-block;padding:3px 12px;border-radius:4px;font-weight:700;color:#fff;"
         "font-size:15px;letter-spacing:.04em}\n";
}

std::string CssTables() {
  return "section{background:#fff;border:1px solid #dcdfe4;border-radius:6px;padding:12px 16px;margin:14px 0}\n"
         ".scroll{overflow-x:auto}\n"
         "table{border-collapse:collapse;font-size:13px}\n"
         "th,td{border:1px solid #dcdfe4;padding:4px 9px;text-align:left;vertical-align:top}\n"
         "th{background:#f0f2f5;font-weight:600}\n"
         "td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}\n";
}

std::string CssPlots() {
  return "svg.plot{display:block;max-width:100%;height:auto;margin:6px 0}\n"
         "svg text{font-family:inherit}\n";
}

std::string CssResultPage() {
  return CssFrame() + "h3{font-size:15px;margin:14px 0 6px}\n" + CssBadge() +
         ".badge.small{font-size:12px;padding:2px 8px;vertical-align:2px;margin-left:8px}\n"
         ".badge.pass{background:" + std::string(kPassColour) + "}.badge.fail{background:" + kFailColour +
         "}.badge.unknown{background:#777}\n"
         ".meta{color:#444;width:100%}.meta span{margin-right:18px}\n"
         ".desc{margin:4px 0 0;color:#333;max-width:1100px}\n"
         "nav{margin:6px 0 0;font-size:13px}nav a{margin-right:14px;color:#0b57a4}\n" +
         CssTables() +
         "td.pass{color:" + std::string(kPassColour) + ";font-weight:700}td.fail{color:" + kFailColour +
         ";font-weight:700}td.na{color:#777}\n"
         "tr.failrow td{background:#fdecea}\n";
}

std::string PageStart(const std::string& title_html, const std::string& css) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<title>" + title_html + "</title>\n";
  h += "<style>\n" + css + "</style>\n</head>\n<body>\n";
  return h;
}

std::string VerdictText(const std::optional<bool>& passed) { return !passed ? "UNKNOWN" : *passed ? "PASS" : "FAIL"; }

std::string VerdictBadge(const std::optional<bool>& passed) {
  return "<span class=\"badge " + std::string(!passed ? "unknown" : *passed ? "pass" : "fail") + "\">" +
         VerdictText(passed) + "</span>";
}

std::string SmallBadge(const std::optional<bool>& passed, const char* yes, const char* no) {
  if (!passed) return "<span class=\"badge small unknown\">n/a</span>";
  return *passed ? std::string("<span class=\"badge small pass\">") + yes + "</span>"
                 : std::string("<span class=\"badge small fail\">") + no + "</span>";
}

std::string YesNoCell(const std::optional<bool>& b, const char* yes, const char* no) {
  if (!b) return "<td class=\"na\">n/a</td>";
  return *b ? std::string("<td class=\"pass\">") + yes + "</td>" : std::string("<td class=\"fail\">") + no + "</td>";
}

std::string Plural(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string HaloText(double x, double y, const std::string& text, const std::string& anchor, const std::string& fill,
                     bool bold, double font, bool vertical) {
  std::string s = "<text x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" font-size=\"" + FormatFixed(font, 0) + "\" fill=\"" +
                  fill + "\" text-anchor=\"" + anchor + "\"" + (bold ? " font-weight=\"700\"" : "") +
                  " stroke=\"#fff\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
  if (vertical) s += " dy=\"0.35em\" transform=\"rotate(-90 " + Px(x) + " " + Px(y) + ")\"";
  return s + ">" + EscapeXml(text) + "</text>\n";
}

// ------------------------------------------------------------------------------------------------------------
// Reading the JSON.

double Num(const json& obj, const char* key) {
  if (!obj.is_object()) return kNaN;
  const auto it = obj.find(key);
  if (it == obj.end() || !it->is_number()) return kNaN;
  return it->get<double>();
}

std::string Str(const json& obj, const char* key) {
  if (!obj.is_object()) return "";
  const auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return "";
  if (it->is_string()) return it->get<std::string>();
  return it->dump(-1, ' ', false, json::error_handler_t::replace);
}

std::optional<bool> Bool(const json& obj, const char* key) {
  if (!obj.is_object()) return std::nullopt;
  const auto it = obj.find(key);
  if (it == obj.end() || !it->is_boolean()) return std::nullopt;
  return it->get<bool>();
}

const json& Field(const json& obj, const char* key) {
  static const json kNull;
  if (!obj.is_object()) return kNull;
  const auto it = obj.find(key);
  return it == obj.end() ? kNull : *it;
}

void Missing(const char* doc, const std::string& field, const char* what) {
  throw std::invalid_argument(std::string(doc) + ": required field '" + field + "' " + what);
}

namespace {

const json& Required(const json& obj, const char* key, const std::string& field, const char* doc) {
  const auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) Missing(doc, field, "is missing");
  return *it;
}

std::string FieldPath(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

}  // namespace

std::string RequiredString(const json& obj, const char* key, const std::string& where, const char* doc) {
  const std::string field = FieldPath(where, key);
  const json& v = Required(obj, key, field, doc);
  if (!v.is_string()) Missing(doc, field, "is not a string");
  return v.get<std::string>();
}

const json& RequiredArray(const json& obj, const char* key, const std::string& where, const char* doc) {
  const std::string field = FieldPath(where, key);
  const json& v = Required(obj, key, field, doc);
  if (!v.is_array()) Missing(doc, field, "is not an array");
  return v;
}

std::vector<CriterionRow> Criteria(const json& obj) {
  std::vector<CriterionRow> out;
  const json& criteria = Field(obj, "criteria");
  if (criteria.is_array())
    for (const json& k : criteria) {
      if (!k.is_object()) continue;
      out.push_back({Str(k, "name"), Str(k, "metric"), Str(k, "op"), Str(k, "reference"), Num(k, "threshold"),
                     Num(k, "value"), Bool(k, "passed")});
    }
  return out;
}

// ------------------------------------------------------------------------------------------------------------
// The plot frame.

void PlotFrame::LayoutYAxis(double step) {
  if (!(step > 0.0)) step = NiceStep(y_view.Span() / std::max(2.0, plot_h_ / 45.0));
  if (integer_y) step = std::max(1.0, step);
  y_ticks_.clear();
  for (const Tick& t : TicksFor(y_view, step))
    if (t.value <= y_tick_max + 1e-9) y_ticks_.push_back(t);
  double widest = 0.0;
  for (const Tick& t : y_ticks_) widest = std::max(widest, TextWidth(t.label, kTickFont));
  left_ = 12.0 + (y_label.empty() ? 0.0 : kLabelFont + 6.0) + widest + 8.0;
}

void PlotFrame::PlaceLegend(const std::vector<std::string>& labels, double symbol_w, double width) {
  symbol_w_ = symbol_w;
  double lx = 12.0;
  int row = 0;
  placed_.clear();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double w = symbol_w + TextWidth(labels[i], kLegendFont) + 14.0;
    if (lx > 12.0 && lx + w > width - 8.0) {
      lx = 12.0;
      ++row;
    }
    placed_.push_back({i, labels[i], lx, row});
    lx += w;
  }
  legend_h_ = placed_.empty() ? 0.0 : (row + 1) * kRowH + 6.0;
}

std::string PlotFrame::RenderFrame(bool any_data, double width, double height, const std::string& extra_marks,
                                   const std::string& extra_labels,
                                   const std::function<std::string(std::size_t, double, double)>& symbol) const {
  const double total_h = height + legend_h_;
  const std::string clip = id + "-clip";
  std::string s;
  s += "<svg class=\"plot " + css_class + "\" id=\"" + id + "\" width=\"" + Px(width) + "\" height=\"" + Px(total_h) +
       "\" viewBox=\"0 0 " + Px(width) + " " + Px(total_h) + "\" role=\"img\" aria-label=\"" + EscapeXml(title) +
       "\">\n";
  s += "<defs><clipPath id=\"" + clip + "\"><rect x=\"" + Px(left_) + "\" y=\"" + Px(top_) + "\" width=\"" +
       Px(plot_w_) + "\" height=\"" + Px(plot_h_) + "\"/></clipPath></defs>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  s += "<rect x=\"" + Px(left_) + "\" y=\"" + Px(top_) + "\" width=\"" + Px(plot_w_) + "\" height=\"" + Px(plot_h_) +
       "\" fill=\"#fbfbfc\"/>\n";
  std::string grid;
  for (const Tick& t : y_ticks_) grid += "M" + Px(left_) + " " + Px(Y(t.value)) + "H" + Px(left_ + plot_w_);
  for (const Tick& t : x_ticks_) grid += "M" + Px(X(t.value)) + " " + Px(top_) + "V" + Px(top_ + plot_h_);
  if (!grid.empty()) s += "<path d=\"" + grid + "\" stroke=\"#e2e4e8\" stroke-width=\"1\" fill=\"none\"/>\n";
  s += "<g clip-path=\"url(#" + clip + ")\">\n" + data + "</g>\n" + overlay;
  if (!any_data)
    s += "<text x=\"" + Px(left_ + plot_w_ / 2) + "\" y=\"" + Px(top_ + plot_h_ / 2) + "\" font-size=\"" +
         FormatFixed(kLabelFont, 0) + "\" fill=\"#888\" text-anchor=\"middle\">" + EscapeXml(empty_message) +
         "</text>\n";
  s += "<rect x=\"" + Px(left_) + "\" y=\"" + Px(top_) + "\" width=\"" + Px(plot_w_) + "\" height=\"" + Px(plot_h_) +
       "\" fill=\"none\" stroke=\"#555\" stroke-width=\"1\"/>\n";
  std::string marks;
  std::string labels = "<g font-size=\"" + FormatFixed(kTickFont, 0) + "\" fill=\"#333\">";
  const double base = top_ + plot_h_;
  for (const Tick& t : x_ticks_) {
    marks += "M" + Px(X(t.value)) + " " + Px(base) + "v4";
    labels += "<text x=\"" + Px(X(t.value)) + "\" y=\"" + Px(base + 6 + kTickFont) + "\" text-anchor=\"middle\">" +
              EscapeXml(t.label) + "</text>";
  }
  marks += extra_marks;
  labels += extra_labels;
  for (const Tick& t : y_ticks_) {
    marks += "M" + Px(left_) + " " + Px(Y(t.value)) + "h-4";
    labels += "<text x=\"" + Px(left_ - 7) + "\" y=\"" + Px(Y(t.value) + 0.35 * kTickFont) +
              "\" text-anchor=\"end\">" + EscapeXml(t.label) + "</text>";
  }
  labels += "</g>\n";
  s += "<path d=\"" + marks + "\" stroke=\"#555\" fill=\"none\"/>\n" + labels;
  if (!x_label.empty())
    s += "<text x=\"" + Px(left_ + plot_w_ / 2) + "\" y=\"" + Px(height - 10) + "\" font-size=\"" +
         FormatFixed(kLabelFont, 0) + "\" fill=\"#222\" text-anchor=\"middle\">" + EscapeXml(x_label) + "</text>\n";
  if (!y_label.empty()) {
    const double x = 12.0 + kLabelFont * 0.8, y = top_ + plot_h_ / 2;
    s += "<text transform=\"translate(" + Px(x) + " " + Px(y) + ") rotate(-90)\" font-size=\"" +
         FormatFixed(kLabelFont, 0) + "\" fill=\"#222\" text-anchor=\"middle\">" + EscapeXml(y_label) + "</text>\n";
  }
  if (!title.empty())
    s += "<text x=\"" + Px(left_) + "\" y=\"" + Px(top_ - 10) + "\" font-size=\"" + FormatFixed(kTitleFont, 0) +
         "\" font-weight=\"600\" fill=\"#111\">" + EscapeXml(title) + "</text>\n";
  if (!placed_.empty()) {
    s += "<g class=\"legend\" font-size=\"" + FormatFixed(kLegendFont, 1) + "\" fill=\"#222\">";
    for (const Placed& e : placed_) {
      const double y_mid = height + e.row * kRowH + kRowH / 2;
      s += symbol(e.entry, e.x, y_mid);
      s += "<text x=\"" + Px(e.x + symbol_w_) + "\" y=\"" + Px(y_mid + 0.35 * kLegendFont) + "\">" +
           EscapeXml(e.label) + "</text>";
    }
    s += "</g>\n";
  }
  return s + "</svg>\n";
}

}  // namespace scenarios::report_html
