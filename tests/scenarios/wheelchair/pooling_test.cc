// How the wheelchair's figures pool over seeds (scenarios/wheelchair/runner.h, PoolWheelchairMetrics and
// PoolWheelchairMot) on two hand-built seeds: detection counts over every frame of every seed, tracking per seed
// (an identity must not chain from one seed into the next) with the counts added, map counts added, and nothing of
// the per-seed figures (approach, drift), which the core pools by the catalogue.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scenarios/wheelchair/runner.h"
#include "scenarios/wheelchair/scoring.h"

namespace scenarios {
namespace {

perception::BoxDetection Box(const std::string& cls, double x) { return {cls, 0.9, x, 10.0, 40.0, 100.0}; }

TruthBox Truth(int id, const std::string& cls, double x) { return {id, cls, Box(cls, x), 3.0}; }

// A seed of `frames` frames with one door (object 0) at x = 100, detected in every frame but the last and tracked
// by track `track_id`; `false_door` adds a detection of nothing in the first frame.
WheelchairSeedResult Seed(int seed, int frames, int track_id, bool false_door) {
  WheelchairSeedResult s;
  s.record.seed = seed;
  s.record.completed = true;
  for (int f = 0; f < frames; ++f) {
    DetectionFrame df;
    MotFrame mf;
    df.truth.push_back(Truth(0, "door", 100));
    if (f + 1 < frames) {
      df.detections.push_back(Box("door", 101));
      mf.hypotheses.push_back({track_id, "door", Box("door", 101)});
    }
    if (f == 0 && false_door) df.detections.push_back(Box("door", 400));
    mf.truth = df.truth;
    s.detection_frames.push_back(df);
    s.mot_frames.push_back(mf);
  }
  s.map.expected = 1;
  s.map.missed = 0;
  s.map.phantoms = false_door ? 1 : 0;
  s.map_phantoms_by_class = {{"door", s.map.phantoms}, {"handle", 0}};
  s.record.metrics["approach_success_rate"] = 1.0;
  return s;
}

TEST(WheelchairPooling, DetectionsPoolOverEveryFrameOfEverySeed) {
  const WheelchairSeedResult a = Seed(1, 4, 7, true), b = Seed(2, 6, 7, false);
  const auto m = PoolWheelchairMetrics({&a, &b});
  // Truths 4 + 6 = 10, true positives 3 + 5 = 8, detections 3 + 1 + 5 = 9.
  EXPECT_DOUBLE_EQ(m.at("door_recall"), 8.0 / 10.0);
  EXPECT_DOUBLE_EQ(m.at("door_precision"), 8.0 / 9.0);
  EXPECT_DOUBLE_EQ(m.at("door_detections"), 9.0);
  // Not the mean of the seeds' precisions (3/4 and 5/5).
  EXPECT_NE(m.at("door_precision"), (3.0 / 4.0 + 1.0) / 2.0);
  // Map counts add up.
  EXPECT_DOUBLE_EQ(m.at("map_expected"), 2.0);
  EXPECT_DOUBLE_EQ(m.at("map_phantoms"), 1.0);
  EXPECT_DOUBLE_EQ(m.at("door_map_phantoms"), 1.0);
  // Per-seed figures are the core's to pool (by the catalogue), not this function's.
  EXPECT_EQ(m.count("approach_success_rate"), 0u);
  for (const auto& [name, value] : m) {
    const MetricSpec* spec = WheelchairMetrics().Find(name);
    ASSERT_NE(spec, nullptr) << name;
    EXPECT_EQ(spec->pooling, Pooling::kPooled) << name;
  }
}

TEST(WheelchairPooling, TrackingIsScoredPerSeedAndTheCountsAdded) {
  // Each seed misses its last frame.
  const WheelchairSeedResult a = Seed(1, 4, 7, false), b = Seed(2, 6, 7, false);
  const MotStats pooled = PoolWheelchairMot({&a, &b}, "");
  const MotStats sa = ScoreMot(a.mot_frames), sb = ScoreMot(b.mot_frames);
  EXPECT_EQ(pooled.truths, sa.truths + sb.truths);
  EXPECT_EQ(pooled.misses, 2);
  EXPECT_EQ(pooled.id_switches, 0);
  EXPECT_DOUBLE_EQ(pooled.mota, 1.0 - 2.0 / 10.0);
  // Another track id in the second seed is no switch: identities do not chain across seeds. Scored as one
  // sequence, the object would switch from track 7 to track 9.
  const WheelchairSeedResult c = Seed(2, 6, 9, false);
  EXPECT_EQ(PoolWheelchairMot({&a, &c}, "").id_switches, 0);
  std::vector<MotFrame> chained = a.mot_frames;
  chained.insert(chained.end(), c.mot_frames.begin(), c.mot_frames.end());
  EXPECT_EQ(ScoreMot(chained).id_switches, 1);
  // And the pooled metrics carry the same figures.
  const auto m = PoolWheelchairMetrics({&a, &c});
  EXPECT_DOUBLE_EQ(m.at("mota"), 0.8);
  EXPECT_DOUBLE_EQ(m.at("door_mota"), 0.8);
  EXPECT_DOUBLE_EQ(m.at("id_switches"), 0.0);
  EXPECT_TRUE(std::isfinite(m.at("idf1")));
}

}  // namespace
}  // namespace scenarios
