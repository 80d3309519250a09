#include "sweep_command.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "scenarios/core/output_dir.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/scenario_runner.h"
#include "scenarios/core/sweep.h"
#include "scenarios/core/text_format.h"
#include "scenarios/core/yaml_fields.h"
#include "scenarios/reporting/sweep_page.h"
#include "sim/offscreen_renderer.h"
#include "sim/scene_composer.h"
#include "build_info.h"
#include "workers.h"

namespace scenarios::cli {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

std::vector<std::string> Texts(const SweepPoint& p) {
  std::vector<std::string> out;
  for (const FieldOverride& o : p.overrides) out.push_back(OverrideText(o));
  return out;
}

// The field of the sweep file behind a loader's error at `point`: the swept path the error is about, when it is one.
std::string FieldBehind(const SweepConfig& sweep, const SweepPoint& point, const std::string& error_field) {
  for (const FieldOverride& o : point.overrides) {
    if (error_field == o.path || error_field.rfind(o.path + ".", 0) == 0 || error_field.rfind(o.path + "[", 0) == 0) {
      return sweep.FieldOf(point.index, o.path);
    }
  }
  return sweep.FieldOf(point.index, "");
}

// Loads (and, with a context, prepares) the scenario at one point; the scenario's complaints become the sweep's.
std::unique_ptr<Scenario> LoadPoint(const SystemRegistry& registry, const SweepConfig& sweep, const SweepPoint& point,
                                    const RunContext* context) {
  try {
    ScopedOverrides scope(sweep.scenario_file, point.overrides);
    std::unique_ptr<Scenario> s = registry.Load(sweep.scenario_file);
    if (context) s->Prepare(*context);
    return s;
  } catch (const ScenarioError& e) {
    throw ScenarioError(sweep.file, FieldBehind(sweep, point, e.field()), "refused at " + point.Label() + ": " + e.what());
  } catch (const sim::SceneError& e) {
    throw ScenarioError(sweep.file, FieldBehind(sweep, point, e.field()), "refused at " + point.Label() + ": " + e.what());
  }
}

std::vector<int> PointSeeds(const SweepConfig& sweep, const Scenario& scenario, bool ci) {
  const std::optional<int> count = ci ? (sweep.ci_seeds ? sweep.ci_seeds : std::nullopt) : sweep.seeds;
  try {
    return SelectSeeds(scenario.info(), ci, count.value_or(0), "");
  } catch (const ScenarioError& e) {
    throw ScenarioError(sweep.file, ci ? "ci_seeds" : "seeds", e.what());
  }
}

std::string PointCommand(const SweepConfig& sweep, const SweepPoint& point, bool ci, const std::vector<int>& seeds) {
  std::string c = "testbed run " + ShellQuote(sweep.scenario_file);
  for (const FieldOverride& o : point.overrides) c += " --set " + ShellQuote(OverrideText(o));
  if (ci) c += " --ci";
  return c + " --seed " + SeedSpec(seeds);
}

std::optional<json> ReadJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

// The scenario file as the point ran it, for the point's folder.
std::string ResolvedScenario(const SweepConfig& sweep, const SweepPoint& point) {
  ScopedOverrides scope(sweep.scenario_file, point.overrides);
  const YAML::Node root = yaml_detail::LoadScenarioFile(sweep.scenario_file);
  YAML::Emitter e;
  e << root;
  return "# " + sweep.scenario_file + " as point " + std::to_string(point.index) + " of sweep " + sweep.file +
         " ran it (" + point.Label() + ").\n# Relative paths in it are relative to " +
         fs::path(sweep.scenario_file).parent_path().string() + "/.\n" + e.c_str() + "\n";
}

std::string Seconds(double s) { return std::to_string(static_cast<long>(s + 0.5)) + " s"; }

}  // namespace

