// Time per sample of the dataset pipeline (paper 003, Table 9) in the simulated UR5 cell: simulated robot
// acquisition time per sample beside the reference's 2.390 s (robot 2.337 s), and the wall time per sample
// of rendering (the reference's "camera"), annotation (2D box + 3D box + 6DoF pose, reference 0.254 s) and
// storage on this machine. A benchmark, not a test: it prints and asserts nothing.
//   dataset_bench [--parts N] [--gl osmesa|egl] [--scenario FILE]
#include "common/allocator_policy.h"
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "scenarios/dataset_cell/config.h"
#include "scenarios/dataset_cell/runner.h"

int main(int argc, char** argv) {
  testbed::KeepFreedMemoryForReuse();  // as the testbed binary does (common/allocator_policy.h)
  int parts = 2;
  std::string gl_name = "osmesa";
  std::string file = std::string(TESTBED_SOURCE_DIR) + "/scenarios/dataset_cell/reference_cell.yaml";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--parts")) parts = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--gl")) gl_name = argv[i + 1];
    if (!std::strcmp(argv[i], "--scenario")) file = argv[i + 1];
  }
  scenarios::DatasetScenarioConfig c = scenarios::LoadDatasetScenario(file);
  if (parts > 0 && parts < static_cast<int>(c.parts.size())) c.parts.resize(parts);
  c.ci_parts = c.parts;
  c.cases.resize(1);
  sim::GlContext gl(sim::ParseGlBackend(gl_name), 1280, 1024);
  scenarios::DatasetRunner runner(c, gl, false);
  runner.Prepare();
  const std::string out = (std::filesystem::temp_directory_path() / "testbed_dataset_bench").string();
  std::filesystem::remove_all(out);
  const scenarios::DatasetCaseResult r = runner.RunCase(0, out);
  std::filesystem::remove_all(out);
  if (!r.completed) {
    std::fprintf(stderr, "dataset_bench: case failed: %s\n", r.failure_reason.c_str());
    return 1;
  }
  auto m = [&](const char* k) { return r.overall.at(k); };
  const double samples = m("images");
  std::printf("dataset_bench: %s, %d parts, %.0f samples at %d x %d (%s)\n\n", c.name.c_str(), parts, samples,
              c.width, c.height, gl_name.c_str());
  std::printf("%-44s %14s %14s %10s\n", "per sample", "this testbed", "reference", "ref/here");
  std::printf("%-44s %12.3f s %12.3f s %9.2fx\n", "robot motion + settling (simulated time)", m("acquisition_s_per_sample"),
              2.337, 2.337 / m("acquisition_s_per_sample"));
  std::printf("%-44s %11.1f ms %11.1f ms %9.2fx\n", "camera: render RGB-D + 2 segmentation passes",
              m("render_ms_per_sample"), 11.0, 11.0 / m("render_ms_per_sample"));
  std::printf("%-44s %11.1f ms %11.1f ms %9.2fx\n", "storage (BOP + ground truth + COCO + YOLO)",
              m("storage_ms_per_sample"), 42.0, 42.0 / m("storage_ms_per_sample"));
  const double acquisition = m("acquisition_s_per_sample") + (m("render_ms_per_sample") + m("storage_ms_per_sample")) / 1e3;
  std::printf("%-44s %12.3f s %12.3f s %9.2fx\n", "acquisition = robot + camera + storage", acquisition, 2.390,
              2.390 / acquisition);
  std::printf("%-44s %11.2f ms %11.1f ms %9.1fx\n", "annotation: mask, 2D box, 3D box, 6DoF pose",
              m("annotation_ms_per_sample"), 254.0, 254.0 / m("annotation_ms_per_sample"));
  std::printf("\nreference: paper 003 Table 9, average per image (robot 2.337 s, camera 0.011 s, storage 0.042 s,\n"
              "acquisition 2.390 s; 2D box 0.124 s, 3D box 0.014 s, 6DoF pose 0.117 s, annotation 0.254 s).\n"
              "Robot time here is simulated seconds; camera, storage and annotation are wall time on this machine.\n");
  return 0;
}
