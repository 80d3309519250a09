// Per-stage cost and the real-time factor of aimm/fetch_part (paper 002's whole operation), one run per part. Each
// skill renders only the camera it reads: navigate none (the two lasers are ray casts), dock the docking camera,
// calibrate and estimate the wrist camera; the torso D435 is never rendered. The deployable stages (marker pose,
// AMCL, planning and following, part pose, grasp planning) are what would run on the robot; rendering, the
// simulated sensors and physics are the testbed's cost. A benchmark, not a test: it prints and asserts nothing.
//   fetch_part_bench [--scenario FILE] [--gl osmesa|egl] [--seeds N]
#include "common/allocator_policy.h"
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "scenarios/mobile_manipulator/config.h"
#include "scenarios/mobile_manipulator/runner.h"
#include "sim/offscreen_renderer.h"

int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();  // as the testbed binary does (common/allocator_policy.h)
  std::string gl_name = "osmesa";
  std::string file = std::string(TESTBED_SOURCE_DIR) + "/scenarios/mobile_manipulator/fetch_part.yaml";
  int seeds = 6;  // one of each part (the seeds' round-robin order)
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--gl")) gl_name = argv[i + 1];
    if (!std::strcmp(argv[i], "--scenario")) file = argv[i + 1];
    if (!std::strcmp(argv[i], "--seeds")) seeds = std::atoi(argv[i + 1]);
  }
  const scenarios::MobileManipulatorScenarioConfig c = scenarios::LoadMobileManipulatorScenario(file);
  sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);
  scenarios::MobileManipulatorRunner runner(c, gl);
  struct Total {
    int count = 0;
    double total_ms = 0.0, max_p95 = 0.0;
  };
  std::map<std::string, Total> stages;
  std::map<std::string, double> skill_sim_s;
  double sim_s = 0.0, wall_s = 0.0;
  int done = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const scenarios::MobileManipulatorSeedResult r = runner.RunSeed(seed);
    if (!r.record.completed) {
      std::fprintf(stderr, "fetch_part_bench: seed %d aborted: %s\n", seed, r.record.failure_reason.c_str());
      continue;
    }
    ++done;
    sim_s += r.record.sim_duration_s;
    wall_s += r.record.wall_s;
    for (const auto& t : r.record.timings) {
      auto& s = stages[t.stage];
      s.count += t.count;
      s.total_ms += t.mean_ms * t.count;
      s.max_p95 = std::max(s.max_p95, t.p95_ms);
    }
    for (const auto& st : r.behaviour_trace.steps) skill_sim_s[st.skill] += st.t_end_s - st.t_start_s;
    std::printf("seed %d (%s): %s, %.1f s simulated in %.1f s\n", seed, r.part.c_str(), r.outcome.c_str(),
                r.record.sim_duration_s, r.record.wall_s);
  }
  if (done == 0) return 1;
  std::printf("\nfetch_part_bench: %s, %d runs (%s)\n\n", c.name.c_str(), done, gl_name.c_str());
  std::printf("%-28s %8s %10s %10s %12s %8s\n", "stage", "calls", "mean ms", "p95 ms", "ms / run", "share");
  double skills_ms = 0.0;
  for (const auto& [name, s] : stages) {
    if (name.rfind("skill.", 0) == 0) skills_ms += s.total_ms;
  }
  for (const auto& [name, s] : stages) {
    std::printf("%-28s %8d %10.2f %10.2f %12.1f %7.1f%%\n", name.c_str(), s.count, s.total_ms / s.count, s.max_p95,
                s.total_ms / done, 100.0 * s.total_ms / (1000.0 * wall_s));
  }
  std::printf("\n%-28s %12s %12s %10s\n", "skill", "sim s / run", "wall s / run", "RT factor");
  for (const auto& [skill, t] : skill_sim_s) {
    const auto it = stages.find("skill." + skill);
    const double wall = it == stages.end() ? 0.0 : it->second.total_ms / 1000.0;
    std::printf("%-28s %12.1f %12.1f %10.2f\n", skill.c_str(), t / done, wall / done, wall > 0 ? t / wall : 0.0);
  }
  std::printf("\n%-28s %12.2f (simulated %.1f s in %.1f s wall over %d runs; the skills' wall share %.0f%%)\n",
              "real-time factor", sim_s / wall_s, sim_s, wall_s, done, 100.0 * skills_ms / (1000.0 * wall_s));
  return 0;
}
