#include "scenarios/dataset_cell/system.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>

#include "control/hemisphere_viewpoints.h"
#include "scenarios/dataset_cell/config.h"
#include "scenarios/dataset_cell/label_accuracy_page.h"
#include "scenarios/dataset_cell/runner.h"
#include "scenarios/dataset_cell/scoring.h"
#include "scenarios/core/seed_files.h"
#include "scenarios/reporting/format.h"

namespace scenarios {
namespace {

using report_format::MetricsToJson;
using report_format::NumberOrNull;

class DatasetCaseSeedResult : public SeedResult {
 public:
  DatasetCaseResult result;
  nlohmann::json case_json;  // the case's entry of label_accuracy.json
};

nlohmann::json NumberMapJson(const std::map<std::string, double>& m) {
  nlohmann::json o = nlohmann::json::object();
  for (const auto& [k, v] : m) o[k] = SavedNumber(v);
  return o;
}
std::map<std::string, double> NumberMapFromJson(const nlohmann::json& j) {
  std::map<std::string, double> m;
  for (const auto& [k, v] : j.items()) m[k] = LoadedNumber(v);
  return m;
}

nlohmann::json CaseJson(const DatasetCase& dc, const DatasetCaseResult& r, size_t viewpoints) {
  nlohmann::json j;
  j["name"] = r.name;
  j["passed"] = r.passed;
  j["completed"] = r.completed;
  j["failure_reason"] = r.failure_reason;
  j["wall_s"] = r.wall_s;
  const auto& s = dc.annotation.segmentation;
  const auto& f = dc.faults;
  j["settings"] = {{"viewpoints", viewpoints},
                   {"radius_mm", dc.viewpoints.radius_m * 1e3},
                   {"azimuth_step_deg", dc.viewpoints.azimuth_step_rad * 180 / M_PI},
                   {"polar_step_deg", dc.viewpoints.polar_step_rad * 180 / M_PI},
                   {"use_depth", s.depth.enabled},
                   {"chroma_gray", {s.chroma.gray_min, s.chroma.gray_max}},
                   {"depth_threshold_mm", s.depth.max_depth_m * 1e3},
                   {"faults",
                    {{"hand_eye_translation_mm", f.hand_eye_translation_m * 1e3},
                     {"hand_eye_rotation_deg", f.hand_eye_rotation_rad * 180 / M_PI},
                     {"joint_offset_deg", f.joint_offset_rad * 180 / M_PI},
                     {"placement_translation_mm", f.placement_translation_m * 1e3},
                     {"placement_rotation_deg", f.placement_rotation_rad * 180 / M_PI},
                     {"light_scale", f.light_scale}}}};
  j["overall"] = MetricsToJson(r.overall);
  j["per_class"] = nlohmann::json::object();
  for (const auto& [k, m] : r.per_class) j["per_class"][k] = MetricsToJson(m);
  j["criteria"] = nlohmann::json::array();
  for (const auto& c : r.criteria) {
    j["criteria"].push_back({{"name", c.name}, {"metric", c.metric}, {"op", c.op}, {"threshold", c.threshold},
                             {"value", NumberOrNull(c.value)}, {"passed", c.passed}, {"reference", c.reference}});
  }
  j["images"] = nlohmann::json::array();
  for (const auto& e : r.images) {
    j["images"].push_back({{"part", e.part}, {"view", e.view}, {"polar_deg", e.polar_deg},
                           {"azimuth_deg", e.azimuth_deg}, {"labelled", e.labelled},
                           {"mask_iou", NumberOrNull(e.mask_iou)}, {"bbox_iou", NumberOrNull(e.bbox_iou)},
                           {"trans_err_nominal_mm", NumberOrNull(e.trans_err_nominal_mm)},
                           {"trans_err_refined_mm", NumberOrNull(e.trans_err_refined_mm)},
                           {"rot_err_deg", NumberOrNull(e.rot_err_deg)}, {"box3d_iou", NumberOrNull(e.box3d_iou)},
                           {"visible_px", e.visible_px}});
  }
  j["thumbnails"] = r.thumbnails;
  return j;
}

class DatasetCellScenario : public Scenario {
 public:
  explicit DatasetCellScenario(DatasetScenarioConfig config) : config_(std::move(config)) {
    info_.kind = "dataset_cell";
    info_.file = config_.file;
    info_.name = config_.name;
    info_.description = config_.description;
    info_.seeds = info_.ci_seeds = info_.max_seed = static_cast<int>(config_.cases.size());
    info_.seed_noun = "case";
    // A case's criteria hold on that case's metrics, "<case>.<metric>" in the summary.
    for (const auto& dc : config_.cases) {
      for (CriterionConfig k : dc.criteria) {
        k.metric = dc.name + "." + k.metric;
        info_.criteria.push_back(k);
      }
    }
  }

