#include "perception/constant_velocity_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace perception {
namespace {

constexpr double kDt = 1.0 / 15.0;  // Kinect frame rate

PoseMeasurement Measure(const std::string& cls, double x, double y, double yaw, double score = 0.9) {
  return {cls, score, {x, y, common::WrapAngle(yaw)}};
}

TEST(ConstantVelocityTracker, ConvergesOnMovingObjectAndConfirms) {
  ConstantVelocityTracker tracker;
  std::mt19937 rng(1);
  std::normal_distribution<double> nxy(0.0, 0.02), nyaw(0.0, 0.04);
  const double vx = 0.2, vy = -0.1, w = 0.1;
  for (int k = 0; k < 75; ++k) {  // 5 s
    const double t = k * kDt;
    const auto& tracks = tracker.Update(
        t, {Measure("chair", 1.0 + vx * t + nxy(rng), 2.0 + vy * t + nxy(rng), 0.3 + w * t + nyaw(rng))});
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_EQ(tracks[0].confirmed, k >= 2) << "frame " << k;
    EXPECT_EQ(tracks[0].hits, k + 1);
  }
  const Track& track = tracker.tracks()[0];
  const double t = 74 * kDt;
  EXPECT_EQ(track.class_name, "chair");
  EXPECT_NEAR(track.pose.x, 1.0 + vx * t, 0.02);
  EXPECT_NEAR(track.pose.y, 2.0 + vy * t, 0.02);
  EXPECT_NEAR(track.pose.yaw, 0.3 + w * t, 0.03);
  EXPECT_NEAR(track.vx, vx, 0.04);
  EXPECT_NEAR(track.vy, vy, 0.04);
  EXPECT_NEAR(track.yaw_rate, w, 0.08);
}

TEST(ConstantVelocityTracker, KeepsTrackThroughThreeSecondOcclusion) {
  ConstantVelocityTracker tracker;
  // Pushed at 0.3 m/s, then hidden for 3 s, during which it stops after 1 s: the prediction overshoots
  // by 0.6 m, beyond the base gate, so only the gate grown with the unseen time re-acquires it.
  auto x_at = [](double t) { return t < 3.0 ? 0.3 * t : 0.9 + 0.3 * std::min(t - 3.0, 1.0); };
  int k = 0;
  for (; k * kDt < 3.0; ++k) tracker.Update(k * kDt, {Measure("table", x_at(k * kDt), 1.0, 0.0)});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const int id = tracker.tracks()[0].id;
  const double x_before = tracker.tracks()[0].pose.x;
  for (int gap = 0; gap < 45; ++gap, ++k) {
    const auto& tracks = tracker.Update(k * kDt, {});
    ASSERT_EQ(tracks.size(), 1u) << "deleted during the occlusion";
    EXPECT_EQ(tracks[0].missed_frames, gap + 1);
  }
  // The unmatched track reports its constant-velocity prediction.
  EXPECT_NEAR(tracker.tracks()[0].pose.x - x_before, 0.3 * 45 * kDt, 0.1);
  for (int again = 0; again < 10; ++again, ++k) {
    const auto& tracks = tracker.Update(k * kDt, {Measure("table", x_at(k * kDt), 1.0, 0.0)});
    ASSERT_EQ(tracks.size(), 1u) << "re-acquisition frame " << again;
    EXPECT_EQ(tracks[0].id, id);
    EXPECT_EQ(tracks[0].missed_frames, 0);
  }
}

TEST(ConstantVelocityTracker, YawCrossingPiStaysSmoothWithoutNewTrack) {
  ConstantVelocityTracker tracker;
  // Noisy yaw, so near +-pi the measurement and the prediction often sit on opposite sides of the cut.
  std::mt19937 rng(2);
  std::normal_distribution<double> nyaw(0.0, 0.03);
  const double w = 0.5;  // rad/s, from 2.6 rad through +pi to about -2.5 rad
  double previous_yaw = 0.0;
  int id = -1;
  for (int k = 0; k < 60; ++k) {
    const double t = k * kDt, yaw_true = 2.6 + w * t;
    const auto& tracks = tracker.Update(t, {Measure("chair", 1.0, 1.0, yaw_true + nyaw(rng))});
    ASSERT_EQ(tracks.size(), 1u) << "frame " << k;
    const Track& track = tracks[0];
    if (k == 0) id = track.id;
    EXPECT_EQ(track.id, id);
    EXPECT_GT(track.pose.yaw, -common::kPi);
    EXPECT_LE(track.pose.yaw, common::kPi);
    if (k > 0) {
      EXPECT_LT(std::abs(common::AngleDiff(track.pose.yaw, previous_yaw)), 0.1) << "frame " << k;
    }
    if (k > 10) {
      EXPECT_LT(std::abs(common::AngleDiff(track.pose.yaw, yaw_true)), 0.06) << "frame " << k;
    }
    previous_yaw = track.pose.yaw;
  }
  ASSERT_GT(2.6 + w * 59 * kDt, common::kPi + 1.0);  // the truth did wrap, well past pi
  EXPECT_NEAR(tracker.tracks()[0].yaw_rate, w, 0.15);
}

TEST(ConstantVelocityTracker, StationaryAtPiStaysWrapped) {
  // Facing backwards: noisy measurements land on both sides of the cut, and so do the corrections.
  ConstantVelocityTracker tracker;
  std::mt19937 rng(4);
  std::normal_distribution<double> nyaw(0.0, 0.03);
  for (int k = 0; k < 100; ++k) {
    const auto& tracks = tracker.Update(k * kDt, {Measure("sofa", 2.0, 0.5, common::kPi + nyaw(rng))});
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_GT(tracks[0].pose.yaw, -common::kPi) << "frame " << k;
    EXPECT_LE(tracks[0].pose.yaw, common::kPi) << "frame " << k;
    EXPECT_LT(std::abs(common::AngleDiff(tracks[0].pose.yaw, common::kPi)), 0.05) << "frame " << k;
  }
}

TEST(ConstantVelocityTracker, CrossingObjectsKeepDistinctIds) {
  // Opposite lanes 6 cm apart at 5 Hz: each step moves 0.1 m, so near the crossing a measurement is
  // closer to the other object's last position than to its own; only the prediction keeps them apart.
  ConstantVelocityTracker tracker;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 0.003);
  const double dt = 0.2, v = 0.5;
  int id_a = -1, id_b = -1;
  for (int k = 0; k <= 40; ++k) {
    const double t = k * dt;
    const PoseMeasurement a = Measure("chair", -2.0 + v * t + n(rng), 0.0 + n(rng), 0.0);
    const PoseMeasurement b = Measure("chair", 2.0 - v * t + n(rng), 0.06 + n(rng), common::kPi);
    const auto& tracks =
        tracker.Update(t, k % 2 ? std::vector<PoseMeasurement>{a, b} : std::vector<PoseMeasurement>{b, a});
    ASSERT_EQ(tracks.size(), 2u) << "frame " << k;
    if (k == 0) {
      const bool a_first = std::abs(tracks[0].pose.y) < 0.03;
      id_a = tracks[a_first ? 0 : 1].id;
      id_b = tracks[a_first ? 1 : 0].id;
      ASSERT_NE(id_a, id_b);
    }
    for (const Track& track : tracks) {
      const PoseMeasurement& own = track.id == id_a ? a : b;
      ASSERT_TRUE(track.id == id_a || track.id == id_b);
      EXPECT_LT(std::hypot(track.pose.x - own.pose.x, track.pose.y - own.pose.y), 0.03)
          << "frame " << k << ": track " << track.id << " swapped";
    }
  }
}

