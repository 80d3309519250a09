# scenarios/keypoint_dataset: rendered keypoint training and held-out sets (COCO keypoints) from the closed-loop
# rooms, and the evaluation of a learned keypoint detector on them (issue 11).
testbed_add_scenario_system(NAME keypoint_dataset KIND keypoint_dataset FACTORY scenarios::MakeKeypointDatasetSystem
  SOURCES
    src/config.cc
    src/runner.cc
    src/scoring.cc
    src/report_page.cc
    src/system.cc
)
