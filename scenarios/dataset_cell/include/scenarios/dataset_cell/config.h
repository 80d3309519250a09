// A dataset scenario (kind: dataset_cell): the UR5 eye-in-hand cell of paper 003 rendering and labelling
// parts from hemisphere viewpoints, with fault knobs and label-accuracy pass criteria. Plain structs
// with defaults and a strict loader: every error names the file and the field. Schema:
// scenarios/README.md ("Dataset scenarios").
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "control/hemisphere_viewpoints.h"
#include "control/joint_move.h"
#include "control/viewpoint_acquisition_planner.h"
#include "control/ur5_kinematics.h"
#include "perception/dataset_annotator.h"
#include "scenarios/core/criteria.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/stated_calibration.h"
#include "scenarios/core/yaml_fields.h"
#include "sim/depth_sensor_model.h"

namespace scenarios {

// What goes wrong in a real cell, as magnitudes; directions and signs are drawn from the seed.
struct DatasetFaults {
  double hand_eye_translation_m = 0.0;  // error of the calibrated X_ee_camera
  double hand_eye_rotation_rad = 0.0;
  double joint_offset_rad = 0.0;        // encoder offset of each joint, random sign
  double placement_translation_m = 0.0;  // part placed off its nominal bottom-centre point (in the rack plane)
  double placement_rotation_rad = 0.0;   // and turned about its vertical axis
  double light_scale = 1.0;              // cell lighting; < 1 pushes the white fabric under the chroma key
};

struct DatasetCase {
  std::string name;  // e.g. "n80", "chroma_only"; output folder DIR/<name>
  control::HemisphereViewpointConfig viewpoints;
  perception::AnnotationConfig annotation;
  DatasetFaults faults;
  std::vector<CriterionConfig> criteria;  // the scenario's criteria, plus the case's own
};

struct DatasetScenarioConfig : yaml_detail::ScenarioHead {
  std::string arm_model = "ur5";
  std::string tool_model = "d435_eye_in_hand";
  std::string camera_name = "color";  // camera in the tool model
  Eigen::Vector3d arm_base_world = Eigen::Vector3d(0.0, 0.0, 0.80);
  Eigen::Isometry3d X_base_object = Eigen::Isometry3d::Identity();  // H_OBJ^ROB, nominal
  std::vector<std::string> parts;     // connector classes, e.g. "a0"
  std::vector<std::string> ci_parts;  // subset for --ci
  int seed = 1;
  int width = 640, height = 480;
  // Offscreen antialiasing (sim::RendererOptions). A dataset's colour images are its product and its labels are made
  // from them, so the cell keeps MuJoCo's 4 samples unless the file says otherwise: single-sampled, the flat-lit cell's
  // chroma key cuts exactly the rendered ground-truth silhouette (mask IoU 1.000, measured), which no real camera's
  // optics allow.
  int multisamples = 4;
  sim::DepthNoiseConfig depth_noise;
  // The intrinsics the annotation is told (scenarios/core/stated_calibration.h; drawn per case). The camera's
  // extrinsics are the hand-eye calibration, whose error is faults.hand_eye_*.
  CalibrationErrorConfig calibration_error;
  control::JointLimits permissible = control::JointLimits::Ur5();
  // Paper 003's rule (no link inside the viewpoint hemisphere) or the occlusion rule it stands for (no link
  // in the camera's view at a viewpoint, none near the part while moving): control/viewpoint_acquisition_planner.h.
  control::LinkClearanceRule clearance_rule = control::LinkClearanceRule::kHemisphere;
  control::MotionLimits motion;
  std::vector<DatasetCase> cases;  // at least one
};

// Loads and validates; throws ScenarioError naming the file and the field.
DatasetScenarioConfig LoadDatasetScenario(const std::string& path);

}  // namespace scenarios
