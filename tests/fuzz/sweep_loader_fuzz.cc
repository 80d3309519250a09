// Fuzzes LoadSweep (scenarios/core/src/sweep.cc) and, for the points it expands, the field overrides applied to a
// real furniture scenario as the sweep command applies them before loading (scenarios/core/src/scenario_overrides.cc):
// any bytes as a sweep file in <scratch>/sweeps/, beside a link to the source tree's scenarios/, so that
// `scenario: ../scenarios/furniture/two_chairs_swap.yaml` resolves.
#include "scenarios/core/scenario_overrides.h"
#include "scenarios/core/sweep.h"
#include "scenarios/furniture/config.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool linked = [] {
    std::error_code ec;
    std::filesystem::create_directory_symlink(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenarios",
                                              testbed_fuzz::ScratchRoot() / "scenarios", ec);
    return true;
  }();
  (void)linked;
  const std::string file = testbed_fuzz::WriteInput(data, size, "sweeps", "input.yaml");
  testbed_fuzz::ExpectOnlyUserErrors([&] {
    const scenarios::SweepConfig sweep = scenarios::LoadSweep(file);
    // A few points: each is the scenario loaded under its overrides (a furniture loader's strict schema).
    for (size_t i = 0; i < sweep.points.size() && i < 4; ++i) {
      try {
        scenarios::ScopedOverrides scope(sweep.scenario_file, sweep.points[i].overrides);
        scenarios::LoadFurnitureScenario(sweep.scenario_file);
      } catch (const scenarios::ScenarioError&) {
        // the scenario refused the point (the sweep command reports it naming the sweep file): next point
      }
    }
  });
  return 0;
}
