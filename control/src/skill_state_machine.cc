#include "control/skill_state_machine.h"

#include <algorithm>
#include <deque>
#include <set>
#include <stdexcept>

namespace control {

SkillCatalogue AimmSkillCatalogue() {
  SkillCatalogue c;
  c.outcomes["navigate"] = {"succeeded", "blocked", "localisation_lost", "timeout"};
  c.outcomes["dock"] = {"succeeded", "marker_lost", "timeout"};
  c.outcomes["undock"] = {"succeeded", "failed"};
  c.outcomes["calibrate"] = {"succeeded", "failed"};
  c.outcomes["estimate"] = {"succeeded", "no_part", "poor_fit"};
  c.outcomes["grasp"] = {"succeeded", "unreachable", "missed"};
  return c;
}

namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

bool Contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Collects issues with both the by-name path and the by-index one.
class IssueList {
 public:
  void Behaviour(const std::string& field, const std::string& what) { issues_.push_back({field, what, -1, ""}); }
  void State(int index, const std::string& name, const std::string& state_field, const std::string& what) {
    const std::string field = "states." + name + (state_field.empty() ? "" : "." + state_field);
    issues_.push_back({field, "state '" + name + "': " + what, index, state_field});
  }
  std::vector<BehaviourIssue> Take() { return std::move(issues_); }

 private:
  std::vector<BehaviourIssue> issues_;
};

}  // namespace

