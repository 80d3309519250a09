// Fuzzes LoadDatasetScenario (scenarios/dataset_cell/src/config.cc): any bytes as a scenario file beside the real scenes and models.
#include "scenarios/dataset_cell/config.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = testbed_fuzz::WriteInput(data, size, "scenarios/dataset_cell", "input.yaml");
  testbed_fuzz::ExpectOnlyUserErrors([&] { scenarios::LoadDatasetScenario(file); });
  return 0;
}
