#!/usr/bin/env bash
# All tests: unit tests per module and the scenarios as regression tests (CI seed counts, same criteria).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd "${BUILD_DIR:-build}"
ctest --output-on-failure --timeout 1500 "$@"
