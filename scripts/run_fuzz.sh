#!/usr/bin/env bash
# The libFuzzer harnesses of tests/fuzz (issue 13, item 5): installs clang-16 if missing, configures build-fuzz
# (-DTESTBED_FUZZ=ON: ASan + UBSan + libFuzzer), builds the harnesses and runs each for S seconds on its seeds, then
# prints executions, exec/s and findings per harness. A harness stops at its first finding; the input is saved under
# build-fuzz/findings/<harness>/ (replay: build-fuzz/fuzz/fuzz_<harness> FILE). Exit status 1 when any harness found one.
# Usage: scripts/run_fuzz.sh [--seconds S] [--no-build] [harness ...]    (default 20 s each, every harness)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=20
build_first=1
harnesses=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --no-build) build_first=0; shift ;;  # e.g. a second invocation beside a running one
    -h|--help) sed -n 2,6p "$0"; exit 0 ;;
    *) harnesses+=("$1"); shift ;;
  esac
done
all=(furniture_loader wheelchair_loader dataset_loader mobile_manipulator_loader keypoint_dataset_loader sweep_loader
     registry_dispatch run_record baseline_summary scene_compose)
[ ${#harnesses[@]} -eq 0 ] && harnesses=("${all[@]}")

if ! command -v clang++-16 >/dev/null || ! ls /usr/lib/llvm-16/lib/clang/16/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "== installing clang-16 (libFuzzer)"
  apt-get install -y clang-16 libclang-rt-16-dev llvm-16 >/dev/null ||
    { apt-get update >/dev/null && apt-get install -y clang-16 libclang-rt-16-dev llvm-16 >/dev/null; }
fi

build="${FUZZ_BUILD_DIR:-build-fuzz}"
if [ "$build_first" -eq 1 ] && [ ! -f "$build/CMakeCache.txt" ]; then
  # -O1 with assertions on (no NDEBUG): a broken invariant is a finding too.
  CC=clang-16 CXX=clang++-16 cmake -S . -B "$build" -DTESTBED_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" >/dev/null
fi
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
if [ "$build_first" -eq 1 ]; then
  echo "== building ${targets[*]}"
  cmake --build "$build" -j"$(nproc)" --target "${targets[@]}" >"$build/fuzz_build.log" 2>&1 ||
    { tail -40 "$build/fuzz_build.log"; exit 1; }
fi

# Seeds: the checked-in corpus (hand-made seeds and every regression input, replayed on each run) plus the shipped
# files the harness reads: the scenario files of its system, all of them for the registry, the rooms for scenes.
seed_dirs() {
  echo "tests/fuzz/corpus/$1"
  case "$1" in
    furniture_loader) echo scenarios/furniture ;;
    wheelchair_loader) echo scenarios/wheelchair ;;
    dataset_loader) echo scenarios/dataset_cell ;;
    mobile_manipulator_loader) echo scenarios/mobile_manipulator ;;
    keypoint_dataset_loader) echo scenarios/keypoint_dataset ;;
    sweep_loader) echo scenarios/furniture/sweeps ;;
    registry_dispatch) echo scenarios/furniture scenarios/wheelchair scenarios/dataset_cell scenarios/mobile_manipulator ;;
    scene_compose) echo scenes/living_room.xml scenes/dataset_cell.xml ;;
  esac
}

printf '\n%-28s %8s %12s %9s %8s  %s\n' harness seconds executions exec/s corpus findings
status=0
summary=()
for h in "${harnesses[@]}"; do
  work="$build/corpus/$h"        # what libFuzzer adds, kept between runs
  findings="$build/findings/$h"
  mkdir -p "$work" "$findings"
  seeds="$build/seeds/$h"        # only the seed files (YAML / XML / JSON), not the folders' CMakeLists or sources
  rm -rf "$seeds"; mkdir -p "$seeds"
  for d in $(seed_dirs "$h"); do
    [ -f "$d" ] && { cp "$d" "$seeds/"; continue; }
    find "$d" -maxdepth 1 -type f \( -name '*.yaml' -o -name '*.xml' -o -name '*.json' -o -name 'crash-*' \
      -o -name 'regression-*' \) -exec cp {} "$seeds/" \;
  done
  count_findings() { find "$findings" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l; }
  before=$(count_findings)
  log="$build/fuzz_$h.log"
  # The scene harness stays cheap: the two small rooms as seeds, inputs up to 8 KB (MuJoCo compiles the workshop's
  # meshes for seconds under ASan); its timeout is MuJoCo's compile time on a loaded machine, not a hang.
  limits=(-timeout=10)
  case "$h" in
    run_record|baseline_summary) dict=tests/fuzz/json.dict ;;
    scene_compose) dict=""; limits=(-timeout=60 -max_len=8192) ;;
    *) dict=tests/fuzz/yaml.dict ;;
  esac
  # rss: MuJoCo compiles of a fuzzed room may ask for large textures; 2 GB is far above any real scene.
  "$build/fuzz/fuzz_$h" -max_total_time="$seconds" "${limits[@]}" -rss_limit_mb=2048 -print_final_stats=1 \
    ${dict:+-dict=$dict} -artifact_prefix="$findings/" "$work" "$seeds" >"$log" 2>&1 || true
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  if [ -z "$execs" ]; then  # a crash skips the final stats: take the last progress line
    execs=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#' || true)
  fi
  new=$(( $(count_findings) - before ))
  what=$new
  if [ "$new" -gt 0 ]; then
    status=1
    what="$new: $(grep -m1 -E 'FUZZ FINDING|ERROR: (Address|Undefined|LeakSanitizer|libFuzzer)|runtime error' "$log" | cut -c1-150)"
  fi
  printf '%-28s %8s %12s %9s %8s  %s\n' "$h" "$seconds" "${execs:-?}" "${rate:-?}" "$(ls "$work" | wc -l)" "$what"
done

# Scratch folders of finished harness processes (a crash exit skips their atexit clean-up).
for d in /dev/shm/testbed-fuzz-*; do
  [ -d "$d" ] || continue
  pid="${d##*-}"
  kill -0 "$pid" 2>/dev/null || rm -rf "$d"
done
[ "$status" -eq 0 ] || echo "findings: see $build/findings/<harness>/ and $build/fuzz_<harness>.log"
exit "$status"
