#include "scenarios/mobile_manipulator/report_page.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "scenarios/core/text_format.h"
#include "scenarios/reporting/format.h"
#include "scenarios/reporting/html_page.h"

namespace scenarios {
namespace {

using report_html::Num;
using report_html::Px;

std::string Fixed(double v, int decimals) { return std::isfinite(v) ? FormatFixed(v, decimals) : "n/a"; }

// The envelope: one cell per (attack angle, distance), green docked / red failed, with the final error or the reason.
std::string EnvelopeSvg(const nlohmann::json& j) {
  std::set<double> angles, distances;
  std::map<std::pair<double, double>, std::vector<const nlohmann::json*>> runs;
  for (const auto& s : j.at("seeds")) {
    if (!s.value("completed", false)) continue;
    const double a = Num(s, "attack_angle_deg"), d = Num(s, "distance_m");
    angles.insert(a);
    distances.insert(d);
    runs[{a, d}].push_back(&s);
  }
  if (angles.empty()) return "<p>no completed runs</p>";
  const double cw = 64, ch = 40, left = 70, top = 30;
  // Wide enough for the title and axis label however few angles the grid has.
  const double w = std::max(left + cw * angles.size() + 20, 620.0), h = top + ch * distances.size() + 50;
  std::ostringstream o;
  o << "<svg width=\"" << Px(w) << "\" height=\"" << Px(h) << "\" role=\"img\" aria-label=\"docking envelope\">";
  const double fail_angle = Num(j, "reference_failure_angle_deg"), fail_dist = Num(j, "reference_failure_distance_m");
  int col = 0;
  for (double a : angles) {
    int row = 0;
    for (auto it = distances.rbegin(); it != distances.rend(); ++it, ++row) {
      const double d = *it;
      const double x = left + col * cw, y = top + row * ch;
      const auto found = runs.find({a, d});
      std::string fill = "#eee", label = "";
      if (found != runs.end()) {
        int ok = 0;
        double err = 0;
        std::string reason;
        for (const auto* s : found->second) {
          if (s->value("success", false)) {
            ++ok;
            err = std::max(err, Num(*s, "position_error_mm"));
          } else {
            reason = s->value("outcome", std::string("failed"));
          }
        }
        const bool all = ok == static_cast<int>(found->second.size());
        fill = all ? "#b7e1c1" : (ok > 0 ? "#ffe08a" : "#f4b4b4");
        label = all ? Fixed(err, 1) + " mm" : (reason == "marker_lost" ? "lost" : reason);
      }
      const bool region = std::abs(a) > fail_angle + 1e-9 && d < fail_dist - 1e-9;
      o << "<rect x=\"" << Px(x) << "\" y=\"" << Px(y) << "\" width=\"" << Px(cw - 2) << "\" height=\"" << Px(ch - 2)
        << "\" fill=\"" << fill << "\"" << (region ? " stroke=\"#333\" stroke-width=\"2\" stroke-dasharray=\"4 2\"" : "")
        << "><title>" << FormatFixed(a, 0) << " deg, " << FormatFixed(d, 2) << " m: " << EscapeXml(label)
        << "</title></rect>";
      o << "<text x=\"" << Px(x + cw / 2 - 1) << "\" y=\"" << Px(y + ch / 2 + 4) << "\" font-size=\"10\" text-anchor=\"middle\">"
        << EscapeXml(label) << "</text>";
      if (col == 0) {
        o << "<text x=\"" << Px(left - 6) << "\" y=\"" << Px(y + ch / 2 + 4) << "\" font-size=\"11\" text-anchor=\"end\">"
          << FormatFixed(d, 2) << " m</text>";
      }
    }
    o << "<text x=\"" << Px(left + col * cw + cw / 2 - 1) << "\" y=\"" << Px(top + ch * distances.size() + 14)
      << "\" font-size=\"11\" text-anchor=\"middle\">" << FormatFixed(a, 0) << "&#176;</text>";
    ++col;
  }
  o << "<text x=\"" << Px(left) << "\" y=\"" << Px(top + ch * distances.size() + 34)
    << "\" font-size=\"12\">attack angle from the station's normal</text>";
  o << "<text x=\"" << Px(left) << "\" y=\"16\" font-size=\"12\">distance of the docking camera from the marker "
       "(dashed: where the reference fails)</text>";
  o << "</svg>";
  return o.str();
}

// Docking paths in the world, around the station: start (circle), path, end (cross); red when the run failed.
std::string PathsSvg(const nlohmann::json& j) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  };
  const auto& marker = j.at("station").at("marker");
  grow(marker[0], marker[1]);
  for (const auto& s : j.at("seeds")) {
    if (!s.contains("path")) continue;
    for (const auto& p : s["path"]) grow(p[0], p[1]);
  }
  const double pad = 0.3, size = 520;
  const double span = std::max(x1 - x0, y1 - y0) + 2 * pad;
  auto X = [&](double x) { return (x - x0 + pad) / span * size; };
  auto Y = [&](double y) { return size - (y - y0 + pad) / span * size; };
  std::ostringstream o;
  o << "<svg width=\"" << size << "\" height=\"" << size << "\" role=\"img\" aria-label=\"docking paths\">"
    << "<rect width=\"100%\" height=\"100%\" fill=\"#fafafa\" stroke=\"#ccc\"/>";
  for (const auto& s : j.at("seeds")) {
    if (!s.contains("path") || s["path"].empty()) continue;
    const std::string colour = s.value("success", false) ? "#1f77b4" : "#c62828";
    o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.2\" points=\"";
    for (const auto& p : s["path"]) o << Px(X(p[0])) << "," << Px(Y(p[1])) << " ";
    o << "\"/>";
    const auto& st = s["path"].front();
    o << "<circle cx=\"" << Px(X(st[0])) << "\" cy=\"" << Px(Y(st[1])) << "\" r=\"2.5\" fill=\"" << colour << "\"/>";
  }
  const auto& docked = j.at("station").at("docked");
  o << "<circle cx=\"" << Px(X(docked[0])) << "\" cy=\"" << Px(Y(docked[1])) << "\" r=\"5\" fill=\"none\" stroke=\"#1a7f37\" "
       "stroke-width=\"2\"><title>docked pose</title></circle>";
  o << "<rect x=\"" << Px(X(marker[0]) - 4) << "\" y=\"" << Px(Y(marker[1]) - 4)
    << "\" width=\"8\" height=\"8\" fill=\"#000\"><title>marker</title></rect>";
  o << "<text x=\"8\" y=\"16\" font-size=\"11\">1 m = " << Px(size / span) << " px; blue docked, red failed</text></svg>";
  return o.str();
}

