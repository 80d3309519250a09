#include "perception/part_pose_estimator.h"

#include <gtest/gtest.h>

#include <ctime>
#include <iomanip>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>

#include "perception/pose_error.h"
#include "synthetic_part_scene.h"

namespace perception {
namespace {

using testing::AngledBracket;
using testing::DepthNoise;
using testing::FlangedBushing;
using testing::LBracket;
using testing::PlacedPart;
using testing::Primitive;
using testing::TableScene;
using testing::ViewSample;

struct Trial {
  PartPoseResult result;
  Eigen::Isometry3d X_frame_part_true;
  double add_m = 0.0;   // ADD
  double adds_m = 0.0;  // ADD-S
  double cpu_ms = 0.0;  // process CPU time of the estimate (the test machine is shared: wall time overstates)
};

// One synthetic view of `prims` at a random resting pose; the estimate is expressed in X_frame_world's frame.
Trial RunTrial(const std::vector<Primitive>& prims, const PartModel& model, uint64_t seed, const DepthNoise& noise,
               const PartPoseConfig& config = {},
               const Eigen::Isometry3d& X_frame_world = Eigen::Isometry3d::Identity()) {
  std::mt19937_64 rng(seed);
  TableScene scene;
  const ViewSample view = testing::RandomView(scene, &rng);
  scene.parts.push_back(PlacedPart{prims, view.X_world_part});
  const CameraIntrinsics k = testing::WristTofIntrinsics();
  const cv::Mat depth = testing::RenderDepth(scene, k, view.X_world_camera, noise, &rng);
  Trial trial;
  trial.X_frame_part_true = X_frame_world * view.X_world_part;
  const std::clock_t cpu_start = std::clock();
  trial.result = EstimatePartPose(depth, k, X_frame_world * view.X_world_camera,
                                  X_frame_world.linear() * Eigen::Vector3d::UnitZ(), model, config, seed);
  trial.cpu_ms = 1e3 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  trial.add_m = AddError(model.points, trial.result.X_frame_part, trial.X_frame_part_true);
  trial.adds_m = AddSError(model.points, trial.result.X_frame_part, trial.X_frame_part_true);
  return trial;
}

void Print(const std::string& label, int i, const Trial& t, const PartModel& model) {
  std::cout << std::fixed << std::setprecision(2) << label << " #" << i << ": " << ToString(t.result.status)
            << " ADD " << t.add_m * 1e3 << " mm, ADD-S " << t.adds_m * 1e3 << " mm (0.1 d = "
            << 0.1 * model.diameter_m * 1e3 << "), fitness " << t.result.fitness << ", rmse "
            << t.result.rmse_m * 1e3 << " mm, free-space " << t.result.free_space_violation << ", cluster "
            << t.result.cluster_points << ", global " << t.result.global_converged << ", prior "
            << t.result.from_table_prior << " " << t.result.message << "\n";
}

double TotalMs(const PartPoseResult& r) {
  double total = 0.0;
  for (const auto& [stage, ms] : r.stage_ms) total += ms;
  return total;
}

class PartPoseEstimatorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    l_bracket_ = new PartModel(testing::SampleModel("l_bracket", LBracket(), false));
    bushing_ = new PartModel(testing::SampleModel("flanged_bushing", FlangedBushing(), true));
    angled_ = new PartModel(testing::SampleModel("angled_bracket", AngledBracket(), false));
  }
  static void TearDownTestSuite() {
    delete l_bracket_;
    delete bushing_;
    delete angled_;
  }
  static PartModel* l_bracket_;
  static PartModel* bushing_;
  static PartModel* angled_;
};
PartModel* PartPoseEstimatorTest::l_bracket_ = nullptr;
PartModel* PartPoseEstimatorTest::bushing_ = nullptr;
PartModel* PartPoseEstimatorTest::angled_ = nullptr;

