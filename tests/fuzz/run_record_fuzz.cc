// Fuzzes RunRecordFromJson (scenarios/core/src/result_files.cc), the reader of runs.jsonl lines. Its documented
// contract for a malformed record is std::invalid_argument (it has no file to name); a line that is not JSON at all
// is the caller's to reject. A record it accepts must survive the round trip through RunRecordToJson.
#include "scenarios/core/result_files.h"

#include <stdexcept>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return 0;
  testbed_fuzz::ExpectOnlyUserErrors<std::invalid_argument>([&] {
    const scenarios::RunRecord r = scenarios::RunRecordFromJson(j);
    const scenarios::RunRecord back = scenarios::RunRecordFromJson(scenarios::RunRecordToJson(r));
    if (back.seed != r.seed || back.completed != r.completed || back.metrics.size() != r.metrics.size() ||
        back.timings.size() != r.timings.size()) {
      testbed_fuzz::Finding("run record changed in the round trip");
    }
  });
  return 0;
}
