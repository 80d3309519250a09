#!/usr/bin/env bash
# Wall time of one closed-loop scenario run in one process and with --jobs 2, and the parallel efficiency
# t_seq / (2 t_par) (1.0: two workers halve the time). Not a test: it prints a table. Both runs must give the
# same numbers; the script checks that the seeded metrics agree. A sweep file (kind: sweep) runs as `testbed sweep`,
# and every point's seeded metrics must agree.
#   usage: bench/parallel_bench.sh TESTBED [SCENARIO.yaml | SWEEP.yaml [testbed run/sweep options...]]
#   default: scenarios/furniture/two_chairs_swap.yaml --ci (4 seeds of 45 s)
#   e.g. bench/parallel_bench.sh build/testbed scenarios/furniture/sweeps/two_chairs_swap_speed.yaml --log-level info
set -eu
testbed=${1:?usage: parallel_bench.sh TESTBED [SCENARIO.yaml [options...]]}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
scenario=${2:-$repo/scenarios/furniture/two_chairs_swap.yaml}
shift $(( $# >= 2 ? 2 : 1 ))
options=("$@")
[[ ${#options[@]} -eq 0 ]] && options=(--ci)
sub=run
result=summary.json
if grep -qE '^kind: *sweep *$' "$scenario"; then sub=sweep; result=sweep.json; fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

now() { date +%s.%N; }
t0=$(now)
"$testbed" $sub "$scenario" "${options[@]}" --out "$out/seq" >"$out/seq.txt" 2>&1 || true
t1=$(now)
"$testbed" $sub "$scenario" "${options[@]}" --jobs 2 --out "$out/par" >"$out/par.txt" 2>&1 || true
t2=$(now)
[[ -f "$out/seq/$result" && -f "$out/par/$result" ]] || { tail "$out/seq.txt" "$out/par.txt"; exit 1; }
/usr/bin/python3 - "$out" "$t0" "$t1" "$t2" "$scenario" "$(nproc)" <<'PY'
import json, sys
out, t0, t1, t2, scenario, cores = sys.argv[1], *map(float, sys.argv[2:5]), sys.argv[5], sys.argv[6]
import os
sweep = os.path.exists(f"{out}/seq/sweep.json")
seq, par = (json.load(open(f"{out}/{r}/{'sweep' if sweep else 'summary'}.json")) for r in ("seq", "par"))
wall = lambda k: k.startswith("timing_") or k == "real_time_factor"
seeded = lambda m: {k: v for k, v in m.items() if not wall(k)}
if sweep:
    same = [seeded(p["metrics"]) for p in seq["points"]] == [seeded(p["metrics"]) for p in par["points"]]
    seq["scenario"] = f"{seq['sweep']} ({len(seq['points'])} points of {seq['scenario']})"
else:
    same = seeded(seq["metrics"]) == seeded(par["metrics"])
t_seq, t_par = t1 - t0, t2 - t1
print(f"scenario {seq['scenario']}  seeds {seq['seeds']}  cores {cores}")
print(f"{'run':<12} {'wall_s':>9}")
print(f"{'sequential':<12} {t_seq:9.1f}")
print(f"{'--jobs 2':<12} {t_par:9.1f}")
print(f"speed-up {t_seq / t_par:.2f}  parallel efficiency t_seq / (2 t_par) = {t_seq / (2 * t_par):.2f}")
print("seeded metrics identical:", same)
sys.exit(0 if same else 1)
PY