TEST_F(PartPoseEstimatorTest, ModelsLookLikeTheParts) {
  // part_1 spans 100 x 60 x 80 mm: diameter sqrt(0.1^2 + 0.06^2 + 0.08^2) = 141 mm.
  EXPECT_NEAR(l_bracket_->diameter_m, 0.1414, 0.002);
  EXPECT_GT(l_bracket_->points.size(), 2000u);
  // Flange bottom rim to the chamfer ring's top rim on the far side: (35 + 20, 57) mm.
  EXPECT_NEAR(bushing_->diameter_m, std::hypot(0.055, 0.057), 0.002);
}

TEST_F(PartPoseEstimatorTest, AsymmetricLBracketAtRandomYaws) {
  constexpr int kTrials = 10;
  int within = 0;
  for (int i = 0; i < kTrials; ++i) {
    const Trial t = RunTrial(LBracket(), *l_bracket_, 100 + i, DepthNoise{});
    Print("l_bracket", i, t, *l_bracket_);
    if (i == 0) {
      std::cout << "stage ms:";
      for (const auto& [stage, ms] : t.result.stage_ms) std::cout << " " << stage << " " << ms;
      std::cout << " total " << TotalMs(t.result) << " (wall), " << t.cpu_ms << " CPU ms\n";
    }
    if (t.result.ok() && AddSAccepted(t.add_m, l_bracket_->diameter_m)) {
      ++within;
      EXPECT_LT(t.result.rmse_m, 0.0025) << i;
      EXPECT_GT(t.result.fitness, 0.8) << i;
    }
  }
  EXPECT_GE(within, 9) << "ADD < 0.1 d in " << within << " of " << kTrials;
}

TEST_F(PartPoseEstimatorTest, SymmetricBushingByAddS) {
  constexpr int kTrials = 6;
  for (int i = 0; i < kTrials; ++i) {
    const Trial t = RunTrial(FlangedBushing(), *bushing_, 200 + i, DepthNoise{});
    Print("bushing", i, t, *bushing_);
    EXPECT_TRUE(t.result.ok()) << i << " " << t.result.message;
    EXPECT_TRUE(AddSAccepted(t.adds_m, bushing_->diameter_m)) << i << " ADD-S " << t.adds_m;
    // The yaw about the axis is not observable: turning the estimate about the model's z leaves ADD-S alone.
    for (const double angle : {0.7, 2.0, 3.1}) {
      const Eigen::Isometry3d turned =
          t.result.X_frame_part * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ());
      EXPECT_NEAR(AddSError(bushing_->points, turned, t.X_frame_part_true), t.adds_m, 0.001) << i << " " << angle;
    }
  }
}

TEST_F(PartPoseEstimatorTest, ThreeMillimetreNoise) {
  constexpr int kTrials = 5;
  int within = 0;
  for (int i = 0; i < kTrials; ++i) {
    const Trial t = RunTrial(LBracket(), *l_bracket_, 300 + i, DepthNoise{0.003, 0.01});
    Print("l_bracket 3 mm", i, t, *l_bracket_);
    if (AddSAccepted(t.add_m, l_bracket_->diameter_m)) ++within;
  }
  EXPECT_EQ(within, kTrials);
}

TEST_F(PartPoseEstimatorTest, ThinAngledBracket) {
  constexpr int kTrials = 6;
  int within = 0;
  for (int i = 0; i < kTrials; ++i) {
    const Trial t = RunTrial(AngledBracket(), *angled_, 400 + i, DepthNoise{});
    Print("angled_bracket", i, t, *angled_);
    if (t.result.ok() && AddSAccepted(t.add_m, angled_->diameter_m)) ++within;
  }
  EXPECT_GE(within, 5);
}

// Without the table prior only FPFH + SampleConsensusPrerejective proposes: on these partial views it often lands
// on a mirrored or flipped pose. The free-space score must then flag the pose (kPoorFit) rather than report it.
TEST_F(PartPoseEstimatorTest, GlobalRegistrationAloneNeverAcceptsAWrongPose) {
  PartPoseConfig config;
  config.table_prior_yaws = 0;
  constexpr int kTrials = 10;
  int within = 0, accepted = 0;
  for (int i = 0; i < kTrials; ++i) {
    const Trial t = RunTrial(LBracket(), *l_bracket_, 100 + i, DepthNoise{}, config);
    Print("l_bracket global only", i, t, *l_bracket_);
    const bool correct = AddSAccepted(t.add_m, l_bracket_->diameter_m);
    if (correct) ++within;
    if (t.result.ok()) {
      ++accepted;
      EXPECT_TRUE(correct) << i << ": accepted with ADD " << t.add_m;
    }
  }
  std::cout << "global only: ADD < 0.1 d in " << within << " of " << kTrials << ", accepted " << accepted << "\n";
}

