// A finished seed's result as a file that outlives the process: DIR/seeds/<seed>.json holds the core's record
// (RunRecordToJson) and the system's part (Scenario::SaveSeed), written atomically as soon as the seed ends, so
// that a shard resumes after a kill and a merge summarises saved seeds exactly as a single run summarises the ones
// it ran (issue 12). Helpers for the systems' hooks: doubles that round-trip with NaN as null.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/scenario_system.h"

namespace scenarios {

// DIR/seeds/<seed>.json.
std::filesystem::path SeedFilePath(const std::filesystem::path& dir, int seed);

// {"record": RunRecordToJson(result.record), "system": scenario.SaveSeed(result) or null for a plain SeedResult}.
nlohmann::json SeedResultToJson(const Scenario& scenario, const SeedResult& result);
// The inverse: LoadSeed for a "system" part, a plain SeedResult for null. Throws std::invalid_argument.
std::unique_ptr<SeedResult> SeedResultFromJson(const Scenario& scenario, const nlohmann::json& j);

// Writes DIR/seeds/<record.seed>.json atomically (tmp + rename).
void WriteSeedFile(const Scenario& scenario, const SeedResult& result, const std::filesystem::path& dir);
// Reads one back; throws std::invalid_argument naming the file when it is unreadable, malformed or of another seed.
std::unique_ptr<SeedResult> ReadSeedFile(const Scenario& scenario, const std::filesystem::path& file, int seed);

// For SaveSeed / LoadSeed: a double as a JSON number, non-finite as null; and back (null -> NaN).
nlohmann::json SavedNumber(double v);
double LoadedNumber(const nlohmann::json& j);
std::vector<double> LoadedNumbers(const nlohmann::json& j);
nlohmann::json SavedNumbers(const std::vector<double>& v);

}  // namespace scenarios
