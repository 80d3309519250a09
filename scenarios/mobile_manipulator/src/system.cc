#include "scenarios/mobile_manipulator/system.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "control/occupancy_grid_io.h"
#include "scenarios/mobile_manipulator/config.h"
#include "scenarios/mobile_manipulator/behaviour_diagram.h"
#include "scenarios/mobile_manipulator/report_page.h"
#include "scenarios/mobile_manipulator/runner.h"
#include "scenarios/mobile_manipulator/scoring.h"
#include "scenarios/core/seed_files.h"
#include "scenarios/reporting/format.h"
#include "scenarios/reporting/tum.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;

using nlohmann::json;

json PoseJson(const common::PlanarPose& p) { return {SavedNumber(p.x), SavedNumber(p.y), SavedNumber(p.yaw)}; }
common::PlanarPose PoseFromJson(const json& j) { return {LoadedNumber(j.at(0)), LoadedNumber(j.at(1)), LoadedNumber(j.at(2))}; }
json PosesJson(const std::vector<common::PlanarPose>& v) {
  json a = json::array();
  for (const auto& p : v) a.push_back(PoseJson(p));
  return a;
}
std::vector<common::PlanarPose> PosesFromJson(const json& j) {
  std::vector<common::PlanarPose> v;
  for (const auto& p : j) v.push_back(PoseFromJson(p));
  return v;
}
json PointJson(const Eigen::Vector2d& p) { return {SavedNumber(p.x()), SavedNumber(p.y())}; }
Eigen::Vector2d PointFromJson(const json& j) { return {LoadedNumber(j.at(0)), LoadedNumber(j.at(1))}; }
json PointsJson(const std::vector<Eigen::Vector2d>& v) {
  json a = json::array();
  for (const auto& p : v) a.push_back(PointJson(p));
  return a;
}
std::vector<Eigen::Vector2d> PointsFromJson(const json& j) {
  std::vector<Eigen::Vector2d> v;
  for (const auto& p : j) v.push_back(PointFromJson(p));
  return v;
}

