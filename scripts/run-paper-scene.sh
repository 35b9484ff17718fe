#!/usr/bin/env bash
# Sets up and builds spheroid, then runs the paper scene with the solid model
# (slow release; pass another .prm file to run that instead).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
prm=${1:-prm/paper-solid-slow-release.prm}
echo "Running $prm"
build/spheroid "$prm"
