// The file form of the AIMM's skill state machine (paper 002, Sec. 2.4.2; control/skill_state_machine.h): a
// `behaviour:` mapping in a scenario file, written like a FlexBE behaviour (an initial state, the behaviour's
// outcomes, and states that each run one skill and map every outcome of it to a state or a behaviour outcome).
// Strict: unknown keys, wrong types and every structural problem Validate finds are a ScenarioError naming the file
// and the field (states by position: "behaviour.states[3].transitions.missed"). Schema: scenarios/README.md.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "control/skill_state_machine.h"

namespace scenarios {

// Reads `node` (the mapping found at `path` of `file`, e.g. path "behaviour") against the skills of `catalogue`
// (control::AimmSkillCatalogue() for the AIMM) and returns a behaviour that validates; throws ScenarioError at the
// first problem, in the order Validate lists them.
control::Behaviour LoadBehaviour(const YAML::Node& node, const std::string& file, const std::string& path,
                                 const control::SkillCatalogue& catalogue);

}  // namespace scenarios
