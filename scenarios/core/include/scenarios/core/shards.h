// Running one scenario's seeds in several processes or machines and merging them (issue 12): a shard runs the
// deterministic slice seeds[i], i % N == K, of the selected seeds into its own folder with a manifest.json that
// says what it is a slice of; `merge` checks the shards' manifests agree and cover every seed once, loads their
// seed results (Scenario::LoadSeed) and summarises them through the same SummariseSeeds as an unsplit run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/scenario_runner.h"

namespace scenarios {

// DIR/manifest.json of a shard.
struct ShardManifest {
  std::string scenario_file;  // as given on the command line (summary.json's scenario_file)
  std::string file_hash;      // "fnv1a64:<16 hex>" of the file's bytes
  std::vector<std::string> overrides;  // "path=value" (--set, a sweep's point), set in the file before it is loaded
  std::string scenario_name, kind;
  std::vector<int> seeds;     // every seed of the run, in order
  int shard = 0, shards = 1;  // K of N
  std::vector<int> slice;     // seeds[i] with i % N == K
  // The options that change results or outputs; shards of one run must agree on them.
  bool ci = false;
  int save_frames_every = 0;
  std::string gl;
  std::string revision;  // the build's (BuildRevision)
  bool done = false;     // every seed of the slice has its seeds/<seed>.json
};
nlohmann::json ManifestToJson(const ShardManifest& m);
// Throws ScenarioError(file, field, ...) for a missing or mistyped field.
ShardManifest ManifestFromJson(const nlohmann::json& j, const std::string& file);
ShardManifest ReadManifest(const std::filesystem::path& shard_dir);

// seeds[i] with i % count == index.
std::vector<int> ShardSlice(const std::vector<int>& seeds, int index, int count);
// "fnv1a64:<hex>" of a file's bytes; throws ScenarioError(file, "scenario", ...) when it cannot be read.
std::string FileContentHash(const std::string& file);
// "K/N" with 0 <= K < N; throws ScenarioError(file, "--shard", ...) otherwise.
std::pair<int, int> ParseShardSpec(const std::string& file, const std::string& spec);

// The manifest of shard K/N of a scenario with these seeds and options (done = false).
ShardManifest MakeManifest(const Scenario& scenario, const std::vector<int>& seeds, int shard, int shards, bool ci,
                           int save_frames_every, const std::string& gl,
                           const std::vector<std::string>& overrides = {});

// Runs the slice into `dir` (not staged: a shard's folder is its own staging, and done says whether it is complete).
// If `dir` already holds a manifest it must equal `wanted` but for `done` (else ScenarioError naming
// DIR/manifest.json and the first field that differs: bad input); its finished seeds are kept and the rest run.
// Writes manifest.json (done: false, then true), seeds/<seed>.json and runs.jsonl.
void RunShard(Scenario& scenario, const ShardManifest& wanted, const std::filesystem::path& dir,
              const std::string& progress_prefix = "");

// Checks the shards' manifests: every one done, all of the same run (file hash, name, kind, seeds, N, options,
// revision), every K of 0..N-1 exactly once and every seed in exactly one slice with its seeds/<seed>.json
// present. ScenarioError naming the shard folder (or manifest) and the seed or field otherwise.
std::vector<ShardManifest> CheckShards(const std::vector<std::filesystem::path>& shard_dirs);

// Merges checked shards of `scenario` into `out` (staged, not committed): copies every file the shards' seeds
// wrote (trajectories, MOT sequences, dataset folders, frames, seeds/) except their manifest.json and runs.jsonl,
// loads the seed results and summarises them as an unsplit run does. A file at the same place in several shards
// must be identical, or be a .jsonl with a line per seed (merged in seed-list order); anything else is a
// std::runtime_error. options.seeds is set from the manifests.
ScenarioSummary MergeShards(const Scenario& scenario, const std::vector<std::filesystem::path>& shard_dirs,
                            const std::vector<ShardManifest>& manifests, SummaryOptions options, const OutputDir& out);

}  // namespace scenarios
