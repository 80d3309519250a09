// Fuzzes LoadWheelchairScenario (scenarios/wheelchair/src/config.cc): any bytes as a scenario file beside the real scenes and models.
#include "scenarios/wheelchair/config.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = testbed_fuzz::WriteInput(data, size, "scenarios/wheelchair", "input.yaml");
  testbed_fuzz::ExpectOnlyUserErrors([&] { scenarios::LoadWheelchairScenario(file); });
  return 0;
}
