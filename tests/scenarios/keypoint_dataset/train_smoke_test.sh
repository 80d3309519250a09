#!/usr/bin/env bash
# scripts/train/train_keypoints.py end to end on a tiny set: the training set's CI images are rendered, one epoch is
# trained and exported, and the held-out evaluation loads the new ONNX in C++ and scores it. Checks the files the
# script promises (ONNX, model card with how it was made, training log) and that evaluation ran (pck_chair in the
# summary). The tiny network is not expected to be any good: only the pipeline is under test.
#   usage: train_smoke_test.sh TESTBED_EXECUTABLE SCRATCH_DIR
set -euo pipefail
testbed=${1:?usage}
scratch=${2:?usage}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
rm -rf "$scratch"
mkdir -p "$scratch"

"$testbed" run "$repo/scenarios/keypoint_dataset/furniture_train.yaml" --ci --out "$scratch/data" >/dev/null 2>&1
/usr/bin/python3 "$repo/scripts/train/train_keypoints.py" --data "$scratch/data" --out "$scratch/model/tiny" \
  --epochs 1 --batch 4 >"$scratch/train.txt"
for f in tiny.onnx tiny.json tiny.train_log.txt; do
  [[ -s $scratch/model/$f ]] || { echo "FAIL: $f not written"; exit 1; }
done
/usr/bin/python3 - "$scratch/model/tiny.json" <<'PY'
import json, sys
card = json.load(open(sys.argv[1]))
assert card["format"] == "testbed-keypoint-centernet-1", card["format"]
assert [c["name"] for c in card["classes"]] == ["chair", "sofa", "table"], card["classes"]
t = card["training"]
assert "train_keypoints.py" in t["command"] and t["seed"] == 1 and t["epochs"] == 1 and t["images"] == 8, t
assert t["data"][0]["images"] == "1..8", t["data"]
PY
grep -q "^epoch 1/1: " "$scratch/model/tiny.train_log.txt" || { echo "FAIL: no epoch line in the log"; exit 1; }

sed "s#\.\./\.\./models/detectors/furniture_keypoints.json#$scratch/model/tiny.json#; s#\.\./\.\./#$repo/#g" \
  "$repo/scenarios/keypoint_dataset/furniture_heldout.yaml" >"$scratch/heldout.yaml"
set +e
"$testbed" run "$scratch/heldout.yaml" --seeds 3 --out "$scratch/eval" >/dev/null 2>"$scratch/eval.txt"
rc=$?
set -e
# 0 or 1 (criteria met or not); anything else is a crash or a rejected model
[[ $rc -le 1 ]] || { echo "FAIL: evaluation exited $rc"; cat "$scratch/eval.txt"; exit 1; }
/usr/bin/python3 -c "
import json, sys
m = json.load(open('$scratch/eval/summary.json'))['metrics']
assert 'pck_chair' in m and 'oks_ap_chair' in m, sorted(m)
print('evaluated the tiny model: pck_chair', m['pck_chair'])
"
echo "training pipeline works"
