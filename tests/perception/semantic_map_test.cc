#include "perception/semantic_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace perception {
namespace {

struct Truth {
  std::string class_name;
  Eigen::Vector3d p;
};

// A corridor with four doors 1.5 m apart on the left wall, each with its handle 0.4 m from the door's
// centre at handle height; the handles are 1.5 m apart too, well outside each other's cluster radius.
std::vector<Truth> Corridor() {
  std::vector<Truth> truth;
  for (int i = 0; i < 4; ++i) {
    truth.push_back({"door", {1.0 + 1.5 * i, 1.2, 1.0}});
    truth.push_back({"handle", {1.4 + 1.5 * i, 1.15, 0.95}});
  }
  return truth;
}

TEST(SemanticMap, NoisyObservationsOfFourDoorsAndFourHandlesGiveEightEntries) {
  const std::vector<Truth> truth = Corridor();
  std::mt19937 rng(11);
  std::normal_distribution<double> door_noise(0.0, 0.05), handle_noise(0.0, 0.025);
  // Each object is seen by three tracks in turn (SORT fragments when the wheelchair turns away), 30 times in
  // all; the observations of all objects are interleaved in time as the wheelchair drives by.
  std::vector<SemanticObservation> obs;
  for (int n = 0; n < 30; ++n) {
    for (int o = 0; o < static_cast<int>(truth.size()); ++o) {
      std::normal_distribution<double>& noise = truth[o].class_name == "door" ? door_noise : handle_noise;
      const Eigen::Vector3d p = truth[o].p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      obs.push_back({truth[o].class_name, 100 * o + n / 10, p, 0.1 * n});
    }
  }
  SemanticMap map;
  for (const SemanticObservation& o : obs) map.Add(o);
  const std::vector<SemanticMapEntry> entries = map.Entries(3.0);
  ASSERT_EQ(entries.size(), 8u);
  for (int o = 0; o < static_cast<int>(truth.size()); ++o) {
    const auto nearest = std::min_element(entries.begin(), entries.end(), [&](const auto& a, const auto& b) {
      return (a.position - truth[o].p).norm() < (b.position - truth[o].p).norm();
    });
    EXPECT_EQ(nearest->class_name, truth[o].class_name);
    EXPECT_LT((nearest->position - truth[o].p).norm(), truth[o].class_name == "door" ? 0.05 : 0.02) << "object " << o;
    EXPECT_EQ(nearest->observations, 30);
    EXPECT_EQ(nearest->track_ids, (std::vector<int>{100 * o, 100 * o + 1, 100 * o + 2}));
    EXPECT_DOUBLE_EQ(nearest->last_seen, 2.9);
  }
  for (size_t i = 1; i < entries.size(); ++i) EXPECT_LT(entries[i - 1].id, entries[i].id);
}

TEST(SemanticMap, HandleNextToADoorStaysApartFromIt) {
  // Clustering is per class: a handle 0.4 m from its door, inside the door radius, never joins the door.
  SemanticMap map;
  for (int n = 0; n < 3; ++n) {
    map.Add({"door", 1, {2.0, 1.2, 1.0}, 0.1 * n});
    map.Add({"handle", 2, {2.4, 1.2, 0.95}, 0.1 * n});
  }
  const std::vector<SemanticMapEntry> entries = map.Entries(0.3);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].class_name, "door");
  EXPECT_EQ(entries[1].class_name, "handle");
}

TEST(SemanticMap, PrefersTheEntryThatHoldsTheTrack) {
  // Two handle entries 0.35 m apart; an observation between them, slightly nearer the first, joins the
  // second because its track built that one.
  SemanticMapConfig config;
  config.min_observations = 1;
  SemanticMap map(config);
  map.Add({"handle", 1, {0.0, 0.0, 0.0}, 0.0});
  map.Add({"handle", 2, {0.35, 0.0, 0.0}, 0.0});
  map.Add({"handle", 2, {0.16, 0.0, 0.0}, 0.1});
  std::vector<SemanticMapEntry> entries = map.Entries(0.1);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].observations, 1);
  EXPECT_EQ(entries[1].observations, 2);
  EXPECT_NEAR(entries[1].position.x(), 0.255, 1e-12);
  // An observation of a track that neither holds joins the nearest.
  map.Add({"handle", 3, {0.05, 0.0, 0.0}, 0.2});
  entries = map.Entries(0.2);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].observations, 2);
  EXPECT_EQ(entries[0].track_ids, (std::vector<int>{1, 3}));
  // Outside every radius: a new entry, even for a track that already has one.
  map.Add({"handle", 1, {0.5, 0.0, 0.0}, 0.3});
  EXPECT_EQ(map.Entries(0.3).size(), 3u);
}