// The recorded (planning) map with every run's planned path (dashed), driven path (blue arrived, red failed), start
// (circle) and pre-docking goal (triangle), and the station.
std::string NavigationMapSvg(const nlohmann::json& j) {
  const auto& m = j.at("map");
  const double res = Num(m, "resolution"), ox = m.at("origin")[0], oy = m.at("origin")[1];
  const double w = Num(m, "width"), h = Num(m, "height");
  const double scale = 900.0 / w;  // px per cell
  auto X = [&](double x) { return (x - ox) / res * scale; };
  auto Y = [&](double y) { return (h - (y - oy) / res) * scale; };
  std::ostringstream o;
  o << "<svg width=\"" << Px(w * scale) << "\" height=\"" << Px(h * scale) << "\" role=\"img\" aria-label=\"map\">"
    << "<image width=\"" << Px(w * scale) << "\" height=\"" << Px(h * scale)
    << "\" style=\"image-rendering:pixelated\" href=\"data:image/png;base64," << report_html::Str(m, "png_base64") << "\"/>";
  for (const auto& s : j.at("seeds")) {
    if (!s.contains("planned_path")) continue;
    const bool ok = s.value("nav_success", false) && s.value("success", false);
    const std::string colour = ok ? "#1f77b4" : "#c62828";
    o << "<polyline fill=\"none\" stroke=\"#888\" stroke-dasharray=\"4 3\" stroke-width=\"1\" points=\"";
    for (const auto& p : s["planned_path"]) o << Px(X(p[0])) << "," << Px(Y(p[1])) << " ";
    o << "\"/><polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
    for (const auto& p : s["nav_path"]) o << Px(X(p[0])) << "," << Px(Y(p[1])) << " ";
    o << "\"><title>seed " << s.value("seed", 0) << "</title></polyline>";
    // Unmapped obstacles (brown), the routes replanned around them (dotted purple), what the robot marked (purple).
    for (const auto& ob : s.value("obstacles", nlohmann::json::array())) {
      o << "<polygon fill=\"#8d6e63\" fill-opacity=\"0.8\" stroke=\"#4e342e\" stroke-width=\"0.8\" points=\"";
      for (const auto& p : ob["corners"]) o << Px(X(p[0])) << "," << Px(Y(p[1])) << " ";
      o << "\"><title>seed " << s.value("seed", 0) << ": " << EscapeXml(ob.value("model", std::string()))
        << " (unmapped)</title></polygon>";
    }
    for (const auto& path : s.value("replanned_paths", nlohmann::json::array())) {
      o << "<polyline fill=\"none\" stroke=\"#7b1fa2\" stroke-dasharray=\"1 2\" stroke-width=\"1\" points=\"";
      for (const auto& p : path) o << Px(X(p[0])) << "," << Px(Y(p[1])) << " ";
      o << "\"/>";
    }
    for (const auto& p : s.value("marked_obstacle_points", nlohmann::json::array())) {
      o << "<circle cx=\"" << Px(X(p[0])) << "\" cy=\"" << Px(Y(p[1])) << "\" r=\"1.2\" fill=\"#7b1fa2\"/>";
    }
    const auto& st = s["nav_start"];
    o << "<circle cx=\"" << Px(X(st[0])) << "\" cy=\"" << Px(Y(st[1])) << "\" r=\"4\" fill=\"" << colour
      << "\"><title>start of seed " << s.value("seed", 0) << "</title></circle>";
    const auto& g = s["predock_goal"];
    const double gx = X(g[0]), gy = Y(g[1]);
    o << "<path d=\"M" << Px(gx) << "," << Px(gy - 5) << " L" << Px(gx - 4) << "," << Px(gy + 3) << " L" << Px(gx + 4) << ","
      << Px(gy + 3) << " Z\" fill=\"#ff9800\"><title>pre-docking goal</title></path>";
  }
  const auto& marker = j.at("station").at("marker");
  o << "<rect x=\"" << Px(X(marker[0]) - 4) << "\" y=\"" << Px(Y(marker[1]) - 4)
    << "\" width=\"8\" height=\"8\" fill=\"#2e7d32\"><title>station marker</title></rect></svg>";
  return o.str();
}

}  // namespace

