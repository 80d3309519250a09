#include "perception/box_iou.h"
#include "perception/sort_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace perception {
namespace {

BoxDetection Box(const std::string& cls, double cx, double cy, double w, double h, double score = 0.9) {
  return {cls, score, cx - 0.5 * w, cy - 0.5 * h, w, h};
}

const SortTrack* FindId(const std::vector<SortTrack>& tracks, int id) {
  for (const SortTrack& t : tracks)
    if (t.id == id) return &t;
  return nullptr;
}

TEST(SortTracker, TwoObjectsMovingAtConstantVelocityKeepTheirIds) {
  SortTracker tracker;
  std::map<int, int> object_of_id;  // track id -> object index, from detection_index
  for (int k = 0; k < 40; ++k) {
    const BoxDetection a = Box("door", 100.0 + 5.0 * k, 200.0, 80.0, 200.0);
    const BoxDetection b = Box("door", 400.0 - 3.0 * k, 220.0 + 1.0 * k, 70.0, 180.0);
    const bool swap = k % 2 == 1;  // detector order must not matter
    const std::vector<BoxDetection> dets = swap ? std::vector<BoxDetection>{b, a} : std::vector<BoxDetection>{a, b};
    const std::vector<SortTrack> out = tracker.Update(dets);
    ASSERT_EQ(out.size(), 2u) << "frame " << k;  // frames 1..3 by the warm-up rule, then confirmed
    for (const SortTrack& t : out) {
      ASSERT_GE(t.detection_index, 0);
      const int object = (t.detection_index == 0) != swap ? 0 : 1;
      if (k == 0) object_of_id[t.id] = object;
      EXPECT_EQ(object_of_id.at(t.id), object) << "frame " << k << " id " << t.id;
      EXPECT_EQ(t.confirmed, k >= 2);
      EXPECT_EQ(t.hits, k + 1);
      EXPECT_EQ(t.age_since_update, 0);
    }
  }
  EXPECT_EQ(object_of_id.size(), 2u);
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_EQ(tracker.tracks()[0].id, 1);
  EXPECT_EQ(tracker.tracks()[1].id, 2);
  // The filtered box follows the detection closely once the velocity is learned.
  const SortTrack& a = tracker.tracks()[object_of_id.at(1) == 0 ? 0 : 1];
  const BoxDetection last_a = Box("door", 100.0 + 5.0 * 39, 200.0, 80.0, 200.0);
  EXPECT_NEAR(a.box.x, last_a.x, 0.5);
  EXPECT_NEAR(a.box.y, last_a.y, 0.5);
  EXPECT_NEAR(a.box.width, last_a.width, 0.5);
  EXPECT_NEAR(a.box.height, last_a.height, 0.5);
  EXPECT_EQ(a.box.class_name, "door");
}

TEST(SortTracker, SameClassBoxesCrossingPathsKeepTheirIds) {
  // Two handles sliding past each other (the wheelchair turning past two doors): at the crossing their
  // boxes overlap by IoU ~0.7, but the velocity-predicted boxes still tell them apart.
  SortTracker tracker;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::map<int, int> object_of_id;
  for (int k = 0; k < 41; ++k) {
    const BoxDetection dets[2] = {Box("handle", 100.0 + 6.0 * k + noise(rng), 200.0 + noise(rng), 40.0, 80.0),
                                  Box("handle", 340.0 - 6.0 * k + noise(rng), 210.0 + noise(rng), 40.0, 80.0)};
    const std::vector<SortTrack> out = tracker.Update({dets[0], dets[1]});
    ASSERT_EQ(out.size(), 2u) << "frame " << k;
    for (const SortTrack& t : out) {
      if (k == 0) object_of_id[t.id] = t.detection_index;
      ASSERT_TRUE(object_of_id.count(t.id)) << "new id " << t.id << " at frame " << k;
      EXPECT_EQ(object_of_id.at(t.id), t.detection_index) << "identity switch at frame " << k;
    }
    if (k == 20) {
      EXPECT_GT(BoxIoU(dets[0], dets[1]), 0.6);  // they do overlap at the crossing
    }
  }
  EXPECT_EQ(tracker.tracks().size(), 2u);
}

// One door moving at 4 px/frame, detected for 10 frames, missed for `gap` frames, then detected again.
// Returns the ids the tracker reports after the gap.
std::vector<int> IdsAfterGap(int gap, int max_age, int* id_before) {
  SortConfig config;
  config.max_age = max_age;
  SortTracker tracker(config);
  const auto det = [](int k) { return Box("door", 150.0 + 4.0 * k, 240.0, 60.0, 120.0); };
  int k = 0;
  for (; k < 10; ++k) tracker.Update({det(k)});
  *id_before = tracker.tracks().at(0).id;
  for (int missed = 1; missed <= gap; ++missed, ++k) {
    EXPECT_TRUE(tracker.Update({}).empty()) << "a coasting track is not reported";
    if (missed <= max_age) {
      EXPECT_EQ(tracker.tracks().size(), 1u);
      EXPECT_EQ(tracker.tracks().at(0).age_since_update, missed);
      EXPECT_EQ(tracker.tracks().at(0).detection_index, -1);
    } else {
      EXPECT_TRUE(tracker.tracks().empty()) << "deleted after more than max_age misses";
    }
  }
  std::vector<int> ids;
  for (int again = 0; again < 5; ++again, ++k) {
    for (const SortTrack& t : tracker.Update({det(k)})) ids.push_back(t.id);
  }
  return ids;
}

TEST(SortTracker, GapUpToMaxAgeKeepsTheIdLongerFragments) {
  int before = 0;
  // Gap shorter than max_age, and equal to it: the constant-velocity prediction re-acquires the door and
  // the (already confirmed) track is reported on its first frame back.
  for (int gap : {2, 3}) {
    const std::vector<int> ids = IdsAfterGap(gap, 3, &before);
    EXPECT_EQ(ids, std::vector<int>(5, before)) << "gap " << gap;
  }
  // One frame more: the track was deleted, the door comes back as a new id, reported once it has min_hits.
  const std::vector<int> ids = IdsAfterGap(4, 3, &before);
  EXPECT_EQ(ids, std::vector<int>(3, before + 1));
  // Default max_age = 1: a single missed frame is bridged, two are not.
  EXPECT_EQ(IdsAfterGap(1, 1, &before), std::vector<int>(5, before));
  EXPECT_EQ(IdsAfterGap(2, 1, &before), std::vector<int>(3, before + 1));
}

TEST(SortTracker, ClassAwareKeepsADoorBoxOffAHandleTrack) {
  const BoxDetection door = Box("door", 300.0, 240.0, 50.0, 60.0);
  BoxDetection handle = door;
  handle.class_name = "handle";
  for (bool class_aware : {true, false}) {
    SortConfig config;
    config.class_aware = class_aware;
    SortTracker tracker(config);
    for (int k = 0; k < 5; ++k) tracker.Update({handle});
    const int handle_id = tracker.tracks().at(0).id;
    // Same box, now labelled door.
    tracker.Update({door});
    if (class_aware) {
      ASSERT_EQ(tracker.tracks().size(), 2u);
      EXPECT_EQ(tracker.tracks()[0].id, handle_id);
      EXPECT_EQ(tracker.tracks()[0].class_name, "handle");
      EXPECT_EQ(tracker.tracks()[0].age_since_update, 1);
      EXPECT_EQ(tracker.tracks()[1].class_name, "door");
      EXPECT_EQ(tracker.tracks()[1].detection_index, 0);
    } else {
      ASSERT_EQ(tracker.tracks().size(), 1u);
      EXPECT_EQ(tracker.tracks()[0].id, handle_id);
      EXPECT_EQ(tracker.tracks()[0].class_name, "door");  // follows the last matched detection
      EXPECT_EQ(tracker.tracks()[0].hits, 6);
    }
  }
  // With both present each box goes to its own class's track, whatever the detection order.
  SortTracker tracker;
  for (int k = 0; k < 4; ++k) tracker.Update({handle, door});
  const std::vector<SortTrack> out = tracker.Update({door, handle});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].class_name, "handle");
  EXPECT_EQ(out[0].detection_index, 1);
  EXPECT_EQ(out[1].class_name, "door");
  EXPECT_EQ(out[1].detection_index, 0);
}

