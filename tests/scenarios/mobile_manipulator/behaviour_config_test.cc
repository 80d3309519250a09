// The behaviour loader (scenarios/mobile_manipulator/behaviour_config.h): the fetch-part behaviour reads as written
// and runs; each kind of mistake in the file (an unknown skill or transition target, an unreachable state, a skill
// outcome without a transition, a misspelt key, a parameter that is not a number, a repeated outcome) is a
// ScenarioError naming the file and the field, by the state's position in the list.
#include "scenarios/mobile_manipulator/behaviour_config.h"

#include <gtest/gtest.h>

#include <string>

#include "mobile_manipulator/fetch_part_behaviour.h"
#include "scenarios/core/scenario_error.h"

namespace scenarios {
namespace {

const std::string kFile = "aimm/fetch_part.yaml";

control::Behaviour Load(const std::string& text) {
  return LoadBehaviour(YAML::Load(text)["behaviour"], kFile, "behaviour", control::AimmSkillCatalogue());
}

// The fetch-part text with one substring replaced (which must be there).
std::string Edited(const std::string& from, const std::string& to) {
  std::string text = test::kFetchPartBehaviourYaml;
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("fixture lacks: " + from);
  return text.replace(at, from.size(), to);
}

void ExpectError(const std::string& text, const std::string& field, const std::string& what) {
  try {
    Load(text);
    ADD_FAILURE() << "no error for field " << field;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), kFile) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    // One line: file, field, what.
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(kFile + ": " + field + ": ", 0), 0u) << e.what();
  }
}

TEST(BehaviourConfigTest, FetchPartReadsAsWritten) {
  const control::Behaviour b = Load(test::kFetchPartBehaviourYaml);
  EXPECT_EQ(b.initial, "navigate");
  EXPECT_EQ(b.outcomes, (std::vector<std::string>{"finished", "failed"}));
  ASSERT_EQ(b.states.size(), 9u);
  const control::BehaviourState& redock = b.states[2];
  EXPECT_EQ(redock.name, "redock");
  EXPECT_EQ(redock.skill, "undock");
  EXPECT_EQ(redock.max_entries, 2);
  ASSERT_EQ(redock.params.count("distance_m"), 1u);
  EXPECT_DOUBLE_EQ(redock.params.at("distance_m"), 0.8);
  EXPECT_EQ(redock.transitions.at("succeeded"), "dock");
  EXPECT_EQ(redock.transitions.at("failed"), "failed");
  EXPECT_EQ(b.states[3].max_entries, 1);  // default
  EXPECT_EQ(b.states[4].transitions.at("poor_fit"), "other_viewpoint");
  EXPECT_TRUE(control::Validate(b, control::AimmSkillCatalogue()).empty());
}

TEST(BehaviourConfigTest, LoadedBehaviourRuns) {
  const control::Behaviour b = Load(test::kFetchPartBehaviourYaml);
  double t = 0.0;
  const control::BehaviourTrace trace = control::RunBehaviour(
      b, control::AimmSkillCatalogue(),
      [](const control::BehaviourState& s, int entry) {
        return s.name == "estimate" && entry == 1 ? std::string("poor_fit") : std::string("succeeded");
      },
      [&] { return t += 1.0; });
  EXPECT_EQ(trace.outcome, "finished");
  ASSERT_EQ(trace.steps.size(), 9u);
  EXPECT_EQ(trace.steps[3].state, "estimate");
  EXPECT_EQ(trace.steps[4].state, "other_viewpoint");
  EXPECT_EQ(trace.steps[5].state, "estimate");
  EXPECT_EQ(trace.steps[5].entry, 2);
}

TEST(BehaviourConfigTest, OutcomesDefaultToFinishedAndFailed) {
  const control::Behaviour b = Load(Edited("  outcomes: [finished, failed]\n", ""));
  EXPECT_EQ(b.outcomes, (std::vector<std::string>{"finished", "failed"}));
}

TEST(BehaviourConfigTest, UnknownSkill) {
  ExpectError(Edited("skill: calibrate", "skill: calibration"), "behaviour.states[3].skill",
              "unknown skill 'calibration'");
}

TEST(BehaviourConfigTest, UnknownTransitionTarget) {
  ExpectError(Edited("marker_lost: redock", "marker_lost: re_dock"), "behaviour.states[1].transitions.marker_lost",
              "unknown target 're_dock'");
}

TEST(BehaviourConfigTest, UnreachableState) {
  ExpectError(Edited("marker_lost: redock, timeout: redock", "marker_lost: failed, timeout: failed"),
              "behaviour.states[2]", "state 'redock': unreachable");
}

TEST(BehaviourConfigTest, OutcomeWithoutTransition) {
  ExpectError(Edited("unreachable: other_viewpoint, missed: estimate", "unreachable: other_viewpoint"),
              "behaviour.states[6].transitions.missed", "no transition for outcome 'missed' of skill 'grasp'");
}

TEST(BehaviourConfigTest, TransitionFromAnOutcomeTheSkillDoesNotHave) {
  ExpectError(Edited("missed: estimate", "missed: estimate, dropped: estimate"),
              "behaviour.states[6].transitions.dropped", "has no outcome 'dropped'");
}

TEST(BehaviourConfigTest, MisspeltKeys) {
  ExpectError(Edited("max_entries: 2,\n       transitions: {succeeded: calibrate",
                     "max_entry: 2,\n       transitions: {succeeded: calibrate"),
              "behaviour.states[1].max_entry", "unknown key");
  ExpectError(Edited("  initial: navigate", "  inital: navigate"), "behaviour.inital", "unknown key");
  ExpectError(Edited("{name: calibrate, skill: calibrate, transitions:",
                     "{name: calibrate, skill: calibrate, transition:"),
              "behaviour.states[3].transition", "unknown key");
}

TEST(BehaviourConfigTest, UnknownInitialState) {
  ExpectError(Edited("initial: navigate", "initial: start"), "behaviour.initial", "'start' is not a state");
}

TEST(BehaviourConfigTest, ParamsAreNumbers) {
  ExpectError(Edited("params: {distance_m: 0.8}, max_entries: 2", "params: {distance_m: far}, max_entries: 2"),
              "behaviour.states[2].params.distance_m", "expected a number");
}

TEST(BehaviourConfigTest, MaxEntriesAtLeastOne) {
  ExpectError(Edited("name: grasp, skill: grasp, max_entries: 2", "name: grasp, skill: grasp, max_entries: 0"),
              "behaviour.states[6].max_entries", "must be >= 1");
}

TEST(BehaviourConfigTest, DuplicateStateNameIsNamedByPosition) {
  ExpectError(std::string(test::kFetchPartBehaviourYaml) +
                  "    - {name: dock, skill: dock, transitions: {succeeded: calibrate, marker_lost: failed, "
                  "timeout: failed}}\n",
              "behaviour.states[9].name", "duplicate state name (also states[1])");
}

TEST(BehaviourConfigTest, RepeatedTransitionKey) {
  ExpectError(Edited("failed: failed}}\n    - {name: calibrate",
                     "failed: failed, succeeded: failed}}\n    - {name: calibrate"),
              "behaviour.states[2].transitions.succeeded", "repeated key");
}

TEST(BehaviourConfigTest, EmptyStatesList) {
  ExpectError("behaviour: {initial: a, states: []}\n", "behaviour.states", "non-empty list");
}

}  // namespace
}  // namespace scenarios