TEST_F(PartPoseEstimatorTest, TiltedResultFrameUsesUpInFrame) {
  // The arm base frame turned and shifted against the world: the table's normal is up_in_frame, not frame z.
  Eigen::Isometry3d X_base_world = Eigen::Isometry3d::Identity();
  X_base_world.linear() = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()) *
                           Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  X_base_world.translation() = Eigen::Vector3d(-0.4, 0.3, -0.9);
  for (int i = 0; i < 3; ++i) {
    const Trial t = RunTrial(LBracket(), *l_bracket_, 500 + i, DepthNoise{}, PartPoseConfig{}, X_base_world);
    Print("l_bracket tilted frame", i, t, *l_bracket_);
    EXPECT_TRUE(t.result.ok()) << i << " " << t.result.message;
    EXPECT_TRUE(AddSAccepted(t.add_m, l_bracket_->diameter_m)) << i << " ADD " << t.add_m;
    const Eigen::Vector3d up = X_base_world.linear() * Eigen::Vector3d::UnitZ();
    EXPECT_GT(t.result.table_plane.head<3>().dot(up), std::cos(0.02)) << i;
  }
}

TEST_F(PartPoseEstimatorTest, SameSeedSamePoseAndPreparedModelAgrees) {
  std::mt19937_64 rng(7);
  TableScene scene;
  const ViewSample view = testing::RandomView(scene, &rng);
  scene.parts.push_back(PlacedPart{LBracket(), view.X_world_part});
  const CameraIntrinsics k = testing::WristTofIntrinsics();
  const cv::Mat depth = testing::RenderDepth(scene, k, view.X_world_camera, DepthNoise{}, &rng);
  const PartPoseConfig config;
  const PartPoseResult a = EstimatePartPose(depth, k, view.X_world_camera, Eigen::Vector3d::UnitZ(), *l_bracket_,
                                            config, 42);
  const PartPoseResult b = EstimatePartPose(depth, k, view.X_world_camera, Eigen::Vector3d::UnitZ(), *l_bracket_,
                                            config, 42);
  const PreparedPartModel prepared(*l_bracket_, config);
  const PartPoseResult c = EstimatePartPose(depth, k, view.X_world_camera, Eigen::Vector3d::UnitZ(), prepared,
                                            config, 42);
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_EQ(a.X_frame_part.matrix(), b.X_frame_part.matrix());
  EXPECT_EQ(a.X_frame_part.matrix(), c.X_frame_part.matrix());
  EXPECT_EQ(a.inliers, c.inliers);
  EXPECT_EQ(a.stage_ms.count("model"), 1u);
  EXPECT_EQ(c.stage_ms.count("model"), 0u);
  std::cout << "prepared model (" << prepared.num_points() << " points), stage ms:";
  double total = 0.0;
  for (const auto& [stage, ms] : c.stage_ms) {
    std::cout << " " << stage << " " << ms;
    total += ms;
  }
  std::cout << " total " << total << " (preparing it took " << a.stage_ms.at("model") << ")\n";
  // A prepared model must match the config it is used with.
  PartPoseConfig other = config;
  other.voxel_m = 0.004;
  try {
    EstimatePartPose(depth, k, view.X_world_camera, Eigen::Vector3d::UnitZ(), prepared, other, 42);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("voxel_m"), std::string::npos) << e.what();
  }
}

