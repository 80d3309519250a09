// Replays the part pose estimator (perception/part_pose_estimator.h) on wrist-camera depth images dumped from
// aimm/fetch_part (paper 002, Sec. 2.2 and 4: the AIMM's ToF camera on the workshop table) and prints, per image,
// the status, fitness, rmse, free-space share and ADD(S) against 0.1 d, plus the same acceptance test applied to
// the true pose and to wrong poses (turned, tipped over, shifted 1-3 cm: those beyond 0.1 d of the truth). A tool,
// not a test: it asserts nothing.
// The model is what the scenario gives the estimator: sim::InstanceGeometry::SampleSurface(0.0025) of the part
// alone, its body's centre of mass, ModelDiameter of its mesh.
//   part_pose_replay [--data DIR] [--seed N] [--png OUT_DIR] [--fixture BASE OUT_DIR]...
// DIR holds <base>.json with <base>_depth.png (16-bit, 0.1 mm: what `testbed run aimm/fetch_part.yaml --save-frames K`
// writes for every estimate into frames/, and the fixtures of tests/perception/data) or <base>_depth.yml.gz
// (cv::FileStorage `depth`, `depth_exact`). --png writes colour-mapped depth, |depth - depth_exact| and the
// free-space violations of the estimate and of the true pose; --fixture converts one estimate to the test layout.
#include "common/allocator_policy.h"
#include <dirent.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "perception/part_pose_estimator.h"
#include "perception/pose_error.h"
#include "sim/instance_geometry.h"
#include "sim/world.h"

namespace {

struct Estimate {
  std::string base;
  nlohmann::json info;
  cv::Mat depth, depth_exact;  // CV_32FC1 m; depth_exact empty when the input is a fixture
  perception::CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_frame_camera, X_frame_part_true;
  Eigen::Vector3d up;
};

Eigen::Isometry3d Pose(const nlohmann::json& j) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = j.at(static_cast<size_t>(4 * r + c)).get<double>();
  }
  return Eigen::Isometry3d(m);
}

bool Load(const std::string& dir, const std::string& base, Estimate* e) {
  std::ifstream in(dir + "/" + base + ".json");
  if (!in) return false;
  e->base = base;
  in >> e->info;
  const auto& k = e->info.at("intrinsics");
  e->intrinsics.width = k.at(0).get<int>();
  e->intrinsics.height = k.at(1).get<int>();
  e->intrinsics.fx = k.at(2).get<double>();
  e->intrinsics.fy = k.at(3).get<double>();
  e->intrinsics.cx = k.at(4).get<double>();
  e->intrinsics.cy = k.at(5).get<double>();
  e->X_frame_camera = Pose(e->info.at("X_frame_camera"));
  e->X_frame_part_true = Pose(e->info.at("X_frame_part_true"));
  const auto& u = e->info.at("up_in_frame");
  e->up = Eigen::Vector3d(u.at(0).get<double>(), u.at(1).get<double>(), u.at(2).get<double>());
  const std::string yml = dir + "/" + base + "_depth.yml.gz";
  cv::FileStorage fs;
  if (std::ifstream(yml).good() && fs.open(yml, cv::FileStorage::READ)) {
    fs["depth"] >> e->depth;
    fs["depth_exact"] >> e->depth_exact;
  } else {
    const cv::Mat mm10 = cv::imread(dir + "/" + base + "_depth.png", cv::IMREAD_UNCHANGED);
    if (mm10.empty() || mm10.type() != CV_16UC1) return false;
    mm10.convertTo(e->depth, CV_32FC1, 1e-4);
  }
  return !e->depth.empty();
}

// The model the scenario gives the estimator (fetch_part.cc), built from the part's MJCF alone.
perception::PartModel ModelOf(const std::string& source_dir, const std::string& part, const std::string& file,
                              bool symmetric) {
  sim::SceneSpec spec;
  const std::string scene = "/tmp/part_pose_replay_empty_scene.xml";
  std::ofstream(scene) << "<mujoco model=\"empty\"><worldbody/></mujoco>";
  spec.scene_file = scene;
  // A relative model_file is under the source tree (the fixtures); a scenario's saved frames name it absolutely.
  spec.static_objects.push_back({part, (std::filesystem::path(source_dir) / file).string()});
  sim::World world(spec);
  world.Forward();
  const int body = world.BodyId(part);
  const Eigen::Vector3d com_world(world.data()->subtree_com + 3 * body);
  const sim::InstanceGeometry geometry(world, part);
  perception::PartModel model;
  model.name = part;
  for (const sim::SurfaceSample& s : geometry.SampleSurface(0.0025)) {
    model.points.push_back(s.point);
    model.normals.push_back(s.normal);
  }
  model.centroid = world.BodyPose(body).inverse() * com_world;
  model.symmetric = symmetric;
  model.diameter_m = perception::ModelDiameter(geometry.Mesh().vertices);
  return model;
}

