#!/usr/bin/env bash
# Installs the Debian 12 packages the testbed needs (only the missing ones), then configures and builds.
# Used by scripts/run_suite.sh and scripts/run_tests.sh; safe to run again (a no-op when all is in place).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config git
  libmujoco-dev libosmesa6-dev libtinyxml2-dev
  libeigen3-dev libopencv-dev libopencv-contrib-dev libpcl-dev libceres-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libbullet-dev
  python3 python3-yaml   # the CLI tests read summary.json and the Kubernetes manifests with Debian's python3
  python3-torch python3-onnx python3-numpy python3-pil  # training the learned detectors (scripts/train/)
  slurm-wlm munge        # the Slurm job-array test starts a private single-node cluster (tests/scenarios/cluster_slurm_test.sh)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

BUILD_DIR="${BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
