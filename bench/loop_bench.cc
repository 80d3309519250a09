// The closed loop against its render-bound limit, per system: one seed of a scenario of each kind run through the
// scenario core's hooks (as `testbed run FILE --seed K`), with the time of its render passes (every stage whose
// name starts with "render" or ends in "_render", as the runners time them) beside the whole seed's wall time.
//   render-bound x real time = simulated seconds / seconds spent rendering (what the loop could reach if
//                              physics, simulated sensors, perception and control cost nothing)
//   loop x real time         = simulated seconds / wall seconds of the seed
//   share                    = loop / render-bound (1.0: the loop is all rendering)
// For the dataset cell, which simulates no time, labelled samples per second instead (its CI parts, 240 samples).
// A benchmark, not a test.
//   loop_bench [--seed K] [--gl osmesa|egl] [SCENARIO.yaml ...]   (default: one scenario of each system)
#include "common/allocator_policy.h"
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "registered_systems.h"
#include "scenarios/core/scenario_system.h"
#include "scenarios/core/system_registry.h"
#include "sim/offscreen_renderer.h"

namespace {

bool IsRenderStage(const std::string& stage) {
  return stage.rfind("render", 0) == 0 || (stage.size() > 7 && stage.compare(stage.size() - 7, 7, "_render") == 0);
}

}  // namespace

int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();  // as the testbed binary does (common/allocator_policy.h)
  int seed = 1;
  std::string gl_name = "osmesa";
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      seed = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--gl") && i + 1 < argc) {
      gl_name = argv[++i];
    } else {
      files.push_back(argv[i]);
    }
  }
  if (files.empty()) {
    for (const char* f : {"furniture/two_chairs_swap", "wheelchair/door_arc", "mobile_manipulator/nav_dock",
                          "dataset_cell/reference_cell"}) {
      files.push_back(std::string(TESTBED_SOURCE_DIR) + "/scenarios/" + f + ".yaml");
    }
  }
  scenarios::SystemRegistry registry;
  scenarios::RegisterSystems(&registry);
  sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);
  scenarios::RunContext context;
  context.gl = &gl;
  context.ci = true;  // the dataset cell's CI parts: a bench run, not a dataset

  std::printf("loop_bench: seed %d of each scenario, GL backend %s\n\n", seed, gl_name.c_str());
  std::printf("%-36s %8s %8s %9s | %13s %9s %6s | %s\n", "scenario", "sim s", "wall s", "render s", "render-bound x",
              "loop x", "share", "render stages (ms per call)");
  for (const std::string& file : files) {
    std::unique_ptr<scenarios::Scenario> scenario = registry.Load(file);
    scenario->Prepare(context);
    scenarios::SeedContext seed_context;
    seed_context.seed = seed;
    seed_context.staging = std::filesystem::temp_directory_path() / ("loop_bench_" + std::to_string(::getpid()));
    std::filesystem::create_directories(seed_context.staging);
    const auto t0 = std::chrono::steady_clock::now();
    const std::unique_ptr<scenarios::SeedResult> r = scenario->RunSeed(seed_context);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::filesystem::remove_all(seed_context.staging);
    double render_s = 0.0;
    std::string stages;
    for (const auto& t : r->record.timings) {
      if (!IsRenderStage(t.stage)) continue;
      render_s += t.mean_ms * t.count / 1000.0;
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s%s %.1f x%d", stages.empty() ? "" : ", ", t.stage.c_str(), t.mean_ms, t.count);
      stages += buf;
    }
    const std::string& name = scenario->info().name;
    const double sim_s = r->record.sim_duration_s;
    if (std::isfinite(sim_s) && sim_s > 0.0) {
      const double bound = sim_s / render_s, loop = sim_s / wall;
      std::printf("%-36s %8.1f %8.1f %9.1f | %13.2f %9.2f %6.2f | %s\n", name.c_str(), sim_s, wall, render_s, bound,
                  loop, loop / bound, stages.c_str());
    } else {
      // No simulated time: a dataset's case. Labelled samples per second, from the case's own counts (its runner
      // times the render of each sample: colour + depth, the segmentation and the amodal pass).
      const auto metric = [&](const char* k) {
        const auto it = r->record.metrics.find(k);
        return it == r->record.metrics.end() ? std::nan("") : it->second;
      };
      const double samples = metric("images"), render_ms = metric("render_ms_per_sample");
      const double bound = 1000.0 / render_ms, loop = samples / wall;
      std::printf("%-36s %8s %8.1f %9.1f | %10.1f /s %7.1f /s %6.2f | render %.1f ms per sample (%.0f samples)\n",
                  name.c_str(), "-", wall, samples * render_ms / 1000.0, bound, loop, loop / bound, render_ms, samples);
    }
    if (!r->record.completed) std::printf("  (seed did not complete: %s)\n", r->record.failure_reason.c_str());
  }
  return 0;
}
