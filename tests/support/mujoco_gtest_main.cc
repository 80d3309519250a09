// The gtest main of every test executable that runs MuJoCo: fails a test on any MuJoCo warning
// (tests/support/mujoco_warnings.h).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/allocator_policy.h"
#include "mujoco_warnings.h"

namespace test_support {
namespace {

std::vector<std::string>* collected = nullptr;

void Fail(const char* message) { ADD_FAILURE() << "MuJoCo warning: " << message; }
void Collect(const char* message) { collected->push_back(message); }

}  // namespace

void FailTestsOnMujocoWarnings() { mju_user_warning = Fail; }

ScopedMujocoWarnings::ScopedMujocoWarnings() {
  collected = new std::vector<std::string>();
  mju_user_warning = Collect;
}
ScopedMujocoWarnings::~ScopedMujocoWarnings() {
  FailTestsOnMujocoWarnings();
  delete collected;
  collected = nullptr;
}
const std::vector<std::string>& ScopedMujocoWarnings::warnings() const { return *collected; }
void ScopedMujocoWarnings::clear() { collected->clear(); }

}  // namespace test_support

int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();  // as the testbed binary does (common/allocator_policy.h)
  ::testing::InitGoogleTest(&argc, argv);
  test_support::FailTestsOnMujocoWarnings();
  return RUN_ALL_TESTS();
}