TEST(SemanticMap, EntriesWhoseMeansConvergeMerge) {
  // A door first seen far away with a bad depth starts an entry 0.8 m off; the good observations that follow start
  // a second one at the truth. As the first entry's mean moves toward the truth it comes within the radius of the
  // second: they merge into the older entry, observations and tracks added.
  SemanticMapConfig config;
  config.min_observations = 1;
  SemanticMap map(config);
  map.Add({"door", 1, {0.8, 0.0, 0.0}, 0.0});
  map.Add({"door", 2, {0.0, 0.0, 0.0}, 0.1});  // 0.8 > 0.6: a second entry
  ASSERT_EQ(map.Entries(0.1).size(), 2u);
  map.Add({"door", 1, {0.5, 0.0, 0.0}, 0.2});  // joins entry 1 (holds track 1): its mean 0.65 -> still apart
  ASSERT_EQ(map.Entries(0.2).size(), 2u);
  map.Add({"door", 1, {0.05, 0.0, 0.0}, 0.3});  // joins entry 1 (0.6 away, holds track 1): mean 0.45 -> merge
  const auto entries = map.Entries(0.3);
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].id, 1);
  EXPECT_EQ(entries[0].observations, 4);
  EXPECT_NEAR(entries[0].position.x(), (0.8 + 0.5 + 0.05 + 0.0) / 4, 1e-12);
  EXPECT_EQ(entries[0].track_ids, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(entries[0].last_seen, 0.3);
  // Another class never merges, however near.
  map.Add({"handle", 3, {0.34, 0.0, 0.0}, 0.4});
  EXPECT_EQ(map.Entries(0.4).size(), 2u);
}

TEST(SemanticMap, EntriesAverageThePlaneNormalsTheyAreGiven) {
  SemanticMapConfig config;
  config.min_observations = 1;
  SemanticMap map(config);
  SemanticObservation a{"door", 1, {1.0, 0.0, 1.0}, 0.0};
  map.Add(a);  // no normal
  ASSERT_EQ(map.Entries(0.0).at(0).normals, 0);
  a.normal_odom = Eigen::Vector3d(std::cos(0.1), std::sin(0.1), 0.0);
  map.Add(a);
  a.normal_odom = Eigen::Vector3d(std::cos(-0.1), std::sin(-0.1), 0.0);
  map.Add(a);
  const SemanticMapEntry e = map.Entries(0.0).at(0);
  EXPECT_EQ(e.normals, 2);
  EXPECT_NEAR(e.normal.x(), 1.0, 1e-12);
  EXPECT_NEAR(e.normal.y(), 0.0, 1e-12);
}

TEST(SemanticMap, MaxDepthDropsFarPlacements) {
  SemanticMapConfig config;
  config.min_observations = 1;
  config.max_depth_m = 6.0;
  SemanticMap map(config);
  SemanticObservation far{"door", 1, {9.0, 0.0, 1.0}, 0.0, 9.0}, near{"door", 1, {5.0, 0.0, 1.0}, 0.1, 5.0};
  SemanticObservation unknown{"door", 2, {0.0, 3.0, 1.0}, 0.2};  // no depth given: mapped
  map.Add(far);
  EXPECT_TRUE(map.Entries(0.0).empty());
  map.Add(near);
  map.Add(unknown);
  EXPECT_EQ(map.Entries(0.2).size(), 2u);
  config.max_depth_m = -1.0;
  EXPECT_THROW(SemanticMap{config}, std::invalid_argument);
}

TEST(SemanticMap, MinObservationsFiltersAOneOffPhantom) {
  SemanticMap map;  // min_observations = 3
  for (int n = 0; n < 5; ++n) map.Add({"door", 4, {3.0, 0.0, 1.0}, 0.1 * n});
  map.Add({"door", 9, {6.0, 2.0, 1.0}, 0.3});  // a single false detection
  const std::vector<SemanticMapEntry> entries = map.Entries(0.5);
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].observations, 5);
  // Two more sightings make it real.
  map.Add({"door", 9, {6.0, 2.0, 1.0}, 0.6});
  EXPECT_EQ(map.Entries(0.6).size(), 1u);
  map.Add({"door", 9, {6.0, 2.0, 1.0}, 0.7});
  EXPECT_EQ(map.Entries(0.7).size(), 2u);
}

