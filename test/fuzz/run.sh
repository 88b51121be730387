#!/usr/bin/env bash
# test/fuzz/run.sh [SECONDS] [TARGET ...]: installs what it needs (clang 14 and libFuzzer, when
# missing; needs root), builds the libFuzzer targets of test/fuzz into build-fuzz/ (or
# $SWARM_FUZZ_BUILD_DIR) and runs each (default: all) for SECONDS (default 60) on a scratch copy
# of its corpus, test/fuzz/corpus/TARGET/, which it never changes. Prints, per target, the
# executions, the coverage (edges `cov`, features `ft`) at the start and at the end, and the
# corpus size. Fails if a target crashes, breaks an invariant, leaks, times out (10 s on one
# input) or runs out of memory; the input that did it is kept in the scratch directory, whose
# path it prints (`build-fuzz/test/fuzz/fuzz_TARGET FILE` replays it).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${SWARM_FUZZ_BUILD_DIR:-$here/build-fuzz}
seconds=${1:-60}
[ $# -gt 0 ] && shift
all=(chain_codec chain_rules sync_node config_loader event_log json)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
case "$seconds" in '' | *[!0-9]*) echo "run.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;; esac
for t in "${targets[@]}"; do
    [ -d "$here/test/fuzz/corpus/$t" ] || { echo "run.sh: no target '$t' (targets: ${all[*]})" >&2; exit 2; }
done

# launch/build.sh's build dependencies, clang 14 and its libFuzzer runtime.
packages=(cmake ninja-build pkg-config g++ ccache
          libfastrtps-dev libfastcdr-dev fastddsgen
          libeigen3-dev libyaml-cpp-dev libssl-dev libgtest-dev libwebsocketpp-dev libasio-dev
          clang-14 libclang-rt-14-dev)
# shellcheck source=launch/packages.sh
source "$here/launch/packages.sh"
ensure_packages run.sh "${packages[@]}"

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DSWARM_FUZZ=ON >/dev/null
cmake --build "$build" -j "${SWARM_JOBS:-2}" --target fuzz_targets

scratch=$(mktemp -d "${TMPDIR:-/tmp}/swarm-fuzz.XXXXXX")
# libFuzzer finds leaks itself (LeakSanitizer); UBSan aborts (-fno-sanitize-recover).
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
failed=()
printf '%-14s %8s %12s %10s %15s %15s %15s\n' target seconds executions exec/s "cov start/end" "ft start/end" "corpus start/end"
for t in "${targets[@]}"; do
    dir=$scratch/$t
    mkdir -p "$dir/corpus"
    cp "$here/test/fuzz/corpus/$t/"* "$dir/corpus/"
    seeds=$(find "$dir/corpus" -type f | wc -l)
    rc=0
    # The outer timeout only catches a target that hangs in libFuzzer's own out-of-memory report.
    (cd "$dir" && timeout -k 10 $((seconds + 120)) "$build/test/fuzz/fuzz_$t" -max_total_time="$seconds" \
        -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$dir/" corpus >"$dir/log" 2>&1) ||
        rc=$?
    stat() { sed -n "s/^stat::$1: *//p" "$dir/log" | tail -1; }
    field() { grep -a -E "$1" "$dir/log" | tail -1 | sed -n "s/.* $2: \([0-9]*\).*/\1/p"; }
    printf '%-14s %8s %12s %10s %15s %15s %15s\n' "$t" "$seconds" "$(stat number_of_executed_units)" \
        "$(stat average_exec_per_sec)" "$(field INITED cov)/$(field 'cov:' cov)" "$(field INITED ft)/$(field 'ft:' ft)" \
        "$seeds/$(find "$dir/corpus" -type f | wc -l)"
    if [ "$rc" -ne 0 ]; then
        failed+=("$t")
        echo "run.sh: fuzz_$t failed (exit $rc); its log: $dir/log" >&2
        grep -a -E 'invariant broken|ERROR:|SUMMARY|Test unit written' "$dir/log" | head -5 >&2 || true
    fi
done
if [ ${#failed[@]} -gt 0 ]; then
    echo "run.sh: FAILED: ${failed[*]} (inputs and logs in $scratch)" >&2
    exit 1
fi
rm -rf "$scratch"
echo "run.sh: every target ran ${seconds} s without a finding"
