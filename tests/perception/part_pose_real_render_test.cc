// The part pose estimator on real renders of aimm/fetch_part (paper 002, Sec. 2.2 and 4): wrist ToF depth of the
// workshop table dumped by the scenario (tests/perception/data: 16-bit PNG in 0.1 mm, 0 invalid, and the camera,
// up vector and true pose in the arm's DH base frame, whose z is horizontal). part_5 stands tall enough that its top
// lies within the ToF's 0.5 m near range: a hole in the depth that splits it into fragments and leaves little for
// the free-space test; beside it lies a tray cut by the image's border. part_4 is the polished bracket (specular
// holes and multipath bias): it need not be found, but no wrong pose of it may be accepted.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "perception/part_pose_estimator.h"
#include "perception/pose_error.h"
#include "synthetic_part_scene.h"

namespace perception {
namespace {

const std::string kSource = TESTBED_SOURCE_DIR;

struct Fixture {
  std::string base;
  std::string part;
  bool symmetric = false;
  cv::Mat depth;  // CV_32FC1 m
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_frame_camera, X_frame_part_true;
  Eigen::Vector3d up;
};

Eigen::Isometry3d PoseOf(const nlohmann::json& j) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = j.at(static_cast<size_t>(4 * r + c)).get<double>();
  }
  return Eigen::Isometry3d(m);
}

Fixture Load(const std::string& base) {
  const std::string dir = kSource + "/tests/perception/data/";
  std::ifstream in(dir + base + ".json");
  if (!in) throw std::runtime_error("cannot read " + dir + base + ".json");
  nlohmann::json j;
  in >> j;
  Fixture f;
  f.base = base;
  f.part = j.at("part").get<std::string>();
  f.symmetric = j.at("symmetric").get<bool>();
  const auto& k = j.at("intrinsics");
  f.intrinsics.width = k.at(0).get<int>();
  f.intrinsics.height = k.at(1).get<int>();
  f.intrinsics.fx = k.at(2).get<double>();
  f.intrinsics.fy = k.at(3).get<double>();
  f.intrinsics.cx = k.at(4).get<double>();
  f.intrinsics.cy = k.at(5).get<double>();
  f.X_frame_camera = PoseOf(j.at("X_frame_camera"));
  f.X_frame_part_true = PoseOf(j.at("X_frame_part_true"));
  f.up = Eigen::Vector3d(j.at("up_in_frame").at(0).get<double>(), j.at("up_in_frame").at(1).get<double>(),
                         j.at("up_in_frame").at(2).get<double>());
  const cv::Mat mm10 = cv::imread(dir + base + "_depth.png", cv::IMREAD_UNCHANGED);
  if (mm10.empty() || mm10.type() != CV_16UC1) throw std::runtime_error("cannot read " + base + "_depth.png");
  mm10.convertTo(f.depth, CV_32FC1, 1e-4);
  return f;
}

// The part's CAD model from its MJCF (boxes and cylinders with pos and a single-axis euler in degrees, as the
// models/parts files are written), sampled as the scenario does (2.5 mm), centroid by volume (one density each).
PartModel ModelFromMjcf(const std::string& part, bool symmetric) {
  const std::string file = kSource + "/models/parts/" + part + ".xml";
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  auto vec = [](const std::string& geom, const std::string& name) {
    std::smatch m;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    if (!std::regex_search(geom, m, std::regex(" " + name + "=\"([^\"]*)\""))) return v;
    std::istringstream values(m[1].str());
    for (int i = 0; i < 3 && (values >> v[i]); ++i) {
    }
    return v;
  };
  std::vector<testing::Primitive> prims;
  const std::regex geom_re("<geom [^>]*>");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), geom_re); it != std::sregex_iterator(); ++it) {
    const std::string geom = it->str();
    testing::Primitive p;
    const Eigen::Vector3d size = vec(geom, "size");
    if (geom.find("type=\"box\"") != std::string::npos) {
      p.kind = testing::Primitive::Kind::kBox;
      p.half = size;
    } else if (geom.find("type=\"cylinder\"") != std::string::npos) {
      p.kind = testing::Primitive::Kind::kCylinder;
      p.half = Eigen::Vector3d(size.x(), size.x(), size.y());
    } else {
      throw std::runtime_error(file + ": a geom other than a box or a cylinder: " + geom);
    }
    const Eigen::Vector3d euler = vec(geom, "euler") * (testing::kPi / 180.0);
    p.X_part_primitive.translation() = vec(geom, "pos");
    p.X_part_primitive.linear() = (Eigen::AngleAxisd(euler.x(), Eigen::Vector3d::UnitX()) *
                                   Eigen::AngleAxisd(euler.y(), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(euler.z(), Eigen::Vector3d::UnitZ()))
                                      .toRotationMatrix();
    prims.push_back(p);
  }
  if (prims.empty()) throw std::runtime_error(file + ": no geoms");
  return testing::SampleModel(part, prims, symmetric, 0.0025);
}

