// The `testbed` command line. It parses arguments and dispatches to the scenario core; it knows no system by
// name (they register themselves through scenarios/cli/CMakeLists.txt).
//   testbed run SCENARIO.yaml [--seeds N | --seed K|K-L|K,M] [--ci] [--out DIR] [--gl osmesa|egl] [--save-frames K]
//                             [--baseline SUMMARY.json]
//   testbed dataset SCENARIO.yaml [...]     the same as run, for a file of kind dataset_cell
//   testbed suite DIR [--ci] [--out DIR] [...]   every *.yaml under DIR, one results table
//   testbed systems                         the registered kinds and their metrics
// Exit codes: 0 every criterion held, 1 a criterion failed or a metric regressed significantly against --baseline,
// 2 bad input (nothing written), 3 internal error.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "registered_systems.h"
#include "scenarios/core/baseline.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/scenario_runner.h"
#include "scenarios/core/system_registry.h"
#include "sim/offscreen_renderer.h"
#include "sim/scene_composer.h"

namespace fs = std::filesystem;
using namespace scenarios;

namespace {

std::string SafeName(const std::string& s) {
  std::string o = s;
  std::replace(o.begin(), o.end(), '/', '_');
  return o;
}

// The command line as a shell would take it back: arguments with anything but [A-Za-z0-9_./=:,+-] quoted.
std::string CommandLine(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool plain = !a.empty() && a.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                         "0123456789_./=:,+-") == std::string::npos;
    std::string q = a;
    if (!plain) {
      q = "'";
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      q += "'";
    }
    out += (i ? " " : "") + q;
  }
  return out;
}

// A scenario is good when its criteria held and nothing regressed against the baseline.
bool Good(const ScenarioSummary& s) { return s.passed && (!s.baseline || s.baseline->Regressions().empty()); }

void PrintTable(const std::vector<ScenarioSummary>& all) {
  std::printf("\n%-36s %-7s %s\n", "scenario", "result", "criteria (value op threshold)");
  for (const auto& s : all) {
    std::ostringstream crit;
    for (const auto& k : s.criteria) {
      char buf[200];
      if (k.confidence > 0.0) {  // the bound is what was compared
        std::snprintf(buf, sizeof buf, "%s%s %.4g [%g%% %s %.4g] %s %.4g", k.passed ? "" : "!", k.metric.c_str(),
                      k.value, 100.0 * k.confidence, k.op == "<=" ? "high" : "low", k.bound, k.op.c_str(), k.threshold);
      } else {
        std::snprintf(buf, sizeof buf, "%s%s %.4g %s %.4g", k.passed ? "" : "!", k.metric.c_str(), k.value,
                      k.op.c_str(), k.threshold);
      }
      crit << (crit.tellp() > 0 ? "; " : "") << buf;
    }
    std::printf("%-36s %-7s %s\n", s.scenario_name.c_str(), Good(s) ? "PASS" : "FAIL", crit.str().c_str());
  }
}

// The comparison with --baseline: one line per metric, the regressions marked.
void PrintBaseline(const ScenarioSummary& s) {
  if (!s.baseline) return;
  std::printf("\nbaseline %s\n%-36s %12s %12s %9s  %s\n", s.baseline->file.c_str(), "metric", "baseline", "now",
              "p", "verdict");
  for (const auto& [name, v] : s.baseline->metrics) {
    std::printf("%-36s %12.4g %12.4g %9.3g  %s%s\n", name.c_str(), v.baseline_value, v.value, v.p_value,
                v.verdict.c_str(), v.verdict == "worse" ? "  (regression)" : "");
  }
}

