// Number formatting, JSON helpers and SVG axis helpers shared by every report page and data file a system writes
// (report.html, wheelchair.json, label_accuracy.html, ...): locale independent (a report must not change with the
// LC_NUMERIC of whoever runs it), "n/a" for missing numbers, JSON null for non-finite ones. The formatting
// primitives and the atomic file write come from scenarios/core/text_format.h.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/text_format.h"

namespace scenarios::report_format {

using scenarios::FormatFixed;
using scenarios::FormatSignificant;
using scenarios::WriteFileAtomically;
// For tables and labels meant for people; the JSON outputs keep full precision.
std::string FormatForTable(double v);
nlohmann::json NumberOrNull(double v);
// Standard base64 (RFC 4648, with padding): images embedded in the pages as data: URIs.
std::string Base64(const std::vector<unsigned char>& bytes);
nlohmann::json MetricsToJson(const std::map<std::string, double>& metrics);

// Inline-SVG plot helpers shared by report.html and label_accuracy.html.
constexpr double kCharWidthEm = 0.6;  // average glyph width of the pages' sans-serif font, in em
// Estimated width of a text in pixels at `font` px (UTF-8 aware), for laying out labels without a renderer.
double TextWidth(const std::string& s, double font);
// The range of the finite values added.
struct Interval {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v);
  bool Empty() const { return lo > hi; }
  double Span() const { return hi - lo; }
};
// 1, 2 or 5 times a power of ten: ticks a reader can interpolate between.
double NiceStep(double raw);
int DecimalsForStep(double step);
struct Tick {
  double value = 0.0;
  std::string label;
};
// Multiples of `step` within the interval, labelled with as many decimals as the step needs.
std::vector<Tick> TicksFor(const Interval& r, double step);

}  // namespace scenarios::report_format
