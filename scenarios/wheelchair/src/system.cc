#include "scenarios/wheelchair/system.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenarios/core/seed_files.h"
#include "scenarios/reporting/format.h"
#include "scenarios/reporting/tum.h"
#include "scenarios/wheelchair/mot_challenge.h"
#include "scenarios/wheelchair/config.h"
#include "scenarios/wheelchair/report_page.h"
#include "scenarios/wheelchair/runner.h"
#include "scenarios/wheelchair/scoring.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;

nlohmann::json StatsJson(const DepthErrorStats& s) {
  using report_format::NumberOrNull;
  return {{"n", s.n}, {"median_cm", NumberOrNull(s.median_cm)}, {"mean_cm", NumberOrNull(s.mean_cm)},
          {"std_cm", NumberOrNull(s.std_cm)}, {"median_pct", NumberOrNull(s.median_pct)},
          {"mean_pct", NumberOrNull(s.mean_pct)}, {"std_pct", NumberOrNull(s.std_pct)},
          {"mean_true_m", NumberOrNull(s.mean_true_m)}, {"signed_mean_cm", NumberOrNull(s.signed_mean_cm)}};
}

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
json BoxJson(const perception::BoxDetection& b) {
  return {b.class_name, SavedNumber(b.score), SavedNumber(b.x), SavedNumber(b.y), SavedNumber(b.width), SavedNumber(b.height)};
}
perception::BoxDetection BoxFromJson(const json& j) {
  perception::BoxDetection b;
  b.class_name = j.at(0).get<std::string>();
  b.score = LoadedNumber(j.at(1));
  b.x = LoadedNumber(j.at(2));
  b.y = LoadedNumber(j.at(3));
  b.width = LoadedNumber(j.at(4));
  b.height = LoadedNumber(j.at(5));
  return b;
}
json TruthJson(const std::vector<TruthBox>& v) {
  json a = json::array();
  for (const auto& t : v) a.push_back({t.object_id, t.class_name, BoxJson(t.box), SavedNumber(t.distance_m)});
  return a;
}
std::vector<TruthBox> TruthFromJson(const json& j) {
  std::vector<TruthBox> v;
  for (const auto& t : j) v.push_back({t.at(0).get<int>(), t.at(1).get<std::string>(), BoxFromJson(t.at(2)), LoadedNumber(t.at(3))});
  return v;
}
json NumberMapJson(const std::map<std::string, double>& m) {
  json o = json::object();
  for (const auto& [k, v] : m) o[k] = SavedNumber(v);
  return o;
}
std::map<std::string, double> NumberMapFromJson(const json& j) {
  std::map<std::string, double> m;
  for (const auto& [k, v] : j.items()) m[k] = LoadedNumber(v);
  return m;
}

// Saves every k-th frame with the detections (thin) and the confirmed tracks (thick, with ids) drawn.
WheelchairFrameHook FrameWriter(const fs::path& dir, int every) {
  return [dir, every, n = 0](const WheelchairFrameView& f) mutable {
    if (n++ % every != 0) return;
    cv::Mat bgr;
    cv::cvtColor(f.images->rgb, bgr, cv::COLOR_RGB2BGR);
    for (const auto& d : *f.detections) {
      const cv::Scalar col = d.class_name == "door" ? cv::Scalar(255, 160, 0) : cv::Scalar(0, 200, 255);
      cv::rectangle(bgr, cv::Rect2d(d.x, d.y, d.width, d.height), col, 1);
    }
    for (const auto& t : *f.tracks) {
      const cv::Scalar col = t.class_name == "door" ? cv::Scalar(255, 80, 0) : cv::Scalar(0, 120, 255);
      cv::rectangle(bgr, cv::Rect2d(t.box.x, t.box.y, t.box.width, t.box.height), col, 2);
      cv::putText(bgr, t.class_name + " " + std::to_string(t.id), cv::Point2d(t.box.x + 2, t.box.y + 14),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, col, 1, cv::LINE_AA);
    }
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06.2f.png", f.t);
    cv::imwrite((dir / name).string(), bgr);
  };
}

struct ReferenceFigure {
  const char* quantity;
  double reference;
  const char* metric;
  const char* unit;
};

