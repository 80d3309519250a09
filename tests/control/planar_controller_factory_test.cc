#include "control/planar_controller.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace control {
namespace {

// Returns the error MakePlanarController throws, failing the test if it does not throw one.
ControllerConfigError ConfigErrorOf(const std::string& name, const ControllerParams& params) {
  try {
    MakePlanarController(name, params);
  } catch (const ControllerConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ControllerConfigError for " << name;
  return ControllerConfigError("", "");
}

TEST(PlanarControllerFactory, BuildsEveryListedName) {
  EXPECT_EQ(PlanarControllerNames(), (std::vector<std::string>{"translate_then_rotate", "proportional_holonomic"}));
  for (const std::string& name : PlanarControllerNames()) {
    const auto controller = MakePlanarController(name, {});
    ASSERT_NE(controller, nullptr);
    EXPECT_EQ(controller->name(), name);
  }
}

TEST(PlanarControllerFactory, UnknownNameListsValidNames) {
  const ControllerConfigError e = ConfigErrorOf("translate_rotate", {});
  EXPECT_EQ(e.field, "name");
  const std::string msg = e.what();
  EXPECT_NE(msg.find("translate_rotate"), std::string::npos) << msg;
  EXPECT_NE(msg.find("translate_then_rotate"), std::string::npos) << msg;
  EXPECT_NE(msg.find("proportional_holonomic"), std::string::npos) << msg;
  EXPECT_THROW(MakePlanarController("nope", {}), std::invalid_argument);
}

TEST(PlanarControllerFactory, UnknownParamKeyIsNamed) {
  const ControllerConfigError e = ConfigErrorOf("translate_then_rotate", {{"linear_speed", 0.1}});
  EXPECT_EQ(e.field, "linear_speed");
  const std::string msg = e.what();
  EXPECT_NE(msg.find("'linear_speed'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("linear_speed_mps"), std::string::npos) << msg;  // lists the valid keys
  EXPECT_NE(msg.find("retrigger_factor"), std::string::npos) << msg;
  // A key valid for one controller is not silently accepted by the other.
  EXPECT_EQ(ConfigErrorOf("proportional_holonomic", {{"linear_speed_mps", 0.1}}).field, "linear_speed_mps");
}

TEST(PlanarControllerFactory, RejectsNonPositiveSpeedsAndTolerances) {
  ControllerConfigError e = ConfigErrorOf("translate_then_rotate", {{"position_tolerance_m", -0.01}});
  EXPECT_EQ(e.field, "position_tolerance_m");
  EXPECT_NE(std::string(e.what()).find("position_tolerance_m"), std::string::npos);
  EXPECT_EQ(ConfigErrorOf("translate_then_rotate", {{"linear_speed_mps", 0.0}}).field, "linear_speed_mps");
  EXPECT_EQ(ConfigErrorOf("translate_then_rotate", {{"retrigger_factor", 0.5}}).field, "retrigger_factor");
  EXPECT_EQ(ConfigErrorOf("proportional_holonomic", {{"yaw_tolerance_rad", -1.0}}).field, "yaw_tolerance_rad");
  EXPECT_EQ(ConfigErrorOf("proportional_holonomic", {{"max_speed_mps", std::nan("")}}).field, "max_speed_mps");
}

TEST(PlanarControllerFactory, AppliesParams) {
  auto ttr = MakePlanarController("translate_then_rotate", {{"linear_speed_mps", 0.1}});
  EXPECT_NEAR(ttr->Compute({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}).twist.vx, 0.1, 1e-12);
  auto p = MakePlanarController("proportional_holonomic", {{"max_speed_mps", 0.05}});
  EXPECT_NEAR(p->Compute({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}).twist.vy, 0.05, 1e-12);
}

}  // namespace
}  // namespace control
