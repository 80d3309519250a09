# scenarios/dataset_cell: the UR5 eye-in-hand dataset cell (ref 003): viewpoint plans, rendering, automatic
# labels scored against the exact ones, BOP / COCO / YOLO export, the label-accuracy page, and its ScenarioSystem.
testbed_add_scenario_system(NAME dataset_cell KIND dataset_cell FACTORY scenarios::MakeDatasetCellSystem
  SOURCES
    src/config.cc
    src/scoring.cc
    src/export.cc
    src/runner.cc
    src/label_accuracy_page.cc
    src/system.cc
)