std::string MobileManipulatorReportHtml(const nlohmann::json& j) {
  const std::string name = report_html::RequiredString(j, "scenario", "", "aimm JSON");
  report_html::RequiredArray(j, "seeds", "", "aimm JSON");
  const std::optional<bool> passed = report_html::Bool(j, "passed");
  std::ostringstream o;
  o << report_html::PageStart(EscapeXml(name) + " - testbed report", report_html::CssResultPage());
  o << "<header><h1>" << EscapeXml(name) << " " << report_html::VerdictBadge(passed) << "</h1><p class=\"desc\">"
    << EscapeXml(report_html::Str(j, "description")) << "</p></header>";
  o << "<section><h2>Criteria</h2><table><tr><th>criterion</th><th>value</th><th>verdict</th><th>reference</th></tr>";
  for (const auto& c : report_html::Criteria(j)) {
    o << "<tr><td>" << EscapeXml(c.name) << "</td><td class=\"num\">" << report_format::FormatForTable(c.value)
      << "</td>" << report_html::YesNoCell(c.passed, "pass", "FAIL") << "<td>" << EscapeXml(c.reference) << "</td></tr>";
  }
  o << "</table></section>";
  const std::string task = report_html::Str(j, "task");
  const bool navigation = task == "nav_dock";
  if (task == "fetch_part") {
    o << "<section><h2>Per part, beside paper 002</h2><p>Each run fetches one part: navigation from the charging spot, "
         "docking, the hand-eye calibration, the part's pose from the wrist camera's depth, the touch of its centroid "
         "(success: the fingertip midpoint within the contact tolerance of the true centre of mass with a finger "
         "touching the part, read from the simulator's contacts). ADD(S) is ADD for the asymmetric parts and ADD-S "
         "for the symmetric ones (bold), accepted below 0.1 of the part's diameter. The reference's ADD(S) (Table 1) "
         "is its network on synthetic test images; its successes (Table 2) are on the real robot.</p>"
         "<table><tr><th>part</th><th>runs</th><th>successes</th><th>%</th><th>reference (Table 2)</th>"
         "<th>ADD(S) accepted</th><th>ADD(S) mean (mm)</th><th>reference ADD(S) (Table 1, %)</th></tr>";
    int runs = 0, ok = 0, ref_runs = 0, ref_ok = 0;
    for (const auto& p : j.value("parts", nlohmann::json::array())) {
      const int n = p.value("runs", 0), k = p.value("successes", 0);
      runs += n;
      ok += k;
      ref_runs += p.value("reference_runs", 0);
      ref_ok += p.value("reference_successes", 0);
      const std::string name = EscapeXml(p.value("part", std::string()));
      o << "<tr><td>" << (p.value("symmetric", false) ? "<b>" + name + "</b>" : name) << "</td><td class=\"num\">" << n
        << "</td><td class=\"num\">" << k << "</td><td class=\"num\">" << Fixed(n ? 100.0 * k / n : NAN, 1)
        << "</td><td class=\"num\">" << p.value("reference_successes", 0) << " / " << p.value("reference_runs", 0)
        << "</td><td class=\"num\">" << p.value("add_s_accepted", 0) << " / " << p.value("estimated", 0)
        << "</td><td class=\"num\">" << Fixed(Num(p, "add_s_mean_mm"), 1) << "</td><td class=\"num\">"
        << Fixed(Num(p, "reference_add_s_percent"), 2) << "</td></tr>";
    }
    o << "<tr><td><b>total</b></td><td class=\"num\">" << runs << "</td><td class=\"num\">" << ok
      << "</td><td class=\"num\">" << Fixed(runs ? 100.0 * ok / runs : NAN, 1) << "</td><td class=\"num\">" << ref_ok
      << " / " << ref_runs << "</td><td></td><td></td><td></td></tr></table></section>";
    o << "<section><h2>Behaviour</h2><p>The state machine of the scenario file (FlexBE-like, paper 002 Fig. 7) with the "
         "number of runs that took each transition; red: where runs ended failed.</p><div class=\"scroll\">"
      << j.value("behaviour_svg", std::string()) << "</div></section>";
    o << "<section><h2>Navigation</h2><p>From the charging spot to the workstation's pre-docking pose, on the recorded "
         "map.</p>"
      << NavigationMapSvg(j) << "</section>";
    o << "<section><h2>Runs</h2><div class=\"scroll\"><table><tr><th>seed</th><th>part</th><th>result</th>"
         "<th>path through the behaviour</th><th>dock error (mm)</th><th>ADD(S) (mm)</th><th>TCP to centroid (mm)</th>"
         "</tr>";
    for (const auto& s : j.at("seeds")) {
      const bool completed = s.value("completed", false);
      const bool ok = completed && s.value("success", false);
      std::string path;
      for (const auto& st : s.value("steps", nlohmann::json::array())) {
        path += (path.empty() ? "" : " &#8594; ") + EscapeXml(st.value("state", std::string())) + " (" +
                EscapeXml(st.value("outcome", std::string())) + ")";
      }
      const nlohmann::json empty = nlohmann::json::object();
      const nlohmann::json& m = s.contains("metrics") ? s["metrics"] : empty;
      o << "<tr" << (ok ? "" : " class=\"failed\"") << "><td>" << s.value("seed", 0) << "</td><td>"
        << EscapeXml(s.value("part", std::string())) << "</td><td>"
        << EscapeXml(completed ? s.value("outcome", std::string()) : "aborted: " + s.value("failure_reason", std::string()))
        << "</td><td>" << path << "</td><td class=\"num\">" << Fixed(Num(s, "position_error_mm"), 1)
        << "</td><td class=\"num\">" << Fixed(Num(m, "pose_add_s_mm"), 1) << "</td><td class=\"num\">"
        << Fixed(Num(m, "tcp_centroid_error_mm"), 1) << "</td></tr>";
    }
  } else if (task == "hand_eye_calibration") {
    o << "<section><h2>Hand-eye calibration</h2><p>Docked at the workstation, the right arm moves the wrist camera "
         "to viewpoints generated around a rough guess of the chessboard's pose (paper 002, Eq. 2-3); the corners found "
         "on each rendered image and the arm's forward kinematics go into a joint Ceres optimisation of the "
         "flange-camera transform and the pattern pose (Eq. 4-5). The consistency figure is the paper's: the mean error "
         "of the pattern's pose over the images (real robot: 1.67 mm and 3.87 mrad). The mount error is against the "
         "simulator's true transform, which the real robot cannot measure. The robot's joints carry hidden encoder "
         "offsets drawn per seed: its kinematic error.</p>";
    o << "<div class=\"scroll\"><table><tr><th>seed</th><th>outcome</th><th>views used / planned</th>"
         "<th>mount error (mm / mrad)</th><th>pattern error (mm / mrad)</th><th>consistency (mm / mrad)</th>"
         "<th>reprojection RMS (px)</th></tr>";
    for (const auto& s : j.at("seeds")) {
      const nlohmann::json empty = nlohmann::json::object();
      const nlohmann::json& m = s.contains("metrics") ? s["metrics"] : empty;
      const bool ok = s.value("completed", false) && s.value("outcome", std::string()) == "calibrated";
      o << "<tr" << (ok ? "" : " class=\"failed\"") << "><td>" << s.value("seed", 0) << "</td><td>"
        << EscapeXml(s.value("outcome", s.value("failure_reason", std::string()))) << "</td><td class=\"num\">"
        << Fixed(Num(m, "views_used"), 0) << " / " << Fixed(Num(m, "views_planned"), 0) << "</td><td class=\"num\">"
        << Fixed(Num(m, "hand_eye_translation_error_mm"), 2) << " / " << Fixed(Num(m, "hand_eye_rotation_error_mrad"), 2)
        << "</td><td class=\"num\">" << Fixed(Num(m, "pattern_translation_error_mm"), 2) << " / "
        << Fixed(Num(m, "pattern_rotation_error_mrad"), 2) << "</td><td class=\"num\">"
        << Fixed(Num(m, "consistency_translation_mm"), 2) << " / " << Fixed(Num(m, "consistency_rotation_mrad"), 2)
        << "</td><td class=\"num\">" << Fixed(Num(m, "reprojection_rms_px"), 3) << "</td></tr>";
    }
    o << "<tr><td>paper 002</td><td>real AIMM</td><td></td><td></td><td></td><td class=\"num\">1.67 / 3.87</td><td></td></tr>";
  } else if (navigation) {
    o << "<section><h2>Navigation</h2><p>The recorded map (a laser survey of the workshop; black occupied, grey unknown) "
         "with each run's planned path (dashed), driven path (blue: navigated and docked, red: failed), start (circle) "
         "and pre-docking goal (orange); the unmapped obstacles placed per seed (brown); what the torso camera saw that "
         "the planning map does not hold and the robot marked on its own map (purple dots: the obstacles, and table tops "
         "and rack decks that lie between the survey's scan heights); the routes it replanned when those blocked its way "
         "(dotted purple). The map files are in map/ (map_server format).</p>"
      << NavigationMapSvg(j) << "</section>";
    o << "<section><h2>Runs</h2><div class=\"scroll\"><table><tr><th>seed</th><th>navigation</th><th>time (s)</th>"
         "<th>path (m)</th><th>AMCL error mean / max (m)</th><th>obstacles / replans</th><th>obstacle clearance (m)</th>"
         "<th>docking</th><th>docked</th><th>position error (mm)</th>"
         "<th>yaw error (deg)</th></tr>";
    for (const auto& s : j.at("seeds")) {
      const bool completed = s.value("completed", false);
      const bool ok = completed && s.value("nav_success", false) && s.value("success", false);
      o << "<tr" << (ok ? "" : " class=\"failed\"") << "><td>" << s.value("seed", 0) << "</td><td>"
        << EscapeXml(completed ? s.value("nav_outcome", std::string()) : "aborted: " + s.value("failure_reason", std::string()))
        << "</td><td class=\"num\">" << Fixed(Num(s, "nav_time_s"), 1) << "</td><td class=\"num\">"
        << Fixed(Num(s, "nav_path_length_m"), 1) << "</td><td class=\"num\">" << Fixed(Num(s, "localisation_error_mean_m"), 3)
        << " / " << Fixed(Num(s, "localisation_error_max_m"), 3) << "</td><td class=\"num\">"
        << s.value("obstacles", nlohmann::json::array()).size() << " / " << Fixed(Num(s, "nav_replans"), 0)
        << "</td><td class=\"num\">" << Fixed(Num(s, "unmapped_obstacle_clearance_m"), 3) << "</td><td>"
        << EscapeXml(s.value("outcome", std::string()))
        << "</td>" << report_html::YesNoCell(completed ? std::optional<bool>(s.value("success", false)) : std::nullopt)
        << "<td class=\"num\">" << Fixed(Num(s, "position_error_mm"), 1) << "</td><td class=\"num\">"
        << Fixed(Num(s, "yaw_error_deg"), 2) << "</td></tr>";
    }
  } else {
    o << "<section><h2>Docking envelope</h2><p>Each cell is one start: the docking camera at the distance from the "
         "marker, on the ray at the attack angle from the station's normal, the robot facing the marker. The reference "
         "(paper 002, Sec. 4) docks from almost any distance and fails only beyond 45&#176; closer than 60 cm, where the "
         "marker leaves the camera's view. "
      << EscapeXml(report_html::Str(j, "envelope_summary")) << "</p>" << EnvelopeSvg(j) << "</section>";
    o << "<section><h2>Docking paths</h2>" << PathsSvg(j) << "</section>";
    o << "<section><h2>Runs</h2><div class=\"scroll\"><table><tr><th>seed</th><th>attack (deg)</th><th>distance (m)</th>"
         "<th>outcome</th><th>docked</th><th>position error (mm)</th><th>yaw error (deg)</th><th>time (s)</th></tr>";
    for (const auto& s : j.at("seeds")) {
      const bool completed = s.value("completed", false);
      o << "<tr" << (completed && s.value("success", false) ? "" : " class=\"failed\"") << "><td>" << s.value("seed", 0)
        << "</td><td class=\"num\">" << Fixed(Num(s, "attack_angle_deg"), 0) << "</td><td class=\"num\">"
        << Fixed(Num(s, "distance_m"), 2) << "</td><td>"
        << EscapeXml(completed ? s.value("outcome", std::string()) : "aborted: " + s.value("failure_reason", std::string()))
        << "</td>" << report_html::YesNoCell(completed ? std::optional<bool>(s.value("success", false)) : std::nullopt)
        << "<td class=\"num\">" << Fixed(Num(s, "position_error_mm"), 1) << "</td><td class=\"num\">"
        << Fixed(Num(s, "yaw_error_deg"), 2) << "</td><td class=\"num\">" << Fixed(Num(s, "time_s"), 1) << "</td></tr>";
    }
  }
  o << "</table></div></section>" << report_html::kPageEnd;
  return o.str();
}

void WriteMobileManipulatorReportHtml(const std::string& path, const nlohmann::json& j) {
  WriteFileAtomically(path, MobileManipulatorReportHtml(j));
}

}  // namespace scenarios