// Saves every k-th docking camera frame with the detected marker outlined and the law's state, and every frame of the
// other cameras (with the estimate's input beside an estimate frame).
DockingFrameHook FrameWriter(const fs::path& dir, int every) {
  return [dir, every, n = 0](const DockingFrameView& f) mutable {
    // Every k-th docking-camera frame; the few frames of the other cameras (calibration views, estimates, touches) all.
    if (f.docking_camera && n++ % every != 0) return;
    cv::Mat bgr;
    cv::cvtColor(*f.rgb, bgr, cv::COLOR_RGB2BGR);
    if (f.marker_found && f.corners_px.size() == 4) {
      for (int i = 0; i < 4; ++i) {
        cv::line(bgr, f.corners_px[i], f.corners_px[(i + 1) % 4], cv::Scalar(0, 200, 0), 2, cv::LINE_AA);
      }
    }
    cv::putText(bgr, f.state + (f.marker_found || !f.docking_camera ? "" : " (marker not found)"), cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX,
                0.55, cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06.2f.png", f.t);
    cv::imwrite((dir / name).string(), bgr);
    if (f.depth && f.estimate_input) {
      // The estimate's input in bench/part_pose_replay's layout: depth as 16-bit PNG in 0.1 mm (0 invalid), and json.
      std::snprintf(name, sizeof name, "estimate_%06.2f", f.t);
      cv::Mat mm10;
      f.depth->convertTo(mm10, CV_16UC1, 1e4);
      cv::imwrite((dir / (std::string(name) + "_depth.png")).string(), mm10);
      std::ofstream(dir / (std::string(name) + ".json")) << f.estimate_input->dump(1) << "\n";
    }
  };
}

class MobileManipulatorScenario : public Scenario {
 public:
  explicit MobileManipulatorScenario(MobileManipulatorScenarioConfig config)
      : config_(std::move(config)),
        info_{"mobile_manipulator", config_.file, config_.name, config_.description, config_.seeds, config_.ci_seeds,
              config_.seeds, "run", config_.criteria} {}

  const ScenarioInfo& info() const override { return info_; }
  const MetricCatalogue& metrics() const override { return MobileManipulatorMetrics(); }

  void Prepare(const RunContext& context) override {
    runner_ = std::make_unique<MobileManipulatorRunner>(config_, *context.gl);
  }

  std::unique_ptr<SeedResult> RunSeed(const SeedContext& seed) override {
    DockingFrameHook hook;
    if (seed.save_frames_every > 0) hook = FrameWriter(seed.staging / "frames", seed.save_frames_every);
    auto r = std::make_unique<MobileManipulatorSeedResult>(runner_->RunSeed(seed.seed, hook));
    fs::create_directories(seed.staging / "trajectories");
    WriteTumTrajectory((seed.staging / "trajectories" / ("seed" + std::to_string(seed.seed) + "_truth.tum")).string(),
                       r->t, r->truth);
    if (!r->nav_truth.empty()) {
      std::vector<double> t;
      const double dt = 1.0 / config_.navigation.control_rate_hz;
      for (size_t i = 0; i < r->nav_truth.size(); ++i) t.push_back(i * dt);
      const std::string base = (seed.staging / "trajectories" / ("seed" + std::to_string(seed.seed))).string();
      WriteTumTrajectory(base + "_navigation_truth.tum", t, r->nav_truth);
      WriteTumTrajectory(base + "_navigation_amcl.tum", t, r->nav_estimate);
    }
    return r;
  }

  std::map<std::string, double> PoolSeeds(const std::vector<const SeedResult*>& completed) const override {
    auto pooled = PoolMobileManipulatorMetrics(Ours(completed),
                                               config_.task == MobileManipulatorScenarioConfig::Task::kDockEnvelope);
    // Each task pools what it measured: no docking or navigation figures for a calibration, and the reverse.
    const bool hand_eye = config_.task == MobileManipulatorScenarioConfig::Task::kHandEyeCalibration;
    for (auto it = pooled.begin(); it != pooled.end();) {
      const bool calibration_metric = it->first.rfind("hand_eye_", 0) == 0;
      it = calibration_metric == hand_eye ? std::next(it) : pooled.erase(it);
    }
    return pooled;
  }

  json SaveSeed(const SeedResult& result) const override {
    const auto& r = dynamic_cast<const MobileManipulatorSeedResult&>(result);
    json obstacles = json::array(), replanned = json::array(), steps = json::array();
    for (const auto& o : r.obstacles) {
      json corners = json::array();
      for (const auto& c : o.corners_world) corners.push_back(PointJson(c));
      obstacles.push_back({{"model", o.model}, {"pose", PoseJson(o.pose)}, {"half_extents", PointJson(o.half_extents)},
                           {"center", PointJson(o.center)}, {"corners_world", corners}});
    }
    for (const auto& path : r.replanned_paths) replanned.push_back(PointsJson(path));
    for (const auto& st : r.behaviour_trace.steps) {
      steps.push_back({st.state, st.skill, st.outcome, st.entry, SavedNumber(st.t_start_s), SavedNumber(st.t_end_s)});
    }
    return {{"cell", {SavedNumber(r.cell.attack_angle_rad), SavedNumber(r.cell.distance_m), r.cell.repeat,
                      r.cell.in_reference_failure_region}},
            {"outcome", r.outcome}, {"success", r.success}, {"t", SavedNumbers(r.t)}, {"truth", PosesJson(r.truth)},
            {"marker_seen", std::vector<bool>(r.marker_seen)}, {"start", PoseJson(r.start)},
            {"final_pose", PoseJson(r.final_pose)}, {"docked_pose", PoseJson(r.docked_pose)},
            {"predock_goal", PoseJson(r.predock_goal)}, {"planned_path", PointsJson(r.planned_path)},
            {"nav_truth", PosesJson(r.nav_truth)}, {"nav_estimate", PosesJson(r.nav_estimate)},
            {"nav_success", r.nav_success}, {"obstacles", obstacles}, {"obstacle_route", PointsJson(r.obstacle_route)},
            {"replanned_paths", replanned}, {"marked_obstacle_points", PointsJson(r.marked_obstacle_points)},
            {"report", r.report}, {"part", r.part},
            {"behaviour_trace", {{"steps", steps}, {"outcome", r.behaviour_trace.outcome},
                                 {"failed_state", r.behaviour_trace.failed_state}, {"reason", r.behaviour_trace.reason}}}};
  }

  std::unique_ptr<SeedResult> LoadSeed(const json& j) const override {
    auto r = std::make_unique<MobileManipulatorSeedResult>();
    try {
      const json& cell = j.at("cell");
      r->cell = {LoadedNumber(cell.at(0)), LoadedNumber(cell.at(1)), cell.at(2).get<int>(), cell.at(3).get<bool>()};
      r->outcome = j.at("outcome").get<std::string>();
      r->success = j.at("success").get<bool>();
      r->t = LoadedNumbers(j.at("t"));
      r->truth = PosesFromJson(j.at("truth"));
      r->marker_seen = j.at("marker_seen").get<std::vector<bool>>();
      r->start = PoseFromJson(j.at("start"));
      r->final_pose = PoseFromJson(j.at("final_pose"));
      r->docked_pose = PoseFromJson(j.at("docked_pose"));
      r->predock_goal = PoseFromJson(j.at("predock_goal"));
      r->planned_path = PointsFromJson(j.at("planned_path"));
      r->nav_truth = PosesFromJson(j.at("nav_truth"));
      r->nav_estimate = PosesFromJson(j.at("nav_estimate"));
      r->nav_success = j.at("nav_success").get<bool>();
      for (const auto& o : j.at("obstacles")) {
        MobileManipulatorSeedResult::PlacedObstacle p;
        p.model = o.at("model").get<std::string>();
        p.pose = PoseFromJson(o.at("pose"));
        p.half_extents = PointFromJson(o.at("half_extents"));
        p.center = PointFromJson(o.at("center"));
        for (size_t i = 0; i < p.corners_world.size(); ++i) p.corners_world[i] = PointFromJson(o.at("corners_world").at(i));
        r->obstacles.push_back(p);
      }
      r->obstacle_route = PointsFromJson(j.at("obstacle_route"));
      for (const auto& path : j.at("replanned_paths")) r->replanned_paths.push_back(PointsFromJson(path));
      r->marked_obstacle_points = PointsFromJson(j.at("marked_obstacle_points"));
      r->report = j.at("report");
      r->part = j.at("part").get<std::string>();
      const json& trace = j.at("behaviour_trace");
      for (const auto& st : trace.at("steps")) {
        r->behaviour_trace.steps.push_back({st.at(0).get<std::string>(), st.at(1).get<std::string>(),
                                            st.at(2).get<std::string>(), st.at(3).get<int>(), LoadedNumber(st.at(4)),
                                            LoadedNumber(st.at(5))});
      }
      r->behaviour_trace.outcome = trace.at("outcome").get<std::string>();
      r->behaviour_trace.failed_state = trace.at("failed_state").get<std::string>();
      r->behaviour_trace.reason = trace.at("reason").get<std::string>();
    } catch (const json::exception& e) {
      throw std::invalid_argument(std::string("mobile manipulator seed: ") + e.what());
    }
    return r;
  }

  std::string SeedHeadline(const SeedResult& result) const override {
    const auto* r = dynamic_cast<const MobileManipulatorSeedResult*>(&result);
    if (!r) return "";
    const auto& m = r->record.metrics;
    auto metric = [&](const char* k) { return m.count(k) ? m.at(k) : NAN; };
    const std::string dock =
        fmt::format("{} ({}), error {:.1f} mm {:.2f} deg", r->success ? "docked" : "FAILED", r->outcome,
                    1000 * metric("dock_position_error_m"), metric("dock_yaw_error_deg"));
    if (config_.task == MobileManipulatorScenarioConfig::Task::kHandEyeCalibration) {
      return fmt::format("{}: mount error {:.2f} mm {:.2f} mrad, consistency {:.2f} mm {:.2f} mrad (paper 1.67 mm 3.87 mrad), "
                         "{:.0f} of {:.0f} views used",
                         r->outcome, metric("hand_eye_translation_error_mm"), metric("hand_eye_rotation_error_mrad"),
                         metric("consistency_translation_mm"), metric("consistency_rotation_mrad"), metric("views_used"),
                         metric("views_planned"));
    }
    if (config_.task == MobileManipulatorScenarioConfig::Task::kFetchPart) {
      std::string path;
      for (const auto& st : r->behaviour_trace.steps) path += (path.empty() ? "" : " > ") + st.state + ":" + st.outcome;
      return fmt::format("{}: {}; ADD(S) {:.1f} mm, TCP to centroid {:.1f} mm, dock {:.1f} mm; {}", r->part,
                         r->success ? "SUCCESS" : "FAILED (" + r->outcome + ")", metric("pose_add_s_mm"),
                         metric("tcp_centroid_error_mm"), 1000 * metric("dock_position_error_m"), path);
    }
    if (config_.task == MobileManipulatorScenarioConfig::Task::kDockEnvelope) {
      return fmt::format("attack {:+.0f} deg at {:.2f} m: {} in {:.1f} s", metric("attack_angle_deg"),
                         metric("start_distance_m"), dock, metric("dock_time_s"));
    }
    return fmt::format("navigation {} in {:.1f} s over {:.1f} m (AMCL error mean {:.3f} max {:.3f} m), then {}",
                       r->nav_success ? "arrived" : "FAILED", metric("nav_time_s"), metric("nav_path_length_m"),
                       metric("localisation_error_mean_m"), metric("localisation_error_max_m"), dock);
  }

  void WriteReport(const ScenarioSummary& summary, const std::vector<const SeedResult*>& seeds,
                   const OutputDir& out) const override {
    using report_format::NumberOrNull;
    nlohmann::json j;
    j["scenario"] = config_.name;
    j["scenario_file"] = config_.file;
    j["description"] = config_.description;
    j["passed"] = summary.passed;
    j["wall_s"] = summary.wall_s;
    j["criteria"] = nlohmann::json::array();
    for (const auto& k : summary.criteria) {
      j["criteria"].push_back({{"name", k.name}, {"metric", k.metric}, {"op", k.op}, {"threshold", k.threshold},
                               {"value", NumberOrNull(k.value)}, {"passed", k.passed}, {"reference", k.reference}});
    }
    j["metrics"] = report_format::MetricsToJson(summary.metrics);
    j["reference_failure_angle_deg"] = config_.envelope.reference_failure_angle_rad * 180.0 / M_PI;
    j["reference_failure_distance_m"] = config_.envelope.reference_failure_distance_m;
    j["station"] = runner_ ? runner_->SceneOutline() : nlohmann::json{{"marker", {0, 0}}, {"docked", {0, 0, 0}}};
    j["seeds"] = nlohmann::json::array();
    int failed_in = 0, failed_out = 0;
    std::vector<std::string> where;
    for (const SeedResult* s : seeds) {
      if (const auto* r = dynamic_cast<const MobileManipulatorSeedResult*>(s)) {
        j["seeds"].push_back(r->report);
        if (!r->success && config_.task == MobileManipulatorScenarioConfig::Task::kDockEnvelope) {
          (r->cell.in_reference_failure_region ? failed_in : failed_out) += 1;
          where.push_back(fmt::format("{:+.0f} deg at {:.2f} m ({})", r->cell.attack_angle_rad * 180.0 / M_PI,
                                      r->cell.distance_m, r->outcome));
        }
      } else {
        j["seeds"].push_back({{"seed", s->record.seed}, {"completed", false}, {"failure_reason", s->record.failure_reason}});
      }
    }
    std::string text = fmt::format("Here {} of {} runs failed to dock: {} inside the reference's failure region, {} outside it.",
                                   failed_in + failed_out, seeds.size(), failed_in, failed_out);
    if (!where.empty()) {
      text += " Failed starts:";
      for (size_t i = 0; i < where.size(); ++i) text += (i ? ", " : " ") + where[i];
      text += ".";
    }
    j["envelope_summary"] = text;
    const bool fetch = config_.task == MobileManipulatorScenarioConfig::Task::kFetchPart;
    if (fetch) {
      // The behaviour drawn with the transitions the runs took, and the per-part table beside paper 002's Tables 1-2.
      std::vector<control::BehaviourTrace> traces;
      for (const SeedResult* s : seeds) {
        if (const auto* r = dynamic_cast<const MobileManipulatorSeedResult*>(s)) traces.push_back(r->behaviour_trace);
      }
      j["behaviour_svg"] = BehaviourDiagramSvg(config_.fetch.behaviour, traces);
      // Paper 002: Table 1's ADD(S) per object (synthetic test images, %) and Table 2's executions / successes.
      static const std::map<std::string, std::array<double, 3>> kReference = {
          {"part_1", {5.12, 7, 6}}, {"part_2", {1.02, 4, 3}}, {"part_3", {86.05, 5, 5}},
          {"part_4", {8.77, 3, 0}}, {"part_5", {68.89, 6, 6}}, {"part_6", {87.47, 5, 5}}};
      j["parts"] = nlohmann::json::array();
      for (const auto& part : config_.fetch.parts) {
        int runs = 0, ok = 0, accepted = 0, estimated = 0;
        double add_sum = 0.0;
        for (const SeedResult* s : seeds) {
          const auto* r = dynamic_cast<const MobileManipulatorSeedResult*>(s);
          if (!r || r->part != part.model) continue;
          ++runs;
          const auto& m = r->record.metrics;
          ok += m.count("fetch_success") && m.at("fetch_success") > 0.5;
          if (m.count("pose_add_s_mm")) {
            ++estimated;
            add_sum += m.at("pose_add_s_mm");
            accepted += m.count("pose_add_s_accepted") && m.at("pose_add_s_accepted") > 0.5;
          }
        }
        nlohmann::json row = {{"part", part.model}, {"symmetric", part.symmetric}, {"runs", runs}, {"successes", ok},
                              {"estimated", estimated}, {"add_s_accepted", accepted},
                              {"add_s_mean_mm", estimated ? NumberOrNull(add_sum / estimated) : nlohmann::json()}};
        const auto ref = kReference.find(part.model);
        if (ref != kReference.end()) {
          row["reference_add_s_percent"] = ref->second[0];
          row["reference_runs"] = ref->second[1];
          row["reference_successes"] = ref->second[2];
        }
        j["parts"].push_back(row);
      }
    }
    if (runner_ && (config_.task == MobileManipulatorScenarioConfig::Task::kNavDock || fetch)) {
      // The recorded map and the planning map, as map_server files (ROS tools read them unchanged).
      fs::create_directories(out.Path("map"));
      control::WriteOccupancyGrid(runner_->recorded_map(), out.Path("map/recorded_map.yaml").string());
      control::WriteOccupancyGrid(runner_->planning_map(), out.Path("map/planning_map.yaml").string());
      const auto& g = runner_->planning_map();
      // The map as a picture for the page: free white, occupied black, unknown grey, +y up.
      cv::Mat img(g.height, g.width, CV_8UC1);
      for (int iy = 0; iy < g.height; ++iy) {
        for (int ix = 0; ix < g.width; ++ix) {
          const int8_t v = g.At(ix, iy);
          img.at<uint8_t>(g.height - 1 - iy, ix) =
              v == common::OccupancyGrid::kOccupied ? 40 : (v == common::OccupancyGrid::kFree ? 255 : 200);
        }
      }
      std::vector<unsigned char> png;
      cv::imencode(".png", img, png);
      j["map"] = {{"file", "map/planning_map.yaml"}, {"width", g.width}, {"height", g.height},
                  {"resolution", g.resolution}, {"origin", {g.origin_x, g.origin_y}},
                  {"png_base64", report_format::Base64(png)}};
      j["task"] = fetch ? "fetch_part" : "nav_dock";
    } else if (config_.task == MobileManipulatorScenarioConfig::Task::kHandEyeCalibration) {
      j["task"] = "hand_eye_calibration";
    } else {
      j["task"] = "dock_envelope";
    }
    out.WriteFile("aimm.json", j.dump(1));
    WriteMobileManipulatorReportHtml(out.Path("report.html").string(), j);
  }

 private:
  static std::vector<const MobileManipulatorSeedResult*> Ours(const std::vector<const SeedResult*>& seeds) {
    std::vector<const MobileManipulatorSeedResult*> out;
    for (const SeedResult* s : seeds) {
      if (const auto* r = dynamic_cast<const MobileManipulatorSeedResult*>(s)) out.push_back(r);
    }
    return out;
  }

  MobileManipulatorScenarioConfig config_;
  ScenarioInfo info_;
  std::unique_ptr<MobileManipulatorRunner> runner_;
};

std::unique_ptr<Scenario> Load(const std::string& file) {
  return std::make_unique<MobileManipulatorScenario>(LoadMobileManipulatorScenario(file));
}

}  // namespace

std::unique_ptr<ScenarioSystem> MakeMobileManipulatorSystem() {
  return std::make_unique<BasicScenarioSystem>(
      "mobile_manipulator",
      "industrial mobile manipulator (paper 002): ArUco docking envelope of a swerve base in a workshop",
      Load, MobileManipulatorMetrics);
}

}  // namespace scenarios
