// The AIMM's task manager (paper 002, Sec. 2.4.1-2.4.2): skills (navigate, dock, estimate object pose, grasp, undock)
// sequenced in a state machine like a FlexBE behaviour. Each state runs one skill; each skill ends in one of the
// outcomes its catalogue declares (success or a named failure), and the state's transitions say where each outcome
// leads: another state (retry, re-dock, re-estimate from another viewpoint) or an outcome of the behaviour (abort).
//
// Plain data and two functions: Validate lists every structural problem before anything runs (as FlexBE refuses to
// launch a behaviour with an unconnected outcome), RunBehaviour executes a valid one against a skill callback and a
// clock, and returns the trace (the path the run took, its times, and where and why it failed). No YAML here: the
// scenario package reads the file form (scenarios/mobile_manipulator/behaviour_config.h).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace control {

// What each skill can end in: the catalogue the executor's skills declare, outcomes in their declared order (the
// first is the skill's success, by convention "succeeded").
struct SkillCatalogue {
  std::map<std::string, std::vector<std::string>> outcomes;
};

// The AIMM's skills (paper 002, Sec. 2.4.1) and their outcomes:
//   navigate  {succeeded, blocked, localisation_lost, timeout}   global planner + local planner (Sec. 2.1.1)
//   dock      {succeeded, marker_lost, timeout}                  marker docking law (Sec. 2.1.1 "Accurate Docking")
//   undock    {succeeded, failed}                                docking in reverse, coarser (Sec. 2.4.1)
//   calibrate {succeeded, failed}                                hand-eye calibration (Sec. 2.3)
//   estimate  {succeeded, no_part, poor_fit}                     part pose from RGB-D (Sec. 2.2, Fig. 8)
//   grasp     {succeeded, unreachable, missed}                   approach, touch the centroid, retreat (Fig. 9)
SkillCatalogue AimmSkillCatalogue();

// One state: runs `skill` with `params` (numbers the skill reads, e.g. an undock distance), then follows the
// transition of the outcome the skill ended in. `max_entries` bounds retries: entering the state once more ends the
// behaviour as failed (exhausted), so every behaviour terminates.
struct BehaviourState {
  std::string name, skill;
  std::map<std::string, double> params;
  std::map<std::string, std::string> transitions;  // skill outcome -> state name or behaviour outcome
  int max_entries = 1;                             // visits allowed before the behaviour fails as exhausted
};

// `outcomes` are the behaviour's own outcomes, the first being its success (FlexBE's default pair).
struct Behaviour {
  std::string initial;
  std::vector<BehaviourState> states;
  std::vector<std::string> outcomes = {"finished", "failed"};
};

// One problem of a behaviour. `field` is a dotted path by state name ("states.grasp.transitions.missed",
// "initial", "outcomes"); `state` is the index into Behaviour::states the issue is about (-1 when it is about the
// behaviour itself) and `state_field` the rest of the path within that state ("transitions.missed", "skill", "" for
// the state as a whole), so that a file reader can name the entry by its position (states[3]...) even when two
// states share a name.
struct BehaviourIssue {
  std::string field;
  std::string what;
  int state = -1;
  std::string state_field;
};

// Every problem, in a fixed order: the initial state (missing, unknown); the behaviour's outcomes (none, empty,
// duplicate, named like a state: every target is checked against them, so they come first); then each state in
// order (empty or duplicate name, unknown skill, max_entries < 1, a transition from an outcome its skill does not
// have, then each outcome of its skill in catalogue order with no transition or a target that is neither a state
// nor a behaviour outcome); then the graph: states not
// reachable from the initial state, and reachable states with no path to any behaviour outcome (field "initial"
// when that is the initial state: no run could ever end other than exhausted). Empty: the behaviour is valid.
std::vector<BehaviourIssue> Validate(const Behaviour& behaviour, const SkillCatalogue& catalogue);

// One skill execution: the state, its skill, the outcome it returned, which visit of the state it was (1-based)
// and the clock before and after it.
struct BehaviourStep {
  std::string state, skill, outcome;
  int entry = 0;
  double t_start_s = 0.0, t_end_s = 0.0;
};

// The path one run took. `outcome` is the behaviour outcome it reached, or "failed" when a state was entered more
// than its max_entries times or a skill returned an outcome outside its catalogue. Unless the outcome is the
// behaviour's first (success) outcome, `failed_state` is the state the run ended in and `reason` says why.
struct BehaviourTrace {
  std::vector<BehaviourStep> steps;
  std::string outcome;
  std::string failed_state;
  std::string reason;
};

// Runs from the initial state: calls run_skill(state, entry) and follows the transition of the outcome it returns
// until a behaviour outcome. A state entered more than max_entries times ends the behaviour as "failed" with reason
// "<state> entered more than N times" (that entry runs no skill and adds no step). `clock` gives the step times.
// Throws std::invalid_argument (naming the first issue) if the behaviour does not validate.
BehaviourTrace RunBehaviour(const Behaviour& behaviour, const SkillCatalogue& catalogue,
                            const std::function<std::string(const BehaviourState&, int entry)>& run_skill,
                            const std::function<double()>& clock);

}  // namespace control