int RunSweepCommand(const SystemRegistry& registry, const SweepCommandOptions& o) {
  const Clock::time_point start = Clock::now();
  const SweepConfig sweep = LoadSweep(o.file);
  // Every point loads and prepares before anything runs or is written.
  sim::GlContext gl(sim::ParseGlBackend(o.gl), 1280, 1024);
  RunContext context;
  context.gl = &gl;
  context.ci = o.ci;
  std::vector<std::vector<int>> seeds;
  std::vector<std::string> commands;
  for (const SweepPoint& p : sweep.points) {
    const std::unique_ptr<Scenario> s = LoadPoint(registry, sweep, p, &context);
    for (size_t k = 0; k < sweep.objectives.size() && p.index == 0; ++k) {
      if (!s->metrics().Find(sweep.objectives[k].metric)) {
        throw ScenarioError(sweep.file, "objectives[" + std::to_string(k) + "].metric",
                            "'" + sweep.objectives[k].metric + "' is not a metric of kind " + s->info().kind +
                                " (known: " + s->metrics().NameList() + ")");
      }
    }
    seeds.push_back(PointSeeds(sweep, *s, o.ci));
    commands.push_back(PointCommand(sweep, p, o.ci, seeds.back()));
  }
  std::string safe = sweep.name;
  std::replace(safe.begin(), safe.end(), '/', '_');
  const fs::path final_dir = o.out_dir.empty() ? fs::path("out") / safe : fs::path(o.out_dir);
  OutputDir out(final_dir, OutputDir::Staging::kKeep);  // points an interrupted sweep finished are kept
  spdlog::info("[sweep {}] {} points x {} seed(s) of {} ({}) -> {}", sweep.name, sweep.points.size(), seeds.front().size(),
               sweep.scenario_file, OverridesText(sweep.points.front().overrides, ", "), final_dir.string());

  std::vector<SweepPointResult> results;
  double run_s = 0.0;
  int ran = 0;
  for (size_t i = 0; i < sweep.points.size(); ++i) {
    const SweepPoint& p = sweep.points[i];
    const fs::path dir = out.staging() / p.Dir();
    const std::string tag = "[sweep " + sweep.name + "] point " + std::to_string(i + 1) + "/" +
                            std::to_string(sweep.points.size()) + " (" + p.Label() + ")";
    std::optional<json> summary = ReadJson(dir / "summary.json");
    const bool kept = summary && summary->is_object() && summary->value("command", "") == commands[i] &&
                      summary->value("revision", "") == std::string(BuildRevision());
    const Clock::time_point t0 = Clock::now();
    if (!kept) {
      std::unique_ptr<Scenario> scenario = LoadPoint(registry, sweep, p, &context);
      if (o.jobs > 1) {
        WorkerOptions w{sweep.scenario_file, seeds[i], o.ci, 0, o.gl, o.log_level, Texts(p)};
        SummaryOptions so;
        so.command = commands[i];
        so.replay = {o.ci, p.overrides, BuildInfo()};
        RunInWorkers(*scenario, w, o.jobs, so, dir);
      } else {
        RunOptions ro;
        ro.seeds = seeds[i];
        ro.command = commands[i];
        ro.replay = {o.ci, p.overrides, BuildInfo()};
        RunScenario(*scenario, ro, dir);
      }
      summary = ReadJson(dir / "summary.json");
      if (!summary) throw std::runtime_error(tag + ": the run wrote no readable " + (dir / "summary.json").string());
      run_s += std::chrono::duration<double>(Clock::now() - t0).count();
      ++ran;
    }
    if (!fs::exists(dir / "scenario.yaml")) WriteFileAtomically((dir / "scenario.yaml").string(), ResolvedScenario(sweep, p));
    results.push_back({p, commands[i], *summary});
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const size_t left = sweep.points.size() - i - 1;
    std::string eta = left == 0 ? "done" : ran > 0 ? "about " + Seconds(run_s / ran * left) + " left" : "";
    spdlog::info("{}: {}{}; elapsed {}{}", tag, results.back().passed() ? "PASS" : "FAIL",
                 kept ? " (kept from an earlier run)" : " in " + Seconds(std::chrono::duration<double>(Clock::now() - t0).count()),
                 Seconds(elapsed), eta.empty() ? "" : ", " + eta);
  }

  // Point folders an interrupted sweep of another grid left beyond this one's points are not this sweep's.
  if (fs::is_directory(out.staging() / "points")) {
    std::set<std::string> mine;
    for (const SweepPoint& p : sweep.points) mine.insert(fs::path(p.Dir()).filename().string());
    for (const auto& e : fs::directory_iterator(out.staging() / "points")) {
      if (!mine.count(e.path().filename().string())) fs::remove_all(e.path());
    }
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const json j = SweepToJson(sweep, results, o.ci, o.command, wall_s);
  out.WriteFile("sweep.json", j.dump(1) + "\n");
  out.WriteFile("sweep.csv", SweepCsv(sweep, results));
  out.WriteFile("junit.xml", SweepJUnit(sweep, results, wall_s));
  out.WriteFile("sweep.html", report_html::SweepPageHtml(j));
  out.Commit();

  // The table: each point's verdict and the metrics that have a direction.
  const std::vector<SweepBest> best = BestPoints(sweep, results);
  std::printf("\n%-6s %-7s %s\n", "point", "result", "setting; metrics with a direction");
  int passed = 0;
  for (const SweepPointResult& r : results) {
    passed += r.passed();
    std::ostringstream line;
    for (const SweepBest& b : best) line << "; " << b.metric << " " << FormatSignificant(r.Metric(b.metric), 4);
    std::printf("%-6d %-7s %s%s\n", r.point.index, r.passed() ? "PASS" : "FAIL", r.point.Label().c_str(), line.str().c_str());
  }
  std::printf("\nbest per metric (points whose 95%% interval overlaps the best one's are not told apart by these seeds):\n");
  for (const SweepBest& b : best) {
    if (b.point < 0) {
      std::printf("  %-40s no point has a value\n", b.metric.c_str());
      continue;
    }
    std::printf("  %-40s %s: point %d (%s) %s, %zu indistinguishable\n", b.metric.c_str(),
                b.higher_is_better ? "highest" : "lowest", b.point, results[b.point].point.Label().c_str(),
                FormatSignificant(b.value, 4).c_str(), b.indistinguishable.size());
  }
  spdlog::info("[sweep {}] {} of {} points passed in {} -> {}", sweep.name, passed, results.size(), Seconds(wall_s),
               final_dir.string());
  return passed == static_cast<int>(results.size()) ? 0 : 1;
}

}  // namespace scenarios::cli
