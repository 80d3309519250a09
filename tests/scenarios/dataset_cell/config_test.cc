// Dataset scenarios: the strict loader (every error names the file and the field; cases override the
// scenario's sections field by field), the shipped files load, and the label-accuracy measures on cases
// with known answers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenarios/dataset_cell/config.h"
#include "scenarios/dataset_cell/scoring.h"

namespace {

namespace fs = std::filesystem;
using scenarios::LoadDatasetScenario;
using scenarios::ScenarioError;

std::string Valid() {
  return std::string("kind: dataset_cell\nname: test/dataset\nscene: ") + TESTBED_SOURCE_DIR +
         "/scenes/dataset_cell.xml\n"
         "object_pose: {position_mm: [0, -700, 0], euler_xyz_deg: [90, 0, 180]}\n"
         "parts: [a0, q]\n"
         "viewpoints: {azimuth_step_deg: 90}\n"
         "faults: {placement_translation_mm: 2}\n"
         "criteria:\n  - {metric: mask_iou_mean, op: \">=\", threshold: 0.9}\n";
}

std::string Write(const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path p = fs::temp_directory_path() / (std::string("dataset_scenario_test_") + info->name() + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

// Expects LoadDatasetScenario to throw naming `field`.
void ExpectFieldError(const std::string& text, const std::string& field) {
  const std::string path = Write(text);
  try {
    LoadDatasetScenario(path);
    ADD_FAILURE() << "no error for field " << field;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(DatasetScenario, ValidFileLoadsWithDefaultsAndCases) {
  const auto c = LoadDatasetScenario(Write(Valid() + "cases:\n  - name: dim\n    faults: {light_scale: 0.7}\n"
                                                     "  - name: dense\n    viewpoints: {azimuth_step_deg: 22.5}\n"));
  ASSERT_EQ(c.cases.size(), 2u);
  EXPECT_EQ(c.parts, (std::vector<std::string>{"a0", "q"}));
  EXPECT_EQ(c.ci_parts, c.parts);
  // A case overrides field by field: the scenario's placement fault stays, the light changes.
  EXPECT_DOUBLE_EQ(c.cases[0].faults.light_scale, 0.7);
  EXPECT_DOUBLE_EQ(c.cases[0].faults.placement_translation_m, 0.002);
  EXPECT_NEAR(c.cases[0].viewpoints.azimuth_step_rad, M_PI / 2, 1e-12);
  EXPECT_NEAR(c.cases[1].viewpoints.azimuth_step_rad, M_PI / 8, 1e-12);
  EXPECT_EQ(c.cases[1].criteria.size(), 1u);  // inherits the scenario's criteria
  // Paper 003: R = Rx(90) Ry(0) Rz(180): the object's z points away from the robot, its y down.
  EXPECT_LT((c.X_base_object.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((c.X_base_object.linear() * Eigen::Vector3d::UnitY() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((c.X_base_object.translation() - Eigen::Vector3d(0, -0.7, 0)).norm(), 1e-12);
}

TEST(DatasetScenario, ErrorsNameTheField) {
  ExpectFieldError(Replace(Valid(), "viewpoints: {azimuth_step_deg: 90}", "viewpoints: {azimuth_stp_deg: 90}"),
                   "viewpoints.azimuth_stp_deg");
  ExpectFieldError(Replace(Valid(), "parts: [a0, q]", "parts: [a0, zz]"), "parts[1]");
  ExpectFieldError(Replace(Valid(), "parts: [a0, q]", "parts: [a0, a0]"), "parts[1]");
  ExpectFieldError(Replace(Valid(), "kind: dataset_cell", "kind: furniture"), "kind");
  ExpectFieldError(Replace(Valid(), "faults: {placement_translation_mm: 2}", "faults: {placement_translation_mm: -2}"),
                   "faults.placement_translation_mm");
  ExpectFieldError(Replace(Valid(), "{position_mm: [0, -700, 0],", "{position_mm: [0, -700],"), "object_pose.position_mm");
  ExpectFieldError(Valid() + "ci_parts: [f]\n", "ci_parts[0]");
  ExpectFieldError(Valid() + "cases:\n  - name: a/b\n", "cases[0].name");
  ExpectFieldError(Valid() + "cases:\n  - name: x\n  - name: x\n", "cases[1].name");
  ExpectFieldError(Valid() + "annotation: {chroma_gray: [200, 100]}\n", "annotation.chroma_gray");
  // NaN passed the range check and went on to an undefined cast, as did a value beyond int.
  ExpectFieldError(Valid() + "annotation: {chroma_gray: [.nan, 100]}\n", "annotation.chroma_gray");
  ExpectFieldError(Valid() + "annotation: {chroma_gray: [0, 1e300]}\n", "annotation.chroma_gray");
  ExpectFieldError(Replace(Valid(), "criteria:\n  - {metric: mask_iou_mean, op: \">=\", threshold: 0.9}\n", ""),
                   "criteria");
  ExpectFieldError(Valid() + "arm: {model: ur9}\n", "arm.model");
}

TEST(DatasetScenario, ShippedScenariosLoad) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(std::string(TESTBED_SOURCE_DIR) + "/scenarios/dataset_cell")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadDatasetScenario(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(DatasetScoring, OrientedBoxIoUKnownCases) {
  scenarios::OrientedBox a{Eigen::Isometry3d::Identity(), Eigen::Vector3d(0.04, 0.02, 0.01)};
  EXPECT_NEAR(scenarios::OrientedBoxIoU(a, a), 1.0, 1e-9);
  scenarios::OrientedBox b = a;
  b.X_frame_box.translation() = Eigen::Vector3d(0.02, 0, 0);  // half overlaps: IoU = 1/3
  EXPECT_NEAR(scenarios::OrientedBoxIoU(a, b), 1.0 / 3.0, 0.02);
  b.X_frame_box.translation() = Eigen::Vector3d(0.05, 0, 0);
  EXPECT_NEAR(scenarios::OrientedBoxIoU(a, b), 0.0, 1e-9);
  // A cube turned 45 deg about z inside itself: overlap = octagon / (2 squares - octagon).
  scenarios::OrientedBox c{Eigen::Isometry3d::Identity(), Eigen::Vector3d(1, 1, 1)};
  scenarios::OrientedBox d = c;
  d.X_frame_box.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double octagon = 2 * (std::sqrt(2.0) - 1);  // area of the intersection of the two unit squares
  EXPECT_NEAR(scenarios::OrientedBoxIoU(c, d, 60), octagon / (2 - octagon), 0.02);
}

TEST(DatasetScoring, PoseErrorsPercentileAndCoverage) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
  b.translation() = Eigen::Vector3d(0.003, 0.004, 0);
  b.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(scenarios::TranslationErrorM(a, b), 0.005, 1e-12);
  EXPECT_NEAR(scenarios::RotationErrorRad(a, b), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(scenarios::Percentile({1, 2, 3, 4, 5}, 0.5), 3);
  EXPECT_DOUBLE_EQ(scenarios::Percentile({1, 2, 3, 4, 5}, 0.25), 2);
  EXPECT_TRUE(std::isnan(scenarios::Percentile({}, 0.5)));
  std::vector<Eigen::Vector3d> surface, cloud;
  for (int i = 0; i < 100; ++i) surface.emplace_back(i * 0.001, 0, 0);
  for (int i = 0; i < 50; ++i) cloud.emplace_back(i * 0.001, 0.0005, 0);  // covers the first half
  EXPECT_NEAR(scenarios::SurfaceCoverage(surface, cloud, 0.0015), 0.51, 0.011);
}

TEST(DatasetScoring, MissingLabelsCountAsZeroIoU) {
  std::vector<scenarios::ImageLabelError> images(4);
  for (auto& e : images) {
    e.labelled = true;
    e.mask_iou = e.bbox_iou = 1.0;
  }
  images[3].labelled = false;
  const auto m = scenarios::AggregateLabelErrors(images, {});
  EXPECT_DOUBLE_EQ(m.at("label_yield"), 0.75);
  EXPECT_DOUBLE_EQ(m.at("mask_iou_mean"), 0.75);
  EXPECT_DOUBLE_EQ(m.at("images"), 4);
  // Every per-case metric is declared in the catalogue, and every declared label metric is produced.
  for (const auto& [name, value] : m) EXPECT_NE(scenarios::DatasetCellMetrics().Find(name), nullptr) << name;
  for (const auto& spec : scenarios::DatasetCellMetrics().specs()) {
    if (spec.name.find("_ms_per_sample") == std::string::npos && spec.name != "runs_completed") {
      EXPECT_TRUE(m.count(spec.name)) << spec.name;
    }
  }
}

}  // namespace
