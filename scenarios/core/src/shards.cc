#include "scenarios/core/shards.h"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "scenarios/core/scenario_error.h"
#include "scenarios/core/seed_files.h"
#include "scenarios/core/text_format.h"

namespace scenarios {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string ReadWhole(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The first field in which two manifests of the same run differ ("" when none); `done` is not compared.
std::string FirstDifference(const ShardManifest& a, const ShardManifest& b, bool compare_shard) {
  if (a.file_hash != b.file_hash) return "file_hash";
  if (a.overrides != b.overrides) return "overrides";
  if (a.scenario_name != b.scenario_name) return "scenario";
  if (a.kind != b.kind) return "kind";
  if (a.seeds != b.seeds) return "seeds";
  if (a.shards != b.shards) return "shards";
  if (compare_shard && a.shard != b.shard) return "shard";
  if (compare_shard && a.slice != b.slice) return "slice";
  if (a.ci != b.ci) return "ci";
  if (a.save_frames_every != b.save_frames_every) return "save_frames_every";
  if (a.gl != b.gl) return "gl";
  if (a.revision != b.revision) return "revision";
  return "";
}

std::string FieldText(const ShardManifest& m, const std::string& field) {
  const json j = ManifestToJson(m);
  return j.contains(field) ? j[field].dump() : "?";
}

}  // namespace

json ManifestToJson(const ShardManifest& m) {
  return {{"scenario_file", m.scenario_file}, {"file_hash", m.file_hash}, {"overrides", m.overrides},
          {"scenario", m.scenario_name},
          {"kind", m.kind},   {"seeds", m.seeds},  {"shard", m.shard},
          {"shards", m.shards}, {"slice", m.slice}, {"ci", m.ci},
          {"save_frames_every", m.save_frames_every}, {"gl", m.gl}, {"revision", m.revision},
          {"done", m.done}};
}

ShardManifest ManifestFromJson(const json& j, const std::string& file) {
  if (!j.is_object()) throw ScenarioError(file, "manifest", "not a JSON object");
  const auto field = [&](const char* name, json::value_t type) -> const json& {
    if (!j.contains(name)) throw ScenarioError(file, name, "missing");
    const json& v = j[name];
    const bool ok = v.type() == type || (type == json::value_t::number_integer && v.is_number_unsigned());
    if (!ok) throw ScenarioError(file, name, "has the wrong type: " + v.dump());
    return v;
  };
  const auto ints = [&](const char* name) {
    std::vector<int> out;
    for (const json& x : field(name, json::value_t::array)) {
      if (!x.is_number_integer()) throw ScenarioError(file, name, "holds a non-integer: " + x.dump());
      out.push_back(x.get<int>());
    }
    return out;
  };
  ShardManifest m;
  m.scenario_file = field("scenario_file", json::value_t::string).get<std::string>();
  m.file_hash = field("file_hash", json::value_t::string).get<std::string>();
  if (j.contains("overrides")) {  // absent in shards written before --set existed: none
    for (const json& x : field("overrides", json::value_t::array)) {
      if (!x.is_string()) throw ScenarioError(file, "overrides", "holds a non-string: " + x.dump());
      m.overrides.push_back(x.get<std::string>());
    }
  }
  m.scenario_name = field("scenario", json::value_t::string).get<std::string>();
  m.kind = field("kind", json::value_t::string).get<std::string>();
  m.seeds = ints("seeds");
  m.shard = field("shard", json::value_t::number_integer).get<int>();
  m.shards = field("shards", json::value_t::number_integer).get<int>();
  m.slice = ints("slice");
  m.ci = field("ci", json::value_t::boolean).get<bool>();
  m.save_frames_every = field("save_frames_every", json::value_t::number_integer).get<int>();
  m.gl = field("gl", json::value_t::string).get<std::string>();
  m.revision = field("revision", json::value_t::string).get<std::string>();
  m.done = field("done", json::value_t::boolean).get<bool>();
  if (m.shards < 1 || m.shard < 0 || m.shard >= m.shards) {
    throw ScenarioError(file, "shard", std::to_string(m.shard) + "/" + std::to_string(m.shards) + " is not K/N with 0 <= K < N");
  }
  if (m.slice != ShardSlice(m.seeds, m.shard, m.shards)) {
    throw ScenarioError(file, "slice", "is not seeds[i] with i % " + std::to_string(m.shards) + " == " + std::to_string(m.shard));
  }
  return m;
}

ShardManifest ReadManifest(const fs::path& shard_dir) {
  const fs::path file = shard_dir / "manifest.json";
  if (!fs::exists(file)) throw ScenarioError(file.string(), "manifest", "missing: not a shard folder (testbed run --shard K/N)");
  try {
    return ManifestFromJson(json::parse(ReadWhole(file)), file.string());
  } catch (const json::exception& e) {
    throw ScenarioError(file.string(), "manifest", std::string("not valid JSON: ") + e.what());
  }
}

std::vector<int> ShardSlice(const std::vector<int>& seeds, int index, int count) {
  std::vector<int> out;
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (static_cast<int>(i % count) == index) out.push_back(seeds[i]);
  }
  return out;
}

