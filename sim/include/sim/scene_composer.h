// Builds one MJCF document from a room (scenes/*.xml) and model files (models/**/*.xml): static
// furniture becomes mocap bodies (posed per seed without recompiling), each planar robot gets planar joints
// (x, y, yaw) driven by velocity actuators and may carry one piece of furniture rigidly (the Tripous
// attachment of the reference, Sec. IV); articulated robots (arms, the wheelchair) keep their own joints. Model contract: models/README.md.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace sim {

// Bad scene or model input: names the file and the element/field that is wrong.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, std::string field, const std::string& what)
      : std::runtime_error(file + ": " + field + ": " + what), file_(std::move(file)), field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_, field_;
};

struct StaticObjectSpec {
  std::string name;        // instance name, unique in the scene
  std::string model_file;  // path to the model's MJCF
};

struct RobotSpec {
  std::string name;
  std::string model_file;
  std::string carried_name;        // instance name of the carried furniture; empty: none
  std::string carried_model_file;  // its MJCF
  double translational_gain = 400.0;  // N per (m/s): velocity actuator gain on the x/y joints
  double rotational_gain = 40.0;      // N m per (rad/s) on the yaw joint
};

// A robot that keeps the joints and actuators of its model file (names prefixed with the instance name): a fixed-base
// arm (models/robots/ur5.xml) or a mobile robot that drives physically on its own wheels (models/robots/wheelchair.xml,
// free joint "root"; placed at base_position / base_quat, which a seed then overrides with World::SetFreeBodyPose).
// An arm may carry a tool (e.g. models/sensors/d435_eye_in_hand.xml), attached rigidly under its flange body "tool0".
struct ArticulatedSpec {
  std::string name;
  std::string model_file;
  std::array<double, 3> base_position{0.0, 0.0, 0.0};   // m, in the world
  std::array<double, 4> base_quat{1.0, 0.0, 0.0, 0.0};  // w x y z
  std::string tool_name;        // instance name of the tool; empty: none
  std::string tool_model_file;  // its MJCF
};

struct SceneSpec {
  std::string scene_file;  // the room
  std::vector<StaticObjectSpec> static_objects;
  std::vector<RobotSpec> robots;
  std::vector<ArticulatedSpec> articulated;
};

// Returns the composed MJCF text. Asset files (`file` of <texture>, <mesh>, <hfield>, <skin>) become absolute
// paths, resolved relative to the MJCF file that names them (and its <compiler> texturedir/meshdir/assetdir).
// Throws SceneError when a file is missing (an asset file: naming the MJCF file and the element), is not MJCF,
// or breaks the model contract (exactly one top-level body named as the model).
std::string ComposeScene(const SceneSpec& spec);

}  // namespace sim
