// Keypoint labels of symmetric objects (sim/keypoint_labels.h): a rectangular table's keypoint set maps onto itself
// under a half turn, a chair's does not; a table whose front faces away from the camera is labelled as the same table
// turned to face it, the only labelling its pixels can tell.
#include "sim/keypoint_labels.h"

#include <gtest/gtest.h>

#include "sim/world.h"
#include "sim_test_support.h"

namespace sim {
namespace {

TEST(KeypointLabelsTest, HalfTurnSymmetryOfTheShippedModels) {
  SceneSpec spec;
  spec.scene_file = sim_test::LivingRoom();
  spec.static_objects.push_back({"chair", sim_test::Chair()});
  spec.static_objects.push_back({"table", std::string(TESTBED_SOURCE_DIR) + "/models/furniture/table.xml"});
  const World world(spec);
  const auto table = HalfTurnSymmetry(world.KeypointModelOf("table", "table"));
  // foot_fl, foot_fr, foot_br, foot_bl, top_fl, ...: fl <-> br, fr <-> bl
  EXPECT_EQ(table, (std::vector<int>{2, 3, 0, 1, 6, 7, 4, 5}));
  EXPECT_TRUE(HalfTurnSymmetry(world.KeypointModelOf("chair", "chair")).empty());
}

TEST(KeypointLabelsTest, FrontFacingAwayIsRelabelledAsFacingTheCamera) {
  const std::vector<int> symmetry{1, 0};
  std::vector<KeypointLabel> labels(2);
  labels[0].uv = {10, 0};
  labels[1].uv = {20, 0};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // front along +x
  CanonicaliseSymmetricLabels(symmetry, X, Eigen::Vector3d(5, 0, 2), &labels);  // camera in front: unchanged
  EXPECT_EQ(labels[0].uv.x(), 10);
  CanonicaliseSymmetricLabels(symmetry, X, Eigen::Vector3d(-5, 1, 2), &labels);  // camera behind: swapped
  EXPECT_EQ(labels[0].uv.x(), 20);
  EXPECT_EQ(labels[1].uv.x(), 10);
  CanonicaliseSymmetricLabels({}, X, Eigen::Vector3d(-5, 1, 2), &labels);  // no symmetry: untouched
  EXPECT_EQ(labels[0].uv.x(), 20);
}

}  // namespace
}  // namespace sim