std::vector<BehaviourIssue> Validate(const Behaviour& b, const SkillCatalogue& catalogue) {
  IssueList issues;
  const int n = static_cast<int>(b.states.size());
  // The first state of each name is the one a transition reaches; later ones are duplicates.
  std::map<std::string, int> index_of;
  for (int i = 0; i < n; ++i) index_of.emplace(b.states[i].name, i);
  std::vector<std::string> state_names;
  for (const auto& s : b.states) state_names.push_back(s.name);

  bool initial_ok = false;
  if (b.initial.empty()) {
    issues.Behaviour("initial", "missing: name the state the behaviour starts in");
  } else if (!index_of.count(b.initial)) {
    issues.Behaviour("initial", "'" + b.initial + "' is not a state (states: " + Join(state_names) + ")");
  } else {
    initial_ok = true;
  }
  if (n == 0) issues.Behaviour("states", "a behaviour needs at least one state");

  if (b.outcomes.empty()) issues.Behaviour("outcomes", "a behaviour needs at least one outcome");
  for (size_t k = 0; k < b.outcomes.size(); ++k) {
    const std::string& o = b.outcomes[k];
    const std::string field = "outcomes[" + std::to_string(k) + "]";
    if (o.empty()) {
      issues.Behaviour(field, "empty outcome name");
    } else if (std::find(b.outcomes.begin(), b.outcomes.begin() + k, o) != b.outcomes.begin() + k) {
      issues.Behaviour(field, "duplicate behaviour outcome '" + o + "'");
    } else if (index_of.count(o)) {
      issues.Behaviour(field, "behaviour outcome '" + o + "' is also a state's name: a transition to it is ambiguous");
    }
  }

  const auto is_target = [&](const std::string& t) { return index_of.count(t) || Contains(b.outcomes, t); };
  const std::string targets = "states: " + Join(state_names) + "; behaviour outcomes: " + Join(b.outcomes);

  for (int i = 0; i < n; ++i) {
    const BehaviourState& s = b.states[i];
    if (s.name.empty()) issues.State(i, s.name, "name", "missing name");
    if (index_of.at(s.name) != i) {
      issues.State(i, s.name, "name",
                   "duplicate state name (also states[" + std::to_string(index_of.at(s.name)) + "])");
    }
    const auto skill = catalogue.outcomes.find(s.skill);
    if (skill == catalogue.outcomes.end()) {
      std::vector<std::string> known;
      for (const auto& kv : catalogue.outcomes) known.push_back(kv.first);
      issues.State(i, s.name, "skill", "unknown skill '" + s.skill + "' (skills: " + Join(known) + ")");
    }
    if (s.max_entries < 1) {
      issues.State(i, s.name, "max_entries", "must be >= 1, got " + std::to_string(s.max_entries));
    }
    if (skill == catalogue.outcomes.end()) {
      // Without the skill's outcomes only the targets can be checked.
      for (const auto& [outcome, target] : s.transitions) {
        if (!is_target(target)) {
          issues.State(i, s.name, "transitions." + outcome, "unknown target '" + target + "' (" + targets + ")");
        }
      }
      continue;
    }
    const std::vector<std::string>& outcomes = skill->second;
    for (const auto& [outcome, target] : s.transitions) {
      if (!Contains(outcomes, outcome)) {
        issues.State(i, s.name, "transitions." + outcome,
                     "skill '" + s.skill + "' has no outcome '" + outcome + "' (its outcomes: " + Join(outcomes) + ")");
      }
    }
    for (const auto& outcome : outcomes) {
      const auto t = s.transitions.find(outcome);
      if (t == s.transitions.end()) {
        issues.State(i, s.name, "transitions." + outcome,
                     "no transition for outcome '" + outcome + "' of skill '" + s.skill +
                         "': every outcome needs one (a state or a behaviour outcome: " + Join(b.outcomes) + ")");
      } else if (!is_target(t->second)) {
        issues.State(i, s.name, "transitions." + outcome, "unknown target '" + t->second + "' (" + targets + ")");
      }
    }
  }

  if (initial_ok) {
    // Forward: which states a run can enter.
    std::vector<bool> reachable(n, false);
    std::deque<int> queue{index_of.at(b.initial)};
    reachable[queue.front()] = true;
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop_front();
      for (const auto& kv : b.states[i].transitions) {
        const auto t = index_of.find(kv.second);
        if (t != index_of.end() && !reachable[t->second]) {
          reachable[t->second] = true;
          queue.push_back(t->second);
        }
      }
    }
    // Backward: which states have a path to a behaviour outcome (fixed point; the graphs are small).
    std::vector<bool> can_finish(n, false);
    for (bool changed = true; changed;) {
      changed = false;
      for (int i = 0; i < n; ++i) {
        if (can_finish[i]) continue;
        for (const auto& kv : b.states[i].transitions) {
          const auto t = index_of.find(kv.second);
          if (Contains(b.outcomes, kv.second) || (t != index_of.end() && can_finish[t->second])) {
            can_finish[i] = changed = true;
            break;
          }
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      if (!reachable[i] && index_of.at(b.states[i].name) == i) {
        issues.State(i, b.states[i].name, "", "unreachable: no transition leads to it from the initial state '" +
                                                   b.initial + "'");
      }
    }
    if (!can_finish[index_of.at(b.initial)]) {
      issues.Behaviour("initial", "no path from the initial state '" + b.initial + "' to any behaviour outcome (" +
                                      Join(b.outcomes) + "): a run could only end exhausted");
    } else {
      for (int i = 0; i < n; ++i) {
        if (reachable[i] && !can_finish[i] && index_of.at(b.states[i].name) == i) {
          issues.State(i, b.states[i].name, "transitions",
                       "no path from this state to any behaviour outcome (" + Join(b.outcomes) +
                           "): a run entering it could only end exhausted");
        }
      }
    }
  }
  return issues.Take();
}

BehaviourTrace RunBehaviour(const Behaviour& b, const SkillCatalogue& catalogue,
                            const std::function<std::string(const BehaviourState&, int entry)>& run_skill,
                            const std::function<double()>& clock) {
  const std::vector<BehaviourIssue> issues = Validate(b, catalogue);
  if (!issues.empty()) {
    throw std::invalid_argument("behaviour does not validate: " + issues.front().field + ": " + issues.front().what +
                                (issues.size() > 1 ? " (and " + std::to_string(issues.size() - 1) + " more)" : ""));
  }
  std::map<std::string, const BehaviourState*> by_name;
  for (const auto& s : b.states) by_name.emplace(s.name, &s);
  std::map<std::string, int> entries;

  BehaviourTrace trace;
  const BehaviourState* state = by_name.at(b.initial);
  // Terminates: each state runs at most max_entries times, and a valid behaviour has finitely many states.
  for (;;) {
    const int entry = ++entries[state->name];
    if (entry > state->max_entries) {
      trace.outcome = "failed";
      trace.failed_state = state->name;
      trace.reason = state->name + " entered more than " + std::to_string(state->max_entries) + " times";
      return trace;
    }
    BehaviourStep step;
    step.state = state->name;
    step.skill = state->skill;
    step.entry = entry;
    step.t_start_s = clock();
    step.outcome = run_skill(*state, entry);
    step.t_end_s = clock();
    trace.steps.push_back(step);

    const std::vector<std::string>& declared = catalogue.outcomes.at(state->skill);
    if (!Contains(declared, step.outcome)) {
      trace.outcome = "failed";
      trace.failed_state = state->name;
      trace.reason = "skill '" + state->skill + "' returned '" + step.outcome + "', not one of its outcomes (" +
                     Join(declared) + ")";
      return trace;
    }
    const std::string& target = state->transitions.at(step.outcome);
    if (Contains(b.outcomes, target)) {
      trace.outcome = target;
      if (target != b.outcomes.front()) {
        trace.failed_state = state->name;
        trace.reason = state->name + " ended in " + step.outcome + " -> " + target;
      }
      return trace;
    }
    state = by_name.at(target);
  }
}

}  // namespace control