TEST_F(PartPoseEstimatorTest, EmptyTableIsNoCluster) {
  std::mt19937_64 rng(8);
  TableScene scene;
  const ViewSample view = testing::RandomView(scene, &rng);  // no part placed
  const CameraIntrinsics k = testing::WristTofIntrinsics();
  const cv::Mat depth = testing::RenderDepth(scene, k, view.X_world_camera, DepthNoise{}, &rng);
  const PartPoseResult r = EstimatePartPose(depth, k, view.X_world_camera, Eigen::Vector3d::UnitZ(), *l_bracket_,
                                            PartPoseConfig{}, 1);
  EXPECT_EQ(r.status, PartPoseStatus::kNoCluster) << ToString(r.status) << " " << r.message;
  EXPECT_NEAR(r.table_plane.head<3>().dot(Eigen::Vector3d::UnitZ()), 1.0, 1e-3);
  EXPECT_NEAR(-r.table_plane[3], scene.table_z, 0.002);  // n.p + d = 0 at the table top
}

TEST_F(PartPoseEstimatorTest, NoHorizontalPlaneIsNoTable) {
  std::mt19937_64 rng(9);
  TableScene scene;
  scene.has_table = false;
  scene.has_floor = false;
  // A wall 0.5 m in front of a camera looking horizontally at it: a plane, but not one perpendicular to up.
  scene.obstacles.push_back(testing::Box({0.02, 2.0, 2.0}, {1.0, 0.0, 1.0}));
  const Eigen::Isometry3d X_world_camera = testing::LookAt({0.5, 0.0, 1.0}, {1.0, 0.0, 1.0});
  const CameraIntrinsics k = testing::WristTofIntrinsics();
  const cv::Mat depth = testing::RenderDepth(scene, k, X_world_camera, DepthNoise{}, &rng);
  const PartPoseResult r =
      EstimatePartPose(depth, k, X_world_camera, Eigen::Vector3d::UnitZ(), *l_bracket_, PartPoseConfig{}, 1);
  EXPECT_EQ(r.status, PartPoseStatus::kNoTable) << ToString(r.status) << " " << r.message;
  EXPECT_GT(r.cloud_points, 1000);
  // And an image with no valid depth at all.
  const cv::Mat empty(k.height, k.width, CV_32FC1, cv::Scalar(0));
  EXPECT_EQ(EstimatePartPose(empty, k, X_world_camera, Eigen::Vector3d::UnitZ(), *l_bracket_, PartPoseConfig{}, 1)
                .status,
            PartPoseStatus::kNoTable);
}

TEST_F(PartPoseEstimatorTest, BadInputsThrowNamingTheField) {
  const CameraIntrinsics k = testing::WristTofIntrinsics();
  const cv::Mat depth(k.height, k.width, CV_32FC1, cv::Scalar(0));
  auto message = [&](const PartPoseConfig& config, const PartModel& model, const cv::Mat& image) -> std::string {
    try {
      EstimatePartPose(image, k, Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitZ(), model, config, 0);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no throw";
  };
  PartPoseConfig config;
  config.voxel_m = 0.0;
  EXPECT_NE(message(config, *l_bracket_, depth).find("voxel_m"), std::string::npos);
  config = PartPoseConfig{};
  config.icp_final_correspondence_m = 0.02;  // beyond icp_max_correspondence_m
  EXPECT_NE(message(config, *l_bracket_, depth).find("icp_final_correspondence_m"), std::string::npos);
  config = PartPoseConfig{};
  config.fpfh_radius_m = 0.005;  // under normal_radius_m
  EXPECT_NE(message(config, *l_bracket_, depth).find("fpfh_radius_m"), std::string::npos);
  PartModel model = *l_bracket_;
  model.normals.pop_back();
  EXPECT_NE(message(PartPoseConfig{}, model, depth).find("normals"), std::string::npos);
  model = *l_bracket_;
  model.diameter_m = 0.0;
  EXPECT_NE(message(PartPoseConfig{}, model, depth).find("diameter_m"), std::string::npos);
  EXPECT_NE(message(PartPoseConfig{}, *l_bracket_, cv::Mat(k.height, k.width, CV_16UC1)).find("CV_32FC1"),
            std::string::npos);
  EXPECT_NE(message(PartPoseConfig{}, *l_bracket_, cv::Mat(10, 10, CV_32FC1)).find("intrinsics"), std::string::npos);
}

}  // namespace
}  // namespace perception