TEST(SortTracker, MinHitsDelaysConfirmation) {
  SortConfig config;
  config.min_hits = 4;
  SortTracker tracker(config);
  const BoxDetection first = Box("door", 100.0, 200.0, 80.0, 200.0);
  const BoxDetection late = Box("door", 500.0, 200.0, 80.0, 200.0);
  for (int k = 0; k < 12; ++k) {
    std::vector<BoxDetection> dets{first};
    if (k >= 6) dets.push_back(late);
    const std::vector<SortTrack> out = tracker.Update(dets);
    // The first object is reported from frame 1 (SORT's warm-up: frame_count <= min_hits) though it is
    // only confirmed at its 4th hit.
    const SortTrack* a = FindId(out, 1);
    ASSERT_NE(a, nullptr) << "frame " << k;
    EXPECT_EQ(a->confirmed, k >= 3);
    // The late object is tracked at once but reported only from its 4th detection (frame 9).
    if (k >= 6) {
      ASSERT_EQ(tracker.tracks().size(), 2u);
      EXPECT_EQ(tracker.tracks()[1].hits, k - 5);
    }
    EXPECT_EQ(FindId(out, 2) != nullptr, k >= 9) << "frame " << k;
    if (k >= 9) {
      EXPECT_TRUE(FindId(out, 2)->confirmed);
    }
  }
}