// Poses near the truth that are wrong (beyond 0.1 d by ADD(S), or the centroid more than 0.1 d away: the touch
// skill aims at it): turned about up through the centroid by 30, 90 and 180 deg (not a symmetric part), tipped
// 90 deg about the part's x and y axes, shifted 1, 2 and 3 cm in four horizontal directions.
std::vector<Eigen::Isometry3d> WrongPoses(const PartModel& model, const Eigen::Isometry3d& X_true,
                                          const Eigen::Vector3d& up_in_frame) {
  const Eigen::Vector3d c = X_true * model.centroid;
  const Eigen::Vector3d up = up_in_frame.normalized();
  auto about = [&](double angle, const Eigen::Vector3d& axis) {
    return Eigen::Isometry3d(Eigen::Translation3d(c) * Eigen::AngleAxisd(angle, axis) * Eigen::Translation3d(-c) *
                             X_true);
  };
  std::vector<Eigen::Isometry3d> candidates;
  if (!model.symmetric) {
    for (const double deg : {30.0, 90.0, 180.0}) candidates.push_back(about(deg * testing::kPi / 180.0, up));
  }
  candidates.push_back(about(testing::kPi / 2, X_true.linear().col(0)));
  candidates.push_back(about(testing::kPi / 2, X_true.linear().col(1)));
  const Eigen::Vector3d x = X_true.linear().col(0);
  const Eigen::Vector3d h = (x - x.dot(up) * up).normalized();
  for (const double d : {0.01, 0.02, 0.03}) {
    for (const Eigen::Vector3d& dir : {h, up.cross(h), Eigen::Vector3d(-h), Eigen::Vector3d(-up.cross(h))}) {
      candidates.push_back(Eigen::Translation3d(d * dir) * X_true);
    }
  }
  std::vector<Eigen::Isometry3d> wrong;
  for (const Eigen::Isometry3d& X : candidates) {
    const double error = AddOrAddSError(model.points, model.symmetric, X, X_true);
    const double centroid_error = (X * model.centroid - X_true * model.centroid).norm();
    if (!AddSAccepted(error, model.diameter_m) || centroid_error > 0.1 * model.diameter_m) wrong.push_back(X);
  }
  return wrong;
}

class PartPoseRealRenderTest : public ::testing::Test {
 protected:
  const PartPoseConfig config_;
};

constexpr const char* kNonReflective[] = {"seed2_part_2_view0_try1", "seed5_part_5_view0_try1",
                                          "seed5_part_5_view1_try2"};
constexpr const char* kAll[] = {"seed2_part_2_view0_try1", "seed5_part_5_view0_try1", "seed5_part_5_view1_try2",
                                "seed10_part_4_view1_try2"};

TEST_F(PartPoseRealRenderTest, NonReflectivePartsAreOkWithinATenthOfTheDiameter) {
  for (const char* base : kNonReflective) {
    const Fixture f = Load(base);
    const PreparedPartModel model(ModelFromMjcf(f.part, f.symmetric), config_);
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      const PartPoseResult r = EstimatePartPose(f.depth, f.intrinsics, f.X_frame_camera, f.up, model, config_, seed);
      const double error = AddOrAddSError(model.model().points, f.symmetric, r.X_frame_part, f.X_frame_part_true);
      std::cout << std::fixed << std::setprecision(3) << base << " seed " << seed << ": " << ToString(r.status)
                << " fitness " << r.fitness << " rmse " << 1e3 * r.rmse_m << " mm free-space "
                << r.free_space_violation << " (checked " << r.checked_share << ", in view " << r.in_view_share
                << ") ADD(S) " << 1e3 * error << " mm (0.1 d " << 1e2 * model.model().diameter_m << ") "
                << r.message << "\n";
      EXPECT_TRUE(r.ok()) << base << " seed " << seed << ": " << r.message;
      EXPECT_TRUE(AddSAccepted(error, model.model().diameter_m)) << base << " seed " << seed << ": " << 1e3 * error;
    }
  }
}

