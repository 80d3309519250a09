// The AIMM's skill state machine (control/skill_state_machine.h): the fetch-part behaviour validates; each kind of
// structural problem is reported at the field that has it, first issue first; a run follows retry transitions,
// records each step with its visit number and clock times, ends exhausted after max_entries visits, and fails when a
// skill returns an outcome outside its catalogue.
#include "control/skill_state_machine.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace control {
namespace {

BehaviourState State(const std::string& name, const std::string& skill,
                     std::map<std::string, std::string> transitions, int max_entries = 1) {
  BehaviourState s;
  s.name = name;
  s.skill = skill;
  s.transitions = std::move(transitions);
  s.max_entries = max_entries;
  return s;
}

// Paper 002 Fig. 7 with its error handling: re-dock after a lost marker, re-estimate from another viewpoint after a
// poor fit or an unreachable part, re-estimate after a missed grasp, abort on lost localisation or no part.
Behaviour FetchPart() {
  Behaviour b;
  b.initial = "navigate";
  b.states = {
      State("navigate", "navigate",
            {{"succeeded", "dock"}, {"blocked", "navigate"}, {"localisation_lost", "failed"}, {"timeout", "failed"}},
            2),
      State("dock", "dock", {{"succeeded", "calibrate"}, {"marker_lost", "redock"}, {"timeout", "redock"}}, 2),
      State("redock", "undock", {{"succeeded", "dock"}, {"failed", "failed"}}, 2),
      State("calibrate", "calibrate", {{"succeeded", "estimate"}, {"failed", "failed"}}),
      State("estimate", "estimate", {{"succeeded", "grasp"}, {"no_part", "failed"}, {"poor_fit", "reposition"}}, 3),
      State("reposition", "navigate",
            {{"succeeded", "estimate"}, {"blocked", "failed"}, {"localisation_lost", "failed"}, {"timeout", "failed"}},
            2),
      State("grasp", "grasp", {{"succeeded", "undock"}, {"unreachable", "reposition"}, {"missed", "estimate"}}, 2),
      State("undock", "undock", {{"succeeded", "deliver"}, {"failed", "failed"}}),
      State("deliver", "navigate",
            {{"succeeded", "finished"}, {"blocked", "deliver"}, {"localisation_lost", "failed"}, {"timeout", "failed"}},
            2),
  };
  return b;
}

BehaviourState& Named(Behaviour& b, const std::string& name) {
  for (auto& s : b.states)
    if (s.name == name) return s;
  throw std::logic_error("no state " + name);
}

// The first issue (what a loader reports), checked by field, state index and sub-field.
void ExpectFirstIssue(const Behaviour& b, const std::string& field, int state, const std::string& state_field,
                      const std::string& what_part) {
  const std::vector<BehaviourIssue> issues = Validate(b, AimmSkillCatalogue());
  ASSERT_FALSE(issues.empty()) << "expected an issue at " << field;
  EXPECT_EQ(issues.front().field, field) << issues.front().what;
  EXPECT_EQ(issues.front().state, state) << issues.front().what;
  EXPECT_EQ(issues.front().state_field, state_field) << issues.front().what;
  EXPECT_NE(issues.front().what.find(what_part), std::string::npos) << issues.front().what;
}

// Outcomes scripted per state and visit; unscripted visits succeed.
class ScriptedSkills {
 public:
  explicit ScriptedSkills(std::map<std::pair<std::string, int>, std::string> script) : script_(std::move(script)) {}
  std::string operator()(const BehaviourState& s, int entry) {
    calls.push_back(s.name + "#" + std::to_string(entry));
    const auto it = script_.find({s.name, entry});
    return it == script_.end() ? "succeeded" : it->second;
  }
  std::vector<std::string> calls;

