// Fuzzes SystemRegistry::Load (scenarios/core/src/system_registry.cc): the dispatch on `kind:` and then whichever
// real loader the kind names, as `testbed run FILE` does before it runs anything. The systems are registered here
// as BasicScenarioSystem around the real Load*Scenario functions and catalogues (what every system.cc does), with a
// Scenario that only holds what was loaded: the fuzz build does not compile the runners (tests/fuzz/CMakeLists.txt).
#include <stdexcept>

#include "fuzz_support.h"
#include "scenarios/core/system_registry.h"
#include "scenarios/dataset_cell/config.h"
#include "scenarios/dataset_cell/scoring.h"
#include "scenarios/furniture/config.h"
#include "scenarios/furniture/scoring.h"
#include "scenarios/mobile_manipulator/config.h"
#include "scenarios/mobile_manipulator/scoring.h"
#include "scenarios/wheelchair/config.h"
#include "scenarios/wheelchair/scoring.h"

namespace {

using namespace scenarios;

template <typename Config, const MetricCatalogue& (*Catalogue)()>
class LoadedScenario : public Scenario {
 public:
  explicit LoadedScenario(Config config) : config_(std::move(config)) {
    info_.file = config_.file;
    info_.name = config_.name;
    info_.description = config_.description;
  }
  const ScenarioInfo& info() const override { return info_; }
  const MetricCatalogue& metrics() const override { return Catalogue(); }
  void Prepare(const RunContext&) override { throw std::logic_error("fuzz harness: loading only"); }
  std::unique_ptr<SeedResult> RunSeed(const SeedContext&) override { throw std::logic_error("fuzz harness: loading only"); }
  void WriteReport(const ScenarioSummary&, const std::vector<const SeedResult*>&, const OutputDir&) const override {}

 private:
  Config config_;
  ScenarioInfo info_;
};

template <typename Config, Config (*Load)(const std::string&), const MetricCatalogue& (*Catalogue)()>
std::unique_ptr<ScenarioSystem> System(const char* kind) {
  struct Loader {
    static std::unique_ptr<Scenario> Run(const std::string& file) {
      Config c = Load(file);
      return std::make_unique<LoadedScenario<Config, Catalogue>>(std::move(c));
    }
  };
  return std::make_unique<BasicScenarioSystem>(kind, "fuzzed", &Loader::Run, Catalogue);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const SystemRegistry* registry = [] {
    auto* r = new SystemRegistry;
    r->Add(System<FurnitureScenarioConfig, LoadFurnitureScenario, FurnitureMetrics>("furniture"));
    r->Add(System<WheelchairScenarioConfig, LoadWheelchairScenario, WheelchairMetrics>("wheelchair"));
    r->Add(System<DatasetScenarioConfig, LoadDatasetScenario, DatasetCellMetrics>("dataset_cell"));
    r->Add(System<MobileManipulatorScenarioConfig, LoadMobileManipulatorScenario, MobileManipulatorMetrics>(
        "mobile_manipulator"));
    return r;
  }();
  const std::string file = testbed_fuzz::WriteInput(data, size, "scenarios/any", "input.yaml");
  testbed_fuzz::ExpectOnlyUserErrors([&] { registry->Load(file); });
  return 0;
}