  const ScenarioInfo& info() const override { return info_; }
  const MetricCatalogue& metrics() const override { return DatasetCellMetrics(); }

  void Prepare(const RunContext& context) override {
    runner_ = std::make_unique<DatasetRunner>(config_, *context.gl, context.ci);
    runner_->Prepare();  // unreachable viewpoints, a part out of view: ScenarioError, nothing written
  }

  std::unique_ptr<SeedResult> RunSeed(const SeedContext& seed) override {
    const size_t index = static_cast<size_t>(seed.seed - 1);
    const DatasetCase& dc = config_.cases.at(index);
    spdlog::info("[{}] case {} {}: {} parts", config_.name, seed.seed, dc.name, runner_->parts().size());
    auto r = std::make_unique<DatasetCaseSeedResult>();
    r->result = runner_->RunCase(index, (seed.staging / dc.name).string(),
                                 [](const std::string& line) { spdlog::info("{}", line); });
    const size_t views = control::GenerateHemisphereViewpoints(dc.viewpoints).size();
    r->case_json = CaseJson(dc, r->result, views);
    {
      // cases.jsonl: one line per finished case (without the per-image rows), appended as runs.jsonl is.
      std::ofstream jl(seed.staging / "cases.jsonl", std::ios::app);
      nlohmann::json line = r->case_json;
      line.erase("images");
      line.erase("thumbnails");
      jl << line.dump() << "\n";
    }
    r->record.completed = r->result.completed;
    r->record.failure_reason = r->result.completed ? "" : "case " + dc.name + ": " + r->result.failure_reason;
    r->record.wall_s = r->result.wall_s;
    r->record.metrics = r->result.overall;
    r->record.frames_hash = r->result.frames_hash;
    return r;
  }

  std::map<std::string, double> PoolSeeds(const std::vector<const SeedResult*>& completed) const override {
    std::map<std::string, double> out;
    for (const SeedResult* s : completed) {
      const auto* d = dynamic_cast<const DatasetCaseSeedResult*>(s);
      if (!d) continue;
      for (const auto& [k, v] : d->result.overall) out[d->result.name + "." + k] = v;
    }
    return out;
  }

  nlohmann::json SaveSeed(const SeedResult& s) const override {
    const auto& d = dynamic_cast<const DatasetCaseSeedResult&>(s);
    const DatasetCaseResult& r = d.result;
    nlohmann::json images = nlohmann::json::array(), parts = nlohmann::json::array(), criteria = nlohmann::json::array(),
                   per_class = nlohmann::json::object();
    for (const auto& e : r.images) {
      images.push_back({e.part, e.view, SavedNumber(e.polar_deg), SavedNumber(e.azimuth_deg), e.labelled,
                        SavedNumber(e.mask_iou), SavedNumber(e.bbox_iou), SavedNumber(e.trans_err_nominal_mm),
                        SavedNumber(e.trans_err_refined_mm), SavedNumber(e.rot_err_deg), SavedNumber(e.box3d_iou),
                        e.visible_px});
    }
    for (const auto& p : r.parts) {
      parts.push_back({p.part, p.box_ok, SavedNumber(p.box3d_size_err_mm), SavedNumber(p.cloud_to_model_mm_mean),
                       SavedNumber(p.cloud_to_model_mm_p95), SavedNumber(p.cloud_coverage), p.cloud_points,
                       SavedNumber(p.acquisition_s), p.samples});
    }
    for (const auto& c : r.criteria) {
      criteria.push_back({c.name, c.metric, c.op, SavedNumber(c.threshold), c.reference, SavedNumber(c.value), c.passed,
                          SavedNumber(c.confidence), SavedNumber(c.bound)});
    }
    for (const auto& [k, m] : r.per_class) per_class[k] = NumberMapJson(m);
    return {{"name", r.name}, {"completed", r.completed}, {"failure_reason", r.failure_reason}, {"images", images},
            {"parts", parts}, {"overall", NumberMapJson(r.overall)}, {"per_class", per_class},
            {"criteria", criteria}, {"passed", r.passed}, {"thumbnails", r.thumbnails},
            {"wall_s", SavedNumber(r.wall_s)}, {"case_json", d.case_json}};
  }

