// Writes the fetch-part behaviour's diagram (scenarios/mobile_manipulator/behaviour_diagram.h) with simulated runs
// to an HTML page, so that the drawing can be looked at without running a scenario. Each skill ends in a failure
// outcome with a made-up probability (seeded, so the page is the same every time).
// Usage: behaviour_diagram_demo OUT.html [RUNS]   (RUNS defaults to 40)
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "mobile_manipulator/fetch_part_behaviour.h"
#include "scenarios/mobile_manipulator/behaviour_config.h"
#include "scenarios/mobile_manipulator/behaviour_diagram.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT.html [RUNS]\n", argv[0]);
    return 2;
  }
  const int runs = argc > 2 ? std::atoi(argv[2]) : 40;
  try {
    const control::SkillCatalogue catalogue = control::AimmSkillCatalogue();
    const control::Behaviour behaviour = scenarios::LoadBehaviour(
        YAML::Load(scenarios::test::kFetchPartBehaviourYaml)["behaviour"], "fetch_part", "behaviour", catalogue);
    // Probability of each failure outcome per skill (the rest: succeeded).
    const std::map<std::string, std::map<std::string, double>> failure = {
        {"navigate", {{"blocked", 0.06}, {"localisation_lost", 0.01}, {"timeout", 0.0}}},
        {"dock", {{"marker_lost", 0.12}, {"timeout", 0.03}}},
        {"undock", {{"failed", 0.01}}},
        {"calibrate", {{"failed", 0.0}}},
        {"estimate", {{"no_part", 0.02}, {"poor_fit", 0.2}}},
        {"grasp", {{"unreachable", 0.05}, {"missed", 0.1}}}};
    std::mt19937 rng(7);
    std::vector<control::BehaviourTrace> traces;
    for (int r = 0; r < runs; ++r) {
      double t = 0.0;
      traces.push_back(control::RunBehaviour(
          behaviour, catalogue,
          [&](const control::BehaviourState& s, int) {
            double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
            for (const auto& [outcome, p] : failure.at(s.skill)) {
              if (u < p) return outcome;
              u -= p;
            }
            return std::string("succeeded");
          },
          [&] { return t += 5.0; }));
    }
    std::ofstream out(argv[1]);
    out << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>fetch_part behaviour</title></head>"
        << "<body style=\"margin:8px;background:#fff\">\n"
        << scenarios::BehaviourDiagramSvg(behaviour, traces) << "</body></html>\n";
    if (!out) throw std::runtime_error(std::string("cannot write ") + argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