std::string FileContentHash(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file, "scenario", "cannot be read");
  // FNV-1a, 64 bit: enough to tell an edited file from the one a shard ran (not a defence against forgery).
  uint64_t h = 1469598103934665603ull;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ull;
    }
  }
  char hex[32];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + hex;
}

std::pair<int, int> ParseShardSpec(const std::string& file, const std::string& spec) {
  int k = -1, n = 0;
  char extra = 0;
  if (std::sscanf(spec.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 0 || k >= n) {
    throw ScenarioError(file, "--shard", "'" + spec + "' is not K/N with 0 <= K < N (e.g. 0/4)");
  }
  return {k, n};
}

ShardManifest MakeManifest(const Scenario& scenario, const std::vector<int>& seeds, int shard, int shards, bool ci,
                           int save_frames_every, const std::string& gl, const std::vector<std::string>& overrides) {
  const ScenarioInfo& info = scenario.info();
  ShardManifest m;
  m.scenario_file = info.file;
  m.file_hash = FileContentHash(info.file);
  m.overrides = overrides;
  m.scenario_name = info.name;
  m.kind = info.kind;
  m.seeds = seeds;
  m.shard = shard;
  m.shards = shards;
  m.slice = ShardSlice(seeds, shard, shards);
  m.ci = ci;
  m.save_frames_every = save_frames_every;
  m.gl = gl;
  m.revision = BuildRevision();
  return m;
}

void RunShard(Scenario& scenario, const ShardManifest& wanted, const fs::path& dir, const std::string& progress_prefix) {
  const fs::path manifest_file = dir / "manifest.json";
  if (fs::exists(manifest_file)) {
    const ShardManifest old = ReadManifest(dir);
    const std::string field = FirstDifference(old, wanted, true);
    if (!field.empty()) {
      throw ScenarioError(manifest_file.string(), field,
                          "this folder holds another run's shard (" + FieldText(old, field) + ", this run " +
                              FieldText(wanted, field) + "): use another --out or remove it");
    }
  } else if (fs::exists(dir) && !fs::is_empty(dir)) {
    throw ScenarioError(dir.string(), "--out", "exists, is not empty and holds no manifest.json: not a shard folder");
  }
  fs::create_directories(dir);
  ShardManifest m = wanted;
  m.done = false;
  WriteFileAtomically(manifest_file.string(), ManifestToJson(m).dump(1) + "\n");
  SeedLoopOptions loop;
  loop.seeds = m.slice;
  loop.frames_seed = m.seeds.empty() ? 0 : m.seeds.front();
  loop.save_frames_every = m.save_frames_every;
  loop.resume = true;
  loop.progress_prefix = progress_prefix;
  RunSeeds(scenario, loop, dir);
  m.done = true;
  WriteFileAtomically(manifest_file.string(), ManifestToJson(m).dump(1) + "\n");
}

std::vector<ShardManifest> CheckShards(const std::vector<fs::path>& shard_dirs) {
  if (shard_dirs.empty()) throw ScenarioError("merge", "SHARD_DIR", "no shard folder given");
  std::vector<ShardManifest> manifests;
  for (const fs::path& d : shard_dirs) manifests.push_back(ReadManifest(d));
  const ShardManifest& first = manifests.front();
  std::map<int, fs::path> by_index;
  for (size_t i = 0; i < manifests.size(); ++i) {
    const ShardManifest& m = manifests[i];
    const std::string file = (shard_dirs[i] / "manifest.json").string();
    const std::string field = FirstDifference(first, m, false);
    if (!field.empty()) {
      throw ScenarioError(file, field, "differs from " + (shard_dirs.front() / "manifest.json").string() + " (" +
                                           FieldText(m, field) + " vs " + FieldText(first, field) + "): not shards of one run");
    }
    if (!m.done) {
      throw ScenarioError(file, "done", "false: shard " + std::to_string(m.shard) + "/" + std::to_string(m.shards) +
                                            " did not finish (rerun it: it resumes)");
    }
    if (!by_index.emplace(m.shard, shard_dirs[i]).second) {
      throw ScenarioError(shard_dirs[i].string(), "shard",
                          "duplicate: shard " + std::to_string(m.shard) + "/" + std::to_string(m.shards) + " (seed " +
                              (m.slice.empty() ? std::string("-") : std::to_string(m.slice.front())) + ", ...) is also " +
                              by_index.at(m.shard).string());
    }
  }
  // Every seed once: a missing shard leaves its seeds out.
  std::map<int, std::string> owner;
  for (size_t i = 0; i < manifests.size(); ++i) {
    for (int s : manifests[i].slice) {
      if (!owner.emplace(s, shard_dirs[i].string()).second) {
        throw ScenarioError(shard_dirs[i].string(), "seeds", "seed " + std::to_string(s) + " is also in " + owner.at(s));
      }
      if (!fs::exists(SeedFilePath(shard_dirs[i], s))) {
        throw ScenarioError(shard_dirs[i].string(), "seeds", "seed " + std::to_string(s) + " has no " +
                                                                 SeedFilePath(shard_dirs[i], s).string());
      }
    }
  }
  for (size_t i = 0; i < first.seeds.size(); ++i) {
    const int s = first.seeds[i];
    if (!owner.count(s)) {
      const int k = static_cast<int>(i % first.shards);
      throw ScenarioError("merge", "SHARD_DIR", "seed " + std::to_string(s) + " is missing: no shard " +
                                                    std::to_string(k) + "/" + std::to_string(first.shards) +
                                                    " folder given (merge got " + std::to_string(shard_dirs.size()) + ")");
    }
  }
  return manifests;
}

ScenarioSummary MergeShards(const Scenario& scenario, const std::vector<fs::path>& shard_dirs,
                            const std::vector<ShardManifest>& manifests, SummaryOptions options, const OutputDir& out) {
  const ShardManifest& first = manifests.front();
  options.seeds = first.seeds;
  // The seed results, in seed-list order.
  std::map<int, std::unique_ptr<SeedResult>> loaded;
  for (size_t i = 0; i < manifests.size(); ++i) {
    for (int s : manifests[i].slice) {
      try {
        loaded[s] = ReadSeedFile(scenario, SeedFilePath(shard_dirs[i], s), s);
      } catch (const std::invalid_argument& e) {
        throw ScenarioError(shard_dirs[i].string(), "seeds", e.what());
      }
    }
  }
  std::vector<const SeedResult*> all;
  for (int s : first.seeds) all.push_back(loaded.at(s).get());

  // The files the seeds wrote. A .jsonl found in several shards gets its lines back in seed-list order when every
  // shard holds one line per seed of its slice (the dataset cell's cases.jsonl); shard order otherwise.
  std::map<fs::path, std::vector<std::pair<size_t, fs::path>>> jsonl;  // relative -> (shard, file)
  for (size_t i = 0; i < shard_dirs.size(); ++i) {
    for (auto it = fs::recursive_directory_iterator(shard_dirs[i]); it != fs::recursive_directory_iterator(); ++it) {
      // Lexically: fs::relative resolves links, and a link's path would become its target's.
      const fs::path rel = it->path().lexically_relative(shard_dirs[i]);
      if (it->is_symlink()) {
        // A link the seed made (the dataset cell's YOLO images point into its BOP folder, relatively): the same
        // link, so the merged folder is what one process writes.
        const fs::path to = out.staging() / rel;
        const fs::path target = fs::read_symlink(it->path());
        if (fs::is_symlink(fs::symlink_status(to))) {
          if (fs::read_symlink(to) == target) continue;
          throw std::runtime_error("merge: link " + rel.string() + " differs between shards (" + it->path().string() + ")");
        }
        fs::create_directories(to.parent_path());
        fs::create_symlink(target, to);
        continue;
      }
      if (it->is_directory()) {
        fs::create_directories(out.staging() / rel);
        continue;
      }
      if (rel == "manifest.json" || rel == "runs.jsonl") continue;
      if (rel.extension() == ".jsonl") {
        jsonl[rel].push_back({i, it->path()});
        continue;
      }
      const fs::path to = out.staging() / rel;
      if (fs::exists(to)) {
        if (ReadWhole(to) == ReadWhole(it->path())) continue;
        throw std::runtime_error("merge: " + rel.string() + " differs between shards (" + it->path().string() +
                                 "): the system writes a file shared by seeds");
      }
      fs::create_directories(to.parent_path());
      fs::copy_file(it->path(), to);
    }
  }
  for (const auto& [rel, files] : jsonl) {
    std::map<int, std::string> by_seed;
    std::string concatenated;
    bool per_seed = true;
    for (const auto& [shard, file] : files) {
      std::istringstream text(ReadWhole(file));
      std::vector<std::string> lines;
      for (std::string line; std::getline(text, line);) lines.push_back(line);
      const std::vector<int>& slice = manifests[shard].slice;
      per_seed = per_seed && lines.size() == slice.size();
      for (size_t k = 0; k < lines.size(); ++k) {
        concatenated += lines[k] + "\n";
        if (k < slice.size()) by_seed[slice[k]] = lines[k];
      }
    }
    std::string merged;
    if (per_seed) {
      for (int s : first.seeds) {
        if (by_seed.count(s)) merged += by_seed.at(s) + "\n";
      }
    } else {
      spdlog::warn("merge: {} has not one line per seed in every shard: its lines are in shard order", rel.string());
      merged = concatenated;
    }
    out.WriteFile(rel.string(), merged);
  }
  return SummariseSeeds(scenario, all, options, out);
}

}  // namespace scenarios