TEST(SortTracker, IdsAreNeverReused) {
  SortTracker tracker;
  std::set<int> seen;
  int last_new = 0;
  const auto record = [&] {
    for (const SortTrack& t : tracker.tracks()) {
      if (seen.insert(t.id).second) {
        EXPECT_GT(t.id, last_new) << "ids increase";
        last_new = t.id;
      }
    }
  };
  // Objects that come and go at the same place: each comeback after its track died is a new id.
  for (int round = 0; round < 8; ++round) {
    for (int k = 0; k < 4; ++k) {
      tracker.Update({Box("door", 200.0, 200.0, 80.0, 200.0), Box("handle", 230.0, 210.0, 12.0, 8.0)});
      record();
    }
    for (int k = 0; k < 2; ++k) tracker.Update({});  // more than max_age = 1
    EXPECT_TRUE(tracker.tracks().empty());
    if (round == 4) tracker.Reset();
  }
  EXPECT_EQ(seen.size(), 16u);
  EXPECT_EQ(*seen.begin(), 1);
  EXPECT_EQ(*seen.rbegin(), 16);
}

TEST(SortTracker, FilterUsesSortsNoiseMatrices) {
  // One correction after birth, by hand from SORT's matrices: after the prediction the position and area
  // variances are 10 + 1e4 + 1 (P0 + velocity + Q) and the aspect ratio's 10 + 1; R = (1, 1, 10, 10).
  SortTracker tracker;
  const BoxDetection b0 = Box("door", 100.0, 200.0, 40.0, 100.0);
  const BoxDetection b1 = Box("door", 104.0, 202.0, 44.0, 99.0);
  tracker.Update({b0});
  tracker.Update({b1});
  const BoxDetection f = tracker.tracks().at(0).box;  // a copy: the next Update overwrites the track
  const double k_pos = 10011.0 / 10012.0, k_area = 10011.0 / 10021.0, k_ratio = 11.0 / 21.0;
  const double s = 4000.0 + k_area * (44.0 * 99.0 - 4000.0);
  const double r = 0.4 + k_ratio * (44.0 / 99.0 - 0.4);
  EXPECT_NEAR(f.x + 0.5 * f.width, 100.0 + 4.0 * k_pos, 1e-9);
  EXPECT_NEAR(f.y + 0.5 * f.height, 200.0 + 2.0 * k_pos, 1e-9);
  EXPECT_NEAR(f.width, std::sqrt(s * r), 1e-9);
  EXPECT_NEAR(f.height, s / std::sqrt(s * r), 1e-9);
  // The prediction then moves the box by the learned velocity, 4 * 1e4 / 10012 px per frame.
  tracker.Update({});
  const BoxDetection& p = tracker.tracks().at(0).box;
  EXPECT_NEAR(p.x + 0.5 * p.width - (f.x + 0.5 * f.width), 4.0 * 1e4 / 10012.0, 1e-9);
}

TEST(SortTracker, RejectsBadConfigAndDetections) {
  const auto message = [](SortConfig c) {
    try {
      SortTracker tracker(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SortConfig c;
  c.iou_threshold = 0.0;
  EXPECT_NE(message(c).find("iou_threshold"), std::string::npos);
  c = {};
  c.max_age = -1;
  EXPECT_NE(message(c).find("max_age"), std::string::npos);
  c = {};
  c.min_hits = -1;
  EXPECT_NE(message(c).find("min_hits"), std::string::npos);
  SortTracker tracker;
  EXPECT_THROW(tracker.Update({Box("door", 10.0, 10.0, 0.0, 5.0)}), std::invalid_argument);
  EXPECT_THROW(tracker.Update({Box("door", std::nan(""), 10.0, 5.0, 5.0)}), std::invalid_argument);
  EXPECT_EQ(tracker.frame_count(), 0) << "a rejected frame does not count";
}

}  // namespace
}  // namespace perception
