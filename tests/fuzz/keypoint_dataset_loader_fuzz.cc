// Fuzzes LoadKeypointDatasetScenario (scenarios/keypoint_dataset/src/config.cc): any bytes as a scenario file beside
// the real scenes and models.
#include "scenarios/keypoint_dataset/config.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = testbed_fuzz::WriteInput(data, size, "scenarios/keypoint_dataset", "input.yaml");
  testbed_fuzz::ExpectOnlyUserErrors([&] { scenarios::LoadKeypointDatasetScenario(file); });
  return 0;
}
