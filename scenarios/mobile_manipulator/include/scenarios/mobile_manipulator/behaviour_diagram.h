// The AIMM's skill state machine drawn for the report page (paper 002, Fig. 7, with the runs on it): states as
// boxes, each listing its skill's outcomes with how many runs took each transition; arrows to the target states and
// behaviour outcomes, greyed and dashed when no run took them; per state the runs and entries, and in red how many
// runs ended failed there. An inline SVG with its own layered layout (no Graphviz at run time): the success chain
// left to right, retry and recovery states below the state they leave from, behaviour outcomes at the right; arrows
// run in the gaps between columns and rows, so they never cross a box.
#pragma once

#include <string>
#include <vector>

#include "control/skill_state_machine.h"

namespace scenarios {

// Counts per transition: `runs` that took it at least once, `times` in all (a retry loop takes it several times).
// Outcomes[0] of the behaviour is its success; runs ending in any other outcome count as failed at their
// failed_state. A trace whose last step's outcome has no transition (outside the catalogue) shows that outcome as an
// extra, red row of the state.
std::string BehaviourDiagramSvg(const control::Behaviour& behaviour,
                                const std::vector<control::BehaviourTrace>& traces);

}  // namespace scenarios