// Ref 001, Table 1 (detection), Table 2 (depth on 960 detections at 3.75 m mean distance).
constexpr ReferenceFigure kReference[] = {
    {"door precision", 0.90, "door_precision", ""},
    {"door recall", 0.80, "door_recall", ""},
    {"door IoU mean", 0.89, "door_iou_mean", ""},
    {"door IoU median", 0.89, "door_iou_median", ""},
    {"door IoU std", 0.05, "door_iou_std", ""},
    {"door IoUs above 0.5", 0.89, "door_share_iou_above_half", ""},
    {"handle precision", 0.85, "handle_precision", ""},
    {"handle recall", 0.29, "handle_recall", ""},
    {"depth error median", 15.6, "depth_median_cm", "cm"},
    {"depth error mean", 18.1, "depth_mean_cm", "cm"},
    {"depth error std", 13.5, "depth_std_cm", "cm"},
    {"depth error median", 3.2, "depth_median_pct", "%"},
    {"depth error mean", 3.8, "depth_mean_pct", "%"},
    {"depth error std", 2.6, "depth_std_pct", "%"},
    {"mean distance of the depth samples", 3.75, "depth_mean_distance_m", "m"},
};

class WheelchairScenario : public Scenario {
 public:
  explicit WheelchairScenario(WheelchairScenarioConfig config)
      : config_(std::move(config)),
        info_{"wheelchair", config_.file, config_.name, config_.description, config_.seeds, config_.ci_seeds, 0, "seed",
              config_.criteria} {}

  const ScenarioInfo& info() const override { return info_; }
  const MetricCatalogue& metrics() const override { return WheelchairMetrics(); }

  void Prepare(const RunContext& context) override { runner_ = std::make_unique<WheelchairRunner>(config_, *context.gl); }

  std::unique_ptr<SeedResult> RunSeed(const SeedContext& seed) override {
    WheelchairFrameHook hook;
    if (seed.save_frames_every > 0) hook = FrameWriter(seed.staging / "frames", seed.save_frames_every);
    auto r = std::make_unique<WheelchairSeedResult>(runner_->RunSeed(seed.seed, hook));
    fs::create_directories(seed.staging / "trajectories");
    const std::string base = (seed.staging / "trajectories" / ("seed" + std::to_string(seed.seed))).string();
    WriteTumTrajectory(base + "_truth.tum", r->t, r->truth);
    WriteTumTrajectory(base + "_t265.tum", r->t, r->t265);
    WriteTumTrajectory(base + "_wheel_odometry.tum", r->t, r->wheel);
    // The tracker's output and the per-frame truth as MOTChallenge sequences (one per class), so that the CLEAR
    // MOT and IDF1 figures can be recomputed with py-motmetrics or TrackEval; seqmap.txt comes with the report.
    r->mot_sequences = WriteMotChallengeSequences((seed.staging / "mot").string(), "seed" + std::to_string(seed.seed),
                                                  r->mot_frames, config_.camera_rate_hz, config_.width, config_.height);
    return r;
  }

  std::map<std::string, double> PoolSeeds(const std::vector<const SeedResult*>& completed) const override {
    return PoolWheelchairMetrics(Wheelchair(completed));
  }

  json SaveSeed(const SeedResult& result) const override {
    const auto& r = dynamic_cast<const WheelchairSeedResult&>(result);
    json frames = json::array(), mot = json::array(), depth = json::array(), objects = json::array();
    for (const auto& f : r.detection_frames) {
      json d = json::array();
      for (const auto& b : f.detections) d.push_back(BoxJson(b));
      frames.push_back({{"truth", TruthJson(f.truth)}, {"detections", d}});
    }
    for (const auto& f : r.mot_frames) {
      json h = json::array();
      for (const auto& x : f.hypotheses) h.push_back({x.track_id, x.class_name, BoxJson(x.box)});
      mot.push_back({{"truth", TruthJson(f.truth)}, {"hypotheses", h}});
    }
    for (const auto& d : r.depth_samples) {
      depth.push_back({d.class_name, SavedNumber(d.true_m), SavedNumber(d.median_m), SavedNumber(d.centre_m), d.seed,
                       SavedNumber(d.t)});
    }
    for (const auto& o : r.map.objects) {
      objects.push_back({o.name, o.class_name, o.expected, o.mapped, o.entry_id, SavedNumber(o.error_m),
                         SavedNumber(o.horizontal_error_m)});
    }
    const json map = {{"objects", objects}, {"phantom_entry_ids", r.map.phantom_entry_ids},
                      {"expected", r.map.expected}, {"mapped_expected", r.map.mapped_expected},
                      {"missed", r.map.missed}, {"phantoms", r.map.phantoms},
                      {"error_mean_m", NumberMapJson(r.map.error_mean_m)}, {"error_max_m", NumberMapJson(r.map.error_max_m)}};
    return {{"detection_frames", frames}, {"mot_frames", mot}, {"mot_sequences", r.mot_sequences},
            {"depth_samples", depth}, {"map", map}, {"map_phantoms_by_class", r.map_phantoms_by_class},
            {"report", r.report}, {"t", SavedNumbers(r.t)}, {"truth", PosesJson(r.truth)},
            {"t265", PosesJson(r.t265)}, {"wheel", PosesJson(r.wheel)}};
  }

