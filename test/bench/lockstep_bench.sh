#!/usr/bin/env bash
# Prints, for swarms of 5, 21 and 42 robot processes in lockstep over DDS: wall seconds per sim
# second, and the RSS of each node process (sampled mid-run); then the world core's CPU time per
# tick up to 168 robots. Figures only: nothing here is asserted. Runs in a private network
# namespace like the system tests (needs root).
#   test/bench/lockstep_bench.sh [SIM_SECONDS]   (default 60)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
sim=${1:-60}
runs=$(mktemp -d)
trap 'rm -rf "$runs"' EXIT

bench_one() {
    local robots=$1 area
    area=$(awk -v n="$robots" 'BEGIN { printf "%.3f", n / 3 }') # the default density, 3 robots/m²
    local name=n$robots
    SWARM_BUILD_DIR=$build "$here/test/system/in_netns.sh" bash -c '
        "$1/launch/swarm.sh" --runs "$2" --name "$3" --set swarm.robots="$4" --set arena.area="$5" \
            --set clock.duration="$6" --set dds.domain=$((RANDOM % 200 + 10)) >/dev/null 2>&1 &
        launch=$!
        # Sample RSS when the run is a third done.
        while [ "$( (wc -l <"$2/$3/trace.tsv") 2>/dev/null || echo 0)" -lt $(( $4 * $6 * 10 / 3 )) ]; do
            kill -0 $launch 2>/dev/null || break
            sleep 0.2
        done
        awk "\$1==\"node\"{print \$3}" "$2/$3/pids" | while read -r pid; do
            awk "/VmRSS/{print \$2}" /proc/$pid/status 2>/dev/null
        done >"$2/$3.rss"
        wait $launch
    ' bench "$here" "$runs" "$name" "$robots" "$area" "$sim"
    local wall
    wall=$(grep -o '"wall_seconds":[0-9.]*' "$runs/$name/world-summary.json" | cut -d: -f2)
    awk -v n="$robots" -v w="$wall" -v s="$sim" -v f="$runs/$name.rss" 'BEGIN {
        min = 1e18; max = 0; sum = 0; k = 0
        while ((getline v < f) > 0) { sum += v; k++; if (v < min) min = v; if (v > max) max = v }
        printf "%4d robots: %6.3f wall s per sim s (%.1f s for %d s)   node RSS MiB: mean %.1f, min %.1f, max %.1f (%d sampled)\n",
               n, w / s, w, s, sum / (k ? k : 1) / 1024, min / 1024, max / 1024, k
    }'
}

echo "lockstep over Fast DDS, one process per robot, $(nproc) cores"
for n in 5 21 42; do bench_one "$n"; done
echo
"$build/test/bench/bench_world"
