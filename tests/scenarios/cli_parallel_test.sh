#!/usr/bin/env bash
# Sharding, merging and --jobs end to end on a tiny furniture scenario (4 seeds of 1 s, a 64 x 48 camera): shards
# 0/2 and 1/2 merged give the unsplit run's summary (metrics, intervals and criteria; wall-clock figures aside) and
# carry the seeds' trajectories over; a shard rerun skips its finished seeds without duplicating runs.jsonl; a merge
# missing a shard is bad input (exit 2 naming the seed); --jobs 2 gives the same summary as one process.
#   usage: cli_parallel_test.sh TESTBED_EXECUTABLE SCRATCH_DIR
set -u

testbed=${1:?usage: cli_parallel_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
scratch=${2:?usage: cli_parallel_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

rm -rf "$scratch"
mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd)
fail() { echo "FAIL: $*"; exit 1; }

source "$repo/tests/scenarios/test_support/tiny_furniture_scenario.sh"
tiny_furniture_scenario test/cli_parallel "$repo/scenes/living_room.xml" 4 0 >"$scratch/tiny.yaml"

"$testbed" run "$scratch/tiny.yaml" --out "$scratch/whole" >"$scratch/whole.txt" 2>&1 || fail "unsplit run exited $?"
for k in 0 1; do
  "$testbed" run "$scratch/tiny.yaml" --shard $k/2 --out "$scratch/shard$k" >"$scratch/shard$k.txt" 2>&1 \
    || { tail -5 "$scratch/shard$k.txt"; fail "shard $k/2 exited $?"; }
done
"$testbed" merge "$scratch/shard0" "$scratch/shard1" --out "$scratch/merged" >"$scratch/merged.txt" 2>&1 \
  || { tail -5 "$scratch/merged.txt"; fail "merge exited $?"; }

# A job array index that is not a number is bad input naming the variable, not a silent shard 0.
JOB_COMPLETION_INDEX=3a "$testbed" run "$scratch/tiny.yaml" --shard-from-env 2 --out "$scratch/bad_env" \
  >"$scratch/bad_env.txt" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "JOB_COMPLETION_INDEX=3a exited $code, expected 2"
grep -q "JOB_COMPLETION_INDEX='3a'" "$scratch/bad_env.txt" || fail "the error does not name the variable: $(cat "$scratch/bad_env.txt")"
[ ! -e "$scratch/bad_env" ] || fail "bad input left $scratch/bad_env behind"

# A rerun of a finished shard runs nothing and says so.
"$testbed" run "$scratch/tiny.yaml" --shard 0/2 --out "$scratch/shard0" >"$scratch/rerun.txt" 2>&1 || fail "shard rerun exited $?"
[[ $(grep -c "already done" "$scratch/rerun.txt") -eq 2 ]] || { cat "$scratch/rerun.txt"; fail "the rerun did not skip seeds 1 and 3"; }
grep -q "(1/2) done" "$scratch/rerun.txt" && fail "the rerun ran a seed again"

# A merge without shard 1/2: exit 2, one line naming the missing seed.
"$testbed" merge "$scratch/shard0" --out "$scratch/half" >"$scratch/half.txt" 2>"$scratch/half.err"
rc=$?
[[ $rc -eq 2 ]] || fail "a merge missing a shard exited $rc, expected 2"
[[ $(wc -l <"$scratch/half.err") -eq 1 ]] && grep -q "seed 2 is missing" "$scratch/half.err" || { cat "$scratch/half.err"; fail "no one-line error naming seed 2"; }
[[ -e "$scratch/half" ]] && fail "a refused merge left an output folder"

# Another file's shard into the same folder: bad input naming the manifest and the field.
sed 's/duration_s: 1/duration_s: 2/' "$scratch/tiny.yaml" >"$scratch/other.yaml"
"$testbed" run "$scratch/other.yaml" --shard 0/2 --out "$scratch/shard0" >/dev/null 2>"$scratch/other.err"
rc=$?
[[ $rc -eq 2 ]] && grep -q "shard0/manifest.json: file_hash" "$scratch/other.err" || { cat "$scratch/other.err"; fail "a mismatching manifest exited $rc"; }

"$testbed" run "$scratch/tiny.yaml" --jobs 2 --out "$scratch/jobs2" >"$scratch/jobs2.txt" 2>&1 \
  || { tail -5 "$scratch/jobs2.txt"; fail "--jobs 2 exited $?"; }
grep -q "\[shard 1/2 test/cli_parallel\] seed 2" "$scratch/jobs2.txt" || fail "no progress line of worker 1 streamed"
[[ -e "$scratch/jobs2/shards" || -e "$scratch/jobs2.partial" ]] && fail "--jobs left its shards behind"

/usr/bin/python3 - "$scratch" <<'PY' || exit 1
import json, sys, os
d = sys.argv[1]
# Wall-clock metrics (timings, real-time factor) differ from run to run; everything else must not.
wall = lambda k: k.startswith("timing_") or k == "real_time_factor"
def comparable(run):
    s = json.load(open(f"{d}/{run}/summary.json"))
    return {"metrics": {k: v for k, v in s["metrics"].items() if not wall(k)},
            "intervals": {k: v for k, v in s["intervals"].items() if not wall(k)},
            "criteria": s["criteria"], "passed": s["passed"], "seeds": s["seeds"], "flaky": s["flaky"],
            "scenario_file": s["scenario_file"]}
whole = comparable("whole")
assert whole["seeds"] == [1, 2, 3, 4], whole["seeds"]
for run in ("merged", "jobs2"):
    other = comparable(run)
    assert other == whole, (run, {k: (whole[k], other[k]) for k in whole if whole[k] != other[k]})
    seeds = [json.loads(l)["seed"] for l in open(f"{d}/{run}/runs.jsonl")]
    assert seeds == [1, 2, 3, 4], (run, seeds)
    for s in (1, 2, 3, 4):
        assert os.path.exists(f"{d}/{run}/trajectories/seed{s}_chair_gt.tum") or \
            any(f.startswith(f"seed{s}_") for f in os.listdir(f"{d}/{run}/trajectories")), (run, s)
        assert os.path.exists(f"{d}/{run}/seeds/{s}.json"), (run, s)
    assert os.path.exists(f"{d}/{run}/report.html"), run
# The trajectories of the merged runs are the unsplit run's, byte for byte.
for f in os.listdir(f"{d}/whole/trajectories"):
    for run in ("merged", "jobs2"):
        assert open(f"{d}/whole/trajectories/{f}").read() == open(f"{d}/{run}/trajectories/{f}").read(), (run, f)
shard = [json.loads(l)["seed"] for l in open(f"{d}/shard0/runs.jsonl")]
assert shard == [1, 3], shard
m = json.load(open(f"{d}/shard1/manifest.json"))
assert m["slice"] == [2, 4] and m["seeds"] == [1, 2, 3, 4] and m["done"] is True and m["shards"] == 2, m
print("merged and --jobs 2 summaries equal the unsplit run's:", {k: v for k, v in whole["metrics"].items()})
PY
echo "shards, merge and --jobs behave"
