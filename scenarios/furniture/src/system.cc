#include "scenarios/furniture/system.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenarios/furniture/config.h"
#include "scenarios/furniture/report_page.h"
#include "scenarios/furniture/runner.h"
#include "scenarios/furniture/scoring.h"
#include "scenarios/core/seed_files.h"
#include "scenarios/reporting/tum.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;

class FurnitureSeedResult : public SeedResult {
 public:
  std::vector<ObjectTrajectory> objects;
  std::string scene_svg;
};

nlohmann::json PoseJson(const common::PlanarPose& p) { return {SavedNumber(p.x), SavedNumber(p.y), SavedNumber(p.yaw)}; }
common::PlanarPose PoseFromJson(const nlohmann::json& j) {
  return {LoadedNumber(j.at(0)), LoadedNumber(j.at(1)), LoadedNumber(j.at(2))};
}

// Every k-th camera frame of the first seed with the detections drawn, for looking at what the detector saw:
// colour with keypoints (green: an instance's keypoints, red: its class label), and depth.
FurnitureFrameHook FrameWriter(const fs::path& dir, int every) {
  return [dir, every, n = 0](const FurnitureFrameView& f) mutable {
    if (n++ % every != 0) return;
    cv::Mat bgr;
    cv::cvtColor(f.images->rgb, bgr, cv::COLOR_RGB2BGR);
    for (const auto& d : *f.detections) {
      cv::Point2d sum(0, 0);
      int k = 0;
      for (const auto& kp : d.keypoints) {
        if (kp.score <= 0) continue;
        cv::circle(bgr, cv::Point2d(kp.u, kp.v), 3, cv::Scalar(0, 255, 0), -1, cv::LINE_AA);
        sum += cv::Point2d(kp.u, kp.v);
        ++k;
      }
      if (k) cv::putText(bgr, d.class_name, sum / k, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
    }
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06.2f", f.t);
    cv::imwrite((dir / (std::string(name) + "_rgb.png")).string(), bgr);
    cv::Mat depth8;
    f.images->depth.convertTo(depth8, CV_8U, 255.0 / 8.0);
    cv::imwrite((dir / (std::string(name) + "_depth.png")).string(), depth8);
  };
}

class FurnitureScenario : public Scenario {
 public:
  explicit FurnitureScenario(FurnitureScenarioConfig config)
      : config_(std::move(config)),
        info_{"furniture", config_.file, config_.name, config_.description, config_.seeds, config_.ci_seeds, 0, "seed",
              config_.criteria} {}

  const ScenarioInfo& info() const override { return info_; }
  const MetricCatalogue& metrics() const override { return FurnitureMetrics(); }

  void Prepare(const RunContext& context) override { runner_ = std::make_unique<FurnitureRunner>(config_, *context.gl); }

  std::unique_ptr<SeedResult> RunSeed(const SeedContext& seed) override {
    FurnitureFrameHook hook;
    if (seed.save_frames_every > 0) hook = FrameWriter(seed.staging / "frames", seed.save_frames_every);
    FurnitureRun run = runner_->RunSeed(seed.seed, hook);
    fs::create_directories(seed.staging / "trajectories");
    for (const auto& o : run.objects) {
      const fs::path base = seed.staging / "trajectories" / ("seed" + std::to_string(seed.seed) + "_" + o.object_name);
      WriteTumTrajectory(base.string() + "_gt.tum", o.t, o.ground_truth);
      WriteTumTrajectory(base.string() + "_est.tum", o.t, o.estimate, &o.estimate_valid);
    }
    auto result = std::make_unique<FurnitureSeedResult>();
    result->objects = std::move(run.objects);
    result->scene_svg = std::move(run.scene_svg);
    result->record = static_cast<RunRecord&&>(std::move(run));
    return result;
  }

  void WriteReport(const ScenarioSummary& summary, const std::vector<const SeedResult*>& seeds,
                   const OutputDir& out) const override {
    std::vector<FurnitureRun> runs;
    for (const SeedResult* s : seeds) {
      FurnitureRun r;
      static_cast<RunRecord&>(r) = s->record;
      if (const auto* f = dynamic_cast<const FurnitureSeedResult*>(s)) {
        r.objects = f->objects;
        r.scene_svg = f->scene_svg;
      }
      runs.push_back(std::move(r));
    }
    WriteFurnitureReportHtml(out.Path("report.html").string(), summary, runs);
  }

  nlohmann::json SaveSeed(const SeedResult& result) const override {
    const auto& f = dynamic_cast<const FurnitureSeedResult&>(result);
    nlohmann::json objects = nlohmann::json::array();
    for (const ObjectTrajectory& o : f.objects) {
      nlohmann::json gt = nlohmann::json::array(), est = nlohmann::json::array();
      for (const auto& p : o.ground_truth) gt.push_back(PoseJson(p));
      for (const auto& p : o.estimate) est.push_back(PoseJson(p));
      objects.push_back({{"object_name", o.object_name}, {"class_name", o.class_name}, {"mobile", o.mobile},
                         {"t", SavedNumbers(o.t)}, {"ground_truth", gt}, {"estimate", est},
                         {"estimate_valid", std::vector<bool>(o.estimate_valid)},
                         {"goal", o.goal ? PoseJson(*o.goal) : nlohmann::json()}});
    }
    return {{"objects", objects}, {"scene_svg", f.scene_svg}};
  }

  std::unique_ptr<SeedResult> LoadSeed(const nlohmann::json& j) const override {
    auto f = std::make_unique<FurnitureSeedResult>();
    try {
      for (const auto& o : j.at("objects")) {
        ObjectTrajectory t;
        t.object_name = o.at("object_name").get<std::string>();
        t.class_name = o.at("class_name").get<std::string>();
        t.mobile = o.at("mobile").get<bool>();
        t.t = LoadedNumbers(o.at("t"));
        for (const auto& p : o.at("ground_truth")) t.ground_truth.push_back(PoseFromJson(p));
        for (const auto& p : o.at("estimate")) t.estimate.push_back(PoseFromJson(p));
        t.estimate_valid = o.at("estimate_valid").get<std::vector<bool>>();
        if (!o.at("goal").is_null()) t.goal = PoseFromJson(o.at("goal"));
        f->objects.push_back(std::move(t));
      }
      f->scene_svg = j.at("scene_svg").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(std::string("furniture seed: ") + e.what());
    }
    return f;
  }

  std::string SeedHeadline(const SeedResult& r) const override {
    const auto& m = r.record.metrics;
    auto metric = [&](const char* k) { return m.count(k) ? m.at(k) : NAN; };
    return fmt::format("ate_mean x {:.3f} m y {:.3f} m yaw {:.2f} deg  success {}  rtf {:.2f}", metric("ate_mean_x_m"),
                       metric("ate_mean_y_m"), metric("ate_mean_yaw_deg"),
                       m.count("success_rate") ? fmt::format("{:.2f}", metric("success_rate")) : "-",
                       metric("real_time_factor"));
  }

 private:
  FurnitureScenarioConfig config_;
  ScenarioInfo info_;
  std::unique_ptr<FurnitureRunner> runner_;
};

std::unique_ptr<Scenario> Load(const std::string& file) {
  return std::make_unique<FurnitureScenario>(LoadFurnitureScenario(file));
}

}  // namespace

std::unique_ptr<ScenarioSystem> MakeFurnitureSystem() {
  return std::make_unique<BasicScenarioSystem>(
      "furniture", "omni robots carrying furniture, tracked by a fixed RGB-D camera (ref 000): ATE, closed-loop success",
      Load, FurnitureMetrics);
}

}  // namespace scenarios
