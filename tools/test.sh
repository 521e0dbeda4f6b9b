#!/usr/bin/env bash
# Builds gap8sim with warnings as errors (the ci preset) and runs every test: the GoogleTest unit
# tests and the GAP8 programs run on the simulator (ctest). Run tools/setup.sh first on a new machine.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset ci
cmake --build --preset ci
ctest --preset ci "$@"
