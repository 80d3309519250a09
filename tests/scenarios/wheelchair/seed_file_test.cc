// Wheelchair's SaveSeed / LoadSeed on synthetic seeds (detection and MOT frames, depth samples with NaN, a map score,
// trajectories): saved, loaded and saved again is the same JSON; the pooled detection, depth, MOT and map metrics and
// the report (wheelchair.json, report.html, seqmap) from the loaded results equal those from the originals.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/wheelchair/runner.h"
#include "scenarios/wheelchair/system.h"
#include "test_support/seed_round_trip.h"

namespace scenarios {
namespace {

perception::BoxDetection Box(const std::string& c, double x, double score = 1.0) {
  perception::BoxDetection b;
  b.class_name = c;
  b.score = score;
  b.x = x;
  b.y = 10.0 / 3.0;
  b.width = 40.1;
  b.height = 80.7;
  return b;
}

std::unique_ptr<WheelchairSeedResult> Synthetic(int seed) {
  auto r = std::make_unique<WheelchairSeedResult>();
  r->record.seed = seed;
  r->record.completed = true;
  r->record.metrics = {{"door_precision", 0.9}, {"depth_median_cm", 15.0 + seed / 7.0}};
  for (int f = 0; f < 5; ++f) {
    DetectionFrame d;
    d.truth.push_back({1, "door", Box("door", 100 + f * 0.1), 3.0 + f / 3.0});
    d.truth.push_back({2, "handle", Box("handle", 140), 3.2});
    d.detections.push_back(Box("door", 101 + f * 0.37, 0.8));
    if (f % 2) d.detections.push_back(Box("handle", 300, 0.6));
    r->detection_frames.push_back(d);
    MotFrame m;
    m.truth = d.truth;
    m.hypotheses.push_back({7 + (f > 2), "door", Box("door", 100.5 + f * 0.2)});
    r->mot_frames.push_back(m);
    r->depth_samples.push_back({"door", 3.0 + f / 3.0, f == 2 ? NAN : 3.1 + f / 9.0, 3.05 + f / 11.0, seed, f / 15.0});
    r->t.push_back(f / 15.0);
    r->truth.push_back({f * 0.1, 0.01 * seed, 0.3});
    r->t265.push_back({f * 0.1 + 1e-3, 0.0, 0.31});
    r->wheel.push_back({f * 0.11, -1e-17, -0.29});
  }
  r->mot_sequences = {"seed" + std::to_string(seed) + "-door"};
  MapObjectError e;
  e.name = "door_1";
  e.class_name = "door";
  e.mapped = true;
  e.entry_id = 4;
  e.error_m = 0.123456789;
  e.horizontal_error_m = 0.1;
  r->map.objects = {e, MapObjectError{"handle_1", "handle", true, false, -1, NAN, NAN}};
  r->map.phantom_entry_ids = {9};
  r->map.expected = 2;
  r->map.mapped_expected = 1;
  r->map.missed = 1;
  r->map.phantoms = 1;
  r->map.error_mean_m = {{"door", 0.123456789}, {"handle", NAN}};
  r->map.error_max_m = {{"door", 0.123456789}, {"handle", NAN}};
  r->map_phantoms_by_class = {{"handle", 1}};
  r->report = {{"seed", seed}, {"completed", true}, {"metrics", {{"x", 0.1}}}};
  return r;
}

TEST(WheelchairSeedFile, SyntheticSeedsRoundTripExactly) {
  const std::unique_ptr<Scenario> scenario =
      MakeWheelchairSystem()->Load(std::string(TESTBED_SOURCE_DIR) + "/scenarios/wheelchair/door_arc.yaml");
  const auto a = Synthetic(1), b = Synthetic(2);
  SeedResult threw;
  threw.record.seed = 3;
  threw.record.failure_reason = "physics instability";
  const nlohmann::json saved = scenario->SaveSeed(*a);
  EXPECT_TRUE(saved["depth_samples"][2][2].is_null());  // NaN as null
  const auto back = scenario->LoadSeed(saved);
  EXPECT_TRUE(std::isnan(dynamic_cast<const WheelchairSeedResult&>(*back).depth_samples[2].median_m));
  EXPECT_EQ(dynamic_cast<const WheelchairSeedResult&>(*back).depth_samples[1].median_m, a->depth_samples[1].median_m);
  EXPECT_FALSE(scenario->PoolSeeds({a.get(), b.get()}).empty());
  test_support::ExpectSeedResultsRoundTrip(*scenario, {a.get(), b.get(), &threw}, "wheelchair");
}

}  // namespace
}  // namespace scenarios
