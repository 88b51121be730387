#!/usr/bin/env bash
# The paper's largest swarm packed into few processes, N times in a row (issue 25): 168 robots
# (28 m² at density 6, the README's default packing: 42 robots in each of 4 swarm-node
# processes), SIM seconds each, over Fast DDS in a private network namespace and /dev/shm
# (test/system/in_netns.sh). For each run: its exit, the robots the world declared dead (a
# process that stopped acknowledging), the writes DDS refused (any process's log), whether it
# hung (no end within the timeout), and its wall time. A benchmark: it prints figures and exits
# 0; it asserts nothing.
#
#   test/bench/packed_bench.sh [N] [--sim SIM] [--set key=value ...]    N runs (default 10), SIM 10 s
# Needs root (unshare) and a build (launch/build.sh).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
n=10 sim=10 sets=()
while [ $# -gt 0 ]; do
    case $1 in
        --sim) sim=$2; shift 2 ;;
        --set) sets+=(--set "$2"); shift 2 ;;
        *[!0-9]*|'') echo "usage: packed_bench.sh [N] [--sim SIM] [--set key=value ...]" >&2; exit 2 ;;
        *) n=$1; shift ;;
    esac
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/packed-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

lost=0 hangs=0 failed=0 refusals=0 walls=()
for ((i = 1; i <= n; i++)); do
    rc=0
    start=$(date +%s.%N)
    timeout 600 "$here/test/system/in_netns.sh" "$here/launch/swarm.sh" --runs "$tmp" --name "run-$i" \
        --set arena.area=28 --set swarm.density=6 --set clock.duration="$sim" ${sets[@]+"${sets[@]}"} \
        >"$tmp/out-$i" 2>&1 || rc=$?
    wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    dead=$(grep -c 'declared dead at tick' "$tmp/run-$i/logs/world.log" 2>/dev/null || true)
    refused=$(cat "$tmp/run-$i"/logs/*.log 2>/dev/null | grep -c 'DDS refused a sample' || true)
    refusals=$((refusals + ${refused:-0}))
    [ "$rc" -ne 124 ] || hangs=$((hangs + 1))
    [ "$rc" -eq 0 ] || failed=$((failed + 1))
    [ "${dead:-0}" -eq 0 ] || lost=$((lost + 1))
    walls+=("$wall")
    printf 'run %d: exit %d, %d robots declared dead, %d writes refused, %s s wall\n' "$i" "$rc" "${dead:-0}" \
        "${refused:-0}" "$wall"
    [ "${dead:-0}" -eq 0 ] || grep -m1 'declared dead at tick' "$tmp/run-$i/logs/world.log"
    rm -rf "$tmp/run-$i"
done
printf 'packed_bench: %d runs of 168 robots in 4 processes, %s s of sim time: %d runs lost robots, %d failed, %d hung, %d writes refused; wall s median %s\n' \
    "$n" "$sim" "$lost" "$failed" "$hangs" "$refusals" "$(printf '%s\n' "${walls[@]}" | sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }')"
