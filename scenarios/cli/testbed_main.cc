// The `testbed` command line. It parses arguments and dispatches to the scenario core; it knows no system by
// name (they register themselves through scenarios/cli/CMakeLists.txt).
//   testbed run SCENARIO.yaml [--seeds N | --seed K|K-L|K,M] [--ci] [--out DIR] [--gl osmesa|egl] [--save-frames K]
//                             [--baseline SUMMARY.json] [--jobs N] [--set PATH=VALUE ...]
//   --set control.params.linear_speed_mps=0.3 sets a field of the file before it is loaded (its schema checks it)
//   testbed run SCENARIO.yaml --shard K/N --out SHARD_DIR [...]   only seeds[i] with i % N == K, into a shard folder
//                             (manifest.json, seeds/<seed>.json, runs.jsonl); rerunning it resumes. --shard-from-env N
//                             takes K from SLURM_ARRAY_TASK_ID (minus SLURM_ARRAY_TASK_MIN) or JOB_COMPLETION_INDEX
//   testbed merge SHARD_DIR... --out DIR [--baseline SUMMARY.json]   the shards' seeds summarised as one run
//   testbed dataset SCENARIO.yaml [...]     the same as run, for a file of kind dataset_cell
//   testbed suite DIR [--ci] [--out DIR] [--jobs N] [...]   every *.yaml under DIR (sweeps aside), one results table
//   testbed sweep SWEEP.yaml [--ci] [--out DIR] [--jobs N]   a scenario at every point of a grid of field values
//   testbed systems                         the registered kinds and their metrics
// --jobs N runs N worker processes of this binary, each `run FILE --shard j/N` into DIR.partial/shards/j (its own GL
// context), streams their progress lines and merges them into DIR: the same numbers as one process. A worker that
// dies leaves its finished seeds there; the same command again resumes.
// Exit codes: 0 every criterion held, 1 a criterion failed or a metric regressed significantly against --baseline,
// 2 bad input (nothing written), 3 internal error.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/allocator_policy.h"
#include "registered_systems.h"
#include "scenarios/core/scenario_overrides.h"
#include "scenarios/core/sweep.h"
#include "build_info.h"
#include "sweep_command.h"
#include "workers.h"
#include "scenarios/core/baseline.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/scenario_runner.h"
#include "scenarios/core/shards.h"
#include "scenarios/core/system_registry.h"
#include "scenarios/core/text_format.h"
#include "sim/offscreen_renderer.h"
#include "sim/scene_composer.h"

namespace fs = std::filesystem;
using namespace scenarios;
using namespace scenarios::cli;

namespace {

std::string SafeName(const std::string& s) {
  std::string o = s;
  std::replace(o.begin(), o.end(), '/', '_');
  return o;
}

// The command line as a shell would take it back.
std::string CommandLine(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) out += (i ? " " : "") + ShellQuote(argv[i]);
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

// --shard-from-env N: K from the array job's index (SLURM counts from --array's first index, Kubernetes'
// Indexed Jobs from 0).
// An environment variable that must hold a whole number >= 0: anything else (empty, "3a") names the variable, so a
// misconfigured array never silently runs shard 0.
int EnvIndex(const std::string& file, const char* name, const char* text) {
  const std::string t = text;
  if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos) {
    throw ScenarioError(file, "--shard-from-env", std::string(name) + "='" + t + "' is not a whole number >= 0");
  }
  return std::stoi(t);
}

std::string ShardFromEnv(const std::string& file, int count) {
  int k = -1;
  if (const char* id = std::getenv("SLURM_ARRAY_TASK_ID")) {
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    k = EnvIndex(file, "SLURM_ARRAY_TASK_ID", id) - (min ? EnvIndex(file, "SLURM_ARRAY_TASK_MIN", min) : 0);
  } else if (const char* index = std::getenv("JOB_COMPLETION_INDEX")) {
    k = EnvIndex(file, "JOB_COMPLETION_INDEX", index);
  } else {
    throw ScenarioError(file, "--shard-from-env", "neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set");
  }
  return std::to_string(k) + "/" + std::to_string(count);
}

