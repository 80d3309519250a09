#!/usr/bin/env bash
# All tests: unit tests per module and the scenarios as regression tests (CI seed counts, same criteria).
# Ends with the slowest tests and the sum of all test times, so the CI budget stays visible.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/setup.sh
built=$(date +%s)
cd "${BUILD_DIR:-build}"
log=Testing/ctest_times.log
mkdir -p Testing
# In parallel, one test per core: the scenario tests render with OSMesa and still gain 1.5x on 2 cores. The
# tests keep ctest's order (no costs on a fresh clone); on 2 cores they packed to within 3 % of half their summed time
# (2026-12-18: 516 s for 1008 s of tests).
status=0
ctest --output-on-failure --timeout 1500 -j"$(nproc)" "$@" | tee "$log" || status=$?
end=$(date +%s)
echo
echo "slowest tests (s):"
# awk, not head: head would close the pipe early, and sort's SIGPIPE would end this script with 141 under pipefail
# (seen in the chroot CI with 810 tests), whatever the tests did.
grep -E '^ *[0-9]+/[0-9]+ Test +#' "$log" | sed -E 's/^.*Test +#[0-9]+: ([^ ]+) .* ([0-9.]+) sec$/\2 \1/' |
  sort -rn | awk 'NR <= 15 {printf "  %8.1f  %s\n", $1, $2}'
grep -E '^ *[0-9]+/[0-9]+ Test +#' "$log" | sed -E 's/^.* ([0-9.]+) sec$/\1/' |
  awk -v n="$(nproc)" '{s += $1} END {printf "sum of test times %.0f s on %d cores\n", s, n}'
echo "setup and build $((built - start)) s, tests $((end - built)) s, all $((end - start)) s"
exit "$status"
