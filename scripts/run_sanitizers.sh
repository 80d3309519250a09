#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer run of the unit tests that do not render (issue 13, item 6):
# configures build-sanitize (-DTESTBED_SANITIZE=ON, gcc), builds only the target sanitizer_tests (perception/,
# control/, the scenario core, the systems' loader tests: tests/CMakeLists.txt) and runs them with ctest. Any ASan or
# UBSan report fails its test (-fno-sanitize-recover=undefined, halt_on_error). Prints the build and run times.
# Usage: scripts/run_sanitizers.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${SANITIZE_BUILD_DIR:-build-sanitize}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  # -O1 with assertions on (no NDEBUG): fast enough to run, and a broken invariant still stops the test.
  cmake -S . -B "$build" -DTESTBED_SANITIZE=ON -DTESTBED_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" >/dev/null
fi
start=$(date +%s)
cmake --build "$build" -j"$(nproc)" --target sanitizer_tests
built=$(date +%s)
# detect_leaks: the libraries under test own everything through RAII; a leak is a finding like any other.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 \
  -R '^(perception|control|scenarios\.(core|furniture|wheelchair|dataset_cell|mobile_manipulator))\.' \
  -E '_NOT_BUILT' "$@" || status=$?
done_at=$(date +%s)
echo "sanitizers: build $((built - start)) s, tests $((done_at - built)) s on $(nproc) cores"
exit "$status"
