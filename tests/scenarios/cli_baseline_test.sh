#!/usr/bin/env bash
# `testbed run FILE --baseline SUMMARY.json` end to end on a tiny furniture scenario (1 s, 64x48 camera): a run against
# its own summary marks every metric "unchanged" (same numbers, p = 1) and exits as the baseline did; against a
# baseline where every seed succeeded, the same run is a significant regression: a failing junit testcase
# "regression: success_rate" and exit code 1 although every criterion holds.
#   usage: cli_baseline_test.sh TESTBED_EXECUTABLE SCRATCH_DIR
set -u

testbed=${1:?usage: cli_baseline_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
scratch=${2:?usage: cli_baseline_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

rm -rf "$scratch"
mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd)

# The goal is 0.5 m away and the run lasts 1 s: no seed succeeds, and `success_rate >= 0` holds anyway.
source "$repo/tests/scenarios/test_support/tiny_furniture_scenario.sh"
tiny_furniture_scenario test/cli_baseline "$repo/scenes/living_room.xml" 4 0 >"$scratch/tiny.yaml"

"$testbed" run "$scratch/tiny.yaml" --out "$scratch/first" >"$scratch/first.txt" 2>&1
rc_first=$?
[[ $rc_first -eq 0 ]] || { echo "FAIL: first run exited $rc_first"; tail -5 "$scratch/first.txt"; exit 1; }

"$testbed" run "$scratch/tiny.yaml" --out "$scratch/again" --baseline "$scratch/first/summary.json" \
  >"$scratch/again.txt" 2>&1
rc_again=$?
[[ $rc_again -eq 0 ]] || { echo "FAIL: run against its own summary exited $rc_again"; tail -5 "$scratch/again.txt"; exit 1; }
grep -q "^baseline $scratch/first/summary.json" "$scratch/again.txt" || { echo "FAIL: no baseline table printed"; exit 1; }

# A baseline where 50 of 50 seeds succeeded: 0 of 4 now is worse (Fisher p ~ 3e-6).
/usr/bin/python3 - "$scratch" <<'PY' || exit 1
import json, sys
d = sys.argv[1]
first = json.load(open(d + "/first/summary.json"))
again = json.load(open(d + "/again/summary.json"))
# Wall-clock metrics (timings, real-time factor) differ from run to run; everything else must not.
seeded = lambda m: {k: v for k, v in m.items() if not k.startswith("timing_") and k != "real_time_factor"}
assert seeded(first["metrics"]) == seeded(again["metrics"]), "the same command gave other numbers"
iv = first["intervals"]
print("intervals of the first run:", {k: (v["method"], v["n"], round(v["low"], 4), round(v["high"], 4)) for k, v in iv.items()})
assert iv["success_rate"]["method"] == "wilson" and iv["success_rate"]["successes"] == 0, iv["success_rate"]
assert iv["runs_completed"]["successes"] == 4, iv["runs_completed"]
assert "timing_render_ms" not in iv and "real_time_factor" not in iv, "wall-clock metrics got an interval"
assert first["flaky"] is False, first["flaky"]
verdicts = again["baseline"]["metrics"]
assert set(verdicts) == set(iv), (sorted(verdicts), sorted(iv))
bad = {k: v for k, v in verdicts.items() if v["verdict"] != "unchanged" or v["p_value"] != 1}
assert not bad, bad
assert again["baseline"]["regressions"] == []
assert "regression:" not in open(d + "/again/junit.xml").read()
first["intervals"]["success_rate"].update(n=50, successes=50, mean=1.0, sd=0.0, low=0.93, high=1.0)
json.dump(first, open(d + "/all_succeeded.json", "w"))
PY

"$testbed" run "$scratch/tiny.yaml" --out "$scratch/worse" --baseline "$scratch/all_succeeded.json" \
  >"$scratch/worse.txt" 2>&1
rc_worse=$?
[[ $rc_worse -eq 1 ]] || { echo "FAIL: a significant regression exited $rc_worse, expected 1"; tail -5 "$scratch/worse.txt"; exit 1; }
/usr/bin/python3 - "$scratch" <<'PY' || exit 1
import json, sys
d = sys.argv[1]
worse = json.load(open(d + "/worse/summary.json"))
assert worse["passed"] is True, "the criterion should still hold"
v = worse["baseline"]["metrics"]["success_rate"]
assert v["verdict"] == "worse" and v["p_value"] < 1e-4, v
assert worse["baseline"]["regressions"] == ["success_rate"], worse["baseline"]["regressions"]
junit = open(d + "/worse/junit.xml").read()
assert 'name="regression: success_rate"' in junit and 'type="Regression"' in junit, junit
print("regression against the all-succeeded baseline: p =", v["p_value"])
PY
echo "baseline comparisons behave"
