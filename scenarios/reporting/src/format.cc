#include "scenarios/reporting/format.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace scenarios::report_format {



std::string FormatForTable(double v) {
  if (!std::isfinite(v)) return "n/a";
  if (v == std::round(v) && std::abs(v) < 1e12) return FormatFixed(v, 0);
  if (std::abs(v) >= 1000.0) return FormatFixed(v, 1);
  return FormatSignificant(v, 4);
}

nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json MetricsToJson(const std::map<std::string, double>& metrics) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : metrics) j[name] = NumberOrNull(value);
  return j;
}


double TextWidth(const std::string& s, double font) {
  std::size_t glyphs = 0;
  for (unsigned char c : s) glyphs += (c & 0xC0) != 0x80;  // count UTF-8 lead bytes only
  return static_cast<double>(glyphs) * kCharWidthEm * font;
}

void Interval::Add(double v) {
  if (!std::isfinite(v)) return;
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

double NiceStep(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

int DecimalsForStep(double step) { return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9))); }

std::vector<Tick> TicksFor(const Interval& r, double step) {
  std::vector<Tick> ticks;
  const int decimals = DecimalsForStep(step);
  const double eps = step * 1e-6;
  for (double k = std::ceil((r.lo - eps) / step); k * step <= r.hi + eps && ticks.size() < 200; k += 1.0) {
    double v = k * step;
    if (std::abs(v) < eps) v = 0.0;  // no "-0.0" label
    ticks.push_back({v, FormatFixed(v, decimals)});
  }
  return ticks;
}

std::string Base64(const std::vector<unsigned char>& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (in[i] << 16) | (in[i + 1] << 8) | in[i + 2];
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned v = in[i] << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned v = (in[i] << 16) | (in[i + 1] << 8);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

}  // namespace scenarios::report_format
