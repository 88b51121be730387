#!/usr/bin/env bash
# The cost of flushing the logs every tick (issue 10): the same runs with the default build
# (event logs, fire log and trace written whole and flushed at the end of every tick) and with a
# build configured -DSWARM_LOG_FLUSH=OFF (lines still whole, written in 4 KiB batches, as stdio's
# buffer did before). Prints wall s per sim s of a lockstep DDS swarm (world-summary.json's
# wall_seconds) and of swarm-sim, for each build, REPS times each, alternating. Figures only:
# nothing is asserted. The DDS runs use a private network namespace (needs root).
#   test/bench/flush_bench.sh [SIM_SECONDS] [ROBOTS] [REPS]   (default 30 21 3)
# SWARM_BUILD_DIR (default build/) is the flushing build; SWARM_NOFLUSH_BUILD_DIR (default
# build-noflush/) is configured and built here (only the programs) when missing.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
noflush=${SWARM_NOFLUSH_BUILD_DIR:-$here/build-noflush}
sim=${1:-30}
robots=${2:-21}
reps=${3:-3}
runs=$(mktemp -d)
trap 'rm -rf "$runs"' EXIT

if [ ! -x "$noflush/run/swarm-node" ]; then
    cmake -S "$here" -B "$noflush" -G Ninja -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE:-RelWithDebInfo} \
        -DSWARM_LOG_FLUSH=OFF >/dev/null
    cmake --build "$noflush" -j "${SWARM_JOBS:-2}" --target swarm-world swarm-node swarm-keygen swarm-metrics swarm-sim
fi
area=$(awk -v n="$robots" 'BEGIN { printf "%.3f", n / 3 }') # the default density, 3 robots/m²

dds_once() { # BUILD NAME: wall s per sim s of one DDS run
    SWARM_BUILD_DIR=$1 "$here/test/system/in_netns.sh" "$here/launch/swarm.sh" --runs "$runs" --name "$2" \
        --set swarm.robots="$robots" --set arena.area="$area" --set clock.duration="$sim" \
        --set dds.domain=$((RANDOM % 200 + 10)) >/dev/null 2>&1
    grep -o '"wall_seconds":[0-9.e+-]*' "$runs/$2/world-summary.json" | cut -d: -f2 | awk -v s="$sim" '{ printf "%.4f", $1 / s }'
}

sim_once() { # BUILD NAME: wall s per sim s of one swarm-sim run (the whole process)
    local t0 t1
    t0=$(date +%s.%N)
    "$1/run/swarm-sim" --no-metrics --run-dir "$runs/$2" --config "$here/config/default.yaml" --set swarm.robots="$robots" \
        --set arena.area="$area" --set clock.duration="$sim" >/dev/null 2>&1
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" -v s="$sim" 'BEGIN { printf "%.4f", (b - a) / s }'
}

declare -A dds sims
for ((r = 1; r <= reps; r++)); do
    for variant in flush noflush; do
        dir=$build
        [ "$variant" = noflush ] && dir=$noflush
        dds[$variant]+="$(dds_once "$dir" "dds-$variant-$r") "
        sims[$variant]+="$(sim_once "$dir" "sim-$variant-$r") "
    done
done

summary() { # LABEL VALUES...
    local label=$1
    shift
    printf '%s\n' "$@" | awk -v l="$label" '{ s += $1; v[NR] = $1 } END {
        printf "  %-34s mean %.4f wall s per sim s  (", l, s / NR
        for (i = 1; i <= NR; i++) printf "%s%.4f", (i > 1 ? " " : ""), v[i]
        printf ")\n" }'
}
echo "per-tick log flushing, $robots robots, $sim s of sim time, $reps runs each, $(nproc) cores"
# shellcheck disable=SC2086
summary "DDS lockstep, flushed every tick" ${dds[flush]}
# shellcheck disable=SC2086
summary "DDS lockstep, 4 KiB batches (OFF)" ${dds[noflush]}
# shellcheck disable=SC2086
summary "swarm-sim, flushed every tick" ${sims[flush]}
# shellcheck disable=SC2086
summary "swarm-sim, 4 KiB batches (OFF)" ${sims[noflush]}