TEST_F(PartPoseRealRenderTest, TruePoseIsAcceptedAndWrongPosesAreNot) {
  int wrong_scored = 0;
  for (const char* base : kAll) {
    const Fixture f = Load(base);
    const PreparedPartModel model(ModelFromMjcf(f.part, f.symmetric), config_);
    if (f.part != "part_4") {  // the specular bracket's depth need not support even its true pose
      const PartPoseScore truth =
          ScorePartPose(f.depth, f.intrinsics, f.X_frame_camera, f.up, model, config_, f.X_frame_part_true);
      EXPECT_TRUE(truth.accepted()) << base << ": " << truth.message;
    }
    for (const Eigen::Isometry3d& X : WrongPoses(model.model(), f.X_frame_part_true, f.up)) {
      const PartPoseScore s = ScorePartPose(f.depth, f.intrinsics, f.X_frame_camera, f.up, model, config_, X);
      ++wrong_scored;
      EXPECT_FALSE(s.accepted()) << base << ": a wrong pose (ADD(S) "
                                 << 1e3 * AddOrAddSError(model.model().points, f.symmetric, X, f.X_frame_part_true)
                                 << " mm) accepted: fitness " << s.fitness << " rmse " << 1e3 * s.rmse_m
                                 << " mm free-space " << s.free_space_violation;
    }
  }
  EXPECT_GT(wrong_scored, 30);  // the perturbations are not all within 0.1 d
}

TEST_F(PartPoseRealRenderTest, ReflectiveBracketIsNeverAcceptedWrong) {
  const Fixture f = Load("seed10_part_4_view1_try2");
  const PreparedPartModel model(ModelFromMjcf(f.part, f.symmetric), config_);
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const PartPoseResult r = EstimatePartPose(f.depth, f.intrinsics, f.X_frame_camera, f.up, model, config_, seed);
    std::cout << f.base << " seed " << seed << ": " << ToString(r.status) << " " << r.message << "\n";
    if (r.ok()) {
      EXPECT_TRUE(AddSAccepted(AddOrAddSError(model.model().points, false, r.X_frame_part, f.X_frame_part_true),
                               model.model().diameter_m));
    }
  }
}

// With the part blanked out of the depth (as when it lies wholly within the ToF's near range), what is left above
// the table is the tray the image's border cuts: it must not be taken for the part.
TEST_F(PartPoseRealRenderTest, PartBlankedOutIsNotFoundElsewhere) {
  for (const char* base : kNonReflective) {
    Fixture f = Load(base);
    const PreparedPartModel model(ModelFromMjcf(f.part, f.symmetric), config_);
    cv::Mat mask = cv::Mat::zeros(f.depth.size(), CV_8UC1);
    const Eigen::Isometry3d X_camera_part = f.X_frame_camera.inverse() * f.X_frame_part_true;
    for (const Eigen::Vector3d& p : model.model().points) {
      const Eigen::Vector2d px = f.intrinsics.Project(X_camera_part * p);
      cv::circle(mask, cv::Point(static_cast<int>(px.x()), static_cast<int>(px.y())), 6, cv::Scalar(255), -1);
    }
    f.depth.setTo(0.0f, mask);
    const PartPoseResult r = EstimatePartPose(f.depth, f.intrinsics, f.X_frame_camera, f.up, model, config_, 1);
    std::cout << base << " blanked: " << ToString(r.status) << " " << r.message << "\n";
    EXPECT_FALSE(r.ok()) << base << ": accepted a pose with the part blanked out, "
                         << 1e3 * (r.p_frame_centroid - f.X_frame_part_true * model.model().centroid).norm()
                         << " mm from it";
  }
}

}  // namespace
}  // namespace perception
