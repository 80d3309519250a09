#!/usr/bin/env bash
# Every camera fault at a high level in every system that has them (issue 13 item 3): each run must end with a verdict
# (exit 0 or 1, summary.json written), none may crash or report an internal error, and the fault_* metrics must show
# what was injected. Faults are set with --set on shipped scenarios, shortened.
#   usage: cli_faults_test.sh TESTBED_EXECUTABLE SCRATCH_DIR
set -u
testbed=${1:?usage: cli_faults_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
scratch=${2:?usage: cli_faults_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
rm -rf "$scratch" && mkdir -p "$scratch"
failures=0
high='faults={frame_drop_rate: 0.6, latency_jitter_s: 0.5, depth_holes: {fraction: 0.3, blob_px: 30}, detector_outage: {rate_per_min: 30, duration_s: 1.0}}'

# run NAME SCENARIO ARGS...
run() {
  local name=$1 file=$2
  shift 2
  "$testbed" run "$repo/scenarios/$file" --seed 1 --set "$high" "$@" --out "$scratch/$name" >"$scratch/$name.log" 2>&1
  local rc=$?
  if [[ $rc -ne 0 && $rc -ne 1 ]]; then
    echo "FAIL [$name]: exit $rc, expected a verdict (0 or 1):"; tail -5 "$scratch/$name.log" | sed 's/^/    | /'
    failures=$((failures + 1))
    return
  fi
  /usr/bin/python3 - "$scratch/$name/summary.json" "$name" <<'PY' || failures=$((failures + 1))
import json, sys
s = json.load(open(sys.argv[1]))
m = s["metrics"]
want = {"fault_frames_dropped": 1, "fault_dropped_fraction": 0.3, "fault_detector_outage_s": 0.5,
        "fault_latency_jitter_mean_s": 0.05, "fault_depth_hole_fraction": 0.1}
bad = [f"{k} = {m.get(k)} (expected >= {v})" for k, v in want.items() if not (m.get(k) is not None and m[k] >= v)]
if bad:
    print(f"FAIL [{sys.argv[2]}]: " + "; ".join(bad)); sys.exit(1)
print(f"checked [{sys.argv[2]}]: verdict {'PASS' if s['passed'] else 'FAIL'}, " +
      ", ".join(f"{k} {m[k]:.3g}" for k in want))
PY
}

run furniture_closed_loop furniture/two_chairs_swap.yaml --set duration_s=8
run furniture_tracking furniture/track_occluded_chair.yaml --set duration_s=8
run wheelchair_scripted wheelchair/door_arc.yaml --set duration_s=8
run wheelchair_approach wheelchair/approach_door.yaml

if [[ $failures -gt 0 ]]; then echo "$failures check(s) failed; logs in $scratch"; exit 1; fi
echo "every fault at a high level: every run ended with a verdict"
