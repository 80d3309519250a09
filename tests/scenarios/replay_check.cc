// replay_check FULL_DIR REPLAY_DIR: the seeds of a replay (`testbed run FILE --seed K`) against the same seeds of
// a full run. Each replayed seed must have rendered the same first frames (runs.jsonl's frames_hash, present), every
// metric of it in runs.jsonl must be bit-identical to the full run's, except
// those the system's catalogue marks as wall-clock (timings, real-time factor), and every per-seed file
// (trajectories/seed<K>_*, mot/**/seed<K>_*) must be byte-identical. Exit 0 when they are, 1 with the
// differences listed, 2 on unreadable input.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "registered_systems.h"
#include "scenarios/core/system_registry.h"

namespace fs = std::filesystem;

namespace {

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::map<int, nlohmann::json> Runs(const fs::path& dir) {
  std::map<int, nlohmann::json> out;
  std::istringstream lines(Read(dir / "runs.jsonl"));
  for (std::string l; std::getline(lines, l);) {
    const auto j = nlohmann::json::parse(l);
    out[j.at("seed").get<int>()] = j;
  }
  return out;
}

bool SeedFile(const fs::path& p, int seed) {
  const std::string name = p.filename().string(), prefix = "seed" + std::to_string(seed) + "_";
  return name.rfind(prefix, 0) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: replay_check FULL_DIR REPLAY_DIR\n";
    return 2;
  }
  const fs::path full = argv[1], replay = argv[2];
  int differences = 0;
  try {
    scenarios::SystemRegistry registry;
    scenarios::RegisterSystems(&registry);
    const std::string kind = nlohmann::json::parse(Read(full / "summary.json")).at("kind");
    const scenarios::ScenarioSystem* system = registry.Find(kind);
    if (!system) throw std::runtime_error("unknown kind '" + kind + "' in " + (full / "summary.json").string());
    const scenarios::MetricCatalogue catalogue = system->Metrics();
    const auto all = Runs(full), again = Runs(replay);
    if (again.empty()) throw std::runtime_error(replay.string() + "/runs.jsonl holds no seed");
    for (const auto& [seed, r] : again) {
      const auto it = all.find(seed);
      if (it == all.end()) throw std::runtime_error("seed " + std::to_string(seed) + " is not in the full run");
      if (r.at("completed") != it->second.at("completed")) {
        std::cout << "seed " << seed << ": completed differs\n";
        ++differences;
      }
      // The seed rendered the same pixels both times (its first frames' fingerprint), before anything downstream.
      const std::string hash = it->second.value("frames_hash", ""), hash_again = r.value("frames_hash", "");
      if (hash.empty() || hash != hash_again) {
        std::cout << "seed " << seed << ": frames_hash '" << hash << "' in the full run, '" << hash_again
                  << "' replayed" << (hash.empty() ? " (none recorded)" : "") << "\n";
        ++differences;
      }
      int compared = 0;
      for (const auto& [name, value] : it->second.at("metrics").items()) {
        const scenarios::MetricSpec* spec = catalogue.Find(name);
        if (spec && spec->wall_clock) continue;
        ++compared;
        const auto& m = r.at("metrics");
        if (!m.contains(name) || m.at(name) != value) {
          std::cout << "seed " << seed << ": " << name << " " << value.dump() << " in the full run, "
                    << (m.contains(name) ? m.at(name).dump() : std::string("missing")) << " replayed\n";
          ++differences;
        }
      }
      int files = 0;
      for (const auto& e : fs::recursive_directory_iterator(full)) {
        if (!e.is_regular_file() || !SeedFile(e.path(), seed)) continue;
        const fs::path rel = fs::relative(e.path(), full), other = replay / rel;
        ++files;
        if (!fs::exists(other) || Read(other) != Read(e.path())) {
          std::cout << "seed " << seed << ": " << rel.string() << " differs\n";
          ++differences;
        }
      }
      std::cout << "seed " << seed << ": " << compared << " metrics and " << files << " files compared\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "replay_check: " << e.what() << "\n";
    return 2;
  }
  std::cout << (differences ? std::to_string(differences) + " difference(s)" : "identical") << "\n";
  return differences ? 1 : 0;
}