void PrintSystems(const SystemRegistry& registry) {
  for (const ScenarioSystem* s : registry.systems()) {
    std::printf("kind: %s\n  %s\n  metrics (name [unit] pooling: meaning):\n", s->kind().c_str(), s->description().c_str());
    const MetricCatalogue catalogue = s->Metrics();
    for (const MetricSpec& m : catalogue.specs()) {
      std::printf("    %-36s [%s] %s: %s\n", m.name.c_str(), m.unit.c_str(), PoolingName(m.pooling),
                  m.description.c_str());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  SystemRegistry registry;
  RegisterSystems(&registry);

  CLI::App app{"Simulation-backed integration testbed for assistive and industrial mobile robots"};
  app.require_subcommand(1);
  std::string scenario_file, suite_dir, out_dir, gl_name = "osmesa", log_level = "info", seed_spec, baseline_file;
  int seeds = 0, save_frames = 0;
  bool ci = false;
  auto* run = app.add_subcommand("run", "run one scenario (any kind: " + registry.KindList() + ")");
  run->add_option("scenario", scenario_file, "scenario YAML")->required();
  auto* dataset = app.add_subcommand("dataset", "render and label a dataset (`run` for a file of kind dataset_cell)");
  dataset->add_option("scenario", scenario_file, "dataset scenario YAML")->required();
  for (auto* sub : {run, dataset}) {
    auto* n = sub->add_option("--seeds", seeds, "run seeds 1..N (default: the scenario's `seeds`, or `ci_seeds` with --ci)")
                  ->check(CLI::Range(1, 100000));
    sub->add_option("--seed", seed_spec, "run exactly these seeds: K, K-L or a list (K,M-N); replays a seed of a full run")
        ->excludes(n);
    sub->add_option("--baseline", baseline_file,
                    "summary.json of an earlier run of this scenario: mark each metric better, worse or unchanged "
                    "(seed noise accounted for) and fail on a significant regression");
  }
  auto* suite = app.add_subcommand("suite", "run every scenario under a folder and print a results table");
  suite->add_option("dir", suite_dir, "folder of scenario YAML files")->required();
  auto* systems = app.add_subcommand("systems", "list the scenario kinds and their metrics");
  for (auto* sub : {run, dataset, suite}) {
    sub->add_option("--out", out_dir, "output folder (default: out/<scenario name>)");
    sub->add_option("--save-frames", save_frames, "write every K-th camera frame of the first seed to DIR/frames")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--log-level", log_level, "info (default) or debug (per-frame measurements and tracks)")
        ->check(CLI::IsMember({"info", "debug"}));
    sub->add_flag("--ci", ci, "the CI form: the scenario's `ci_seeds` (datasets: `ci_parts`), the same criteria");
    sub->add_option("--gl", gl_name, "rendering backend: osmesa (default) or egl")->check(CLI::IsMember({"osmesa", "egl"}));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "testbed: " << e.what() << " (see testbed --help)\n";
    return 2;
  }
  if (systems->parsed()) {
    PrintSystems(registry);
    return 0;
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
  const bool single = run->parsed() || dataset->parsed();
  const std::string command = CommandLine(argc, argv);

  try {
    // Every file is loaded, its seeds chosen and its scene prepared before anything runs: a typo in the last
    // file costs seconds, not the whole suite, and bad input never leaves an output folder behind.
    std::vector<std::unique_ptr<Scenario>> scenarios;
    std::vector<std::vector<int>> seed_lists;
    for (const auto& f : files) {
      scenarios.push_back(registry.Load(f));
      if (dataset->parsed() && scenarios.back()->info().kind != "dataset_cell") {
        throw ScenarioError(f, "kind", "`testbed dataset` takes a file of kind dataset_cell, this is '" +
                                           scenarios.back()->info().kind + "': use `testbed run`");
      }
      seed_lists.push_back(SelectSeeds(scenarios.back()->info(), ci, seeds, seed_spec));
    }
    std::unique_ptr<BaselineSummary> baseline;
    if (!baseline_file.empty()) {
      baseline = std::make_unique<BaselineSummary>(ReadBaselineSummary(baseline_file));
      CheckBaselineIsOf(*baseline, scenarios.front()->info().kind, scenarios.front()->info().name);
    }
    sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);  // one context for the whole process
    RunContext context;
    context.gl = &gl;
    context.ci = ci;
    for (auto& s : scenarios) s->Prepare(context);

    std::vector<ScenarioSummary> results;
    for (size_t i = 0; i < scenarios.size(); ++i) {
      const std::string& name = scenarios[i]->info().name;
      const fs::path out = out_dir.empty() ? fs::path("out") / SafeName(name)
                                           : (single ? fs::path(out_dir) : fs::path(out_dir) / SafeName(name));
      RunOptions options;
      options.seeds = seed_lists[i];
      options.save_frames_every = save_frames;
      options.command = command;
      options.baseline = baseline.get();
      results.push_back(RunScenario(*scenarios[i], options, out));
      const ScenarioSummary& r = results.back();
      spdlog::info("[{}] {} -> {}", name, Good(r) ? "PASS" : "FAIL", out.string());
      if (r.flaky && *r.flaky) {
        std::string names;
        for (const auto& c : r.flaky_criteria) names += (names.empty() ? "" : "; ") + c;
        spdlog::warn("[{}] flaky: {} (the odd- and even-numbered seeds or the whole run disagree)", name, names);
      }
    }
    PrintTable(results);
    for (const auto& r : results) PrintBaseline(r);
    const bool all = std::all_of(results.begin(), results.end(), [](const auto& s) { return Good(s); });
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
