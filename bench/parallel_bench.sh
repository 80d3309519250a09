#!/usr/bin/env bash
# Wall time of one closed-loop scenario run in one process and with --jobs 2, and the parallel efficiency
# t_seq / (2 t_par) (1.0: two workers halve the time). Not a test: it prints a table. Both runs must give the
# same numbers; the script checks that the seeded metrics agree.
#   usage: bench/parallel_bench.sh TESTBED [SCENARIO.yaml [testbed run options...]]
#   default: scenarios/furniture/two_chairs_swap.yaml --ci (4 seeds of 45 s)
set -eu
testbed=${1:?usage: parallel_bench.sh TESTBED [SCENARIO.yaml [options...]]}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
scenario=${2:-$repo/scenarios/furniture/two_chairs_swap.yaml}
shift $(( $# >= 2 ? 2 : 1 ))
options=("$@")
[[ ${#options[@]} -eq 0 ]] && options=(--ci)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

now() { date +%s.%N; }
t0=$(now)
"$testbed" run "$scenario" "${options[@]}" --out "$out/seq" >"$out/seq.txt" 2>&1 || true
t1=$(now)
"$testbed" run "$scenario" "${options[@]}" --jobs 2 --out "$out/par" >"$out/par.txt" 2>&1 || true
t2=$(now)
[[ -f "$out/seq/summary.json" && -f "$out/par/summary.json" ]] || { tail "$out/seq.txt" "$out/par.txt"; exit 1; }
/usr/bin/python3 - "$out" "$t0" "$t1" "$t2" "$scenario" "$(nproc)" <<'PY'
import json, sys
out, t0, t1, t2, scenario, cores = sys.argv[1], *map(float, sys.argv[2:5]), sys.argv[5], sys.argv[6]
seq, par = (json.load(open(f"{out}/{r}/summary.json")) for r in ("seq", "par"))
wall = lambda k: k.startswith("timing_") or k == "real_time_factor"
same = {k: v for k, v in seq["metrics"].items() if not wall(k)} == {k: v for k, v in par["metrics"].items() if not wall(k)}
t_seq, t_par = t1 - t0, t2 - t1
print(f"scenario {seq['scenario']}  seeds {seq['seeds']}  cores {cores}")
print(f"{'run':<12} {'wall_s':>9}")
print(f"{'sequential':<12} {t_seq:9.1f}")
print(f"{'--jobs 2':<12} {t_par:9.1f}")
print(f"speed-up {t_seq / t_par:.2f}  parallel efficiency t_seq / (2 t_par) = {t_seq / (2 * t_par):.2f}")
print("seeded metrics identical:", same)
sys.exit(0 if same else 1)
PY