TEST(ConstantVelocityTracker, DeletesAfterMaxMissedFrames) {
  TrackerConfig config;
  config.max_missed_frames = 60;
  ConstantVelocityTracker tracker(config);
  for (int k = 0; k < 5; ++k) tracker.Update(k * kDt, {Measure("sofa", 0.0, 0.0, 0.0)});
  int k = 5;
  for (int miss = 1; miss <= 60; ++miss, ++k) ASSERT_EQ(tracker.Update(k * kDt, {}).size(), 1u) << miss;
  EXPECT_TRUE(tracker.Update(k * kDt, {}).empty());
}

TEST(ConstantVelocityTracker, BirthsOnlyAboveScoreThresholdAndWeakMeasurementsStillUpdate) {
  ConstantVelocityTracker tracker;  // birth_min_score = 0.5
  EXPECT_TRUE(tracker.Update(0.0, {Measure("chair", 1.0, 1.0, 0.0, 0.45)}).empty());
  ASSERT_EQ(tracker.Update(kDt, {Measure("chair", 1.0, 1.0, 0.0, 0.5)}).size(), 1u);
  const auto& tracks =
      tracker.Update(2 * kDt, {Measure("chair", 1.01, 1.0, 0.0, 0.2), Measure("chair", 4.0, 1.0, 0.0, 0.3)});
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].hits, 2);
  EXPECT_EQ(tracks[0].missed_frames, 0);
}

