#!/usr/bin/env bash
# Runs every test: unit tests (fast, no DDS) in parallel, then system tests (real processes over
# DDS, each in a private network namespace; needs root) one at a time.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
ctest --test-dir "$build" --output-on-failure -j "${SWARM_JOBS:-2}" "$@"
