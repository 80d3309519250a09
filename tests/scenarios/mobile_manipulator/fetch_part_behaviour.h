// The fetch-part behaviour of paper 002 (Fig. 7 and Sec. 3) in the scenario file form, shared by the behaviour
// tests and the diagram demo: navigate to the workstation, dock, check the hand-eye calibration, estimate the
// part's pose, grasp (touch the centroid), undock and deliver to the operator, with the recoveries of Sec. 3
// ("possible errors ... managed through specific states"): re-dock after a lost marker, re-estimate from another
// viewpoint after a poor fit or an unreachable part, re-estimate after a missed grasp, abort otherwise.
#pragma once

namespace scenarios::test {

inline constexpr const char* kFetchPartBehaviourYaml = R"(behaviour:
  initial: navigate
  outcomes: [finished, failed]
  states:
    - {name: navigate, skill: navigate, max_entries: 3,
       transitions: {succeeded: dock, blocked: navigate, localisation_lost: failed, timeout: failed}}
    - {name: dock, skill: dock, max_entries: 2,
       transitions: {succeeded: calibrate, marker_lost: redock, timeout: redock}}
    - {name: redock, skill: undock, params: {distance_m: 0.8}, max_entries: 2,
       transitions: {succeeded: dock, failed: failed}}
    - {name: calibrate, skill: calibrate, transitions: {succeeded: estimate, failed: failed}}
    - {name: estimate, skill: estimate, max_entries: 3,
       transitions: {succeeded: grasp, no_part: failed, poor_fit: other_viewpoint}}
    - {name: other_viewpoint, skill: navigate, params: {lateral_m: 0.3}, max_entries: 2,
       transitions: {succeeded: estimate, blocked: failed, localisation_lost: failed, timeout: failed}}
    - {name: grasp, skill: grasp, max_entries: 2,
       transitions: {succeeded: undock, unreachable: other_viewpoint, missed: estimate}}
    - {name: undock, skill: undock, params: {distance_m: 0.8}, transitions: {succeeded: deliver, failed: failed}}
    - {name: deliver, skill: navigate, max_entries: 3,
       transitions: {succeeded: finished, blocked: deliver, localisation_lost: failed, timeout: failed}}
)";

}  // namespace scenarios::test
