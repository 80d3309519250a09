#!/usr/bin/env bash
# Replay bundles (issue 12 item 6, first part): a run writes failures/seed_<K>/ for each seed whose own numbers miss a
# criterion, and none for a seed that meets them; the bundle's replay.sh reproduces that seed's numbers exactly, also
# with --set overrides and from a --jobs 2 run.
#   usage: cli_replay_bundle_test.sh TESTBED_EXECUTABLE SCRATCH_DIR
set -u
testbed=${1:?usage: cli_replay_bundle_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
scratch=${2:?usage: cli_replay_bundle_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
testbed=$(cd "$(dirname "$testbed")" && pwd)/$(basename "$testbed")
rm -rf "$scratch" && mkdir -p "$scratch/bin" && scratch=$(cd "$scratch" && pwd)
ln -s "$testbed" "$scratch/bin/testbed"  # replay.sh calls `testbed`
export PATH="$scratch/bin:$PATH"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

source "$repo/tests/scenarios/test_support/tiny_furniture_scenario.sh"
tiny_furniture_scenario test/bundles "$repo/scenes/living_room.xml" 2 0.9 >"$scratch/failing.yaml"   # no seed succeeds
tiny_furniture_scenario test/bundles "$repo/scenes/living_room.xml" 2 0.0 >"$scratch/passing.yaml"

testbed run "$scratch/passing.yaml" --out "$scratch/pass" >/dev/null 2>&1 || fail "passing run exit $?"
[[ ! -e $scratch/pass/failures ]] || fail "a passing run wrote replay bundles"

testbed run "$scratch/failing.yaml" --set control.params.linear_speed_mps=0.2 --jobs 2 --out "$scratch/fail" \
  >/dev/null 2>&1
[[ $? -eq 1 ]] || fail "failing run did not exit 1"
for k in 1 2; do
  for f in bundle.json replay.sh scenario.yaml record.json; do
    [[ -s $scratch/fail/failures/seed_$k/$f ]] || fail "seed $k bundle has no $f"
  done
  sh "$scratch/fail/failures/seed_$k/replay.sh" "$scratch/replay_$k" >/dev/null 2>&1
  [[ -f $scratch/replay_$k/summary.json ]] || fail "replay.sh of seed $k wrote no run"
done
/usr/bin/python3 - "$scratch" <<'PY' || fail "bundles or replays disagree (above)"
import json, sys
d = sys.argv[1]
ok = True
seeded = lambda m: {k: v for k, v in m.items() if not (k.startswith("timing_") or k == "real_time_factor")}
runs = {json.loads(l)["seed"]: json.loads(l) for l in open(d + "/fail/runs.jsonl")}
for k in (1, 2):
    b = json.load(open(f"{d}/fail/failures/seed_{k}/bundle.json"))
    rec = json.load(open(f"{d}/fail/failures/seed_{k}/record.json"))
    replay = json.loads(open(f"{d}/replay_{k}/runs.jsonl").readline())
    checks = [
        (b["seed"] == k, "seed"),
        ([c["metric"] for c in b["missed_criteria"]] == ["success_rate"], "missed criteria %s" % b["missed_criteria"]),
        ("--set control.params.linear_speed_mps=0.2" in b["command"] and f"--seed {k}" in b["command"], "command"),
        (b["overrides"] == ["control.params.linear_speed_mps=0.2"], "overrides"),
        (b["build"].get("mujoco") and b["build"].get("opencv"), "library versions"),
        (rec["record"]["metrics"] == runs[k]["metrics"], "record.json is the run's record"),
        ("trajectories" in json.dumps(rec.get("result", {})) or rec.get("result"), "the saved result"),
        (seeded(replay["metrics"]) == seeded(runs[k]["metrics"]), "replay.sh reproduced other metrics"),
        (replay["frames_hash"] == runs[k]["frames_hash"], "replay.sh rendered other frames"),
    ]
    for good, what in checks:
        if not good:
            print(f"  seed {k}: {what}"); ok = False
    if "linear_speed_mps: 0.2" not in open(f"{d}/fail/failures/seed_{k}/scenario.yaml").read():
        print(f"  seed {k}: scenario.yaml without the override"); ok = False
sys.exit(0 if ok else 1)
PY

if [[ $failures -gt 0 ]]; then echo "$failures check(s) failed; logs in $scratch"; exit 1; fi
echo "replay bundles: written for failing seeds only, and replay.sh reproduces them"
