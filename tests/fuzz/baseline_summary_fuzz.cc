// Fuzzes ReadBaselineSummary (scenarios/core/src/baseline.cc), the reader of `--baseline SUMMARY.json`, and the
// comparison of what it read with a fixed current summary (CheckBaselineIsOf, CompareWithBaseline), as the CLI does.
#include "scenarios/core/baseline.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = testbed_fuzz::WriteInput(data, size, "runs/any", "summary.json");
  testbed_fuzz::ExpectOnlyUserErrors([&] {
    const scenarios::BaselineSummary b = scenarios::ReadBaselineSummary(file);
    scenarios::ScenarioSummary now;
    now.kind = b.kind;
    now.scenario_name = b.scenario;
    for (const auto& [name, interval] : b.intervals) {
      scenarios::MetricInterval m = interval;
      m.mean += 0.1;  // a change, so that the tests run
      now.intervals[name] = m;
      scenarios::Criterion c;
      c.metric = name;
      c.op = name.size() % 2 ? ">=" : "<=";
      now.criteria.push_back(c);
    }
    scenarios::CheckBaselineIsOf(b, now.kind, now.scenario_name);
    scenarios::CompareWithBaseline(b, now);
  });
  return 0;
}
