#include "scenarios/keypoint_dataset/report_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenarios/core/text_format.h"
#include "scenarios/reporting/format.h"
#include "scenarios/reporting/html_page.h"

namespace scenarios {
namespace {

using report_format::FormatForTable;

// Paper 000 Table I: the extended OpenPifPaf on real images, PCK and AP (%).
const std::map<std::string, std::pair<double, double>> kReference = {
    {"chair", {95.2, 87.3}}, {"sofa", {93.5, 79.4}}, {"table", {90.0, 71.1}}};

std::string Name(int seed) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", seed);
  return name;
}

// The image with its labels (green: visible, amber: hidden in the frame; grey box: the visible mask) and, when
// given, the detections (magenta crosses: reported keypoints, lines to the labelled position).
void DrawExample(const OutputDir& out, int seed, const EvaluatedImage& img, bool with_detections,
                 const std::string& file) {
  cv::Mat bgr = cv::imread(out.Path("images/" + Name(seed)).string(), cv::IMREAD_COLOR);
  if (bgr.empty()) return;
  for (const auto& a : img.truth) {
    if (a.area > 0) {
      cv::rectangle(bgr, cv::Rect2d(a.bbox[0], a.bbox[1], a.bbox[2], a.bbox[3]), cv::Scalar(160, 160, 160), 1);
      cv::putText(bgr, a.class_name, cv::Point2d(a.bbox[0], std::max(10.0, a.bbox[1] - 3)), cv::FONT_HERSHEY_SIMPLEX,
                  0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
    for (size_t k = 0; k * 3 < a.keypoints.size(); ++k) {
      const int v = static_cast<int>(a.keypoints[3 * k + 2]);
      if (!v) continue;
      const cv::Point2d p(a.keypoints[3 * k] - 0.5, a.keypoints[3 * k + 1] - 0.5);
      cv::circle(bgr, p, 3, v == 2 ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 170, 255), v == 2 ? -1 : 1, cv::LINE_AA);
    }
  }
  if (with_detections) {
    for (const auto& d : img.detections) {
      for (const auto& kp : d.keypoints) {
        if (kp.score <= 0) continue;
        cv::drawMarker(bgr, cv::Point2d(kp.u, kp.v), cv::Scalar(255, 0, 255), cv::MARKER_CROSS, 8, 1, cv::LINE_AA);
      }
    }
  }
  cv::imwrite(out.Path(file).string(), bgr);
}

}  // namespace

void WriteKeypointDatasetPage(const KeypointDatasetConfig& config, const std::vector<perception::KeypointModel>& classes,
                              const ScenarioSummary& summary, const std::vector<const EvaluatedImage*>& images,
                              const std::vector<int>& ids, bool evaluated, const OutputDir& out) {
  namespace h = report_html;
  std::string html = h::PageStart(EscapeXml(summary.scenario_name), h::CssResultPage() +
                                  "img.example{width:320px;margin:4px;border:1px solid #ccc}\n");
  html += "<header><h1>" + EscapeXml(summary.scenario_name) + "</h1>" + h::VerdictBadge(summary.passed) + "</header>\n";
  html += "<p class=\"desc\">" + EscapeXml(config.description) + "</p>\n";
  html += "<p class=\"meta\">" + std::to_string(images.size()) + " images, " + std::to_string(config.width) + "x" +
          std::to_string(config.height) + ", layout " +
          (config.layout == DatasetLayout::kScatter ? "scatter" : "line_of_sight") + ", seed offset " +
          std::to_string(config.seed_offset) + ", revision " + EscapeXml(summary.revision) +
          ". Labels: annotations/keypoints_coco.json (COCO keypoints; x = u + 0.5: pixel corners).</p>\n";

  html += "<section><h2>Criteria</h2><table><tr><th>criterion</th><th>value</th><th>verdict</th><th>why</th></tr>\n";
  for (const auto& c : summary.criteria) {
    html += "<tr><td>" + EscapeXml(c.name) + "</td><td class=\"num\">" + FormatForTable(c.value) + "</td><td>" +
            h::SmallBadge(c.passed) + "</td><td>" + EscapeXml(c.reference) + "</td></tr>\n";
  }
  html += "</table></section>\n";

  html += "<section><h2>The set</h2><table><tr><th>metric</th><th>value</th></tr>\n";
  for (const auto& [k, v] : summary.metrics) {
    if (k.rfind("detectable", 0) == 0 || k == "images" || k == "instances_labelled" || k == "objects_placed" ||
        k == "visible_keypoint_fraction") {
      html += "<tr><td>" + EscapeXml(k) + "</td><td class=\"num\">" + FormatForTable(v) + "</td></tr>\n";
    }
  }
  html += "</table></section>\n";

  if (evaluated) {
    html += "<section><h2>Learned detector (" + EscapeXml(config.evaluate_model) + ")</h2>\n"
            "<table><tr><th>class</th><th>PCK@0.1</th><th>OKS AP</th><th>AP50</th><th>AR</th><th>instance recall</th>"
            "<th>reference PCK / AP (paper 000 Table I, real images)</th></tr>\n";
    auto metric = [&](const std::string& k) {
      const auto it = summary.metrics.find(k);
      return it == summary.metrics.end() ? std::nan("") : it->second;
    };
    for (const auto& c : classes) {
      const auto ref = kReference.find(c.class_name);
      html += "<tr><td>" + EscapeXml(c.class_name) + "</td>";
      for (const char* m : {"pck_", "oks_ap_", "oks_ap50_", "oks_ar_", "instance_recall_"}) {
        html += "<td class=\"num\">" + FormatForTable(100.0 * metric(m + c.class_name)) + " %</td>";
      }
      html += "<td>" + (ref == kReference.end() ? std::string("-")
                                                 : FormatForTable(ref->second.first) + " / " +
                                                       FormatForTable(ref->second.second) + " %") +
              "</td></tr>\n";
    }
    html += "</table><p>Keypoint error of matched visible keypoints: median " +
            FormatForTable(metric("keypoint_error_px_median")) + " px, p90 " +
            FormatForTable(metric("keypoint_error_px_p90")) + " px; false instances per image " +
            FormatForTable(metric("false_instances_per_image")) + ".</p></section>\n";

    // The worst images by PCK (those with a detectable instance).
    std::vector<std::pair<double, size_t>> ranked;
    for (size_t i = 0; i < images.size(); ++i) {
      const auto e = EvaluateKeypoints({images[i]}, classes, config.oks_sigma);
      int correct = 0, total = 0;
      for (const auto& [cls, ce] : e) correct += ce.correct_keypoints, total += ce.visible_keypoints;
      if (total) ranked.push_back({static_cast<double>(correct) / total, i});
    }
    std::stable_sort(ranked.begin(), ranked.end());
    html += "<section><h2>Worst images</h2><p>Green: visible labels; amber rings: hidden labels; magenta crosses: "
            "the detector's keypoints.</p>\n";
    for (size_t n = 0; n < std::min<size_t>(6, ranked.size()); ++n) {
      const size_t i = ranked[n].second;
      const std::string file = "examples/worst_" + Name(ids[i]);
      DrawExample(out, ids[i], *images[i], true, file);
      html += "<figure style=\"display:inline-block\"><img class=\"example\" src=\"" + file + "\"><figcaption>image " +
              std::to_string(ids[i]) + ": PCK " + FormatForTable(100.0 * ranked[n].first) + " %</figcaption></figure>\n";
    }
    html += "</section>\n";
  }

  html += "<section><h2>Examples</h2><p>Green: visible keypoints (v = 2); amber rings: in the frame but hidden "
          "(v = 1); grey: the visible mask's box.</p>\n";
  for (size_t i = 0; i < std::min<size_t>(6, images.size()); ++i) {
    const std::string file = "examples/labels_" + Name(ids[i]);
    DrawExample(out, ids[i], *images[i], false, file);
    html += "<img class=\"example\" src=\"" + file + "\">\n";
  }
  html += "</section>\n";
  html += h::kPageEnd;
  out.WriteFile("report.html", html);
}

}  // namespace scenarios
