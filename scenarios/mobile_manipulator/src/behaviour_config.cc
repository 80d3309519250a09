#include "scenarios/mobile_manipulator/behaviour_config.h"

#include <set>
#include <vector>

#include "scenarios/core/scenario_error.h"
#include "scenarios/core/yaml_fields.h"

namespace scenarios {
using yaml_detail::Fields;

namespace {

// A mapping's keys, each once: yaml-cpp keeps both entries of a repeated key, and the reader would take one of
// them silently.
void RequireUniqueKeys(Fields& f, const YAML::Node& node, const std::string& path) {
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = yaml_detail::KeyName(f.file(), path, kv.first);
    if (!seen.insert(key).second) f.Fail(path + "." + key, "repeated key");
  }
}

std::map<std::string, double> ReadParams(Fields& f, const std::string& path) {
  const YAML::Node node = f.Node("params");
  if (!node.IsMap()) f.Fail(path, "expected a mapping of names to numbers, e.g. {distance_m: 0.8}");
  RequireUniqueKeys(f, node, path);
  std::map<std::string, double> params;
  for (const auto& kv : node) {
    const std::string key = yaml_detail::KeyName(f.file(), path, kv.first);
    double value = 0.0;
    if (!kv.second.IsScalar() || !YAML::convert<double>::decode(kv.second, value)) {
      f.Fail(path + "." + key, "expected a number");
    }
    params[key] = value;
  }
  return params;
}

std::map<std::string, std::string> ReadTransitions(Fields& f, const std::string& path) {
  const YAML::Node node = f.Node("transitions");
  if (!node.IsMap()) f.Fail(path, "expected a mapping of skill outcomes to targets, e.g. {succeeded: dock}");
  RequireUniqueKeys(f, node, path);
  std::map<std::string, std::string> transitions;
  for (const auto& kv : node) {
    const std::string key = yaml_detail::KeyName(f.file(), path, kv.first);
    if (!kv.second.IsScalar() || kv.second.Scalar().empty()) {
      f.Fail(path + "." + key, "expected the name of a state or a behaviour outcome");
    }
    transitions[key] = kv.second.Scalar();
  }
  return transitions;
}

}  // namespace

control::Behaviour LoadBehaviour(const YAML::Node& node, const std::string& file, const std::string& path,
                                 const control::SkillCatalogue& catalogue) {
  Fields f(file, path, node, {"initial", "outcomes", "states"});
  control::Behaviour b;
  b.initial = f.Required<std::string>("initial");
  if (f.Has("outcomes")) {
    const YAML::Node outcomes = f.Node("outcomes");
    if (!outcomes.IsSequence() || outcomes.size() == 0) {
      f.Fail(f.Path("outcomes"), "expected a non-empty list of names, the first the behaviour's success");
    }
    b.outcomes.clear();
    for (size_t k = 0; k < outcomes.size(); ++k) {
      if (!outcomes[k].IsScalar()) f.Fail(f.Path("outcomes") + "[" + std::to_string(k) + "]", "expected a name");
      b.outcomes.push_back(outcomes[k].Scalar());
    }
  }
  if (!f.Has("states")) f.Fail(f.Path("states"), "required field missing");
  const YAML::Node states = f.Node("states");
  if (!states.IsSequence() || states.size() == 0) f.Fail(f.Path("states"), "expected a non-empty list of states");
  std::vector<std::string> state_paths;
  for (size_t i = 0; i < states.size(); ++i) {
    const std::string p = f.Path("states") + "[" + std::to_string(i) + "]";
    state_paths.push_back(p);
    Fields k(file, p, states[i], {"name", "skill", "params", "transitions", "max_entries"});
    control::BehaviourState s;
    s.name = k.Required<std::string>("name");
    s.skill = k.Required<std::string>("skill");
    if (k.Has("params")) s.params = ReadParams(k, k.Path("params"));
    if (!k.Has("transitions")) {
      k.Fail(k.Path("transitions"), "required field missing: every outcome of the skill needs one");
    }
    s.transitions = ReadTransitions(k, k.Path("transitions"));
    k.Optional("max_entries", &s.max_entries);
    b.states.push_back(std::move(s));
  }

  const std::vector<control::BehaviourIssue> issues = control::Validate(b, catalogue);
  if (!issues.empty()) {
    const control::BehaviourIssue& first = issues.front();
    const std::string field =
        first.state >= 0 ? state_paths.at(first.state) + (first.state_field.empty() ? "" : "." + first.state_field)
                         : f.Path(first.field);
    throw ScenarioError(file, field, first.what);
  }
  return b;
}

}  // namespace scenarios
