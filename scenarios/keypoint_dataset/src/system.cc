#include "scenarios/keypoint_dataset/system.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <spdlog/fmt/fmt.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/learned_keypoint_detector.h"
#include "scenarios/core/seed_files.h"
#include "scenarios/keypoint_dataset/config.h"
#include "scenarios/keypoint_dataset/report_page.h"
#include "scenarios/keypoint_dataset/runner.h"
#include "scenarios/keypoint_dataset/scoring.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;

class KeypointImageResult : public SeedResult {
 public:
  EvaluatedImage image;
};

std::string ImageName(int seed) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", seed);
  return name;
}

nlohmann::json AnnotationJson(const KeypointAnnotation& a) {
  return {{"instance", a.instance},
          {"class", a.class_name},
          {"keypoints", SavedNumbers(a.keypoints)},
          {"num_keypoints", a.num_keypoints},
          {"visible_keypoints", a.visible_keypoints},
          {"bbox", SavedNumbers({a.bbox[0], a.bbox[1], a.bbox[2], a.bbox[3]})},
          {"area", SavedNumber(a.area)},
          {"range_m", SavedNumber(a.range_m)},
          {"detectable", a.detectable}};
}
KeypointAnnotation AnnotationFromJson(const nlohmann::json& j) {
  KeypointAnnotation a;
  a.instance = j.at("instance").get<std::string>();
  a.class_name = j.at("class").get<std::string>();
  a.keypoints = LoadedNumbers(j.at("keypoints"));
  a.num_keypoints = j.at("num_keypoints").get<int>();
  a.visible_keypoints = j.at("visible_keypoints").get<int>();
  const auto b = LoadedNumbers(j.at("bbox"));
  if (b.size() != 4) throw std::invalid_argument("bbox: expected 4 numbers");
  a.bbox = {b[0], b[1], b[2], b[3]};
  a.area = LoadedNumber(j.at("area"));
  a.range_m = LoadedNumber(j.at("range_m"));
  a.detectable = j.at("detectable").get<bool>();
  return a;
}
nlohmann::json DetectionJson(const perception::KeypointDetection& d) {
  nlohmann::json kps = nlohmann::json::array();
  for (const auto& k : d.keypoints) kps.push_back({SavedNumber(k.u), SavedNumber(k.v), SavedNumber(k.score)});
  return {{"class", d.class_name}, {"score", SavedNumber(d.score)}, {"keypoints", kps}};
}
perception::KeypointDetection DetectionFromJson(const nlohmann::json& j) {
  perception::KeypointDetection d;
  d.class_name = j.at("class").get<std::string>();
  d.score = LoadedNumber(j.at("score"));
  for (const auto& k : j.at("keypoints")) d.keypoints.push_back({LoadedNumber(k.at(0)), LoadedNumber(k.at(1)), LoadedNumber(k.at(2))});
  return d;
}

class KeypointDatasetScenario : public Scenario {
 public:
  explicit KeypointDatasetScenario(KeypointDatasetConfig config)
      : config_(std::move(config)),
        info_{"keypoint_dataset", config_.file, config_.name, config_.description, config_.images,
              config_.ci_images, config_.images, "image", config_.criteria} {}

  const ScenarioInfo& info() const override { return info_; }
  const MetricCatalogue& metrics() const override { return KeypointDatasetMetrics(); }

  void Prepare(const RunContext& context) override {
    runner_ = std::make_unique<KeypointDatasetRunner>(config_, *context.gl);
    if (config_.evaluate_model.empty()) return;
    try {
      detector_ = std::make_unique<perception::LearnedKeypointDetector>(config_.evaluate_model);
      detector_->CheckClasses(runner_->classes());
    } catch (const perception::ModelFileError& e) {
      throw ScenarioError(e.file(), e.field(), e.detail() + " (evaluate.model of " + config_.file + ")");
    }
  }

  std::unique_ptr<SeedResult> RunSeed(const SeedContext& seed) override {
    const auto start = std::chrono::steady_clock::now();
    auto result = std::make_unique<KeypointImageResult>();
    RunRecord& rec = result->record;
    rec.seed = seed.seed;
    const auto render_start = std::chrono::steady_clock::now();
    RenderedSample sample = runner_->Render(seed.seed);
    const double render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - render_start).count();
    cv::Mat bgr;
    cv::cvtColor(sample.rgb, bgr, cv::COLOR_RGB2BGR);
    fs::create_directories(seed.staging / "images");
    fs::create_directories(seed.staging / "depth");
    cv::imwrite((seed.staging / "images" / ImageName(seed.seed)).string(), bgr);
    cv::Mat depth_mm;  // 16-bit millimetres, 0 invalid (BOP's depth images with depth_scale 1)
    sample.depth.convertTo(depth_mm, CV_16U, 1000.0);
    cv::imwrite((seed.staging / "depth" / ImageName(seed.seed)).string(), depth_mm);