cv::Mat ColourDepth(const cv::Mat& depth, double lo_m, double hi_m) {
  cv::Mat scaled;
  depth.convertTo(scaled, CV_8UC1, 255.0 / (hi_m - lo_m), -255.0 * lo_m / (hi_m - lo_m));
  cv::Mat out;
  cv::applyColorMap(scaled, out, cv::COLORMAP_JET);
  out.setTo(cv::Scalar(0, 0, 0), depth <= 0.0f);
  return out;
}

// The model placed by a pose drawn over the depth: grey its points, red those the acceptance test finds in free space.
void DrawViolations(const Estimate& e, const perception::PartModel& model, const Eigen::Isometry3d& X_frame_part,
                    const perception::PartPoseScore& score, cv::Mat* canvas) {
  const Eigen::Isometry3d X_camera_frame = e.X_frame_camera.inverse();
  auto draw = [&](const Eigen::Vector3d& p_frame, const cv::Scalar& colour) {
    const Eigen::Vector3d p = X_camera_frame * p_frame;
    if (p.z() <= 0) return;
    const Eigen::Vector2d px = e.intrinsics.Project(p);
    cv::circle(*canvas, cv::Point(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y()))), 0,
               colour, -1);
  };
  for (const Eigen::Vector3d& m : model.points) draw(X_frame_part * m, cv::Scalar(200, 200, 200));
  for (const Eigen::Vector3d& p : score.violating_points) draw(p, cv::Scalar(0, 0, 255));
}

