// Per-frame time of each stage of the wheelchair pipeline and the real-time factor of wheelchair/corridor_map (one
// seed), beside the reference's frame rates (ref 001, Sec. 5: 5.8 FPS on a Jetson TX2, 30 FPS on a desktop GPU, for
// YOLOv3 + depth + SORT). The deployable stages (median box depth, SORT, semantic map) are what would run on the
// chair; rendering, the simulated detector, depth noise and physics are the testbed's cost. A benchmark, not a
// test: it prints and asserts nothing.
//   wheelchair_bench [--scenario FILE] [--gl osmesa|egl]
#include "common/allocator_policy.h"
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "scenarios/wheelchair/config.h"
#include "scenarios/wheelchair/runner.h"

int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();  // as the testbed binary does (common/allocator_policy.h)
  std::string gl_name = "osmesa";
  std::string file = std::string(TESTBED_SOURCE_DIR) + "/scenarios/wheelchair/corridor_map.yaml";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--gl")) gl_name = argv[i + 1];
    if (!std::strcmp(argv[i], "--scenario")) file = argv[i + 1];
  }
  const scenarios::WheelchairScenarioConfig c = scenarios::LoadWheelchairScenario(file);
  sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);
  scenarios::WheelchairRunner runner(c, gl);
  const scenarios::WheelchairSeedResult r = runner.RunSeed(1);
  if (!r.record.completed) {
    std::fprintf(stderr, "wheelchair_bench: run failed: %s\n", r.record.failure_reason.c_str());
    return 1;
  }
  const double frames = r.record.metrics.at("frames");
  std::map<std::string, scenarios::StageTiming> by;
  for (const auto& t : r.record.timings) by[t.stage] = t;
  std::printf("wheelchair_bench: %s, seed 1, %.0f camera frames at %d x %d, %.0f Hz camera (%s)\n\n", c.name.c_str(),
              frames, c.width, c.height, c.camera_rate_hz, gl_name.c_str());
  std::printf("%-34s %-11s %8s %10s %10s %12s\n", "stage", "kind", "calls", "mean ms", "p95 ms", "ms / frame");
  double deployable = 0, testbed = 0;
  const struct {
    const char* stage;
    bool deployable;
  } order[] = {{"render_rgbd", false},       {"render_segmentation", false}, {"render_depth_segmentation", false},
               {"detector_simulated", false},
               {"depth_noise_simulated", false}, {"odometry_simulated", false}, {"box_depth", true},
               {"sort", true},               {"semantic_map", true},         {"control", true},
               {"physics", false}};
  for (const auto& o : order) {
    const auto it = by.find(o.stage);
    if (it == by.end()) continue;
    const auto& t = it->second;
    const double per_frame = t.mean_ms * t.count / frames;
    (o.deployable ? deployable : testbed) += per_frame;
    std::printf("%-34s %-11s %8d %10.3f %10.3f %12.3f\n", o.stage, o.deployable ? "deployable" : "testbed", t.count,
                t.mean_ms, t.p95_ms, per_frame);
  }
  std::printf("\n%-46s %12.3f ms\n", "deployable chain per frame (box depth, SORT, map, control)", deployable);
  std::printf("%-46s %12.3f ms\n", "testbed per frame (render, simulated sensors, physics)", testbed);
  std::printf("%-46s %12.1f FPS (the reference runs YOLOv3 too: 5.8 FPS TX2, 30 FPS desktop GPU)\n",
              "deployable chain alone, without the detector", 1000.0 / deployable);
  std::printf("%-46s %12.2f (simulated %.1f s in %.1f s wall)\n", "real-time factor of the whole run",
              r.record.metrics.at("real_time_factor"), r.record.sim_duration_s, r.record.wall_s);
  std::printf("%-46s %12.2f x (render + segmentation vs deployable chain, same run)\n", "rendering / deployable",
              (by["render_rgbd"].mean_ms + by["render_segmentation"].mean_ms + by["render_depth_segmentation"].mean_ms) /
                  deployable);
  return 0;
}
