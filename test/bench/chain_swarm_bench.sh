#!/usr/bin/env bash
# Chain traffic and speed of whole swarms, in the same run: for 21 and 42 robots (the default
# density, 3 robots/m²), lockstep over DDS (one process per robot, in a private network
# namespace; needs root) and in-process (swarm-sim). Prints chain messages and CDR bytes per
# robot per sim second (from the nodes' stats files) and wall seconds per sim second. Figures
# only: nothing is asserted.
#   test/bench/chain_swarm_bench.sh [SIM_SECONDS]   (default 60)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
sim=${1:-60}
runs=$(mktemp -d)
trap 'rm -rf "$runs"' EXIT

echo "chain traffic and speed, $sim s of sim time, $(nproc) cores"
for n in 21 42; do
    area=$(awk -v n="$n" 'BEGIN { printf "%.3f", n / 3 }')
    sets=(--set swarm.robots="$n" --set arena.area="$area" --set clock.duration="$sim")
    SWARM_BUILD_DIR=$build "$here/test/system/in_netns.sh" "$here/launch/swarm.sh" --runs "$runs" --name "dds$n" \
        "${sets[@]}" --set dds.domain=$((RANDOM % 200 + 10)) >/dev/null 2>&1
    start=$(date +%s.%N)
    "$build/run/swarm-sim" --no-metrics --config "$here/config/default.yaml" "${sets[@]}" --run-dir "$runs/sim$n" >/dev/null 2>&1
    end=$(date +%s.%N)
    dds_wall=$(grep -o '"wall_seconds":[0-9.]*' "$runs/dds$n/world-summary.json" | cut -d: -f2)
    cat "$runs/dds$n"/events/node-*.stats.json | awk -v n="$n" -v s="$sim" -v dw="$dds_wall" \
        -v sw="$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" -F'[:,}]' '{
            msgs += $4; bytes += $6 }
        END {
            printf "%4d robots: %7.2f chain messages and %8.0f bytes per robot per sim s;", n, msgs / n / s, bytes / n / s
            printf "  wall s per sim s: DDS %.3f, swarm-sim %.4f\n", dw / s, sw / s
        }'
    if cmp -s "$runs/dds$n/heads.txt" "$runs/sim$n/heads.txt"; then echo "      same final heads in both"; else echo "      final heads DIFFER"; fi
done