// Poses near the true one that are wrong: turned about up through the centroid by 30, 90 and 180 deg (not for a
// symmetric part), tipped 90 deg about its own x and y axes, shifted 1, 2 and 3 cm in four horizontal directions.
std::vector<Eigen::Isometry3d> WrongPoses(const perception::PartModel& model, const Eigen::Isometry3d& X_true,
                                          const Eigen::Vector3d& up_in_frame) {
  const Eigen::Vector3d c = X_true * model.centroid;
  const Eigen::Vector3d up = up_in_frame.normalized();
  auto about = [&](double angle, const Eigen::Vector3d& axis) {
    return Eigen::Isometry3d(Eigen::Translation3d(c) * Eigen::AngleAxisd(angle, axis) * Eigen::Translation3d(-c) *
                             X_true);
  };
  std::vector<Eigen::Isometry3d> out;
  if (!model.symmetric) {
    for (const double deg : {30.0, 90.0, 180.0}) out.push_back(about(deg * M_PI / 180.0, up));
  }
  out.push_back(about(M_PI / 2, X_true.linear().col(0)));
  out.push_back(about(M_PI / 2, X_true.linear().col(1)));
  const Eigen::Vector3d x = X_true.linear().col(0);
  const Eigen::Vector3d h = (x - x.dot(up) * up).normalized();
  for (const double d : {0.01, 0.02, 0.03}) {
    for (const Eigen::Vector3d& dir : {h, up.cross(h), Eigen::Vector3d(-h), Eigen::Vector3d(-up.cross(h))}) {
      out.push_back(Eigen::Translation3d(d * dir) * X_true);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();  // as the testbed binary does (common/allocator_policy.h)
  std::string dir = std::string(TESTBED_SOURCE_DIR) + "/tests/perception/data";
  std::string png_dir;
  uint64_t seed = 1;
  std::vector<std::pair<std::string, std::string>> fixtures;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) dir = argv[++i];
    else if (!std::strcmp(argv[i], "--png") && i + 1 < argc) png_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--fixture") && i + 2 < argc) {
      fixtures.emplace_back(argv[i + 1], argv[i + 2]);
      i += 2;
    } else {
      std::fprintf(stderr, "usage: part_pose_replay [--data DIR] [--seed N] [--png OUT_DIR] [--fixture BASE OUT_DIR]...\n");
      return 2;
    }
  }
  for (const auto& [base, out] : fixtures) {
    Estimate e;
    if (!Load(dir, base, &e)) {
      std::fprintf(stderr, "part_pose_replay: cannot read %s/%s\n", dir.c_str(), base.c_str());
      return 2;
    }
    cv::Mat mm10;
    e.depth.convertTo(mm10, CV_16UC1, 1e4);  // 0.1 mm; 0 stays invalid
    cv::imwrite(out + "/" + base + "_depth.png", mm10, {cv::IMWRITE_PNG_COMPRESSION, 9});
    std::ofstream(out + "/" + base + ".json") << e.info.dump(1) << "\n";
  }
  if (!fixtures.empty()) return 0;

  std::vector<std::string> bases;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* entry = readdir(d)) {
      const std::string name = entry->d_name;
      if (name.size() > 5 && name.substr(name.size() - 5) == ".json") bases.push_back(name.substr(0, name.size() - 5));
    }
    closedir(d);
  }
  std::sort(bases.begin(), bases.end(), [](const std::string& a, const std::string& b) {
    return std::atoi(a.c_str() + 4) != std::atoi(b.c_str() + 4) ? std::atoi(a.c_str() + 4) < std::atoi(b.c_str() + 4)
                                                                 : a < b;
  });
  if (bases.empty()) {
    std::fprintf(stderr, "part_pose_replay: no <base>.json in %s\n", dir.c_str());
    return 2;
  }

  const perception::PartPoseConfig config;
  std::map<std::string, std::unique_ptr<perception::PreparedPartModel>> prepared;
  std::printf("%-28s %-10s %6s %6s %6s %8s %6s %3s %7s | %-26s | %s\n", "estimate", "status", "fit", "rmse", "free",
              "ADD(S)", "0.1d", "acc", "ms", "true pose: fit rmse free ok", "wrong poses (A: accepted)");
  int ok = 0, accepted = 0, wrong_accepted = 0, wrong_total = 0;
  double ms_total = 0.0;
  for (const std::string& base : bases) {
    Estimate e;
    if (!Load(dir, base, &e)) {
      std::fprintf(stderr, "part_pose_replay: cannot read %s\n", base.c_str());
      continue;
    }
    const std::string part = e.info.at("part").get<std::string>();
    if (!prepared.count(part)) {
      const perception::PartModel model = ModelOf(TESTBED_SOURCE_DIR, part, e.info.at("model_file").get<std::string>(),
                                                  e.info.at("symmetric").get<bool>());
      prepared[part] = std::make_unique<perception::PreparedPartModel>(model, config);
    }
    const perception::PreparedPartModel& pm = *prepared[part];
    const perception::PartModel& model = pm.model();
    const auto t0 = std::chrono::steady_clock::now();
    const perception::PartPoseResult r =
        perception::EstimatePartPose(e.depth, e.intrinsics, e.X_frame_camera, e.up, pm, config, seed);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ms_total += ms;
    double add = -1.0;
    bool acc = false;
    if (r.ok() || r.status == perception::PartPoseStatus::kPoorFit) {
      add = perception::AddOrAddSError(model.points, model.symmetric, r.X_frame_part, e.X_frame_part_true);
      acc = perception::AddSAccepted(add, model.diameter_m);
    }
    ok += r.ok();
    accepted += r.ok() && acc;
    // The acceptance test on the true pose and on wrong ones (about the model's centroid, in the frame).
    const perception::PartPoseScore truth =
        perception::ScorePartPose(e.depth, e.intrinsics, e.X_frame_camera, e.up, pm, config, e.X_frame_part_true);
    // Wrong poses, each scored by the acceptance test: 'A' accepted though its ADD(S) or its centroid lies beyond
    // 0.1 d of the truth (a false accept), '.' rejected; perturbations within 0.1 d on both are not counted.
    std::string wrong;
    for (const Eigen::Isometry3d& X : WrongPoses(model, e.X_frame_part_true, e.up)) {
      const double centroid_error = (X * model.centroid - e.X_frame_part_true * model.centroid).norm();
      if (perception::AddSAccepted(perception::AddOrAddSError(model.points, model.symmetric, X, e.X_frame_part_true),
                                   model.diameter_m) &&
          centroid_error <= 0.1 * model.diameter_m) {
        continue;  // near enough: ADD(S) and the centroid (where the touch aims) within 0.1 d
      }
      const perception::PartPoseScore s =
          perception::ScorePartPose(e.depth, e.intrinsics, e.X_frame_camera, e.up, pm, config, X);
      wrong += s.accepted() ? "A" : ".";
      if (s.accepted() && std::getenv("PART_POSE_REPLAY_VERBOSE")) {
        std::printf("    wrong pose %zu accepted: fitness %.3f rmse %.2f mm free %.3f (checked %.2f) centroid %.1f mm ADD(S) %.1f mm\n",
                    wrong.size() - 1, s.fitness, 1000 * s.rmse_m, s.free_space_violation, s.checked_share, 1000 * centroid_error,
                    1000 * perception::AddOrAddSError(model.points, model.symmetric, X, e.X_frame_part_true));
      }
      wrong_accepted += s.accepted();
      ++wrong_total;
    }
    std::printf("%-28s %-10s %6.3f %6.2f %6.3f %8.1f %6.1f %3s %7.0f | %5.2f %5.2f %5.3f %-3s       | %s\n",
                base.c_str(), perception::ToString(r.status), r.fitness, 1000 * r.rmse_m, r.free_space_violation,
                1000 * add, 100 * model.diameter_m, acc ? "yes" : "no", ms, truth.fitness, 1000 * truth.rmse_m,
                truth.free_space_violation, truth.accepted() ? "ok" : "no", wrong.c_str());
    if (!r.ok() && !r.message.empty()) std::printf("    %s\n", r.message.c_str());
    if (std::getenv("PART_POSE_REPLAY_VERBOSE")) {
      const Eigen::Vector3d n = r.table_plane.head<3>();
      const double tilt = std::acos(std::min(1.0, std::abs(r.X_frame_part.linear().col(2).dot(n)))) * 180.0 / M_PI;
      std::printf("    cloud %d candidates %d cluster %d inliers %d in view %.2f checked %.2f (true %.2f %.2f) hyps %d "
                  "global %d prior %d tilt %.1f deg, origin %.1f mm over the table, centroid error %.1f mm\n",
                  r.cloud_points, r.candidates, r.cluster_points, r.inliers, r.in_view_share, r.checked_share,
                  truth.in_view_share, truth.checked_share, r.hypotheses, r.global_converged, r.from_table_prior, tilt,
                  1000 * (n.dot(r.X_frame_part.translation()) + r.table_plane[3]),
                  1000 * (r.p_frame_centroid - e.X_frame_part_true * model.centroid).norm());
      for (const auto& [stage, t] : r.stage_ms) std::printf("    %s %.1f ms", stage.c_str(), t);
      std::printf("\n");
    }
    if (!png_dir.empty()) {
      const std::string p = png_dir + "/" + base;
      cv::Mat valid = e.depth > 0.0f;
      double lo = 0, hi = 0;
      cv::minMaxLoc(e.depth, &lo, &hi, nullptr, nullptr, valid);
      cv::imwrite(p + "_depth.png", ColourDepth(e.depth, lo, hi));
      if (!e.depth_exact.empty()) {
        cv::imwrite(p + "_exact.png", ColourDepth(e.depth_exact, lo, hi));
        cv::Mat diff = cv::abs(e.depth - e.depth_exact);
        diff.setTo(0.0f, ~valid);
        cv::Mat d8;
        diff.convertTo(d8, CV_8UC1, 255.0 / 0.02);  // 20 mm full scale
        cv::Mat dc;
        cv::applyColorMap(d8, dc, cv::COLORMAP_HOT);
        dc.setTo(cv::Scalar(255, 0, 0), ~valid);  // invalid in blue
        cv::imwrite(p + "_diff.png", dc);
      }
      cv::Mat canvas = ColourDepth(e.depth, lo, hi) / 2;
      DrawViolations(e, model, e.X_frame_part_true, truth, &canvas);
      cv::imwrite(p + "_true_freespace.png", canvas);
      if (r.ok() || r.status == perception::PartPoseStatus::kPoorFit) {
        cv::Mat est = ColourDepth(e.depth, lo, hi) / 2;
        const perception::PartPoseScore s =
            perception::ScorePartPose(e.depth, e.intrinsics, e.X_frame_camera, e.up, pm, config, r.X_frame_part);
        DrawViolations(e, model, r.X_frame_part, s, &est);
        cv::imwrite(p + "_est_freespace.png", est);
      }
    }
  }
  std::printf("\n%zu estimates: %d ok, %d ok within 0.1 d; wrong poses accepted %d of %d; mean %.0f ms\n",
              bases.size(), ok, accepted, wrong_accepted, wrong_total, ms_total / bases.size());
  return 0;
}
