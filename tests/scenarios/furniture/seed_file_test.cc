// Furniture's SaveSeed / LoadSeed on two real seeds of a tiny scenario (1 s, 64 x 48 camera): saved, loaded and
// saved again is the same JSON; pooling and report.html from the loaded results equal those from the originals.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenarios/furniture/system.h"
#include "sim/offscreen_renderer.h"
#include "test_support/seed_round_trip.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;

TEST(FurnitureSeedFile, RealSeedsRoundTripExactly) {
  const fs::path dir = fs::path(::testing::TempDir()) / "furniture_seed_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string src = TESTBED_SOURCE_DIR;
  std::ofstream(dir / "tiny.yaml") << "kind: furniture\nname: test/seed_file\nscene: " << src
                                   << "/scenes/living_room.xml\nmodels_dir: " << src << "/models\n"
                                   << R"(duration_s: 1
seeds: 2
camera: {name: kinect, width: 64, height: 48}
control: {controller: translate_then_rotate}
robots:
  - name: bot
    model: omnibot
    carries: {name: chair, model: chair}
    start: {x: 0, y: 0, yaw_deg: 0}
    goal: {x: 0.5, y: 0, yaw_deg: 0}
criteria:
  - {metric: success_rate, op: ">=", threshold: 0}
)";
  const std::unique_ptr<Scenario> scenario = MakeFurnitureSystem()->Load((dir / "tiny.yaml").string());
  sim::GlContext gl(sim::GlBackend::kOsmesa, 640, 480);
  RunContext context;
  context.gl = &gl;
  scenario->Prepare(context);
  std::vector<std::unique_ptr<SeedResult>> results;
  std::vector<const SeedResult*> ptrs;
  for (int seed : {1, 2}) {
    SeedContext s;
    s.seed = seed;
    s.staging = dir;
    results.push_back(scenario->RunSeed(s));
    results.back()->record.seed = seed;
    ASSERT_TRUE(results.back()->record.completed) << results.back()->record.failure_reason;
    ptrs.push_back(results.back().get());
  }
  auto threw = std::make_unique<SeedResult>();  // a seed that threw: the core's record alone
  threw->record.seed = 3;
  threw->record.failure_reason = "map::at";
  ptrs.push_back(threw.get());
  const nlohmann::json saved = scenario->SaveSeed(*ptrs[0]);
  ASSERT_GE(saved["objects"].size(), 1u);
  EXPECT_GT(saved["objects"][0]["t"].size(), 10u);  // the trajectories travel, not just the record
  test_support::ExpectSeedResultsRoundTrip(*scenario, ptrs, "furniture");
}

}  // namespace
}  // namespace scenarios
