// The `testbed` command line:
//   testbed run SCENARIO.yaml [--seeds N] [--ci] [--out DIR] [--gl osmesa|egl]  (kind: run or wheelchair)
//   testbed dataset SCENARIO.yaml [--ci] [--out DIR] [--gl osmesa|egl]   render + label a dataset (kind: dataset)
//   testbed suite DIR [--ci] [--out DIR] [--gl osmesa|egl]      every *.yaml under DIR, one results table
// Exit codes: 0 all criteria held, 1 a criterion failed, 2 bad input (nothing written), 3 internal error.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenarios/dataset_config.h"
#include "scenarios/dataset_runner.h"
#include "scenarios/label_accuracy_report.h"
#include "scenarios/report_format.h"
#include "scenarios/report_writer.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scoring.h"
#include "scenarios/wheelchair_config.h"
#include "scenarios/wheelchair_runner.h"

namespace fs = std::filesystem;
using namespace scenarios;

namespace {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Everything about a scenario that can be wrong is checked before any output exists.
ScenarioConfig LoadChecked(const std::string& file) {
  ScenarioConfig c = LoadScenario(file);
  for (size_t i = 0; i < c.criteria.size(); ++i) {
    if (!MetricCatalogue().count(c.criteria[i].metric) && c.criteria[i].metric.rfind("timing_", 0) != 0) {
      std::string known;
      for (const auto& [k, v] : MetricCatalogue()) known += (known.empty() ? "" : ", ") + k;
      throw ScenarioError(file, "criteria[" + std::to_string(i) + "].metric",
                          "unknown metric '" + c.criteria[i].metric + "' (known: " + known + ")");
    }
  }
  return c;
}

DatasetScenarioConfig LoadDatasetChecked(const std::string& file) {
  DatasetScenarioConfig c = LoadDatasetScenario(file);
  const auto& known = DatasetMetricNames();
  for (size_t i = 0; i < c.cases.size(); ++i) {
    for (size_t k = 0; k < c.cases[i].criteria.size(); ++k) {
      const std::string& m = c.cases[i].criteria[k].metric;
      if (std::find(known.begin(), known.end(), m) == known.end()) {
        std::string list;
        for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
        throw ScenarioError(file, "criteria: metric", "unknown dataset metric '" + m + "' (known: " + list + ")");
      }
    }
  }
  return c;
}

using report_format::MetricsToJson;
using report_format::NumberOrNull;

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

// Renders every case into DIR.partial/<case>/ and renames DIR.partial to DIR at the end; cases.jsonl is
// appended per case, so a crash keeps the finished cases.
ScenarioSummary RunDataset(const DatasetScenarioConfig& c, DatasetRunner& runner, const fs::path& out) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path partial = out.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  ScenarioSummary summary;
  summary.scenario_name = c.name;
  summary.scenario_file = c.file;
  summary.seeds = {c.seed};
  std::vector<RunRecord> runs;
  nlohmann::json cases = nlohmann::json::array();
  for (size_t i = 0; i < c.cases.size(); ++i) {
    const DatasetCase& dc = c.cases[i];
    spdlog::info("[{}] case {}/{} {}: {} parts", c.name, i + 1, c.cases.size(), dc.name, runner.parts().size());
    DatasetCaseResult r = runner.RunCase(i, (partial / dc.name).string(), [](const std::string& line) { spdlog::info("{}", line); });
    if (!r.completed) spdlog::error("[{}] case {} FAILED: {}", c.name, dc.name, r.failure_reason);
    const size_t views = control::GenerateHemisphereViewpoints(dc.viewpoints).size();
    cases.push_back(CaseJson(dc, r, views));
    {
      std::ofstream jl(partial / "cases.jsonl", std::ios::app);
      nlohmann::json line = cases.back();
      line.erase("images");
      line.erase("thumbnails");
      jl << line.dump() << "\n";
    }
    for (const auto& [k, v] : r.overall) summary.metrics[dc.name + "." + k] = v;
    for (auto k : r.criteria) {
      k.name = dc.name + ": " + k.name;
      k.metric = dc.name + "." + k.metric;
      summary.criteria.push_back(k);
    }
    RunRecord rr;
    rr.seed = static_cast<int>(i) + 1;
    rr.completed = r.completed;
    rr.failure_reason = r.completed ? "" : "case " + dc.name + ": " + r.failure_reason;
    rr.wall_s = r.wall_s;
    rr.metrics = r.overall;
    runs.push_back(rr);
    spdlog::info("[{}] case {} {}: mask IoU {:.3f}, box IoU {:.3f}, pose error {:.2f} mm nominal -> {:.2f} mm refined, "
                 "{:.1f} s",
                 c.name, dc.name, r.passed ? "PASS" : "FAIL", r.overall["mask_iou_mean"], r.overall["bbox_iou_mean"],
                 r.overall["trans_err_nominal_mm_mean"], r.overall["trans_err_refined_mm_mean"], r.wall_s);
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.passed = std::all_of(runs.begin(), runs.end(), [](const RunRecord& r) { return r.completed; }) &&
                   std::all_of(summary.criteria.begin(), summary.criteria.end(), [](const Criterion& k) { return k.passed; });
  nlohmann::json la = {{"scenario", c.name}, {"scenario_file", c.file}, {"description", c.description},
                       {"passed", summary.passed}, {"wall_s", summary.wall_s}, {"cases", cases}};
  report_format::WriteFileAtomically((partial / "label_accuracy.json").string(), la.dump(1));
  WriteLabelAccuracyHtml((partial / "label_accuracy.html").string(), la);
  WriteSummaryJson((partial / "summary.json").string(), summary);
  WriteJUnit((partial / "junit.xml").string(), summary, runs);
  fs::remove_all(out);
  fs::rename(partial, out);
  return summary;
}

std::string SafeName(const std::string& s) {
  std::string o = s;
  std::replace(o.begin(), o.end(), '/', '_');
  return o;
}

// Runs the seeds, writing into DIR.partial and renaming it to DIR at the end: a crash leaves the
// finished seeds in DIR.partial (runs.jsonl is appended per seed) and never a half-written DIR.
// Writes the first seed's camera frames with the detections drawn on them, for looking at what the
// detector saw: colour with keypoints (green: instance's keypoints, red cross: class label), and depth.
FrameHook FrameWriter(const fs::path& dir, int every) {
  return [dir, every, n = 0](const FrameView& f) mutable {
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

ScenarioSummary RunScenario(const ScenarioConfig& c, sim::GlContext& gl, int seeds, const fs::path& out,
                            int save_frames_every) {
  const auto start = std::chrono::steady_clock::now();
  ScenarioRunner runner(c, gl);  // may throw SceneError before anything is written
  const fs::path partial = out.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial / "trajectories");
  std::vector<RunRecord> runs;
  for (int i = 0; i < seeds; ++i) {
    const int seed = i + 1;
    FrameHook hook;
    if (i == 0 && save_frames_every > 0) {
      fs::create_directories(partial / "frames");
      hook = FrameWriter(partial / "frames", save_frames_every);
    }
    RunRecord r;
    try {
      r = runner.RunSeed(seed, hook);
    } catch (const std::exception& e) {
      // One seed going wrong (an unplaceable draw, a broken invariant) fails that seed, not the others.
      r = RunRecord{};
      r.seed = seed;
      r.completed = false;
      r.failure_reason = e.what();
    }
    AppendRunJsonl((partial / "runs.jsonl").string(), r);
    for (const auto& o : r.objects) {
      const fs::path base = partial / "trajectories" / ("seed" + std::to_string(seed) + "_" + o.object_name);
      WriteTumTrajectory(base.string() + "_gt.tum", o.t, o.ground_truth);
      WriteTumTrajectory(base.string() + "_est.tum", o.t, o.estimate, &o.estimate_valid);
    }
    auto metric = [&](const char* k) { return r.metrics.count(k) ? r.metrics.at(k) : NAN; };
    spdlog::info("[{}] seed {}/{} {}  ate_mean x {:.3f} m y {:.3f} m yaw {:.2f} deg  success {}  rtf {:.2f}  {:.1f} s",
                 c.name, i + 1, seeds, r.completed ? "done" : "FAILED: " + r.failure_reason, metric("ate_mean_x_m"),
                 metric("ate_mean_y_m"), metric("ate_mean_yaw_deg"),
                 r.metrics.count("success_rate") ? std::to_string(metric("success_rate")) : "-",
                 metric("real_time_factor"), r.wall_s);
    runs.push_back(std::move(r));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ScenarioSummary summary = Summarise(c, runs, wall);
  WriteSummaryJson((partial / "summary.json").string(), summary);
  WriteJUnit((partial / "junit.xml").string(), summary, runs);
  WriteReportHtml((partial / "report.html").string(), summary, runs);
  fs::remove_all(out);
  fs::rename(partial, out);
  return summary;
}

void PrintTable(const std::vector<ScenarioSummary>& all) {
  std::printf("\n%-36s %-7s %s\n", "scenario", "result", "criteria (value op threshold)");
  for (const auto& s : all) {
    std::ostringstream crit;
    for (const auto& k : s.criteria) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s %.4g %s %.4g", k.passed ? "" : "!", k.metric.c_str(), k.value, k.op.c_str(),
                    k.threshold);
      crit << (crit.tellp() > 0 ? "; " : "") << buf;
    }
    std::printf("%-36s %-7s %s\n", s.scenario_name.c_str(), s.passed ? "PASS" : "FAIL", crit.str().c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Simulation-backed integration testbed for assistive and industrial mobile robots"};
  app.require_subcommand(1);
  std::string scenario_file, suite_dir, out_dir, gl_name = "osmesa", log_level = "info";
  int seeds = 0, save_frames = 0;
  bool ci = false;
  auto* run = app.add_subcommand("run", "run one scenario");
  run->add_option("scenario", scenario_file, "scenario YAML")->required();
  run->add_option("--seeds", seeds, "number of seeds (default: the scenario's `seeds`)")->check(CLI::Range(1, 100000));
  auto* dataset = app.add_subcommand("dataset", "render and label a dataset (a scenario with kind: dataset)");
  dataset->add_option("scenario", scenario_file, "dataset scenario YAML")->required();
  auto* suite = app.add_subcommand("suite", "run every scenario under a folder and print a results table");
  suite->add_option("dir", suite_dir, "folder of scenario YAML files")->required();
  for (auto* sub : {run, dataset, suite}) {
    sub->add_option("--out", out_dir, "output folder (default: out/<scenario name>)");
    sub->add_option("--save-frames", save_frames, "write every K-th camera frame of the first seed to DIR/frames")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--log-level", log_level, "info (default) or debug (per-frame measurements and tracks)")
        ->check(CLI::IsMember({"info", "debug"}));
    sub->add_flag("--ci", ci, "use the scenario's `ci_seeds` (same criteria, fewer seeds)");
    sub->add_option("--gl", gl_name, "rendering backend: osmesa (default) or egl")->check(CLI::IsMember({"osmesa", "egl"}));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "testbed: " << e.what() << " (see testbed --help)\n";
    return 2;
  }

  spdlog::set_level(log_level == "debug" ? spdlog::level::debug : spdlog::level::info);

  std::vector<std::string> files;
  if (run->parsed() || dataset->parsed()) {
    files.push_back(scenario_file);
  } else {
    if (!fs::is_directory(suite_dir)) {
      std::cerr << suite_dir << ": dir: not a folder\n";
      return 2;
    }
    for (const auto& e : fs::recursive_directory_iterator(suite_dir)) {
      if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      std::cerr << suite_dir << ": dir: holds no *.yaml scenario\n";
      return 2;
    }
  }
  // Every file is loaded (and every dataset planned) before anything runs: a typo in the last file
  // costs seconds, not the whole suite.
  std::vector<ScenarioConfig> configs;
  std::vector<DatasetScenarioConfig> datasets;
  std::vector<WheelchairScenarioConfig> wheelchairs;
  enum class Kind { kRun, kDataset, kWheelchair };
  std::vector<std::pair<Kind, size_t>> order;
  try {
    for (const auto& f : files) {
      const std::string kind = ScenarioKind(f);
      const bool is_dataset = kind == "dataset";
      if (run->parsed() && is_dataset) throw ScenarioError(f, "kind", "a dataset scenario: use `testbed dataset`");
      if (dataset->parsed() && !is_dataset) throw ScenarioError(f, "kind", "not a dataset scenario (kind: dataset): use `testbed run`");
      if (is_dataset) {
        datasets.push_back(LoadDatasetChecked(f));
        order.push_back({Kind::kDataset, datasets.size() - 1});
      } else if (kind == "wheelchair") {
        wheelchairs.push_back(LoadWheelchairScenario(f));
        order.push_back({Kind::kWheelchair, wheelchairs.size() - 1});
      } else {
        configs.push_back(LoadChecked(f));
        order.push_back({Kind::kRun, configs.size() - 1});
      }
    }
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }

  try {
    sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);  // one context for the whole process
    std::vector<std::unique_ptr<DatasetRunner>> dataset_runners;
    for (const auto& d : datasets) {
      dataset_runners.push_back(std::make_unique<DatasetRunner>(d, gl, ci));
      dataset_runners.back()->Prepare();  // unreachable viewpoints, part out of view: exit 2, nothing written
    }
    std::vector<std::unique_ptr<WheelchairRunner>> wheelchair_runners;
    for (const auto& w : wheelchairs) wheelchair_runners.push_back(std::make_unique<WheelchairRunner>(w, gl));
    const bool single = run->parsed() || dataset->parsed();
    std::vector<ScenarioSummary> results;
    for (const auto& [kind, i] : order) {
      const std::string name = kind == Kind::kDataset      ? datasets[i].name
                               : kind == Kind::kWheelchair ? wheelchairs[i].name
                                                           : configs[i].name;
      fs::path out = out_dir.empty() ? fs::path("out") / SafeName(name)
                                     : (single ? fs::path(out_dir) : fs::path(out_dir) / SafeName(name));
      if (kind == Kind::kDataset) {
        results.push_back(RunDataset(datasets[i], *dataset_runners[i], out));
      } else if (kind == Kind::kWheelchair) {
        const auto& w = wheelchairs[i];
        const int n = seeds > 0 ? seeds : (ci ? w.ci_seeds : w.seeds);
        results.push_back(RunWheelchairScenario(w, *wheelchair_runners[i], n, out.string(), save_frames));
      } else {
        const auto& c = configs[i];
        const int n = seeds > 0 ? seeds : (ci ? c.ci_seeds : c.seeds);
        results.push_back(RunScenario(c, gl, n, out, save_frames));
      }
      spdlog::info("[{}] {} -> {}", name, results.back().passed ? "PASS" : "FAIL", out.string());
    }
    PrintTable(results);
    const bool all = std::all_of(results.begin(), results.end(), [](const auto& s) { return s.passed; });
    return all ? 0 : 1;
  } catch (const sim::SceneError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Not the user's input: a broken invariant or the system (GL, disk). Finished seeds stay in DIR.partial.
    std::cerr << "testbed: internal error: " << e.what() << "\n";
    return 3;
  }
}
