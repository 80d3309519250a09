// The `testbed` command line:
//   testbed run SCENARIO.yaml [--seeds N] [--ci] [--out DIR] [--gl osmesa|egl]
//   testbed suite DIR [--ci] [--out DIR] [--gl osmesa|egl]      every *.yaml under DIR, one results table
// Exit codes: 0 all criteria held, 1 a criterion failed, 2 bad input (nothing written), 3 internal error.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenarios/report_writer.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scoring.h"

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
  auto* suite = app.add_subcommand("suite", "run every scenario under a folder and print a results table");
  suite->add_option("dir", suite_dir, "folder of scenario YAML files")->required();
  for (auto* sub : {run, suite}) {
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
  if (run->parsed()) {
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
  std::vector<ScenarioConfig> configs;
  try {
    for (const auto& f : files) configs.push_back(LoadChecked(f));
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }

  try {
    sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);  // one context for the whole process
    std::vector<ScenarioSummary> results;
    for (const auto& c : configs) {
      const int n = seeds > 0 ? seeds : (ci ? c.ci_seeds : c.seeds);
      fs::path out = out_dir.empty() ? fs::path("out") / SafeName(c.name)
                                     : (run->parsed() ? fs::path(out_dir) : fs::path(out_dir) / SafeName(c.name));
      results.push_back(RunScenario(c, gl, n, out, save_frames));
      spdlog::info("[{}] {} -> {}", c.name, results.back().passed ? "PASS" : "FAIL", out.string());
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
