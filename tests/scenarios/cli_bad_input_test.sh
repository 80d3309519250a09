#!/usr/bin/env bash
# Bad input to the `testbed` CLI (shared/CONVENTIONS.md, Errors): every case must exit with code 2,
# print exactly ONE line on stderr naming the file and the field, and leave no --out folder (nor
# DIR.partial) behind.
#   usage: cli_bad_input_test.sh TESTBED_EXECUTABLE SCRATCH_DIR
set -u

testbed=${1:?usage: cli_bad_input_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
scratch=${2:?usage: cli_bad_input_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

rm -rf "$scratch"
mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd)

failures=0
fail() {
  echo "FAIL [$case_name]: $*"
  failures=$((failures + 1))
}

# A valid scenario; each case below breaks one thing. $1: scene file.
source "$repo/tests/scenarios/test_support/tiny_furniture_scenario.sh"
valid_scenario() { tiny_furniture_scenario test/cli_bad_input "$1" 1 0.9; }

# expect_bad_input NAME FILE FIELD ARGS...: runs `testbed ARGS... --out OUT` and checks the contract.
# FILE and FIELD must both appear on the one stderr line (FILE may be empty for CLI arguments).
expect_bad_input() {
  case_name=$1
  local file=$2 field=$3
  shift 3
  local out="$scratch/out_$case_name"
  local err="$scratch/stderr_$case_name.txt"
  rm -rf "$out" "$out.partial"
  "$testbed" "$@" --out "$out" >"$scratch/stdout_$case_name.txt" 2>"$err"
  local rc=$?
  [[ $rc -eq 2 ]] || fail "exit code $rc, expected 2"
  local lines
  lines=$(wc -l <"$err")
  local first
  first=$(head -n 1 "$err")
  if [[ $lines -ne 1 || -z $first ]]; then
    fail "stderr has $lines lines, expected exactly one:"
    sed 's/^/    | /' "$err"
  fi
  if [[ -n $file && $first != *"$file"* ]]; then fail "stderr does not name the file '$file': $first"; fi
  if [[ $first != *"$field"* ]]; then fail "stderr does not name the field '$field': $first"; fi
  [[ ! -e $out ]] || fail "output folder $out exists"
  [[ ! -e $out.partial ]] || fail "output folder $out.partial exists"
  echo "checked [$case_name]: rc=$rc, stderr: $first"
}

scene="$repo/scenes/living_room.xml"
valid="$scratch/valid.yaml"
valid_scenario "$scene" >"$valid"

# Malformed scenario: a flow mapping that is never closed.
bad_yaml="$scratch/malformed.yaml"
valid_scenario "$scene" | sed 's/^camera: {name: kinect, width: 64, height: 48}$/camera: {name: kinect, width: 64/' >"$bad_yaml"
expect_bad_input malformed_yaml "$bad_yaml" "line " run "$bad_yaml"

# Unknown class / model of the carried furniture.
bad_model="$scratch/unknown_model.yaml"
valid_scenario "$scene" | sed 's/carries: {name: chair, model: chair}/carries: {name: chair, model: chiar}/' >"$bad_model"
expect_bad_input unknown_model "$bad_model" "robots[0].carries.model" run "$bad_model"

# Unknown controller.
bad_controller="$scratch/unknown_controller.yaml"
valid_scenario "$scene" | sed 's/controller: translate_then_rotate/controller: pid_wizard/' >"$bad_controller"
expect_bad_input unknown_controller "$bad_controller" "control.controller" run "$bad_controller"

# A criterion on a metric that does not exist.
bad_metric="$scratch/unknown_metric.yaml"
valid_scenario "$scene" | sed 's/metric: success_rate/metric: sucess_rate/' >"$bad_metric"
expect_bad_input unknown_metric "$bad_metric" "criteria[0].metric" run "$bad_metric"

# A scene file that is not even XML.
broken_xml="$scratch/broken_xml_scene.xml"
printf '<mujoco model="broken">\n  <worldbody>\n    <geom type="box" size="0.1 0.1 0.1"\n</mujoco>\n' >"$broken_xml"
valid_scenario "$broken_xml" >"$scratch/broken_xml_scene.yaml"
expect_bad_input scene_not_xml "$broken_xml" "file" run "$scratch/broken_xml_scene.yaml"

# A scene file that is XML but that MuJoCo cannot compile (misspelt attribute).
broken_mjcf="$scratch/broken_mjcf_scene.xml"
cat >"$broken_mjcf" <<'EOF'
<mujoco model="broken">
  <worldbody>
    <geom name="floor" type="plane" sizes="3 3 0.1"/>
    <camera name="kinect" pos="0 0 2"/>
  </worldbody>
</mujoco>
EOF
valid_scenario "$broken_mjcf" >"$scratch/broken_mjcf_scene.yaml"
expect_bad_input scene_not_mjcf "$broken_mjcf" "MJCF" run "$scratch/broken_mjcf_scene.yaml"

# A camera the scene does not have, and a camera image larger than the scene's offscreen buffer
# (living_room.xml: offwidth 640 x offheight 480): both found only once the scene is compiled.
bad_camera="$scratch/unknown_camera.yaml"
valid_scenario "$scene" | sed 's/camera: {name: kinect,/camera: {name: webcam,/' >"$bad_camera"
expect_bad_input unknown_camera "$bad_camera" "camera.name" run "$bad_camera"
big_camera="$scratch/camera_too_large.yaml"
valid_scenario "$scene" | sed 's/width: 64, height: 48/width: 1024, height: 768/' >"$big_camera"
expect_bad_input camera_too_large "$big_camera" "camera." run "$big_camera"

# Bad command line arguments (the scenario itself is valid).
expect_bad_input negative_seeds "" "--seeds" run "$valid" --seeds -1
expect_bad_input unknown_flag "" "--bogus" run "$valid" --bogus
expect_bad_input malformed_seed "$valid" "--seed" run "$valid" --seed 2-x
expect_bad_input seed_and_seeds "" "--seed" run "$valid" --seed 2 --seeds 3

# --baseline: a file that does not exist, one that is not JSON, a summary without intervals, and a summary of another
# scenario (all checked before anything runs).
expect_bad_input baseline_missing "$scratch/no_such_summary.json" "file" run "$valid" --baseline "$scratch/no_such_summary.json"
printf '{"kind": "furniture", "scenario": ' >"$scratch/baseline_not_json.json"
expect_bad_input baseline_not_json "$scratch/baseline_not_json.json" "file" run "$valid" --baseline "$scratch/baseline_not_json.json"
printf '{"kind": "furniture", "scenario": "test/cli_bad_input", "metrics": {}}\n' >"$scratch/baseline_no_intervals.json"
expect_bad_input baseline_no_intervals "$scratch/baseline_no_intervals.json" "intervals" \
  run "$valid" --baseline "$scratch/baseline_no_intervals.json"
printf '{"kind": "furniture", "scenario": "furniture/two_chairs_swap", "intervals": {}}\n' >"$scratch/baseline_other.json"
expect_bad_input baseline_other_scenario "$scratch/baseline_other.json" "scenario" \
  run "$valid" --baseline "$scratch/baseline_other.json"

# A criterion with a confidence on a metric without an interval (a max over seeds), and a confidence out of range.
bad_conf="$scratch/confidence_on_max.yaml"
valid_scenario "$scene" | sed 's/  - {metric: success_rate, op: ">=", threshold: 0.9}/  - {metric: success_rate, op: ">=", threshold: 0.9}\n  - {metric: ate_max_x_m, op: "<=", threshold: 0.1, confidence: 0.95}/' >"$bad_conf"
expect_bad_input confidence_on_max "$bad_conf" "criteria[1].confidence" run "$bad_conf"
bad_conf="$scratch/confidence_range.yaml"
valid_scenario "$scene" | sed 's/threshold: 0.9}/threshold: 0.9, confidence: 95}/' >"$bad_conf"
expect_bad_input confidence_range "$bad_conf" "criteria[0].confidence" run "$bad_conf"

# A calibration error in the wrong unit (the file says mm).
bad_cal="$scratch/calibration_unit.yaml"
valid_scenario "$scene" | sed 's/^control: /calibration: {translation_error_m: 0.005}\ncontrol: /' >"$bad_cal"
expect_bad_input calibration_unit "$bad_cal" "calibration.translation_error_m" run "$bad_cal"

# The kind: missing, or one no system registered.
no_kind="$scratch/no_kind.yaml"
valid_scenario "$scene" | sed '/^kind: furniture$/d' >"$no_kind"
expect_bad_input missing_kind "$no_kind" "kind" run "$no_kind"
bad_kind="$scratch/unknown_kind.yaml"
valid_scenario "$scene" | sed 's/^kind: furniture$/kind: furnitur/' >"$bad_kind"
expect_bad_input unknown_kind "$bad_kind" "kind" run "$bad_kind"

# A scenario file that does not exist.
expect_bad_input missing_scenario "$scratch/no_such.yaml" "file" run "$scratch/no_such.yaml"

# Dataset scenarios (kind: dataset_cell): a valid one, then one broken thing each.
valid_dataset() {
  cat <<EOF
kind: dataset_cell
name: test/cli_bad_dataset
scene: $repo/scenes/dataset_cell.xml
object_pose: {position_mm: [0, -700, 0], euler_xyz_deg: [90, 0, 180]}
parts: [a0]
viewpoints: {radius_mm: 300, azimuth_step_deg: 90}
criteria:
  - {metric: mask_iou_mean, op: ">=", threshold: 0.9}
EOF
}
bad_ds="$scratch/dataset_unknown_key.yaml"
valid_dataset | sed 's/azimuth_step_deg: 90/azimuth_stepp_deg: 90/' >"$bad_ds"
expect_bad_input dataset_unknown_key "$bad_ds" "viewpoints.azimuth_stepp_deg" run "$bad_ds"
bad_ds="$scratch/dataset_bad_metric.yaml"
valid_dataset | sed 's/metric: mask_iou_mean/metric: mask_iou_maen/' >"$bad_ds"
expect_bad_input dataset_unknown_metric "$bad_ds" "criteria[0].metric" run "$bad_ds"
# A viewpoint set the arm cannot reach (radius 1.2 m around a part 0.7 m away).
bad_ds="$scratch/dataset_unreachable.yaml"
valid_dataset | sed 's/radius_mm: 300/radius_mm: 1200/' >"$bad_ds"
expect_bad_input dataset_unreachable "$bad_ds" "viewpoints" run "$bad_ds"
# A camera so close that the part leaves the image (radius 40 mm for a 46 mm part).
bad_ds="$scratch/dataset_part_out_of_view.yaml"
valid_dataset | sed 's/radius_mm: 300/radius_mm: 40/' >"$bad_ds"
expect_bad_input dataset_part_out_of_view "$bad_ds" "viewpoints" dataset "$bad_ds"
# A case the scenario does not have (one case: seed 2 does not exist), and a furniture file given to the
# `testbed dataset` alias.
good_ds="$scratch/dataset_valid.yaml"
valid_dataset >"$good_ds"
expect_bad_input dataset_no_such_case "$good_ds" "--seed" run "$good_ds" --seed 2
# The dataset cell's extrinsics are its hand-eye calibration (faults.hand_eye_*), not the calibration block.
bad_ds="$scratch/dataset_calibration_extrinsics.yaml"
valid_dataset | sed 's/^parts: /calibration: {rotation_error_deg: 1}\nparts: /' >"$bad_ds"
expect_bad_input dataset_calibration_extrinsics "$bad_ds" "calibration.rotation_error_deg" run "$bad_ds"
expect_bad_input run_via_dataset "$valid" "kind" dataset "$valid"

# Wheelchair scenarios (kind: wheelchair, `testbed run`): a valid one, then one broken thing each. The target and the
# image size are found only once the scene is composed, still before any output exists.
valid_wheelchair() {
  cat <<EOF
kind: wheelchair
name: test/cli_bad_wheelchair
scene: $repo/scenes/wheelchair_lab.xml
duration_s: 1
camera: {width: 64, height: 48, rate_hz: 5}
start: {position_m: [-1.5, 0], yaw_deg: 15}
approach: {target: door_2}
criteria:
  - {metric: approach_success_rate, op: ">=", threshold: 0.9}
EOF
}
bad_wc="$scratch/wheelchair_unknown_key.yaml"
valid_wheelchair | sed 's/rate_hz: 5/rate_hzz: 5/' >"$bad_wc"
expect_bad_input wheelchair_unknown_key "$bad_wc" "camera.rate_hzz" run "$bad_wc"
bad_wc="$scratch/wheelchair_unknown_metric.yaml"
valid_wheelchair | sed 's/metric: approach_success_rate/metric: approach_sucess_rate/' >"$bad_wc"
expect_bad_input wheelchair_unknown_metric "$bad_wc" "criteria[0].metric" run "$bad_wc"
bad_wc="$scratch/wheelchair_unknown_target.yaml"
valid_wheelchair | sed 's/target: door_2/target: door_9/' >"$bad_wc"
expect_bad_input wheelchair_unknown_target "$bad_wc" "approach.target" run "$bad_wc"
bad_wc="$scratch/wheelchair_camera_too_large.yaml"
valid_wheelchair | sed 's/width: 64, height: 48/width: 1024, height: 768/' >"$bad_wc"
expect_bad_input wheelchair_camera_too_large "$bad_wc" "camera.width/height" run "$bad_wc"
bad_wc="$scratch/wheelchair_via_dataset.yaml"
valid_wheelchair >"$bad_wc"
expect_bad_input wheelchair_via_dataset "$bad_wc" "kind" dataset "$bad_wc"

# Mobile manipulator: a marker id the station does not carry (found only when the scene is compiled), a misspelt key.
bad_mm="$scratch/aimm_unknown_marker.yaml"
sed 's/  marker_id: 8/  marker_id: 9/' "$repo/scenarios/mobile_manipulator/dock_envelope.yaml" \
  | sed "s#scene: ../../scenes/workshop.xml#scene: $repo/scenes/workshop.xml#" >"$bad_mm"
expect_bad_input aimm_unknown_marker "$bad_mm" "docking.marker_id" run "$bad_mm" --seed 1
bad_mm="$scratch/aimm_unknown_key.yaml"
sed 's/  rate_hz: 20/  rate_hzz: 20/' "$repo/scenarios/mobile_manipulator/dock_envelope.yaml" \
  | sed "s#scene: ../../scenes/workshop.xml#scene: $repo/scenes/workshop.xml#" >"$bad_mm"
expect_bad_input aimm_unknown_key "$bad_mm" "docking.rate_hzz" run "$bad_mm"
# fetch_part: a part without a model, a behaviour state naming a skill the robot does not have, and a transition to a
# state that does not exist.
fetch="$repo/scenarios/mobile_manipulator/fetch_part.yaml"
bad_mm="$scratch/aimm_unknown_part.yaml"
sed 's/{model: part_2, runs: 4}/{model: part_9, runs: 4}/' "$fetch" \
  | sed "s#scene: ../../scenes/workshop.xml#scene: $repo/scenes/workshop.xml#" >"$bad_mm"
expect_bad_input aimm_unknown_part "$bad_mm" "fetch.parts[1].model" run "$bad_mm"
bad_mm="$scratch/aimm_unknown_skill.yaml"
sed 's/{name: calibrate, skill: calibrate,/{name: calibrate, skill: calibrat,/' "$fetch" \
  | sed "s#scene: ../../scenes/workshop.xml#scene: $repo/scenes/workshop.xml#" >"$bad_mm"
expect_bad_input aimm_unknown_skill "$bad_mm" "behaviour.states[3].skill" run "$bad_mm"
bad_mm="$scratch/aimm_unknown_target.yaml"
sed 's/transitions: {succeeded: finished, failed: failed}/transitions: {succeeded: deliver, failed: failed}/' "$fetch" \
  | sed "s#scene: ../../scenes/workshop.xml#scene: $repo/scenes/workshop.xml#" >"$bad_mm"
expect_bad_input aimm_unknown_target "$bad_mm" "behaviour.states[7].transitions.succeeded" run "$bad_mm"

# The learned keypoint detector (issue 11): weights missing or corrupt, a card whose classes do not match the network's
# output, a class without a keypoint set, and a simulated detector's setting on a learned one.
card="$repo/models/detectors/furniture_keypoints.json"
learned_scenario() {  # $1: the model card
  valid_scenario "$scene" | sed "s#^control: #detector: {kind: learned, model: $1}\ncontrol: #"
}
mkdir -p "$scratch/cards"
printf '{"format": "testbed-keypoint-centernet-1", "onnx": "no_such.onnx"' >"$scratch/cards/corrupt.json"
learned_scenario "$scratch/cards/corrupt.json" >"$scratch/learned_corrupt_card.yaml"
expect_bad_input learned_corrupt_card "$scratch/cards/corrupt.json" "file" run "$scratch/learned_corrupt_card.yaml"
sed 's#"onnx": "furniture_keypoints.onnx"#"onnx": "no_such.onnx"#' "$card" >"$scratch/cards/missing_weights.json"
learned_scenario "$scratch/cards/missing_weights.json" >"$scratch/learned_missing_weights.yaml"
expect_bad_input learned_missing_weights "$scratch/cards/missing_weights.json" "onnx" run "$scratch/learned_missing_weights.yaml"
head -c 4000 "$repo/models/detectors/furniture_keypoints.onnx" >"$scratch/cards/truncated.onnx"
sed 's#"onnx": "furniture_keypoints.onnx"#"onnx": "truncated.onnx"#' "$card" >"$scratch/cards/corrupt_weights.json"
learned_scenario "$scratch/cards/corrupt_weights.json" >"$scratch/learned_corrupt_weights.yaml"
expect_bad_input learned_corrupt_weights "$scratch/cards/truncated.onnx" "onnx" run "$scratch/learned_corrupt_weights.yaml"
cp "$repo/models/detectors/furniture_keypoints.onnx" "$scratch/cards/"
/usr/bin/python3 - "$card" "$scratch/cards" <<'PY'
import json, sys
card = json.load(open(sys.argv[1]))
shape = dict(card); shape["classes"] = card["classes"][:2]          # one class fewer than the network outputs
json.dump(shape, open(sys.argv[2] + "/shape.json", "w"))
empty = json.loads(json.dumps(card)); empty["classes"][1]["keypoints"] = []  # a class without a keypoint set
json.dump(empty, open(sys.argv[2] + "/no_keypoints.json", "w"))
PY
learned_scenario "$scratch/cards/shape.json" >"$scratch/learned_shape.yaml"
expect_bad_input learned_output_shape "$scratch/cards/shape.json" "classes" run "$scratch/learned_shape.yaml"
learned_scenario "$scratch/cards/no_keypoints.json" >"$scratch/learned_no_keypoints.yaml"
expect_bad_input learned_class_without_keypoints "$scratch/cards/no_keypoints.json" "classes[1].keypoints" \
  run "$scratch/learned_no_keypoints.yaml"
valid_scenario "$scene" | sed "s#^control: #detector: {kind: learned, model: $card, pixel_noise_px: 2}\ncontrol: #" \
  >"$scratch/learned_simulated_key.yaml"
expect_bad_input learned_simulated_key "$scratch/learned_simulated_key.yaml" "detector.pixel_noise_px" \
  run "$scratch/learned_simulated_key.yaml"
# Keypoint datasets: an unknown layout, and an evaluated model that does not exist.
kd="$repo/scenarios/keypoint_dataset/furniture_heldout.yaml"
sed 's/^layout: scatter/layout: scattered/' "$kd" | sed "s#\.\./\.\./#$repo/#g" >"$scratch/kd_layout.yaml"
expect_bad_input keypoint_dataset_layout "$scratch/kd_layout.yaml" "layout" run "$scratch/kd_layout.yaml"
sed "s#\.\./\.\./#$repo/#g" "$kd" | sed 's#furniture_keypoints.json#no_such_card.json#' >"$scratch/kd_model.yaml"
expect_bad_input keypoint_dataset_model "$scratch/kd_model.yaml" "evaluate.model" run "$scratch/kd_model.yaml"

# --set (a field of the file set from the command line; its schema judges it): an unknown key, a refused value, a
# malformed path, and --set on a suite (which has no such option: a scenario's field belongs to one file).
expect_bad_input set_unknown_key "$valid" "control.params.no_such_gain" run "$valid" --set control.params.no_such_gain=1
expect_bad_input set_refused_value "$valid" "duration_s" run "$valid" --set duration_s=-1
expect_bad_input set_malformed_path "$valid" "--set" run "$valid" --set "control..params=1"
expect_bad_input set_through_value "$valid" "duration_s.x" run "$valid" --set duration_s.x=1
mkdir -p "$scratch/suite_dir" && cp "$valid" "$scratch/suite_dir/"
expect_bad_input set_on_suite "" "--set" suite "$scratch/suite_dir" --set duration_s=2
# Sweeps: an unknown field, a value the scenario refuses, an empty grid, an empty value list, both grid and points,
# an objective that is no metric of the system, ci_seeds beyond seeds, a missing scenario.
sweep_file() {  # NAME BODY...: a sweep of the valid scenario
  local f="$scratch/sweep_$1.yaml"
  shift
  printf 'kind: sweep\nname: test/bad_sweep\nscenario: %s\n%s\n' "$valid" "$*" >"$f"
  echo "$f"
}
f=$(sweep_file unknown_field 'grid: {control.params.no_such_gain: [1, 2]}')
expect_bad_input sweep_unknown_field "$f" "grid.control.params.no_such_gain" sweep "$f"
f=$(sweep_file refused_value 'grid: {duration_s: [1, -2]}')
expect_bad_input sweep_refused_value "$f" "grid.duration_s" sweep "$f"
f=$(sweep_file empty_grid 'grid: {}')
expect_bad_input sweep_empty_grid "$f" "grid" sweep "$f"
f=$(sweep_file empty_values 'grid: {duration_s: []}')
expect_bad_input sweep_empty_values "$f" "grid.duration_s" sweep "$f"
f=$(sweep_file grid_and_points $'grid: {duration_s: [1]}\npoints: [{duration_s: 2}]')
expect_bad_input sweep_grid_and_points "$f" "grid" sweep "$f"
f=$(sweep_file points_differ $'points: [{duration_s: 1}, {seeds: 2}]')
expect_bad_input sweep_points_differ "$f" "points[1]" sweep "$f"
f=$(sweep_file objective $'grid: {duration_s: [1]}\nobjectives: [{metric: no_such_metric, better: lower}]')
expect_bad_input sweep_objective_metric "$f" "objectives[0].metric" sweep "$f"
f=$(sweep_file ci_seeds $'seeds: 2\nci_seeds: 3\ngrid: {duration_s: [1]}')
expect_bad_input sweep_ci_seeds "$f" "ci_seeds" sweep "$f"
printf 'kind: sweep\nname: test/bad_sweep\nscenario: no_such.yaml\ngrid: {duration_s: [1]}\n' >"$scratch/sweep_missing.yaml"
expect_bad_input sweep_missing_scenario "$scratch/sweep_missing.yaml" "scenario" sweep "$scratch/sweep_missing.yaml"

if [[ $failures -gt 0 ]]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all bad-input cases behave"