// The error tiers of every command: bad input (ScenarioError, SceneError; a --jobs worker's bad input) exits 2 with
// its one line, a worker that failed otherwise or any other exception (a broken invariant, GL, disk) exits 3. Finished
// seeds stay in DIR.partial.
template <typename Body>
int WithErrorTiers(Body body) {
  try {
    return body();
  } catch (const sim::SceneError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const WorkerFailure& e) {
    std::cerr << "testbed: " << e.what() << "\n";
    return e.bad_input() ? 2 : 3;
  } catch (const std::exception& e) {
    std::cerr << "testbed: internal error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace

static int Main(int argc, char** argv) {
  SystemRegistry registry;
  RegisterSystems(&registry);

  CLI::App app{"Simulation-backed integration testbed for assistive and industrial mobile robots"};
  app.require_subcommand(1);
  std::string scenario_file, suite_dir, out_dir, gl_name = "osmesa", log_level = "info", seed_spec, baseline_file;
  std::string shard_spec;
  std::vector<std::string> merge_dirs, set_args;
  int seeds = 0, save_frames = 0, jobs = 1, shard_from_env = 0;
  bool ci = false;
  auto* run = app.add_subcommand("run", "run one scenario (any kind: " + registry.KindList() + ")");
  run->add_option("scenario", scenario_file, "scenario YAML")->required();
  auto* dataset = app.add_subcommand("dataset", "render and label a dataset (`run` for a file of kind dataset_cell)");
  dataset->add_option("scenario", scenario_file, "dataset scenario YAML")->required();
  auto* merge = app.add_subcommand("merge", "summarise shard folders (run --shard K/N) as one run of all their seeds");
  merge->add_option("shard_dirs", merge_dirs, "the shard folders, one per K of 0..N-1")->required();
  for (auto* sub : {run, dataset}) {
    auto* n = sub->add_option("--seeds", seeds, "run seeds 1..N (default: the scenario's `seeds`, or `ci_seeds` with --ci)")
                  ->check(CLI::Range(1, 100000));
    sub->add_option("--seed", seed_spec, "run exactly these seeds: K, K-L or a list (K,M-N); replays a seed of a full run")
        ->excludes(n);
    auto* shard = sub->add_option("--shard", shard_spec,
                                  "K/N: run only seeds[i] with i % N == K into the shard folder --out (resumes; "
                                  "testbed merge joins the shards)");
    auto* from_env = sub->add_option("--shard-from-env", shard_from_env,
                                     "N: --shard K/N with K from SLURM_ARRAY_TASK_ID (- SLURM_ARRAY_TASK_MIN) or "
                                     "JOB_COMPLETION_INDEX")
                         ->check(CLI::Range(1, 100000))
                         ->excludes(shard);
    sub->add_option("--jobs", jobs, "run the seeds in N worker processes and merge them (default 1: this process)")
        ->check(CLI::Range(1, 256))
        ->excludes(shard)
        ->excludes(from_env);
    sub->add_option("--set", set_args,
                    "PATH=VALUE: set a field of the scenario file before it is loaded (a dotted path such as "
                    "control.params.linear_speed_mps or criteria[0].threshold; the value is YAML); repeatable");
  }
  for (auto* sub : {run, dataset, merge}) {
    sub->add_option("--baseline", baseline_file,
                    "summary.json of an earlier run of this scenario: mark each metric better, worse or unchanged "
                    "(seed noise accounted for) and fail on a significant regression");
  }
  auto* suite = app.add_subcommand("suite", "run every scenario under a folder and print a results table");
  suite->add_option("dir", suite_dir, "folder of scenario YAML files")->required();
  suite->add_option("--jobs", jobs, "run each scenario's seeds in N worker processes (default 1: this process)")
      ->check(CLI::Range(1, 256));
  auto* sweep = app.add_subcommand("sweep", "run a scenario at every point of a grid (or list) of field values");
  std::string sweep_file;
  sweep->add_option("sweep", sweep_file, "sweep YAML (kind: sweep)")->required();
  sweep->add_option("--jobs", jobs, "run each point's seeds in N worker processes (default 1: this process)")
      ->check(CLI::Range(1, 256));
  auto* systems = app.add_subcommand("systems", "list the scenario kinds and their metrics");
  sweep->add_option("--out", out_dir, "output folder (default: out/<sweep name>)");
  sweep->add_flag("--ci", ci, "every point in the CI form: the sweep's ci_seeds (else the scenario's)");
  for (auto* sub : {run, dataset, suite}) {
    sub->add_option("--out", out_dir, "output folder (default: out/<scenario name>)");
    sub->add_option("--save-frames", save_frames, "write every K-th camera frame of the first seed to DIR/frames")
        ->check(CLI::NonNegativeNumber);
    sub->add_flag("--ci", ci, "the CI form: the scenario's `ci_seeds` (datasets: `ci_parts`), the same criteria");
  }
  merge->add_option("--out", out_dir, "output folder of the merged run")->required();
  for (auto* sub : {run, dataset, suite, merge, sweep}) {
    sub->add_option("--log-level", log_level, "info (default) or debug (per-frame measurements and tracks)")
        ->check(CLI::IsMember({"info", "debug"}));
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

  const std::string command = CommandLine(argc, argv);
  if (sweep->parsed()) {
    return WithErrorTiers([&] {
      SweepCommandOptions o;
      o.file = sweep_file;
      o.out_dir = out_dir;
      o.gl = gl_name;
      o.log_level = log_level;
      o.command = command;
      o.ci = ci;
      o.jobs = jobs;
      return RunSweepCommand(registry, o);
    });
  }
  if (merge->parsed()) {
    return WithErrorTiers([&] {
      // The shards say which file and seeds they are of; their seeds are loaded, not run (Prepare still runs: a
      // report may draw the compiled scene).
      const std::vector<fs::path> dirs(merge_dirs.begin(), merge_dirs.end());
      const std::vector<ShardManifest> manifests = CheckShards(dirs);
      const ShardManifest& m = manifests.front();
      std::vector<FieldOverride> overrides;
      for (const std::string& t : m.overrides) {
        overrides.push_back(ParseOverride((dirs.front() / "manifest.json").string(), "overrides", t));
      }
      std::unique_ptr<Scenario> scenario;
      {
        ScopedOverrides scope(m.scenario_file, overrides);
        scenario = registry.Load(m.scenario_file);
      }
      if (FileContentHash(m.scenario_file) != m.file_hash) {
        throw ScenarioError((dirs.front() / "manifest.json").string(), "file_hash",
                            "the shards ran another version of " + m.scenario_file + " than the one there now");
      }
      std::unique_ptr<BaselineSummary> baseline;
      if (!baseline_file.empty()) {
        baseline = std::make_unique<BaselineSummary>(ReadBaselineSummary(baseline_file));
        CheckBaselineIsOf(*baseline, scenario->info().kind, scenario->info().name);
      }
      sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);
      RunContext context;
      context.gl = &gl;
      context.ci = m.ci;
      scenario->Prepare(context);
      SummaryOptions options;
      options.command = command;
      options.baseline = baseline.get();
      options.replay = {m.ci, overrides, BuildInfo()};
      OutputDir out(out_dir);
      const ScenarioSummary r = MergeShards(*scenario, dirs, manifests, options, out);
      out.Commit();
      spdlog::info("[{}] {} shards, {} seeds merged: {} -> {}", r.scenario_name, dirs.size(), r.seeds.size(),
                   Good(r) ? "PASS" : "FAIL", out_dir);
      PrintTable({r});
      PrintBaseline(r);
      return Good(r) ? 0 : 1;
    });
  }

  std::vector<std::string> files;
  if (run->parsed() || dataset->parsed()) {
    files.push_back(scenario_file);
  } else {
    if (!fs::is_directory(suite_dir)) {
      std::cerr << suite_dir << ": dir: not a folder\n";
      return 2;
    }
    for (const auto& e : fs::recursive_directory_iterator(suite_dir)) {
      if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
      if (IsSweepFile(e.path().string())) {
        spdlog::info("{}: a sweep, not run by the suite (testbed sweep {})", e.path().string(), e.path().string());
        continue;
      }
      files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      std::cerr << suite_dir << ": dir: holds no *.yaml scenario\n";
      return 2;
    }
  }
  const bool single = run->parsed() || dataset->parsed();
  return WithErrorTiers([&] {
    // Every file is loaded, its seeds chosen and its scene prepared before anything runs: a typo in the last
    // file costs seconds, not the whole suite, and bad input never leaves an output folder behind.
    std::vector<std::unique_ptr<Scenario>> scenarios;
    std::vector<std::vector<int>> seed_lists;
    std::vector<FieldOverride> overrides;
    for (const std::string& t : set_args) overrides.push_back(ParseOverride(files.front(), "--set", t));
    for (const auto& f : files) {
      ScopedOverrides scope(f, overrides);
      scenarios.push_back(registry.Load(f));
      if (dataset->parsed() && scenarios.back()->info().kind != "dataset_cell") {
        throw ScenarioError(f, "kind", "`testbed dataset` takes a file of kind dataset_cell, this is '" +
                                           scenarios.back()->info().kind + "': use `testbed run`");
      }
      seed_lists.push_back(SelectSeeds(scenarios.back()->info(), ci, seeds, seed_spec));
    }
    if (shard_from_env > 0) shard_spec = ShardFromEnv(files.front(), shard_from_env);
    const bool sharded = !shard_spec.empty();
    std::pair<int, int> shard;
    if (sharded) {
      shard = ParseShardSpec(files.front(), shard_spec);
      if (out_dir.empty()) throw ScenarioError(files.front(), "--out", "a shard needs its own folder (--out SHARD_DIR)");
      if (!baseline_file.empty()) {
        throw ScenarioError(files.front(), "--baseline", "a shard has no summary: give --baseline to testbed merge");
      }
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

    if (sharded) {
      Scenario& scenario = *scenarios.front();
      std::vector<std::string> override_texts;
      for (const FieldOverride& o : overrides) override_texts.push_back(OverrideText(o));
      const ShardManifest manifest = MakeManifest(scenario, seed_lists.front(), shard.first, shard.second, ci,
                                                  save_frames, gl_name, override_texts);
      RunShard(scenario, manifest, out_dir, "shard " + shard_spec + " ");
      spdlog::info("[shard {} {}] done: {} {}s of {} in {} (testbed merge joins the shards)", shard_spec,
                   scenario.info().name, manifest.slice.size(), scenario.info().seed_noun, manifest.seeds.size(),
                   out_dir);
      return 0;
    }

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
      options.replay = {ci, overrides, BuildInfo()};
      if (jobs > 1) {
        WorkerOptions w{files[i], seed_lists[i], ci, save_frames, gl_name, log_level, {}};
        for (const FieldOverride& o : overrides) w.overrides.push_back(OverrideText(o));
        SummaryOptions summary_options;
        summary_options.command = command;
        summary_options.baseline = baseline.get();
        summary_options.replay = options.replay;
        results.push_back(RunInWorkers(*scenarios[i], w, jobs, summary_options, out));
      } else {
        results.push_back(RunScenario(*scenarios[i], options, out));
      }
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
  });
}

// The last tier: whatever escaped Main (a schema mistake in the code, such as a system registered twice or a key read
// that its loader never declared: std::logic_error; or something that is not a std::exception) is an internal error,
// exit 3 with its message, never an abort. User mistakes are exit 2 with file and field (inside Main).
int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "testbed: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "testbed: internal error: an exception that is not a std::exception\n";
  }
  return 3;
}