TEST(ConstantVelocityTracker, ClassIsMajorityVoteAndIdsIncrease) {
  TrackerConfig config;
  config.class_aware_association = false;  // let confused classes reach the track, so the vote decides
  ConstantVelocityTracker tracker(config);
  // Neither the first nor the last class is the majority.
  const char* classes[] = {"table", "chair", "chair", "chair", "table"};
  for (int k = 0; k < 5; ++k) tracker.Update(k * kDt, {Measure(classes[k], 0.0, 0.0, 0.0)});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].class_name, "chair");

  const int first = tracker.tracks()[0].id;
  tracker.Update(5 * kDt, {Measure("chair", 0.0, 0.0, 0.0), Measure("sofa", 3.0, 0.0, 0.0)});
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_GT(tracker.tracks()[1].id, first);
  EXPECT_EQ(tracker.tracks()[1].class_name, "sofa");
  tracker.Reset();
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(ConstantVelocityTracker, ClassAwareAssociationKeepsChairTrackOffPassingTable) {
  // A chair track goes unseen while a table is measured right where the chair was predicted.
  ConstantVelocityTracker tracker;
  for (int k = 0; k < 5; ++k) tracker.Update(k * kDt, {Measure("chair", 0.0, 0.0, 0.0)});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const int chair = tracker.tracks()[0].id;
  for (int k = 5; k < 10; ++k) tracker.Update(k * kDt, {Measure("table", 0.1, 0.0, 1.0)});
  ASSERT_EQ(tracker.tracks().size(), 2u);
  for (const auto& t : tracker.tracks()) {
    if (t.id == chair) {
      EXPECT_EQ(t.class_name, "chair");
      EXPECT_NEAR(t.pose.x, 0.0, 1e-6);  // never corrected by a table measurement
      EXPECT_EQ(t.missed_frames, 5);
    } else {
      EXPECT_EQ(t.class_name, "table");
    }
  }
}

TEST(ConstantVelocityTracker, YawGateRejectsWrongHeadingNearby) {
  ConstantVelocityTracker tracker;
  for (int k = 0; k < 5; ++k) tracker.Update(k * kDt, {Measure("chair", 0.0, 0.0, 0.0)});
  const int id = tracker.tracks()[0].id;
  // 0.1 m away but facing 2.5 rad off, one frame after the last update: another object, not this chair.
  tracker.Update(5 * kDt, {Measure("chair", 0.1, 0.0, 2.5)});
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_EQ(tracker.tracks()[0].id, id);
  EXPECT_EQ(tracker.tracks()[0].missed_frames, 1);
  EXPECT_NEAR(tracker.tracks()[0].pose.yaw, 0.0, 1e-6);
  // A modest heading change is accepted.
  tracker.Update(6 * kDt, {Measure("chair", 0.0, 0.0, 0.3)});
  EXPECT_EQ(tracker.tracks()[0].missed_frames, 0);
}

