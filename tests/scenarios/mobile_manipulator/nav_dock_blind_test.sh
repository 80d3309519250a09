#!/usr/bin/env bash
# The avoidance in aimm/nav_dock is its obstacle sensing's doing: the shipped scenario with the torso camera blinded (no
# cell ever holds enough pixels to count as an obstacle) and the lasers' marking off (they still localise; navigation
# timeout 30 s, seed 1 arrives in 18 s when it sees) must fail its criteria on a seed whose route the obstacles block,
# by touching an obstacle or by not arriving, while the shipped scenario passes on the same seed (the regression test).
#   usage: nav_dock_blind_test.sh TESTBED_EXECUTABLE SCRATCH_DIR
set -u
testbed=${1:?usage: nav_dock_blind_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
scratch=${2:?usage: nav_dock_blind_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
rm -rf "$scratch"
mkdir -p "$scratch"
# The scenario beside the shipped one, so that its relative scene path still resolves; removed on exit.
blind="$repo/scenarios/mobile_manipulator/.nav_dock_blind_$$.yaml"
trap 'rm -f "$blind"' EXIT
sed -e 's/^name: aimm\/nav_dock$/name: aimm\/nav_dock_blind/' \
    -e 's/^\(    min_points_per_cell:\) 3$/\1 1000000/' \
    -e 's/^\(  timeout_s:\) 120$/\1 30/' \
    -e 's/^\(    laser_max_range_m:\) 3.0\(.*\)$/\1 0\2/' \
    "$repo/scenarios/mobile_manipulator/nav_dock.yaml" > "$blind"
if ! grep -q "min_points_per_cell: 1000000" "$blind" || ! grep -q "laser_max_range_m: 0 " "$blind"; then
  echo "FAIL: could not blind the obstacle sensing (nav_dock.yaml's obstacle_camera.min_points_per_cell or laser_max_range_m changed?)"
  exit 1
fi
"$testbed" run "$blind" --seed 1 --out "$scratch/out" > "$scratch/log" 2>&1
rc=$?
if [ "$rc" -ne 1 ]; then
  echo "FAIL: the blinded run exited with $rc (expected 1: criteria failed)"
  tail -5 "$scratch/log"
  exit 1
fi
# Why it failed: the obstacles were placed, never marked, and the base touched one or did not get through.
/usr/bin/python3 - "$scratch/out/runs.jsonl" <<'PY' || exit 1
import json, sys
run = json.loads(open(sys.argv[1]).readline())
m = run["metrics"]
print("blinded seed 1:", {k: m.get(k) for k in ("nav_obstacles_placed", "nav_replans", "nav_collision_frames", "nav_success",
                                                 "unmapped_obstacle_clearance_m")})
assert m["nav_obstacles_placed"] >= 1, "no obstacle placed"
assert m["nav_replans"] == 0, "a blind camera cannot have caused a replan"
assert m["nav_collision_frames"] > 0 or m["nav_success"] < 0.5, "the blind robot got through untouched"
PY
# Where they stood: each footprint's centre within max_lateral_offset_m (0.3) of the route they were placed on, and
# 2.5 m or more from its start and end (min_from_start_m, min_from_goal_m): the placement does what the file says.
/usr/bin/python3 - "$scratch/out/aimm.json" <<'PY' || exit 1
import json, math, sys
seed = json.load(open(sys.argv[1]))["seeds"][0]
route = seed["obstacle_route"]
assert len(route) >= 2 and seed["obstacles"], "no route or no obstacle in the report"
def seg_dist(p, a, b):
    ab = (b[0] - a[0], b[1] - a[1]); L2 = ab[0] ** 2 + ab[1] ** 2
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / L2))
    return math.hypot(p[0] - a[0] - t * ab[0], p[1] - a[1] - t * ab[1])
for o in seed["obstacles"]:
    c = [sum(q[0] for q in o["corners"]) / 4, sum(q[1] for q in o["corners"]) / 4]
    d = min(seg_dist(c, route[i], route[i + 1]) for i in range(len(route) - 1))
    print(f"{o['model']}: centre {d:.3f} m off the route")
    assert d <= 0.3 + 1e-6, f"{o['model']} stands {d:.3f} m off its route"
    for end in (route[0], route[-1]):
        assert math.hypot(c[0] - end[0], c[1] - end[1]) >= 2.5, f"{o['model']} too close to the route's end"
PY
echo "PASS"
