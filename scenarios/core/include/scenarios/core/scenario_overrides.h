// Field overrides: a scenario run with some of its fields set from outside the file (`testbed run FILE --set
// control.params.linear_speed_mps=0.3`, and each point of a sweep, scenarios/core/sweep.h). An override is a dotted
// path into the file's YAML and a YAML value; it is applied to the parsed file before the system's loader reads it, so
// the loader's strict schema (unknown keys, types, ranges) judges it exactly as if it had been written in the file, and
// relative paths in the file still resolve beside it.
//
// Path grammar: names separated by '.', each optionally indexing a list: `camera.depth_noise`,
// `criteria[0].threshold`, `detector.pixel_noise_px`. Missing mappings on the way are created (a field the file leaves
// at its default can be set); a list index must exist.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace scenarios {

struct FieldOverride {
  std::string path;  // "control.params.linear_speed_mps"
  YAML::Node value;  // any YAML value: a scalar, a list, a mapping
};

// "path=value" with the value in YAML flow style ("a.b=0.3", "c=[1, 2]"): what `--set` takes back, and how manifests
// and sweep tables name an override.
std::string OverrideText(const FieldOverride& o);
std::string OverridesText(const std::vector<FieldOverride>& overrides, const std::string& separator = " ");
// The value alone, in YAML flow style ("0.3", "[1, 2]", "ToF").
std::string ValueText(const YAML::Node& value);

// Parses "path=value" (the value as YAML). Throws ScenarioError(file, field, ...) for a text without '=', an empty or
// malformed path, or a value that is not YAML.
FieldOverride ParseOverride(const std::string& file, const std::string& field, const std::string& text);
// Checks a path's grammar; throws ScenarioError(file, field, ...) when it is malformed.
void CheckOverridePath(const std::string& file, const std::string& field, const std::string& path);

// Sets each override in `root` (a scenario file's top level), in order. Throws ScenarioError(file, path, ...) where
// the path runs through something that is not a mapping (or not a list, for an index) or past a list's end.
void ApplyOverrides(const std::string& file, YAML::Node root, const std::vector<FieldOverride>& overrides);

// While alive, every yaml_detail::LoadScenarioFile(file) in this thread applies `overrides` to what it parsed: the
// loaders of every system read the file through it, so none of them knows about overrides. Nested scopes: the inner
// one wins for its file.
class ScopedOverrides {
 public:
  ScopedOverrides(const std::string& file, std::vector<FieldOverride> overrides);
  ~ScopedOverrides();
  ScopedOverrides(const ScopedOverrides&) = delete;
  ScopedOverrides& operator=(const ScopedOverrides&) = delete;

 private:
  const ScopedOverrides* outer_;
  std::string file_;  // lexically normal
  std::vector<FieldOverride> overrides_;
  friend void ApplyScopedOverrides(const std::string& file, YAML::Node root);
};

// What LoadScenarioFile calls: applies the innermost scope's overrides for `file`, if any.
void ApplyScopedOverrides(const std::string& file, YAML::Node root);

}  // namespace scenarios