    int detectable = 0, in_frame = 0, visible = 0;
    for (const auto& a : sample.annotations) {
      detectable += a.detectable;
      in_frame += a.num_keypoints;
      visible += a.visible_keypoints;
      if (a.detectable) rec.metrics["detectable_" + a.class_name] += 1;
    }
    for (const auto& c : runner_->classes()) rec.metrics.emplace("detectable_" + c.class_name, 0.0);
    rec.metrics["images"] = 1;
    rec.metrics["objects_placed"] = sample.objects_placed;
    rec.metrics["instances_labelled"] = static_cast<double>(sample.annotations.size());
    rec.metrics["detectable_instances"] = detectable;
    rec.metrics["detectable_per_image"] = detectable;
    rec.metrics["visible_keypoint_fraction"] = in_frame ? static_cast<double>(visible) / in_frame : 0.0;
    rec.metrics["timing_render_ms"] = render_ms;
    if (detector_) {
      perception::StageTimer timer;
      result->image.detections = detector_->Detect(sample.rgb, &timer);
      for (const auto& [stage, st] : timer.Stats()) {
        rec.timings.push_back({stage, st.count, st.mean_ms, st.p95_ms, st.max_ms});
        rec.metrics["timing_" + stage + "_ms"] = st.mean_ms;
      }
    }
    result->image.truth = std::move(sample.annotations);
    rec.completed = true;
    rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  std::map<std::string, double> PoolSeeds(const std::vector<const SeedResult*>& completed) const override {
    std::map<std::string, double> m;
    if (config_.evaluate_model.empty()) return m;
    std::vector<const EvaluatedImage*> images;
    for (const auto* s : completed) images.push_back(&static_cast<const KeypointImageResult*>(s)->image);
    const auto eval = EvaluateKeypoints(images, runner_->classes(), config_.oks_sigma);
    int correct = 0, total = 0, false_instances = 0;
    std::vector<double> errors;
    for (const auto& [cls, e] : eval) {
      m["pck_" + cls] = e.pck;
      m["oks_ap_" + cls] = e.oks_ap;
      m["oks_ap50_" + cls] = e.oks_ap50;
      m["oks_ar_" + cls] = e.oks_ar;
      m["instance_recall_" + cls] = e.instances ? static_cast<double>(e.matched_instances) / e.instances : std::nan("");
      correct += e.correct_keypoints;
      total += e.visible_keypoints;
      false_instances += e.false_instances;
      errors.insert(errors.end(), e.pixel_errors.begin(), e.pixel_errors.end());
    }
    m["pck"] = total ? static_cast<double>(correct) / total : std::nan("");
    m["false_instances_per_image"] = images.empty() ? std::nan("") : static_cast<double>(false_instances) / images.size();
    std::sort(errors.begin(), errors.end());
    auto q = [&](double p) { return errors.empty() ? std::nan("") : errors[static_cast<size_t>(p * (errors.size() - 1))]; };
    m["keypoint_error_px_median"] = q(0.5);
    m["keypoint_error_px_p90"] = q(0.9);
    const sim::SimulatedKeypointDetectorConfig f = FitSimulatedDetector(images, eval, {}).config;
    m["fitted_pixel_noise_px"] = f.pixel_noise_px;
    m["fitted_far_pixel_noise_per_m"] = f.far_pixel_noise_per_m;
    m["fitted_keypoint_miss_rate"] = f.keypoint_miss_rate;
    m["fitted_keypoint_miss_rate_per_m"] = f.keypoint_miss_rate_per_m;
    m["fitted_instance_miss_rate"] = f.instance_miss_rate;
    m["fitted_class_confusion_rate"] = f.class_confusion_rate;
    m["fitted_false_instances_per_frame"] = f.false_instances_per_frame;
    return m;
  }

