#!/usr/bin/env bash
# All tests: unit tests per module and the scenarios as regression tests (CI seed counts, same criteria).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd "${BUILD_DIR:-build}"
# In parallel, one test per core: the scenario tests render with OSMesa and still gain 1.5x on 2 cores.
ctest --output-on-failure --timeout 1500 -j"$(nproc)" "$@"
