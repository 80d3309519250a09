// Every test executable that runs MuJoCo links testbed_mujoco_gtest_main (tests/support/mujoco_gtest_main.cc):
// a MuJoCo warning (bad qacc, a full contact buffer, a model problem it only reports) fails the test during which
// it happened, naming it, as MuJoCo's own test fixture does. A test that provokes warnings on purpose collects
// them with a ScopedMujocoWarnings instead.
#pragma once

#include <string>
#include <vector>

namespace test_support {

// While alive, MuJoCo's warnings are collected here instead of failing the test.
class ScopedMujocoWarnings {
 public:
  ScopedMujocoWarnings();
  ~ScopedMujocoWarnings();
  ScopedMujocoWarnings(const ScopedMujocoWarnings&) = delete;
  ScopedMujocoWarnings& operator=(const ScopedMujocoWarnings&) = delete;
  const std::vector<std::string>& warnings() const;
  void clear();
};

// Installs the failing handler (done by the shared main; tests need not call it).
void FailTestsOnMujocoWarnings();

}  // namespace test_support
