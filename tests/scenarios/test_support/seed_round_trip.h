// What every system's SaveSeed / LoadSeed must give (issue 12): a result saved, loaded and saved again is the same
// JSON, and pooling and the report from the loaded results equal those from the originals, so that a merge of shards
// reports exactly what one process would have.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/core/output_dir.h"
#include "scenarios/core/scenario_system.h"
#include "scenarios/core/seed_files.h"
#include "test_support/scenario_output_files.h"

namespace scenarios::test_support {

inline void ExpectSeedResultsRoundTrip(const Scenario& scenario, const std::vector<const SeedResult*>& originals,
                                       const std::string& scratch_name) {
  namespace fs = std::filesystem;
  std::vector<std::unique_ptr<SeedResult>> loaded;
  std::vector<const SeedResult*> loaded_ptrs, originals_completed, loaded_completed;
  for (const SeedResult* r : originals) {
    const std::string saved = SeedResultToJson(scenario, *r).dump();
    loaded.push_back(SeedResultFromJson(scenario, nlohmann::json::parse(saved)));
    EXPECT_EQ(SeedResultToJson(scenario, *loaded.back()).dump(), saved) << "seed " << r->record.seed;
    loaded_ptrs.push_back(loaded.back().get());
    if (r->record.completed) {
      originals_completed.push_back(r);
      loaded_completed.push_back(loaded.back().get());
    }
  }
  const std::map<std::string, double> a = scenario.PoolSeeds(originals_completed), b = scenario.PoolSeeds(loaded_completed);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [k, v] : a) {
    ASSERT_TRUE(b.count(k)) << k;
    if (std::isnan(v)) {
      EXPECT_TRUE(std::isnan(b.at(k))) << k;
    } else {
      EXPECT_EQ(v, b.at(k)) << k;
    }
  }
  ScenarioSummary summary;
  summary.kind = scenario.info().kind;
  summary.scenario_name = scenario.info().name;
  summary.metrics = a;
  summary.passed = true;
  summary.wall_s = 1.5;
  const fs::path root = fs::path(::testing::TempDir()) / ("seed_round_trip_" + scratch_name);
  fs::remove_all(root);
  OutputDir from_originals(root / "originals"), from_loaded(root / "loaded");
  scenario.WriteReport(summary, originals, from_originals);
  scenario.WriteReport(summary, loaded_ptrs, from_loaded);
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(from_originals.staging())) {
    if (!e.is_regular_file()) continue;
    ++files;
    const fs::path rel = fs::relative(e.path(), from_originals.staging());
    ASSERT_TRUE(fs::exists(from_loaded.staging() / rel)) << rel;
    EXPECT_TRUE(ReadFile(e.path().string()) == ReadFile((from_loaded.staging() / rel).string())) << rel << " differs";
  }
  EXPECT_GT(files, 0u) << "the report wrote nothing";
}

}  // namespace scenarios::test_support
