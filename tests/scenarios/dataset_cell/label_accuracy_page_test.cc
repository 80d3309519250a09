// Tests of the label accuracy page: a synthetic label_accuracy.json (the dataset runner's schema) is written
// as HTML and read back by text search, the way furniture/report_page_test checks report.html.
#include "scenarios/dataset_cell/label_accuracy_page.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace scenarios {
namespace {

using nlohmann::json;

// A real 1x1 PNG (signature, IHDR, IDAT, IEND with valid CRCs).
constexpr const char* kPng1x1 =
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==";

std::string TempPath(const std::string& name) {
  const std::string path = ::testing::TempDir() + "label_accuracy_report_test_" + name;
  std::remove(path.c_str());
  return path;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t Count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// Deterministic numbers in [0, 1), the same on every platform.
struct Lcg {
  std::uint64_t state;
  double Next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

json Metrics(double quality, double nominal_mm, Lcg* rng) {
  const double j = 0.02 * rng->Next();
  return {{"images", 20},
          {"label_yield", 1.0},
          {"mask_iou_mean", 0.95 * quality + j},
          {"mask_iou_p05", 0.90 * quality},
          {"bbox_iou_mean", 0.96 * quality + j},
          {"bbox_iou_p05", 0.91 * quality},
          {"trans_err_nominal_mm_mean", nominal_mm + j},
          {"trans_err_nominal_mm_p95", nominal_mm * 1.4},
          {"trans_err_refined_mm_mean", 0.6 / quality},
          {"trans_err_refined_mm_p95", 1.2 / quality},
          {"rot_err_deg_mean", 0.1},
          {"rot_err_deg_max", 0.2},
          {"box3d_iou_mean", 0.85 * quality},
          {"box3d_iou_min", 0.7 * quality},
          {"cloud_to_model_mm_mean", 0.4 / quality},
          {"cloud_to_model_mm_p95", 1.1 / quality},
          {"cloud_coverage_mean", 0.8 * quality},
          {"acquisition_s_per_sample", 1.1},
          {"render_ms_per_sample", 60},
          {"annotation_ms_per_sample", 9},
          {"storage_ms_per_sample", 20},
          {"depth_valid_fraction", 0.97}};
}

json MakeCase(const std::string& name, const std::string& description, int classes, int images, double quality,
              double hand_eye_mm, bool passed, std::uint64_t seed) {
  Lcg rng{seed};
  json c;
  c["name"] = name;
  c["description"] = description;
  c["passed"] = passed;
  c["settings"] = {{"viewpoints", 80},
                   {"radius_mm", 300},
                   {"azimuth_step_deg", 22.5},
                   {"polar_step_deg", 22.5},
                   {"use_depth", true},
                   {"chroma_gray", {170, 255}},
                   {"depth_threshold_mm", 350},
                   {"faults",
                    {{"hand_eye_translation_mm", hand_eye_mm},
                     {"hand_eye_rotation_deg", 0.1},
                     {"joint_offset_deg", 0.01},
                     {"placement_translation_mm", 2},
                     {"placement_rotation_deg", 1},
                     {"light_scale", 1}}}};
  c["overall"] = Metrics(quality, 5.0 + hand_eye_mm, &rng);
  c["per_class"] = json::object();
  for (int k = 0; k < classes; ++k) c["per_class"]["A" + std::to_string(k)] = Metrics(quality, 5.0 + hand_eye_mm, &rng);
  c["criteria"] = json::array();
  c["criteria"].push_back({{"name", "masks match ground truth"},
                           {"metric", "mask_iou_mean"},
                           {"op", ">="},
                           {"threshold", 0.9},
                           {"value", c["overall"]["mask_iou_mean"]},
                           {"passed", passed},
                           {"reference", "paper Sec. 6: chroma-key masks"}});
  c["criteria"].push_back({{"name", "refined pose within 1 mm"},
                           {"metric", "trans_err_refined_mm_mean"},
                           {"op", "<="},
                           {"threshold", 1.0},
                           {"value", c["overall"]["trans_err_refined_mm_mean"]},
                           {"passed", true},
                           {"reference", "kinematic labels"}});
  c["images"] = json::array();
  for (int i = 0; i < images; ++i) {
    const int view = i % 80;
    const double polar = 22.5 * (view / 16), azimuth = 22.5 * (view % 16);
    c["images"].push_back({{"part", "A" + std::to_string((i / 80) % classes)},
                           {"view", view},
                           {"polar_deg", polar},
                           {"azimuth_deg", azimuth},
                           {"mask_iou", quality * (0.97 - 0.0008 * polar) - 0.03 * rng.Next()},
                           {"bbox_iou", quality * 0.97 - 0.02 * rng.Next()},
                           {"trans_err_nominal_mm", 5.0 + hand_eye_mm + rng.Next()},
                           {"trans_err_refined_mm", (0.3 + 0.6 * rng.Next() + 0.004 * polar) / quality},
                           {"rot_err_deg", 0.1 * rng.Next()},
                           {"visible_px", 2400}});
  }
  c["thumbnails"] = json::array();
  for (int k = 0; k < std::min(classes, 4); ++k)
    c["thumbnails"].push_back({{"part", "A" + std::to_string(k)},
                               {"view", 12},
                               {"caption", "A" + std::to_string(k) + ", view 12: mask outline & boxes"},
                               {"png_base64", kPng1x1}});
  return c;
}

json MakeLabelAccuracy() {
  json j;
  j["scenario"] = "dataset/reference_cell";
  j["scenario_file"] = "scenes/dataset/reference_cell.yaml";
  j["description"] = "Synthetic <b>& label accuracy";
  j["passed"] = false;
  j["wall_s"] = 123.4;
  j["cases"] = json::array();
  j["cases"].push_back(MakeCase("nominal", "paper settings", 3, 50, 1.0, 0.5, true, 1));
  json fault = MakeCase("hand_eye_fault_2mm", "hand-eye calibration off by 2 mm", 3, 50, 0.9, 2.0, false, 2);
  fault["overall"]["cloud_to_model_mm_p95"] = nullptr;         // not available: "n/a"
  fault["per_class"]["A1"]["mask_iou_mean"] = nullptr;         // an n/a bar
  fault["criteria"][0]["value"] = fault["overall"]["mask_iou_mean"];
  fault["images"][3]["mask_iou"] = nullptr;                    // skipped in the scatter
  j["cases"].push_back(fault);
  return j;
}

TEST(LabelAccuracyHtml, WritesEveryCaseClassCriterionAndChart) {
  const std::string path = TempPath("page.html");
  WriteLabelAccuracyHtml(path, MakeLabelAccuracy());
  const std::string html = ReadFile(path);
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_TRUE(Contains(html, "</html>"));
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());

  EXPECT_TRUE(Contains(html, "dataset/reference_cell"));
  EXPECT_TRUE(Contains(html, "badge fail\">FAIL"));
  EXPECT_TRUE(Contains(html, "wall time: 123.4 s"));
  for (const char* name : {"nominal", "hand_eye_fault_2mm", "A0", "A1", "A2", "masks match ground truth",
                           "refined pose within 1 mm", "paper Sec. 6: chroma-key masks"})
    EXPECT_TRUE(Contains(html, name)) << name;

  // Charts: 6 case comparisons, per case 3 per-class bar charts, 2 scatters and a histogram.
  EXPECT_EQ(Count(html, "<svg class=\"plot cmp "), 6u);
  EXPECT_EQ(Count(html, "<svg class=\"plot per-class "), 2u * 3u);
  EXPECT_EQ(Count(html, "<svg class=\"plot scatter mask-polar\""), 2u);
  EXPECT_EQ(Count(html, "<svg class=\"plot scatter trans-polar\""), 2u);
  EXPECT_EQ(Count(html, "<svg class=\"plot hist "), 2u);
  EXPECT_EQ(Count(html, "<svg"), Count(html, "</svg>"));
  EXPECT_EQ(Count(html, "<svg"), 6u + 2u * 6u);
  // 50 + 49 mask IoU dots (one is null), 50 + 50 translation dots.
  EXPECT_EQ(Count(html, "r=\"2.2\""), 50u + 49u + 50u + 50u);
  EXPECT_TRUE(Contains(html, "1 image without a value (n/a)"));

  // Bars: per case 3 classes x (2 + 2 + 2) series, 7 comparison series x 2 cases, less the null one.
  EXPECT_EQ(Count(html, "class=\"bar\""), 2u * 3u * 6u + 7u * 2u - 1u);
  // The failed criterion of the fault case is highlighted in the table and on its comparison bar.
  EXPECT_TRUE(Contains(html, "class=\"failrow\""));
  EXPECT_TRUE(Contains(html, "td class=\"num failcell\""));
  EXPECT_TRUE(Contains(html, "stroke=\"#c62828\" stroke-width=\"2.2\""));
  // The setting that differs between the cases is marked and listed.
  EXPECT_TRUE(Contains(html, "num diff\">2</td>"));
  EXPECT_TRUE(Contains(html, "faults.hand_eye_translation_mm</code> 0.5 \u2192 2"));

  EXPECT_EQ(Count(html, "<img src=\"data:image/png;base64," + std::string(kPng1x1) + "\""), 2u * 3u);
  EXPECT_TRUE(Contains(html, "A0, view 12: mask outline &amp; boxes"));

  EXPECT_TRUE(Contains(html, "Synthetic &lt;b&gt;&amp; label accuracy"));
  EXPECT_FALSE(Contains(html, "<b>&"));
  EXPECT_FALSE(Contains(html, "http"));
  EXPECT_FALSE(Contains(html, "<script"));
  EXPECT_FALSE(Contains(html, "<link"));
  EXPECT_FALSE(Contains(html, "@import"));
}

TEST(LabelAccuracyHtml, NullsRenderAsNotAvailable) {
  json j = MakeLabelAccuracy();
  j["wall_s"] = nullptr;
  j["cases"][0]["criteria"][1]["value"] = nullptr;
  j["cases"][0]["criteria"][1]["passed"] = nullptr;
  const std::string path = TempPath("nulls.html");
  WriteLabelAccuracyHtml(path, j);
  const std::string html = ReadFile(path);
  EXPECT_TRUE(Contains(html, "wall time: n/a s"));
  EXPECT_TRUE(Contains(html, "<td class=\"num\">n/a</td>"));     // criterion value and cloud_to_model_mm_p95
  EXPECT_TRUE(Contains(html, "<td class=\"na\">n/a</td>"));      // criterion result
  EXPECT_TRUE(Contains(html, ">n/a</text>"));                    // the null per-class bar
  EXPECT_FALSE(Contains(html, "nan"));
  EXPECT_FALSE(Contains(html, "null"));
}

TEST(LabelAccuracyHtml, OneCaseWithoutImagesOrThumbnailsStillRenders) {
  json j = MakeLabelAccuracy();
  j["cases"].erase(1);
  j["cases"][0].erase("images");
  j["cases"][0]["thumbnails"] = json::array();
  j["cases"][0]["thumbnails"].push_back({{"part", "A0"}, {"png_base64", "<script>"}});  // not a PNG
  j.erase("passed");  // derived from the case
  const std::string path = TempPath("one_case.html");
  WriteLabelAccuracyHtml(path, j);
  const std::string html = ReadFile(path);
  EXPECT_TRUE(Contains(html, "badge pass\">PASS"));
  EXPECT_EQ(Count(html, "<svg class=\"plot cmp "), 0u);
  EXPECT_TRUE(Contains(html, "comparing settings needs at least two"));
  EXPECT_EQ(Count(html, "no per-image records"), 3u);
  EXPECT_TRUE(Contains(html, "no valid PNG"));
  EXPECT_FALSE(Contains(html, "<script"));
  EXPECT_EQ(Count(html, "<svg"), Count(html, "</svg>"));
}

TEST(LabelAccuracyHtml, ManyImagesAreSubsampledDeterministically) {
  json j = MakeLabelAccuracy();
  j["cases"].push_back(MakeCase("dense_views", "2500 images", 20, 2500, 0.97, 0.5, true, 3));
  const std::string path = TempPath("dense.html");
  WriteLabelAccuracyHtml(path, j);
  const std::string html = ReadFile(path);
  EXPECT_EQ(Count(html, "r=\"2.2\""), 50u + 49u + 50u + 50u + 2u * 2000u);
  EXPECT_TRUE(Contains(html, "2000 of 2500 images drawn"));
  EXPECT_LT(html.size(), 2u * 1024u * 1024u);
  WriteLabelAccuracyHtml(path, j);
  EXPECT_EQ(ReadFile(path), html);
}

TEST(LabelAccuracyHtml, MissingRequiredFieldsAreNamed) {
  const std::string path = TempPath("missing.html");
  json j = MakeLabelAccuracy();
  j.erase("cases");
  try {
    WriteLabelAccuracyHtml(path, j);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "cases")) << e.what();
  }
  EXPECT_FALSE(std::ifstream(path).good()) << "nothing may be left behind";

  j = MakeLabelAccuracy();
  j["cases"] = json::object();
  EXPECT_THROW(WriteLabelAccuracyHtml(path, j), std::invalid_argument);

  j = MakeLabelAccuracy();
  j["cases"][1].erase("name");
  try {
    WriteLabelAccuracyHtml(path, j);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "cases[1].name")) << e.what();
  }

  j = MakeLabelAccuracy();
  j.erase("scenario");
  try {
    WriteLabelAccuracyHtml(path, j);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "scenario")) << e.what();
  }
}

TEST(LabelAccuracyHtml, UnwritablePathIsNamed) {
  const std::string path = "/nonexistent-label-report-dir/sub/label_accuracy.html";
  try {
    WriteLabelAccuracyHtml(path, MakeLabelAccuracy());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), path)) << e.what();
  }
}

}  // namespace
}  // namespace scenarios
