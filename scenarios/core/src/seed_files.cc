#include "scenarios/core/seed_files.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <typeinfo>

#include "scenarios/core/result_files.h"
#include "scenarios/core/text_format.h"

namespace scenarios {
namespace fs = std::filesystem;
using nlohmann::json;

fs::path SeedFilePath(const fs::path& dir, int seed) { return dir / "seeds" / (std::to_string(seed) + ".json"); }

json SeedResultToJson(const Scenario& scenario, const SeedResult& result) {
  // A seed that threw reaches the core as a plain SeedResult: it has nothing but its record.
  const bool plain = typeid(result) == typeid(SeedResult);
  return {{"record", RunRecordToJson(result.record)}, {"system", plain ? json() : scenario.SaveSeed(result)}};
}

std::unique_ptr<SeedResult> SeedResultFromJson(const Scenario& scenario, const json& j) {
  if (!j.is_object() || !j.contains("record") || !j.contains("system")) {
    throw std::invalid_argument("seed result: expected an object with 'record' and 'system'");
  }
  std::unique_ptr<SeedResult> r = j["system"].is_null() ? std::make_unique<SeedResult>() : scenario.LoadSeed(j["system"]);
  if (!r) throw std::invalid_argument("seed result: LoadSeed returned nothing");
  r->record = RunRecordFromJson(j["record"]);
  return r;
}

void WriteSeedFile(const Scenario& scenario, const SeedResult& result, const fs::path& dir) {
  const fs::path file = SeedFilePath(dir, result.record.seed);
  fs::create_directories(file.parent_path());
  // Compact: trajectories make these files long; error_handler replace as runs.jsonl does for odd failure reasons.
  WriteFileAtomically(file.string(), SeedResultToJson(scenario, result).dump(-1, ' ', false, json::error_handler_t::replace) + "\n");
}

std::unique_ptr<SeedResult> ReadSeedFile(const Scenario& scenario, const fs::path& file, int seed) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  try {
    std::unique_ptr<SeedResult> r = SeedResultFromJson(scenario, json::parse(text.str()));
    if (r->record.seed != seed) {
      throw std::invalid_argument("holds seed " + std::to_string(r->record.seed) + ", expected " + std::to_string(seed));
    }
    return r;
  } catch (const json::exception& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
}

json SavedNumber(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

double LoadedNumber(const json& j) {
  if (j.is_null()) return std::nan("");
  if (!j.is_number()) throw std::invalid_argument("expected a number or null, got " + j.dump());
  return j.get<double>();
}

std::vector<double> LoadedNumbers(const json& j) {
  if (!j.is_array()) throw std::invalid_argument("expected an array of numbers");
  std::vector<double> v;
  v.reserve(j.size());
  for (const auto& x : j) v.push_back(LoadedNumber(x));
  return v;
}

json SavedNumbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(SavedNumber(x));
  return a;
}

}  // namespace scenarios
