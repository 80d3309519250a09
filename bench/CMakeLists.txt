# Benchmarks, not tests: they print tables and ratios, nothing asserts on time.
find_package(benchmark REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Frame pipeline at the reference's two input sizes and the real-time factor of furniture/two_chairs_swap,
# printed beside the reference's execution-speed table (Table IV).
add_executable(pipeline_bench pipeline_bench.cc)
target_link_libraries(pipeline_bench PRIVATE testbed::furniture testbed_warnings)
target_compile_definitions(pipeline_bench PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Micro-benchmarks of the deployable perception stages (Google Benchmark).
add_executable(perception_micro_bench perception_micro_bench.cc)
target_link_libraries(perception_micro_bench PRIVATE testbed::perception benchmark::benchmark testbed_warnings)

# Dataset pipeline time per sample beside the reference's Table 9 (paper 003).
add_executable(dataset_bench dataset_bench.cc)
target_link_libraries(dataset_bench PRIVATE testbed::dataset_cell testbed_warnings)
target_compile_definitions(dataset_bench PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Wheelchair pipeline: per-frame time of each stage and the real-time factor of wheelchair/corridor_map.
add_executable(wheelchair_bench wheelchair_bench.cc)
target_link_libraries(wheelchair_bench PRIVATE testbed::wheelchair testbed_warnings)
target_compile_definitions(wheelchair_bench PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Specular depth model: ms per 640 x 480 frame with no, some and only reflective pixels, beside the ToF noise model.
add_executable(specular_depth_bench specular_depth_bench.cc)
target_link_libraries(specular_depth_bench PRIVATE testbed::sim testbed_warnings)

# The mobile manipulator's whole operation (aimm/fetch_part): per-stage cost, per-skill real-time factor.
add_executable(fetch_part_bench fetch_part_bench.cc)
target_link_libraries(fetch_part_bench PRIVATE testbed::mobile_manipulator testbed_warnings)
target_compile_definitions(fetch_part_bench PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The part pose estimator replayed on wrist-camera depth dumped from aimm/fetch_part (or the test fixtures): status,
# fitness, rmse, free-space share and ADD(S) per image, and the acceptance test on the true and on wrong poses.
add_executable(part_pose_replay part_pose_replay.cc)
target_link_libraries(part_pose_replay PRIVATE testbed::sim testbed::perception nlohmann_json::nlohmann_json
                      opencv_imgcodecs opencv_imgproc testbed_warnings)
target_compile_definitions(part_pose_replay PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# What each off-screen pass costs, single-sampled and with MuJoCo's default 4 samples, and the depth noise models.
add_executable(render_passes_bench render_passes_bench.cc)
target_link_libraries(render_passes_bench PRIVATE testbed::sim testbed_warnings)
target_compile_definitions(render_passes_bench PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The closed loop against its render-bound limit, one scenario of each system through the scenario core's hooks.
add_executable(loop_bench loop_bench.cc)
target_link_libraries(loop_bench PRIVATE testbed::registered_systems testbed::sim testbed_warnings)
target_compile_definitions(loop_bench PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