  void WriteReport(const ScenarioSummary& summary, const std::vector<const SeedResult*>& seeds,
                   const OutputDir& out) const override {
    // COCO keypoints: one category per class (ids in pool order), images and annotations in seed order.
    nlohmann::json coco;
    coco["info"] = {{"description", config_.name}, {"version", summary.revision}};
    coco["licenses"] = nlohmann::json::array();
    coco["categories"] = nlohmann::json::array();
    std::map<std::string, int> category;
    for (const auto& c : runner_->classes()) {
      category[c.class_name] = static_cast<int>(category.size()) + 1;
      coco["categories"].push_back({{"id", category[c.class_name]}, {"name", c.class_name}, {"supercategory", "furniture"},
                                    {"keypoints", c.keypoint_names}, {"skeleton", nlohmann::json::array()}});
    }
    coco["images"] = nlohmann::json::array();
    coco["annotations"] = nlohmann::json::array();
    int ann_id = 0;
    std::vector<const KeypointImageResult*> images;
    for (const auto* s : seeds) {
      if (!s->record.completed) continue;
      const auto* r = static_cast<const KeypointImageResult*>(s);
      images.push_back(r);
      const int id = s->record.seed;
      coco["images"].push_back({{"id", id}, {"file_name", "images/" + ImageName(id)}, {"width", config_.width},
                                {"height", config_.height}, {"depth_file", "depth/" + ImageName(id)}});
      for (const auto& a : r->image.truth) {
        coco["annotations"].push_back({{"id", ++ann_id}, {"image_id", id}, {"category_id", category.at(a.class_name)},
                                       {"keypoints", a.keypoints}, {"num_keypoints", a.num_keypoints},
                                       {"bbox", {a.bbox[0], a.bbox[1], a.bbox[2], a.bbox[3]}}, {"area", a.area},
                                       {"iscrowd", 0}, {"instance", a.instance},
                                       {"detectable", a.detectable}, {"range_m", a.range_m}});
      }
    }
    out.WriteFile("annotations/keypoints_coco.json", coco.dump());
    std::vector<const EvaluatedImage*> evaluated;
    std::vector<int> ids;
    for (const auto* r : images) {
      evaluated.push_back(&r->image);
      ids.push_back(r->record.seed);
    }
    WriteKeypointDatasetPage(config_, runner_->classes(), summary, evaluated, ids, !config_.evaluate_model.empty(), out);
    if (!config_.evaluate_model.empty()) {
      // The simulated detector calibrated to the learned one: a furniture scenario's `detector:` block.
      const SimulatedDetectorFit fit =
          FitSimulatedDetector(evaluated, EvaluateKeypoints(evaluated, runner_->classes(), config_.oks_sigma), {});
      const auto& c = fit.config;
      out.WriteFile("detector_calibration.yaml",
                    fmt::format("# The simulated keypoint detector's error model fitted to {} on {} images of {} "
                                "(revision {}):\n# {} detectable instances, {} visible keypoints of matched instances. "
                                "Paste as a furniture scenario's detector block.\n"
                                "detector: {{kind: simulated, pixel_noise_px: {:.3f}, far_range_start_m: {:.1f}, "
                                "far_pixel_noise_per_m: {:.3f}, keypoint_miss_rate: {:.4f}, keypoint_miss_rate_per_m: {:.4f}, "
                                "instance_miss_rate: {:.4f}, class_confusion_rate: {:.4f}, false_instances_per_frame: {:.4f}}}\n",
                                config_.evaluate_model, fit.images, config_.name, summary.revision, fit.instances,
                                fit.keypoints, c.pixel_noise_px, c.far_range_start_m, c.far_pixel_noise_per_m,
                                c.keypoint_miss_rate, c.keypoint_miss_rate_per_m, c.instance_miss_rate,
                                c.class_confusion_rate, c.false_instances_per_frame));
    }
  }

  std::string SeedHeadline(const SeedResult& result) const override {
    const auto& m = result.record.metrics;
    return m.count("detectable_instances") ? std::to_string(static_cast<int>(m.at("detectable_instances"))) + " detectable" : "";
  }

  nlohmann::json SaveSeed(const SeedResult& result) const override {
    const auto& r = static_cast<const KeypointImageResult&>(result);
    nlohmann::json truth = nlohmann::json::array(), dets = nlohmann::json::array();
    for (const auto& a : r.image.truth) truth.push_back(AnnotationJson(a));
    for (const auto& d : r.image.detections) dets.push_back(DetectionJson(d));
    return {{"annotations", truth}, {"detections", dets}};
  }
  std::unique_ptr<SeedResult> LoadSeed(const nlohmann::json& saved) const override {
    auto r = std::make_unique<KeypointImageResult>();
    try {
      for (const auto& a : saved.at("annotations")) r->image.truth.push_back(AnnotationFromJson(a));
      for (const auto& d : saved.at("detections")) r->image.detections.push_back(DetectionFromJson(d));
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(std::string("keypoint_dataset seed: ") + e.what());
    }
    return r;
  }

 private:
  KeypointDatasetConfig config_;
  ScenarioInfo info_;
  std::unique_ptr<KeypointDatasetRunner> runner_;
  std::unique_ptr<perception::LearnedKeypointDetector> detector_;
};

std::unique_ptr<Scenario> Load(const std::string& file) {
  return std::make_unique<KeypointDatasetScenario>(LoadKeypointDatasetScenario(file));
}

}  // namespace

std::unique_ptr<ScenarioSystem> MakeKeypointDatasetSystem() {
  return std::make_unique<BasicScenarioSystem>(
      "keypoint_dataset", "rendered keypoint training/held-out sets (COCO keypoints) and learned-detector evaluation",
      Load, KeypointDatasetMetrics);
}

}  // namespace scenarios
