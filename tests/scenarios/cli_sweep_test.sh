#!/usr/bin/env bash
# `testbed sweep` end to end on a tiny furniture scenario (issue 12 item 1): a 2 x 2 grid (a field the file sets and
# one it leaves at its default), one seed a point. Checks that
#   - the sweep exits 1 (one criterion threshold per point is swept, so two points fail) and writes sweep.json,
#     sweep.csv, junit.xml, sweep.html and a complete run folder per point with its resolved scenario.yaml;
#   - each point is a normal run: its recorded command, run alone, gives the same metrics;
#   - --jobs 2 gives the same sweep.json metrics as one process;
#   - an interrupted sweep resumes: points it finished are kept, not rerun, and the result is the same.
#   usage: cli_sweep_test.sh TESTBED_EXECUTABLE SCRATCH_DIR
set -u
testbed=${1:?usage: cli_sweep_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
scratch=${2:?usage: cli_sweep_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
testbed=$(cd "$(dirname "$testbed")" && pwd)/$(basename "$testbed")
py=/usr/bin/python3
rm -rf "$scratch" && mkdir -p "$scratch" && scratch=$(cd "$scratch" && pwd)
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

source "$repo/tests/scenarios/test_support/tiny_furniture_scenario.sh"
tiny_furniture_scenario test/sweep_scenario "$repo/scenes/living_room.xml" 3 0.9 >"$scratch/scenario.yaml"
cat >"$scratch/sweep.yaml" <<EOF_YAML
kind: sweep
name: test/tiny_sweep
scenario: scenario.yaml
seeds: 1
grid:
  criteria[0].threshold: [0.0, 0.9]
  control.params.linear_speed_mps: [0.2, 0.4]
objectives:
  - {metric: steady_state_translation_m, better: lower}
EOF_YAML

"$testbed" sweep "$scratch/sweep.yaml" --out "$scratch/seq" >"$scratch/seq.log" 2>&1
rc=$?
[[ $rc -eq 1 ]] || fail "sequential sweep exit $rc, expected 1 (two points fail their threshold)"
for f in sweep.json sweep.csv junit.xml sweep.html; do [[ -s $scratch/seq/$f ]] || fail "no $f"; done
for p in 000 001 002 003; do
  for f in summary.json runs.jsonl junit.xml scenario.yaml report.html; do
    [[ -s $scratch/seq/points/$p/$f ]] || fail "point $p has no $f"
  done
done
grep -q "point 4/4" "$scratch/seq.log" || fail "no progress line for point 4/4"

# The point's own command, run alone (from the sweep file's folder, as recorded), gives the same metrics.
cmd=$($py -c "import json,sys; print(json.load(open(sys.argv[1]))['points'][3]['command'])" "$scratch/seq/sweep.json")
(cd "$scratch" && eval "\"$testbed\" ${cmd#testbed } --out \"$scratch/alone\"") >"$scratch/alone.log" 2>&1
$py - "$scratch" <<'PY' || fail "sweep.json / the points disagree (see above)"
import csv, json, sys
d = sys.argv[1]
sweep = json.load(open(d + "/seq/sweep.json"))
ok = True
def check(cond, what):
    global ok
    if not cond:
        print("  " + what); ok = False
points = sweep["points"]
check(len(points) == 4, "4 points, got %d" % len(points))
check([p["values"]["criteria[0].threshold"] for p in points] == [0.0, 0.0, 0.9, 0.9], "grid order")
check([p["values"]["control.params.linear_speed_mps"] for p in points] == [0.2, 0.4, 0.2, 0.4], "grid order")
check([p["passed"] for p in points] == [True, True, False, False], "verdicts %s" % [p["passed"] for p in points])
alone = json.load(open(d + "/alone/summary.json"))
check(alone["metrics"] == points[3]["metrics"], "point 3 alone: other metrics")
check(alone["command"].startswith(d) or "--set" in alone["command"], "command recorded")
for i, p in enumerate(points):
    s = json.load(open(d + "/seq/" + p["dir"] + "/summary.json"))
    check(s["metrics"] == p["metrics"], "point %d: sweep.json differs from its summary.json" % i)
resolved = open(d + "/seq/points/003/scenario.yaml").read()
check("linear_speed_mps: 0.4" in resolved and "threshold: 0.9" in resolved, "resolved scenario.yaml of point 3")
rows = list(csv.DictReader(open(d + "/seq/sweep.csv")))
check(len(rows) == 4 and rows[3]["passed"] == "false" and rows[0]["control.params.linear_speed_mps"] == "0.2", "sweep.csv rows")
best = {b["metric"]: b for b in sweep["best"]}
check(set(best) >= {"success_rate", "steady_state_translation_m"}, "best: %s" % sorted(best))
st = [p["metrics"]["steady_state_translation_m"] for p in points]
check(best["steady_state_translation_m"]["value"] == min(st), "best steady_state_translation_m is the minimum")
junit = open(d + "/seq/junit.xml").read()
check('tests="4" failures="2"' in junit, "junit counts")
sys.exit(0 if ok else 1)
PY

"$testbed" sweep "$scratch/sweep.yaml" --jobs 2 --out "$scratch/par" >"$scratch/par.log" 2>&1
rc=$?
[[ $rc -eq 1 ]] || fail "parallel sweep exit $rc, expected 1"

# An interrupted sweep: the staging folder with points 0 and 1 finished (as a killed run leaves it).
mkdir -p "$scratch/res.partial/points"
cp -r "$scratch/seq/points/000" "$scratch/seq/points/001" "$scratch/res.partial/points/"
cp -r "$scratch/seq/points/001" "$scratch/res.partial/points/007"  # a point of another, larger grid: not kept
"$testbed" sweep "$scratch/sweep.yaml" --out "$scratch/res" >"$scratch/res.log" 2>&1
rc=$?
[[ $rc -eq 1 ]] || fail "resumed sweep exit $rc, expected 1"
[[ $(grep -c "kept from an earlier run" "$scratch/res.log") -eq 2 ]] || fail "resumed sweep did not keep points 0 and 1"
[[ ! -e $scratch/res.partial ]] || fail "res.partial left behind"
[[ ! -e $scratch/res/points/007 ]] || fail "a point folder of another grid was kept"

$py - "$scratch" <<'PY' || fail "parallel or resumed sweep differs from the sequential one"
import json, sys
d = sys.argv[1]
ref = [p["metrics"] for p in json.load(open(d + "/seq/sweep.json"))["points"]]
for run in ("par", "res"):
    got = [p["metrics"] for p in json.load(open(d + "/" + run + "/sweep.json"))["points"]]
    if got != ref:
        print("  %s: metrics differ from the sequential sweep" % run); sys.exit(1)
PY

if [[ $failures -gt 0 ]]; then
  echo "$failures check(s) failed; logs in $scratch"
  exit 1
fi
echo "sweep: grid, points as normal runs, --jobs 2 and resume all agree"
