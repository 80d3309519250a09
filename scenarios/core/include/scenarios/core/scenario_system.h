// The interface between the fixed scenario core and a system (furniture, wheelchair, dataset cell, ...). The
// core owns the seed loop, output staging, pooling by the metric catalogue, criteria, summary.json, runs.jsonl
// and junit.xml (scenarios/core/scenario_runner.h); a system implements a few hooks, in the shape of
// robosuite's base environment (_load_model, _reset_internal, _check_success around one step() template) and
// CARLA scenario_runner's ScenarioManager (load, execute, analyze) that no scenario modifies:
//   ScenarioSystem::Load        read and validate a scenario file of its kind            (bad input: ScenarioError)
//   Scenario::metrics           its metric catalogue (units, descriptions, pooling)
//   Scenario::Prepare           compile the scene, plan, check what only the scene can tell (nothing written)
//   Scenario::RunSeed           one seed, start to end, independent of every other seed
//   Scenario::PoolSeeds         the metrics that pool from raw records rather than per-seed numbers
//   Scenario::WriteReport       its report page(s) into the staged output folder
//   Scenario::SaveSeed/LoadSeed what its SeedResult keeps beyond the record, as JSON, exactly (seeds/<seed>.json)
// Seeds depend on nothing but their number (scenarios/core/stream_seed.h), so the core can run any subset, in
// any order, in other processes (shards, --jobs), and summarise their saved results as if it had run them.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/criteria.h"
#include "scenarios/core/metric_catalogue.h"
#include "scenarios/core/output_dir.h"
#include "scenarios/core/run_record.h"

namespace sim {
class GlContext;
}

namespace scenarios {

// What the process gives every scenario.
struct RunContext {
  sim::GlContext* gl = nullptr;  // one GL context per process (sim/offscreen_renderer.h)
  bool ci = false;               // the CI form: fewer seeds or parts, the same criteria
};

// What one seed gets.
struct SeedContext {
  int seed = 1;
  std::filesystem::path staging;  // DIR.partial; per-seed files go under it with the seed in their names
  int save_frames_every = 0;      // > 0: write every k-th camera frame to staging/frames/ (first seed of a run)
};

// What one seed produced. Systems derive from it to keep what their pooling and report need; the core only
// reads `record`. A seed that threw reaches the hooks as a plain SeedResult with record.completed = false.
class SeedResult {
 public:
  SeedResult() = default;
  SeedResult(const SeedResult&) = default;
  SeedResult(SeedResult&&) = default;
  SeedResult& operator=(const SeedResult&) = default;
  SeedResult& operator=(SeedResult&&) = default;
  virtual ~SeedResult() = default;
  RunRecord record;
};

// The parts of a loaded scenario file the core reads.
struct ScenarioInfo {
  std::string kind;  // the system's kind
  std::string file;
  std::string name;  // e.g. "furniture/two_chairs_swap"; names the default output folder
  std::string description;
  int seeds = 1;     // seeds 1..seeds by default
  int ci_seeds = 1;  // and 1..ci_seeds with --ci
  int max_seed = 0;  // 0: any seed number is valid; N > 0: only 1..N (a dataset's cases)
  std::string seed_noun = "seed";  // how progress lines call a seed ("case" for datasets)
  std::vector<CriterionConfig> criteria;  // on the summary's metrics
};

class Scenario {
 public:
  virtual ~Scenario() = default;
  virtual const ScenarioInfo& info() const = 0;
  virtual const MetricCatalogue& metrics() const = 0;
  // Compiles the scene and plans; throws sim::SceneError or ScenarioError naming the file and the field for
  // anything the file got wrong that only the compiled scene can tell. Writes nothing.
  virtual void Prepare(const RunContext& context) = 0;
  // Runs one seed. A failure inside the run is record.completed = false with the reason; throwing is treated
  // the same way by the core.
  virtual std::unique_ptr<SeedResult> RunSeed(const SeedContext& seed) = 0;
  // The kPooled metrics of the catalogue, from the completed seeds' results. Default: none.
  virtual std::map<std::string, double> PoolSeeds(const std::vector<const SeedResult*>& completed) const;
  // The system's report page(s) and data files, written into `out` (staged); every seed's result, in seed
  // order, failed ones included.
  virtual void WriteReport(const ScenarioSummary& summary, const std::vector<const SeedResult*>& seeds,
                           const OutputDir& out) const = 0;
  // The numbers a progress line shows for a finished seed, e.g. "ate_mean x 0.012 m y 0.017 m". Default: none.
  virtual std::string SeedHeadline(const SeedResult& result) const;
  // What the system's derived SeedResult keeps for PoolSeeds and WriteReport (trajectories, detection frames,
  // ...), beside the record that the core saves itself (RunRecordToJson), and its inverse. Exact: doubles as JSON
  // numbers (nlohmann writes the shortest form that reads back to the same double), NaN as null and back, so that
  // pooling and the report from loaded results equal those from the originals. SaveSeed only gets results that
  // RunSeed returned (a seed that threw is a plain SeedResult, saved by the core alone); LoadSeed returns the
  // derived result with an empty record, which the core fills. Throws std::invalid_argument on a malformed object.
  virtual nlohmann::json SaveSeed(const SeedResult& result) const = 0;
  virtual std::unique_ptr<SeedResult> LoadSeed(const nlohmann::json& saved) const = 0;
};

// A kind of scenario file: `kind: <kind>` at the top of the file selects it.
class ScenarioSystem {
 public:
  virtual ~ScenarioSystem() = default;
  virtual std::string kind() const = 0;
  virtual std::string description() const = 0;  // one line
  // Reads and validates the file (every key checked, criteria against the catalogue); throws ScenarioError
  // naming the file and the field.
  virtual std::unique_ptr<Scenario> Load(const std::string& file) const = 0;
  // The catalogue of the system's metrics, as documentation (`testbed systems`).
  virtual MetricCatalogue Metrics() const = 0;
};

// A system from its two parts, a loader and a catalogue: what every system so far is.
class BasicScenarioSystem : public ScenarioSystem {
 public:
  using Loader = std::unique_ptr<Scenario> (*)(const std::string& file);
  using Catalogue = const MetricCatalogue& (*)();
  BasicScenarioSystem(std::string kind, std::string description, Loader load, Catalogue metrics)
      : kind_(std::move(kind)), description_(std::move(description)), load_(load), metrics_(metrics) {}
  std::string kind() const override { return kind_; }
  std::string description() const override { return description_; }
  std::unique_ptr<Scenario> Load(const std::string& file) const override { return load_(file); }
  MetricCatalogue Metrics() const override { return metrics_(); }

 private:
  std::string kind_, description_;
  Loader load_;
  Catalogue metrics_;
};

}  // namespace scenarios