 private:
  std::map<std::pair<std::string, int>, std::string> script_;
};

// A clock that advances 1.5 s per reading.
std::function<double()> SteppingClock() {
  auto t = std::make_shared<double>(10.0);
  return [t] { return *t += 1.5; };
}

std::vector<std::string> Path(const BehaviourTrace& trace) {
  std::vector<std::string> p;
  for (const auto& s : trace.steps) p.push_back(s.state + ":" + s.outcome);
  return p;
}

TEST(SkillStateMachineTest, FetchPartBehaviourValidates) {
  const std::vector<BehaviourIssue> issues = Validate(FetchPart(), AimmSkillCatalogue());
  EXPECT_TRUE(issues.empty()) << issues.front().field << ": " << issues.front().what;
}

TEST(SkillStateMachineTest, CatalogueHasTheSixAimmSkills) {
  const SkillCatalogue c = AimmSkillCatalogue();
  ASSERT_EQ(c.outcomes.size(), 6u);
  EXPECT_EQ(c.outcomes.at("navigate"),
            (std::vector<std::string>{"succeeded", "blocked", "localisation_lost", "timeout"}));
  EXPECT_EQ(c.outcomes.at("estimate"), (std::vector<std::string>{"succeeded", "no_part", "poor_fit"}));
  for (const auto& kv : c.outcomes) EXPECT_EQ(kv.second.front(), "succeeded") << kv.first;
}

TEST(SkillStateMachineTest, MissingInitial) {
  Behaviour b = FetchPart();
  b.initial = "";
  ExpectFirstIssue(b, "initial", -1, "", "missing");
}

TEST(SkillStateMachineTest, UnknownInitial) {
  Behaviour b = FetchPart();
  b.initial = "navigte";
  ExpectFirstIssue(b, "initial", -1, "", "'navigte' is not a state");
}

TEST(SkillStateMachineTest, UnknownSkill) {
  Behaviour b = FetchPart();
  Named(b, "calibrate").skill = "calibrat";
  ExpectFirstIssue(b, "states.calibrate.skill", 3, "skill", "unknown skill 'calibrat'");
}

TEST(SkillStateMachineTest, TransitionFromAnOutcomeTheSkillDoesNotHave) {
  Behaviour b = FetchPart();
  Named(b, "grasp").transitions["dropped"] = "estimate";
  ExpectFirstIssue(b, "states.grasp.transitions.dropped", 6, "transitions.dropped", "no outcome 'dropped'");
}

TEST(SkillStateMachineTest, OutcomeWithoutTransition) {
  Behaviour b = FetchPart();
  Named(b, "grasp").transitions.erase("missed");
  ExpectFirstIssue(b, "states.grasp.transitions.missed", 6, "transitions.missed", "no transition for outcome 'missed'");
}

TEST(SkillStateMachineTest, UnknownTransitionTarget) {
  Behaviour b = FetchPart();
  Named(b, "dock").transitions["marker_lost"] = "re_dock";
  ExpectFirstIssue(b, "states.dock.transitions.marker_lost", 1, "transitions.marker_lost", "unknown target 're_dock'");
}

TEST(SkillStateMachineTest, UnreachableState) {
  Behaviour b = FetchPart();
  // Nothing leads to redock any more.
  Named(b, "dock").transitions["marker_lost"] = "failed";
  Named(b, "dock").transitions["timeout"] = "failed";
  ExpectFirstIssue(b, "states.redock", 2, "", "unreachable");
}

TEST(SkillStateMachineTest, DuplicateStateName) {
  Behaviour b = FetchPart();
  b.states.push_back(
      State("dock", "dock", {{"succeeded", "calibrate"}, {"marker_lost", "failed"}, {"timeout", "failed"}}));
  ExpectFirstIssue(b, "states.dock.name", 9, "name", "duplicate state name (also states[1])");
}

TEST(SkillStateMachineTest, MaxEntriesBelowOne) {
  Behaviour b = FetchPart();
  Named(b, "estimate").max_entries = 0;
  ExpectFirstIssue(b, "states.estimate.max_entries", 4, "max_entries", ">= 1");
}

TEST(SkillStateMachineTest, NoPathFromTheInitialStateToAnyOutcome) {
  Behaviour b;
  b.initial = "a";
  b.states = {State("a", "undock", {{"succeeded", "b"}, {"failed", "a"}}, 3),
              State("b", "undock", {{"succeeded", "a"}, {"failed", "b"}}, 3)};
  ExpectFirstIssue(b, "initial", -1, "", "no path from the initial state 'a'");
}

TEST(SkillStateMachineTest, ReachableStateThatCannotFinish) {
  Behaviour b;
  b.initial = "a";
  b.states = {State("a", "undock", {{"succeeded", "finished"}, {"failed", "trap"}}),
              State("trap", "undock", {{"succeeded", "trap"}, {"failed", "trap"}}, 2)};
  ExpectFirstIssue(b, "states.trap.transitions", 1, "transitions", "no path from this state");
}

TEST(SkillStateMachineTest, BehaviourOutcomeNamedLikeAState) {
  Behaviour b = FetchPart();
  b.outcomes = {"finished", "failed", "dock"};
  ExpectFirstIssue(b, "outcomes[2]", -1, "", "also a state's name");
}

TEST(SkillStateMachineTest, IssuesComeInFileOrderAndAllAreListed) {
  Behaviour b = FetchPart();
  Named(b, "grasp").transitions.erase("missed");        // states[6]
  Named(b, "dock").skill = "dok";                       // states[1]
  b.initial = "start";                                  // top
  const std::vector<BehaviourIssue> issues = Validate(b, AimmSkillCatalogue());
  ASSERT_GE(issues.size(), 3u);
  EXPECT_EQ(issues[0].field, "initial");
  EXPECT_EQ(issues[1].field, "states.dock.skill");
  EXPECT_EQ(issues[2].field, "states.grasp.transitions.missed");
  const std::vector<BehaviourIssue> again = Validate(b, AimmSkillCatalogue());
  ASSERT_EQ(again.size(), issues.size());
  for (size_t i = 0; i < issues.size(); ++i) {
    EXPECT_EQ(again[i].field, issues[i].field) << "order must be deterministic";
    EXPECT_EQ(again[i].what, issues[i].what);
  }
}

TEST(SkillStateMachineTest, AllSucceedRunsTheMainChain) {
  ScriptedSkills skills({});
  const BehaviourTrace t = RunBehaviour(FetchPart(), AimmSkillCatalogue(), std::ref(skills), SteppingClock());
  EXPECT_EQ(t.outcome, "finished");
  EXPECT_TRUE(t.failed_state.empty());
  EXPECT_TRUE(t.reason.empty());
  EXPECT_EQ(skills.calls, (std::vector<std::string>{"navigate#1", "dock#1", "calibrate#1", "estimate#1", "grasp#1",
                                                    "undock#1", "deliver#1"}));
}

TEST(SkillStateMachineTest, RetryTransitionsAreFollowedAndStepsCarryEntriesAndTimes) {
  // The marker is lost once (re-dock), the first fit is poor (another viewpoint), the grasp misses once.
  ScriptedSkills skills({{{"dock", 1}, "marker_lost"}, {{"estimate", 1}, "poor_fit"}, {{"grasp", 1}, "missed"}});
  const BehaviourTrace t = RunBehaviour(FetchPart(), AimmSkillCatalogue(), std::ref(skills), SteppingClock());
  EXPECT_EQ(t.outcome, "finished");
  EXPECT_EQ(Path(t), (std::vector<std::string>{"navigate:succeeded", "dock:marker_lost", "redock:succeeded",
                                               "dock:succeeded", "calibrate:succeeded", "estimate:poor_fit",
                                               "reposition:succeeded", "estimate:succeeded", "grasp:missed",
                                               "estimate:succeeded", "grasp:succeeded", "undock:succeeded",
                                               "deliver:succeeded"}));
  ASSERT_EQ(t.steps.size(), 13u);
  EXPECT_EQ(t.steps[1].entry, 1);
  EXPECT_EQ(t.steps[3].entry, 2);   // dock, second visit
  EXPECT_EQ(t.steps[9].entry, 3);   // estimate, third visit
  EXPECT_EQ(t.steps[2].skill, "undock");  // redock runs the undock skill
  // Two clock readings per step, 1.5 s apart, from 11.5.
  for (size_t i = 0; i < t.steps.size(); ++i) {
    EXPECT_DOUBLE_EQ(t.steps[i].t_start_s, 11.5 + 3.0 * i) << i;
    EXPECT_DOUBLE_EQ(t.steps[i].t_end_s, 13.0 + 3.0 * i) << i;
  }
}

TEST(SkillStateMachineTest, StateEnteredMoreThanMaxEntriesEndsExhausted) {
  // dock allows 2 visits: lost twice (re-docking each time), the third entry fails the behaviour without running the
  // skill.
  ScriptedSkills skills({{{"dock", 1}, "marker_lost"}, {{"dock", 2}, "timeout"}});
  const BehaviourTrace t = RunBehaviour(FetchPart(), AimmSkillCatalogue(), std::ref(skills), SteppingClock());
  EXPECT_EQ(t.outcome, "failed");
  EXPECT_EQ(t.failed_state, "dock");
  EXPECT_EQ(t.reason, "dock entered more than 2 times");
  EXPECT_EQ(Path(t), (std::vector<std::string>{"navigate:succeeded", "dock:marker_lost", "redock:succeeded",
                                               "dock:timeout", "redock:succeeded"}));
  EXPECT_EQ(skills.calls.back(), "redock#2");
  EXPECT_EQ(t.steps.back().entry, 2);
}

TEST(SkillStateMachineTest, SelfRetryIsBoundedToo) {
  ScriptedSkills skills({{{"navigate", 1}, "blocked"}, {{"navigate", 2}, "blocked"}});
  const BehaviourTrace t = RunBehaviour(FetchPart(), AimmSkillCatalogue(), std::ref(skills), SteppingClock());
  EXPECT_EQ(t.outcome, "failed");
  EXPECT_EQ(t.reason, "navigate entered more than 2 times");
  EXPECT_EQ(t.steps.size(), 2u);
}

TEST(SkillStateMachineTest, TransitionToAFailureOutcomeNamesTheState) {
  ScriptedSkills skills({{{"estimate", 1}, "no_part"}});
  const BehaviourTrace t = RunBehaviour(FetchPart(), AimmSkillCatalogue(), std::ref(skills), SteppingClock());
  EXPECT_EQ(t.outcome, "failed");
  EXPECT_EQ(t.failed_state, "estimate");
  EXPECT_EQ(t.reason, "estimate ended in no_part -> failed");
  EXPECT_EQ(t.steps.back().outcome, "no_part");
}

TEST(SkillStateMachineTest, OutcomeOutsideTheCatalogueFailsTheRun) {
  ScriptedSkills skills({{{"calibrate", 1}, "exploded"}});
  const BehaviourTrace t = RunBehaviour(FetchPart(), AimmSkillCatalogue(), std::ref(skills), SteppingClock());
  EXPECT_EQ(t.outcome, "failed");
  EXPECT_EQ(t.failed_state, "calibrate");
  EXPECT_NE(t.reason.find("returned 'exploded', not one of its outcomes (succeeded, failed)"), std::string::npos)
      << t.reason;
  ASSERT_EQ(t.steps.size(), 3u);
  EXPECT_EQ(t.steps.back().outcome, "exploded");
}

TEST(SkillStateMachineTest, InvalidBehaviourIsNotRun) {
  Behaviour b = FetchPart();
  Named(b, "grasp").transitions.erase("missed");
  ScriptedSkills skills({});
  try {
    RunBehaviour(b, AimmSkillCatalogue(), std::ref(skills), SteppingClock());
    ADD_FAILURE() << "ran an invalid behaviour";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("states.grasp.transitions.missed"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(skills.calls.empty());
}

}  // namespace
}  // namespace control

