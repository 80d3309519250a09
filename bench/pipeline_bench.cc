// Execution speed of the closed loop, stage by stage, at the reference's two input sizes (640x480 and
// 432x368), beside the reference's Table IV (000_aeaa6fb15fb4acfc, Sec. V-B5), and the real-time factor of
// furniture/two_chairs_swap on this machine. A benchmark, not a test: it prints and asserts nothing.
//   pipeline_bench [--seconds S] [--gl osmesa|egl]
#include "common/allocator_policy.h"
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "scenarios/furniture/runner.h"
#include "scenarios/furniture/config.h"

namespace {

struct Row {
  std::string size;
  std::map<std::string, double> ms;  // stage -> mean ms per frame
  double rtf = 0.0, sim_s = 0.0, wall_s = 0.0;
};

Row Measure(scenarios::FurnitureScenarioConfig c, sim::GlContext& gl, int width, int height, double seconds) {
  c.camera.width = width;
  c.camera.height = height;
  c.duration_s = seconds;
  scenarios::FurnitureRunner runner(c, gl);
  const scenarios::FurnitureRun r = runner.RunSeed(1);
  Row row;
  row.size = std::to_string(width) + " x " + std::to_string(height);
  for (const auto& t : r.timings) {
    // per camera frame: physics runs many steps a frame, so it is scaled to a frame's worth
    const double per_frame_calls = t.stage == "physics" ? t.count / (seconds * c.camera.rate_hz) : 1.0;
    row.ms[t.stage] = t.mean_ms * per_frame_calls;
  }
  row.sim_s = r.sim_duration_s;
  row.wall_s = r.wall_s;
  row.rtf = r.sim_duration_s / r.wall_s;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();  // as the testbed binary does (common/allocator_policy.h)
  double seconds = 45.0;
  std::string gl_name = "osmesa";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--gl")) gl_name = argv[i + 1];
  }
  const std::string file = std::string(TESTBED_SOURCE_DIR) + "/scenarios/furniture/two_chairs_swap.yaml";
  const scenarios::FurnitureScenarioConfig config = scenarios::LoadFurnitureScenario(file);
  sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);

  std::printf("furniture/two_chairs_swap, seed 1, %.0f s simulated per size, GL backend %s\n\n", seconds,
              gl_name.c_str());
  const Row rows[2] = {Measure(config, gl, 640, 480, seconds), Measure(config, gl, 432, 368, seconds)};

  std::printf("Per camera frame (mean ms):\n");
  std::printf("%-10s | %10s %10s %10s | %9s %9s %9s | %8s %7s | %9s %6s\n", "input", "render", "depth",
              "detector", "lifting", "register", "tracking", "physics", "control", "perc. FPS", "RTF");
  std::printf("%-10s | %10s %10s %10s | %9s %9s %9s | %8s %7s | %9s %6s\n", "", "depth+seg", "noise(sim)",
              "(sim)", "", "", "", "/frame", "", "", "");
  for (const Row& r : rows) {
    auto ms = [&](const char* k) { return r.ms.count(k) ? r.ms.at(k) : 0.0; };
    const double perception = ms("lifting") + ms("registration") + ms("tracking");
    std::printf("%-10s | %10.2f %10.2f %10.3f | %9.3f %9.3f %9.3f | %8.2f %7.3f | %9.0f %6.2f\n",
                r.size.c_str(), ms("render_depth_segmentation"), ms("depth_noise_simulated"),
                ms("detection_simulated"), ms("lifting"), ms("registration"), ms("tracking"), ms("physics"),
                ms("control"), 1000.0 / perception, r.rtf);
  }
  std::printf("\nReference Table IV (1920x1080 camera resized; GPU inference; C++/TensorRT accelerator):\n");
  std::printf("%-10s | %11s %14s %8s %16s | %6s\n", "input", "pre-process", "inference(GPU)", "decode",
              "pose recovery", "FPS");
  std::printf("%-10s | %11.2f %14.1f %8.2f %16.2f | %6.1f\n", "640 x 480", 1.31, 39.5, 7.20, 0.31, 20.7);
  std::printf("%-10s | %11.2f %14.1f %8.2f %16.2f | %6.1f\n", "432 x 368", 1.31, 19.6, 5.21, 0.31, 37.4);
  std::printf(
      "\nHere the detector is simulated (its cost is not the learned detector's); 'pose recovery' compares with\n"
      "lifting + register (+ tracking, which the reference times separately). perc. FPS counts those three stages.\n");
  const double pose_here = rows[0].ms.at("lifting") + rows[0].ms.at("registration");
  std::printf("\nRatios in this run: pose recovery reference / here at 640x480 = %.1f; render 640x480 / 432x368 = %.2f;"
              "\nreal-time factor at 640x480 = %.2f (%.1f s simulated in %.1f s wall).\n",
              0.31 / pose_here, rows[0].ms.at("render_depth_segmentation") / rows[1].ms.at("render_depth_segmentation"), rows[0].rtf, rows[0].sim_s,
              rows[0].wall_s);
  return 0;
}
