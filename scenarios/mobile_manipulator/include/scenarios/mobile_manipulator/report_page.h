// report.html of a mobile-manipulator scenario, from aimm.json (what system.cc writes): verdict and criteria, the
// docking envelope as a map (attack angle x distance: docked or the failure, final error per cell) with the
// reference's failure region outlined, the docking paths in the station's frame, and a per-seed table.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace scenarios {

// The page's HTML. Throws std::invalid_argument when a required field (scenario, seeds) is missing.
std::string MobileManipulatorReportHtml(const nlohmann::json& aimm);
void WriteMobileManipulatorReportHtml(const std::string& path, const nlohmann::json& aimm);

}  // namespace scenarios
