#!/usr/bin/env bash
# The main job: the default scenario suite on the built-in scenes, with a results table.
# Usage: scripts/run_suite.sh [--ci] [testbed suite options]   (results in out/suite/<scenario>/)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec "${BUILD_DIR:-build}/testbed" suite scenarios --out out/suite "$@"