TEST(ConstantVelocityTracker, YawRateDecaysWhileCoastingButVelocityIsKept) {
  ConstantVelocityTracker tracker;
  // Turning at 0.4 rad/s while driving at 0.3 m/s along x.
  for (int k = 0; k < 60; ++k) {
    const double t = k * kDt;
    tracker.Update(t, {Measure("chair", 0.3 * t, 0.0, 0.4 * t)});
  }
  const double yaw_rate_seen = tracker.tracks()[0].yaw_rate;
  ASSERT_NEAR(yaw_rate_seen, 0.4, 0.05);
  const double t_last = 59 * kDt, x_last = tracker.tracks()[0].pose.x;
  // Three seconds unseen: the yaw rate has decayed (time constant 1 s), the linear velocity has not.
  for (int k = 1; k <= 45; ++k) tracker.Update(t_last + k * kDt, {});
  const Track& coasted = tracker.tracks()[0];
  EXPECT_LT(std::abs(coasted.yaw_rate), 0.1 * yaw_rate_seen);
  EXPECT_NEAR(coasted.vx, 0.3, 0.03);
  EXPECT_NEAR(coasted.pose.x, x_last + 0.3 * 3.0, 0.1);
  // Integrated over the occlusion, the heading moved by about rate * tau (0.4 rad), not rate * 3 s (1.2 rad).
  EXPECT_LT(common::AngleDiff(coasted.pose.yaw, 0.4 * t_last), 0.6);
}

TEST(ConstantVelocityTracker, PosesFromFewKeypointsCountLess) {
  auto pull = [](int inliers) {
    ConstantVelocityTracker tracker;
    for (int k = 0; k < 30; ++k) tracker.Update(k * kDt, {Measure("chair", 0.0, 0.0, 0.0)});
    PoseMeasurement m = Measure("chair", 0.2, 0.0, 0.0);
    m.num_inliers = inliers;
    tracker.Update(30 * kDt, {m});
    return tracker.tracks()[0].pose.x;
  };
  EXPECT_GT(pull(10), 1.5 * pull(4));  // a 4-keypoint pose moves the estimate much less than a 10-keypoint one
  EXPECT_DOUBLE_EQ(pull(0), pull(10));  // unknown support is treated as full quality
}

TEST(ConstantVelocityTracker, GateStopsGrowingAtGateMax) {
  TrackerConfig config;
  config.gate_max_m = 1.0;
  ConstantVelocityTracker tracker(config);
  for (int k = 0; k < 5; ++k) tracker.Update(k * kDt, {Measure("chair", 0.0, 0.0, 0.0)});
  const int id = tracker.tracks()[0].id;
  // After 3.5 s unseen the uncapped gate would be 0.3 + 0.5 * 3.5 = 2.05 m; 1.5 m away is beyond the cap.
  tracker.Update(4 * kDt + 3.5, {Measure("chair", 1.5, 0.0, 0.0)});
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_EQ(tracker.tracks()[0].id, id);
  EXPECT_EQ(tracker.tracks()[0].missed_frames, 1);
  // Within the cap it is re-acquired.
  tracker.Update(4 * kDt + 3.6, {Measure("chair", 0.8, 0.0, 0.0)});
  EXPECT_EQ(tracker.tracks()[0].missed_frames, 0);
}

TEST(ConstantVelocityTracker, RejectsTimeGoingBackwardsAndBadConfig) {
  ConstantVelocityTracker tracker;
  tracker.Update(1.0, {});
  EXPECT_THROW(tracker.Update(0.5, {}), std::invalid_argument);
  EXPECT_THROW(tracker.Update(2.0, {Measure("chair", std::nan(""), 0.0, 0.0)}), std::invalid_argument);
  TrackerConfig bad;
  bad.meas_sigma_xy_m = 0.0;
  try {
    ConstantVelocityTracker{bad};
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("meas_sigma_xy_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace perception
