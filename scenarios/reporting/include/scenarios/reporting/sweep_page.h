// sweep.html, from sweep.json (scenarios/core/sweep.h): the best setting per metric, every point with its verdict, and
// a plot of each metric against each swept parameter with the 95 % confidence band of every point (one line per
// combination of the other parameters' values), the criterion's threshold dashed. Self-contained (inline SVG).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace scenarios::report_html {

// Throws std::invalid_argument("sweep JSON: required field ...") when `points` or `parameters` is missing.
std::string SweepPageHtml(const nlohmann::json& sweep);

}  // namespace scenarios::report_html
