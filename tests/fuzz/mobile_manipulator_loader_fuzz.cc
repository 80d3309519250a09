// Fuzzes LoadMobileManipulatorScenario (scenarios/mobile_manipulator/src/config.cc): any bytes as a scenario file beside the real scenes and models.
#include "scenarios/mobile_manipulator/config.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = testbed_fuzz::WriteInput(data, size, "scenarios/mobile_manipulator", "input.yaml");
  testbed_fuzz::ExpectOnlyUserErrors([&] { scenarios::LoadMobileManipulatorScenario(file); });
  return 0;
}