  std::unique_ptr<SeedResult> LoadSeed(const json& j) const override {
    auto r = std::make_unique<WheelchairSeedResult>();
    try {
      for (const auto& f : j.at("detection_frames")) {
        DetectionFrame d;
        d.truth = TruthFromJson(f.at("truth"));
        for (const auto& b : f.at("detections")) d.detections.push_back(BoxFromJson(b));
        r->detection_frames.push_back(std::move(d));
      }
      for (const auto& f : j.at("mot_frames")) {
        MotFrame m;
        m.truth = TruthFromJson(f.at("truth"));
        for (const auto& h : f.at("hypotheses")) m.hypotheses.push_back({h.at(0).get<int>(), h.at(1).get<std::string>(), BoxFromJson(h.at(2))});
        r->mot_frames.push_back(std::move(m));
      }
      r->mot_sequences = j.at("mot_sequences").get<std::vector<std::string>>();
      for (const auto& d : j.at("depth_samples")) {
        r->depth_samples.push_back({d.at(0).get<std::string>(), LoadedNumber(d.at(1)), LoadedNumber(d.at(2)),
                                    LoadedNumber(d.at(3)), d.at(4).get<int>(), LoadedNumber(d.at(5))});
      }
      const json& map = j.at("map");
      for (const auto& o : map.at("objects")) {
        MapObjectError e;
        e.name = o.at(0).get<std::string>();
        e.class_name = o.at(1).get<std::string>();
        e.expected = o.at(2).get<bool>();
        e.mapped = o.at(3).get<bool>();
        e.entry_id = o.at(4).get<int>();
        e.error_m = LoadedNumber(o.at(5));
        e.horizontal_error_m = LoadedNumber(o.at(6));
        r->map.objects.push_back(e);
      }
      r->map.phantom_entry_ids = map.at("phantom_entry_ids").get<std::vector<int>>();
      r->map.expected = map.at("expected").get<int>();
      r->map.mapped_expected = map.at("mapped_expected").get<int>();
      r->map.missed = map.at("missed").get<int>();
      r->map.phantoms = map.at("phantoms").get<int>();
      r->map.error_mean_m = NumberMapFromJson(map.at("error_mean_m"));
      r->map.error_max_m = NumberMapFromJson(map.at("error_max_m"));
      r->map_phantoms_by_class = j.at("map_phantoms_by_class").get<std::map<std::string, int>>();
      r->report = j.at("report");
      r->t = LoadedNumbers(j.at("t"));
      r->truth = PosesFromJson(j.at("truth"));
      r->t265 = PosesFromJson(j.at("t265"));
      r->wheel = PosesFromJson(j.at("wheel"));
    } catch (const json::exception& e) {
      throw std::invalid_argument(std::string("wheelchair seed: ") + e.what());
    }
    return r;
  }

  std::string SeedHeadline(const SeedResult& result) const override {
    const auto& m = result.record.metrics;
    auto metric = [&](const char* k) { return m.count(k) ? m.at(k) : NAN; };
    return fmt::format("door P {:.2f} R {:.2f}  handle P {:.2f} R {:.2f}  depth median {:.1f} cm  map missed {} phantom {}{}"
                       "  t265 drift {:.2f} %",
                       metric("door_precision"), metric("door_recall"), metric("handle_precision"),
                       metric("handle_recall"), metric("depth_median_cm"), metric("map_missed"), metric("map_phantoms"),
                       m.count("approach_success_rate")
                           ? fmt::format("  approach {} ({:.3f} m, {:.1f} deg)",
                                         metric("approach_success_rate") > 0 ? "arrived" : "FAILED",
                                         metric("approach_position_error_max_m"), metric("approach_heading_error_max_deg"))
                           : std::string(),
                       metric("t265_drift_pct_max"));
  }

