// The dataset cell's SaveSeed / LoadSeed: a case result (per-image errors with NaN, parts, per-class metrics,
// criteria, its label_accuracy.json entry) loaded from its saved form, saved and loaded again is the same JSON, and
// the pooled "<case>.<metric>" values and label_accuracy.json / .html agree. Its DatasetCaseSeedResult is private to
// the system, so the original here is what LoadSeed made of a hand-written saved case, not a rendered one.
#include <gtest/gtest.h>

#include "scenarios/dataset_cell/system.h"
#include "test_support/seed_round_trip.h"

namespace scenarios {
namespace {

nlohmann::json SavedCase(const std::string& name) {
  using nlohmann::json;
  json images = json::array();
  for (int v = 0; v < 3; ++v) {
    images.push_back({"A0", v, 30.0, 45.0 * v, v != 1, v == 1 ? json() : json(0.9 + v / 300.0), 0.95, 0.4 / 3.0,
                      0.21, 0.5, 0.8, 1200 + v});
  }
  const json overall = {{"mask_iou_mean", 0.91}, {"trans_err_refined_mm_max", nullptr}, {"images", 3}};
  return {{"name", name}, {"completed", true}, {"failure_reason", ""}, {"images", images},
          {"parts", json::array({json::array({"A0", true, 0.25, 0.3, 0.6, 0.97, 5000, 12.5, 3})})},
          {"overall", overall}, {"per_class", {{"A0", overall}}},
          {"criteria", json::array({json::array({"mask_iou_mean >= 0.8", "mask_iou_mean", ">=", 0.8, "paper 003",
                                                 0.91, true, 0.0, nullptr})})},
          {"passed", true}, {"thumbnails", json::array({{{"part", "A0"}, {"png_base64", "iVBORw0KGgo="}}})},
          {"wall_s", 2.25}, {"case_json", {{"name", name}, {"passed", true}, {"images", images}}}};
}

TEST(DatasetCellSeedFile, CaseResultsRoundTripExactly) {
  const std::unique_ptr<Scenario> scenario =
      MakeDatasetCellSystem()->Load(std::string(TESTBED_SOURCE_DIR) + "/scenarios/dataset_cell/fault_sensitivity.yaml");
  std::unique_ptr<SeedResult> a = scenario->LoadSeed(SavedCase("baseline"));
  a->record.seed = 1;
  a->record.completed = true;
  a->record.metrics = {{"mask_iou_mean", 0.91}};
  SeedResult threw;
  threw.record.seed = 2;
  threw.record.failure_reason = "IK failed";
  EXPECT_EQ(scenario->SaveSeed(*a), SavedCase("baseline"));  // nothing lost on the way in
  const auto pooled = scenario->PoolSeeds({a.get()});
  EXPECT_EQ(pooled.at("baseline.mask_iou_mean"), 0.91);
  EXPECT_TRUE(std::isnan(pooled.at("baseline.trans_err_refined_mm_max")));
  test_support::ExpectSeedResultsRoundTrip(*scenario, {a.get(), &threw}, "dataset_cell");
}

}  // namespace
}  // namespace scenarios