  std::unique_ptr<SeedResult> LoadSeed(const nlohmann::json& j) const override {
    auto d = std::make_unique<DatasetCaseSeedResult>();
    DatasetCaseResult& r = d->result;
    try {
      r.name = j.at("name").get<std::string>();
      r.completed = j.at("completed").get<bool>();
      r.failure_reason = j.at("failure_reason").get<std::string>();
      for (const auto& e : j.at("images")) {
        r.images.push_back({e.at(0).get<std::string>(), e.at(1).get<int>(), LoadedNumber(e.at(2)), LoadedNumber(e.at(3)),
                            e.at(4).get<bool>(), LoadedNumber(e.at(5)), LoadedNumber(e.at(6)), LoadedNumber(e.at(7)),
                            LoadedNumber(e.at(8)), LoadedNumber(e.at(9)), LoadedNumber(e.at(10)), e.at(11).get<int>()});
      }
      for (const auto& p : j.at("parts")) {
        r.parts.push_back({p.at(0).get<std::string>(), p.at(1).get<bool>(), LoadedNumber(p.at(2)), LoadedNumber(p.at(3)),
                           LoadedNumber(p.at(4)), LoadedNumber(p.at(5)), p.at(6).get<int>(), LoadedNumber(p.at(7)),
                           p.at(8).get<int>()});
      }
      r.overall = NumberMapFromJson(j.at("overall"));
      for (const auto& [k, m] : j.at("per_class").items()) r.per_class[k] = NumberMapFromJson(m);
      for (const auto& c : j.at("criteria")) {
        r.criteria.push_back({c.at(0).get<std::string>(), c.at(1).get<std::string>(), c.at(2).get<std::string>(),
                              LoadedNumber(c.at(3)), c.at(4).get<std::string>(), LoadedNumber(c.at(5)),
                              c.at(6).get<bool>(), LoadedNumber(c.at(7)), LoadedNumber(c.at(8))});
      }
      r.passed = j.at("passed").get<bool>();
      r.thumbnails = j.at("thumbnails");
      r.wall_s = LoadedNumber(j.at("wall_s"));
      d->case_json = j.at("case_json");
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(std::string("dataset case: ") + e.what());
    }
    return d;
  }

  std::string SeedHeadline(const SeedResult& s) const override {
    const auto* d = dynamic_cast<const DatasetCaseSeedResult*>(&s);
    if (!d) return "";
    const auto& m = d->result.overall;
    auto metric = [&](const char* k) { return m.count(k) ? m.at(k) : NAN; };
    return fmt::format("{} {}: mask IoU {:.3f}, box IoU {:.3f}, pose error {:.2f} mm nominal -> {:.2f} mm refined",
                       d->result.name, d->result.passed ? "PASS" : "FAIL", metric("mask_iou_mean"),
                       metric("bbox_iou_mean"), metric("trans_err_nominal_mm_mean"), metric("trans_err_refined_mm_mean"));
  }

  void WriteReport(const ScenarioSummary& summary, const std::vector<const SeedResult*>& seeds,
                   const OutputDir& out) const override {
    nlohmann::json cases = nlohmann::json::array();
    for (const SeedResult* s : seeds) {
      if (const auto* d = dynamic_cast<const DatasetCaseSeedResult*>(s)) {
        cases.push_back(d->case_json);
      } else {  // the case threw before it had a result
        cases.push_back({{"name", config_.cases.at(s->record.seed - 1).name}, {"passed", false}, {"completed", false},
                         {"failure_reason", s->record.failure_reason}, {"wall_s", s->record.wall_s},
                         {"criteria", nlohmann::json::array()}, {"images", nlohmann::json::array()},
                         {"thumbnails", nlohmann::json::array()}});
      }
    }
    const nlohmann::json la = {{"scenario", config_.name}, {"scenario_file", config_.file},
                               {"description", config_.description}, {"passed", summary.passed},
                               {"wall_s", summary.wall_s}, {"cases", cases}};
    out.WriteFile("label_accuracy.json", la.dump(1));
    WriteLabelAccuracyHtml(out.Path("label_accuracy.html").string(), la);
  }

 private:
  DatasetScenarioConfig config_;
  ScenarioInfo info_;
  std::unique_ptr<DatasetRunner> runner_;
};

std::unique_ptr<Scenario> Load(const std::string& file) {
  return std::make_unique<DatasetCellScenario>(LoadDatasetScenario(file));
}

}  // namespace

std::unique_ptr<ScenarioSystem> MakeDatasetCellSystem() {
  return std::make_unique<BasicScenarioSystem>(
      "dataset_cell", "UR5 eye-in-hand cell rendering and labelling a part dataset (ref 003): label accuracy, BOP/COCO/YOLO",
      Load, DatasetCellMetrics);
}

}  // namespace scenarios