  void WriteReport(const ScenarioSummary& summary, const std::vector<const SeedResult*>& seeds,
                   const OutputDir& out) const override {
    const WheelchairScenarioConfig& c = config_;
    // A seed that threw has no wheelchair record: it shows as a failed seed with its reason.
    std::vector<WheelchairSeedResult> failed;
    std::vector<const WheelchairSeedResult*> ptrs;
    for (const SeedResult* s : seeds) {
      if (const auto* w = dynamic_cast<const WheelchairSeedResult*>(s)) {
        ptrs.push_back(w);
        continue;
      }
      WheelchairSeedResult f;
      f.record = s->record;
      f.report = {{"seed", s->record.seed}, {"completed", false}, {"failure_reason", s->record.failure_reason}};
      failed.push_back(std::move(f));
    }
    for (const auto& f : failed) ptrs.push_back(&f);
    std::sort(ptrs.begin(), ptrs.end(), [](const auto* a, const auto* b) { return a->record.seed < b->record.seed; });

    // wheelchair.json: everything the report page shows.
    using report_format::NumberOrNull;
    nlohmann::json j;
    j["scenario"] = c.name;
    j["scenario_file"] = c.file;
    j["description"] = c.description;
    j["passed"] = summary.passed;
    j["wall_s"] = summary.wall_s;
    j["mode"] = c.mode == WheelchairScenarioConfig::Mode::kApproach ? "approach" : "scripted";
    j["criteria"] = nlohmann::json::array();
    for (const auto& k : summary.criteria) {
      j["criteria"].push_back({{"name", k.name}, {"metric", k.metric}, {"op", k.op}, {"threshold", k.threshold},
                               {"value", NumberOrNull(k.value)}, {"passed", k.passed}, {"reference", k.reference}});
    }
    j["metrics"] = report_format::MetricsToJson(summary.metrics);
    j["reference_table"] = nlohmann::json::array();
    for (const auto& r : kReference) {
      const auto it = summary.metrics.find(r.metric);
      j["reference_table"].push_back({{"quantity", r.quantity}, {"reference", r.reference}, {"metric", r.metric},
                                      {"measured", NumberOrNull(it == summary.metrics.end() ? NAN : it->second)},
                                      {"unit", r.unit}});
    }
    std::vector<DetectionFrame> frames;
    for (const auto* r : ptrs) frames.insert(frames.end(), r->detection_frames.begin(), r->detection_frames.end());
    j["detection"] = nlohmann::json::object();
    for (const auto& [cls, st] : ScoreDetections(frames)) {
      j["detection"][cls] = {{"detections", st.detections}, {"truths", st.truths}, {"tp", st.tp}, {"fp", st.fp},
                             {"fn", st.fn}, {"precision", NumberOrNull(st.precision)}, {"recall", NumberOrNull(st.recall)},
                             {"iou_mean", NumberOrNull(st.iou_mean)}, {"iou_median", NumberOrNull(st.iou_median)},
                             {"iou_std", NumberOrNull(st.iou_std)},
                             {"share_best_iou_above_half", NumberOrNull(st.share_best_iou_above_half)},
                             {"matched_ious", st.matched_ious}};
    }
    // Depth: both methods on the same detections.
    std::map<std::string, std::map<std::string, std::vector<DepthSample>>> by;  // method -> class ("all") -> samples
    nlohmann::json samples = nlohmann::json::array();
    for (const auto* r : ptrs) {
      for (const auto& s : r->depth_samples) {
        for (const auto& [method, v] : {std::pair<std::string, double>{"median", s.median_m}, {"centre_pixel", s.centre_m}}) {
          if (!std::isfinite(v)) continue;
          by[method]["all"].push_back({s.class_name, s.true_m, v});
          by[method][s.class_name].push_back({s.class_name, s.true_m, v});
        }
        samples.push_back({{"class", s.class_name}, {"true_m", s.true_m}, {"median_m", NumberOrNull(s.median_m)},
                           {"centre_m", NumberOrNull(s.centre_m)}, {"seed", s.seed}, {"t", s.t}});
      }
    }
    nlohmann::json depth;
    depth["bands"] = nlohmann::json::array();
    for (const auto& [method, classes] : by) {
      for (const auto& [cls, v] : classes) {
        depth["methods"][method][cls] = StatsJson(SummariseDepthErrors(v));
        for (const auto& [band, st] : DepthErrorsByBand(v, c.depth_bands_m)) {
          nlohmann::json b = StatsJson(st);
          b["band"] = band;
          b["class"] = cls;
          b["method"] = method;
          depth["bands"].push_back(b);
        }
      }
      nlohmann::json line = nlohmann::json::array();
      for (const auto& [x, y] : SlidingRelativeError(classes.count("all") ? classes.at("all") : std::vector<DepthSample>{}, 5)) {
        line.push_back({x, y});
      }
      depth["sliding"][method] = line;
    }
    // Cap the samples the page plots (the JSON keeps the statistics of all).
    if (samples.size() > 6000) {
      nlohmann::json kept = nlohmann::json::array();
      const size_t step = samples.size() / 6000 + 1;
      for (size_t i = 0; i < samples.size(); i += step) kept.push_back(samples[i]);
      samples = kept;
    }
    depth["samples"] = samples;
    j["depth"] = depth;
    for (const std::string cls : {"all", "door", "handle"}) {
      const MotStats sum = PoolWheelchairMot(ptrs, cls == "all" ? "" : cls);
      j["mot"][cls] = {{"frames", sum.frames}, {"truths", sum.truths}, {"matches", sum.matches},
                       {"false_positives", sum.false_positives}, {"misses", sum.misses}, {"id_switches", sum.id_switches},
                       {"fragmentations", sum.fragmentations}, {"mota", NumberOrNull(sum.mota)},
                       {"motp_iou", NumberOrNull(sum.motp_iou)},
                       {"truth_objects", sum.truth_objects}, {"track_ids", sum.track_ids},
                       {"mostly_tracked", sum.mostly_tracked}, {"mostly_lost", sum.mostly_lost},
                       {"partially_tracked", sum.partially_tracked}, {"predictions", sum.predictions},
                       {"motp_iou_distance", NumberOrNull(sum.motp_iou_distance)}, {"idtp", sum.idtp},
                       {"idfp", sum.idfp}, {"idfn", sum.idfn}, {"idp", NumberOrNull(sum.idp)},
                       {"idr", NumberOrNull(sum.idr)}, {"idf1", NumberOrNull(sum.idf1)}};
    }
    j["seeds"] = nlohmann::json::array();
    for (const auto* r : ptrs) j["seeds"].push_back(r->report);

    std::vector<std::string> sequences;
    for (const auto* r : ptrs) sequences.insert(sequences.end(), r->mot_sequences.begin(), r->mot_sequences.end());
    WriteMotChallengeSeqmap(out.Path("mot/seqmap.txt").parent_path().string(), sequences);
    out.WriteFile("wheelchair.json", j.dump(1));
    WriteWheelchairReportHtml(out.Path("report.html").string(), j);
  }

 private:
  static std::vector<const WheelchairSeedResult*> Wheelchair(const std::vector<const SeedResult*>& seeds) {
    std::vector<const WheelchairSeedResult*> out;
    for (const SeedResult* s : seeds) {
      if (const auto* w = dynamic_cast<const WheelchairSeedResult*>(s)) out.push_back(w);
    }
    return out;
  }

  WheelchairScenarioConfig config_;
  ScenarioInfo info_;
  std::unique_ptr<WheelchairRunner> runner_;
};

std::unique_ptr<Scenario> Load(const std::string& file) {
  return std::make_unique<WheelchairScenario>(LoadWheelchairScenario(file));
}

}  // namespace

std::unique_ptr<ScenarioSystem> MakeWheelchairSystem() {
  return std::make_unique<BasicScenarioSystem>(
      "wheelchair", "smart wheelchair mapping doors and handles and approaching a door (ref 001): detection, depth, MOT, map",
      Load, WheelchairMetrics);
}

}  // namespace scenarios