TEST(SemanticMap, ForgetAfterDropsStaleEntries) {
  SemanticMapConfig config;
  config.forget_after_s = 5.0;
  SemanticMap map(config);
  for (int n = 0; n < 3; ++n) map.Add({"door", 1, {1.0, 0.0, 1.0}, 1.0 + n});  // last seen at 3 s
  for (int n = 0; n < 3; ++n) map.Add({"door", 2, {8.0, 0.0, 1.0}, 5.0 + n});  // last seen at 7 s
  const std::vector<SemanticMapEntry> now = map.Entries(8.0);
  ASSERT_EQ(now.size(), 2u);
  const int old_id = now[0].id;
  const std::vector<SemanticMapEntry> later = map.Entries(8.5);
  ASSERT_EQ(later.size(), 1u);
  EXPECT_EQ(later[0].track_ids, std::vector<int>{2});
  // A forgotten entry does not absorb a new sighting: the first door seen again starts over, with a new id.
  for (int n = 0; n < 3; ++n) map.Add({"door", 5, {1.0, 0.0, 1.0}, 9.0 + 0.1 * n});
  const std::vector<SemanticMapEntry> restarted = map.Entries(9.2);
  ASSERT_EQ(restarted.size(), 2u);
  EXPECT_EQ(restarted[1].observations, 3);
  EXPECT_EQ(restarted[1].track_ids, std::vector<int>{5});
  EXPECT_GT(restarted[1].id, old_id);
  EXPECT_TRUE(map.Entries(20.0).empty());
  // forget_after_s = 0 keeps everything.
  SemanticMap forever;
  for (int n = 0; n < 3; ++n) forever.Add({"door", 1, {1.0, 0.0, 1.0}, static_cast<double>(n)});
  EXPECT_EQ(forever.Entries(1e6).size(), 1u);
}

TEST(SemanticMap, CameraPointToOdomComposesBasePoseAndMounting) {
  // Base at (2, 1) facing +y in odometry; camera 0.3 m ahead of the base, 1.1 m up, optical axis along the
  // base's x (optical z forward, x right, y down).
  Eigen::Isometry3d X_odom_base = Eigen::Isometry3d::Identity();
  X_odom_base.translation() = Eigen::Vector3d(2.0, 1.0, 0.0);
  X_odom_base.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d X_base_camera = Eigen::Isometry3d::Identity();
  X_base_camera.translation() = Eigen::Vector3d(0.3, 0.0, 1.1);
  Eigen::Matrix3d R_base_camera;
  R_base_camera.col(0) = -Eigen::Vector3d::UnitY();  // camera x (right) = base -y
  R_base_camera.col(1) = -Eigen::Vector3d::UnitZ();  // camera y (down) = base -z
  R_base_camera.col(2) = Eigen::Vector3d::UnitX();   // camera z (forward) = base x
  X_base_camera.linear() = R_base_camera;
  // 2 m straight ahead of the camera, 0.1 m below its axis: in the base frame (2.3, 0, 1.0); the base faces
  // +y, so in odometry (2, 1 + 2.3, 1.0).
  const Eigen::Vector3d p = CameraPointToOdom(X_odom_base, X_base_camera, {0.0, 0.1, 2.0});
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(2.0, 3.3, 1.0), 1e-12)) << p.transpose();
  // 0.5 m to the camera's right is the base's -y, odometry +x.
  const Eigen::Vector3d q = CameraPointToOdom(X_odom_base, X_base_camera, {0.5, 0.1, 2.0});
  EXPECT_TRUE(q.isApprox(Eigen::Vector3d(2.5, 3.3, 1.0), 1e-12)) << q.transpose();
  EXPECT_TRUE(q.isApprox(X_odom_base * X_base_camera * Eigen::Vector3d(0.5, 0.1, 2.0), 1e-12));
}

TEST(SemanticMap, RejectsBadConfigAndObservations) {
  const auto message = [](SemanticMapConfig c) {
    try {
      SemanticMap map(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SemanticMapConfig c;
  c.cluster_radius_door_m = 0.0;
  EXPECT_NE(message(c).find("cluster_radius_door_m"), std::string::npos);
  c = {};
  c.cluster_radius_handle_m = -1.0;
  EXPECT_NE(message(c).find("cluster_radius_handle_m"), std::string::npos);
  c = {};
  c.min_observations = 0;
  EXPECT_NE(message(c).find("min_observations"), std::string::npos);
  c = {};
  c.forget_after_s = -1.0;
  EXPECT_NE(message(c).find("forget_after_s"), std::string::npos);
  SemanticMap map;
  try {
    map.Add({"Door", 1, {0.0, 0.0, 0.0}, 0.0});
    ADD_FAILURE() << "a misspelt class must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'Door'"), std::string::npos);
  }
  EXPECT_THROW(map.Add({"door", 1, {std::nan(""), 0.0, 0.0}, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace perception
