#!/usr/bin/env bash
# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (issue 10): installs the
# Debian packages it needs (when missing; needs root), builds only the unit test binaries into
# build-asan/ (or $SWARM_ASAN_BUILD_DIR) with -DSWARM_SANITIZE=ON, and runs the tests labelled
# `unit` (no DDS processes, no root). Any finding (a bad read or write, a leak, undefined
# behaviour) aborts the test that made it, and the script fails.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SWARM_ASAN_BUILD_DIR:-$here/build-asan}

# launch/build.sh's build dependencies, and GCC's sanitizer runtimes.
packages=(build-essential cmake ninja-build pkg-config ccache
          libfastrtps-dev libfastcdr-dev fastddsgen
          libeigen3-dev libyaml-cpp-dev libssl-dev libgtest-dev libwebsocketpp-dev libasio-dev
          clang-format
          libasan8 libubsan1)
# shellcheck source=launch/packages.sh
source "$here/launch/packages.sh"
ensure_packages test-sanitized.sh "${packages[@]}"

# halt_on_error: the first finding ends the process (UBSan is built with
# -fno-sanitize-recover=undefined, so it aborts too). detect_leaks: the unit tests start no DDS
# participant, so every leak is ours. Test binaries also run at build time (gtest discovery),
# so the options apply there too.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

# -O1 -g1 (line tables: enough for the reports' stack traces) instead of RelWithDebInfo's -O2 -g:
# half the compile time of the instrumented code (sync_node_test.cpp: 16 s instead of 33 s).
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="${SWARM_ASAN_OPT:--O1 -g1}" -DSWARM_SANITIZE=ON
cmake --build "$build" -j "${SWARM_JOBS:-2}" --target unit_tests
ctest --test-dir "$build" --output-on-failure -j "${SWARM_JOBS:-2}" -L unit "$@"
