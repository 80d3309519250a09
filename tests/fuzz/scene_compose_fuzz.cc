// Fuzzes scene composition as a scenario's Prepare does it (sim::World: ComposeScene, then MuJoCo's compiler), with
// the input as the room (scenes/*.xml) and a fixed cheap cast from models/: one static chair and an omnibot
// carrying a chair. No rendering, no stepping.
#include "sim/world.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string room = testbed_fuzz::WriteInput(data, size, "scenes_input", "room.xml");
  const std::string models = (testbed_fuzz::ScratchRoot() / "models").string();
  sim::SceneSpec spec;
  spec.scene_file = room;
  spec.static_objects.push_back({"static_chair", models + "/furniture/chair.xml"});
  sim::RobotSpec robot;
  robot.name = "robot";
  robot.model_file = models + "/robots/omnibot.xml";
  robot.carried_name = "carried_chair";
  robot.carried_model_file = models + "/furniture/chair.xml";
  spec.robots.push_back(robot);
  testbed_fuzz::ExpectOnlyUserErrors([&] { sim::World world(spec); });
  return 0;
}
