#!/usr/bin/env bash
# Prints one table of how a lockstep DDS swarm scales with its size (issue 11): for each N and
# each packing (robots per swarm-node process; 1 = one process per robot), the time until every
# robot is ready, wall s per sim s, node CPU per robot tick, RSS per robot, and the DDS samples
# and chain bytes per sim s. Figures only: nothing is asserted. Each run is in a private network
# namespace like the system tests (needs root); runs that fail are reported as such.
#   test/bench/scale_bench.sh [--sizes 7,21,42,84,168] [--packs 1,auto,21] [--discovery simple,server]
#                             [--sim SECONDS] [--startup S] [--set key=value ...]
# A pack is robots per process, or auto for the launcher's choice; the table's pack column is the
# most robots any process held. --discovery lists the dds.discovery modes to run each size and
# pack in. --set goes to every run (e.g. dds.security=on; security_bench.sh).
# Defaults: all five sizes, one process per robot, simple discovery, 20 s of sim time, 600 s
# startup timeout.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
sizes=7,21,42,84,168
packs=1
discoveries=simple
sim=20
startup=600
sets=()
while [ $# -gt 0 ]; do
    case $1 in
        --sizes) sizes=$2; shift 2 ;;
        --packs) packs=$2; shift 2 ;;
        --discovery) discoveries=$2; shift 2 ;;
        --sim) sim=$2; shift 2 ;;
        --startup) startup=$2; shift 2 ;;
        --set) sets+=(--set "$2"); shift 2 ;;
        -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) echo "scale_bench.sh: unknown argument $1" >&2; exit 2 ;;
    esac
done
runs=$(mktemp -d)
trap 'rm -rf "$runs"' EXIT

# The node processes in RUN/pids (a packed process holds several robots: once each).
node_pids() { awk '$1 == "node" { print $3 }' "$1/pids" | sort -u; }
# The node processes' CPU seconds (user + system) from their first tick to their end, and the
# ticks they ran, each process once (its first robot's stats): what each process measured itself
# (getrusage), since a run of a few wall seconds ends between two samples taken from outside, and
# a process gone from /proc had made the difference negative.
node_cpu_run() {
    awk '$1 == "node" && !seen[$3]++ { print $2 }' "$1/pids" | while read -r id; do
        cat "$1/events/node-$id.stats.json"; echo
    done | /usr/bin/python3 -c '
import json, sys
cpu = [json.loads(l)["process_cpu_s"] for l in sys.stdin if l.strip()]
print("%.3f" % sum(c["total"] - c["until_first_tick"] for c in cpu))'
}
# KiB of resident memory of the node processes in RUN/pids.
node_rss() {
    node_pids "$1" | while read -r pid; do
        awk '/VmRSS/ { print $2 }' "/proc/$pid/status" 2>/dev/null || true
    done | awk '{ s += $1 } END { print s + 0 }'
}
# Ticks in RUN's trace so far (a header, then one line per robot and tick).
ticks_traced() { echo $(( ( $( (wc -l <"$1/trace.tsv") 2>/dev/null || echo 1) - 1) / $2 )); }

bench_one() { # N PACK DISCOVERY
    local n=$1 pack=$2 discovery=$3 name=n$1-p$2-$3 area
    area=$(awk -v n="$n" 'BEGIN { printf "%.3f", n / 3 }') # the default density, 3 robots/m²
    local dir=$runs/$name
    local pack_arg=(--pack "$pack")
    [ "$pack" != auto ] || pack_arg=()
    export -f node_pids node_rss ticks_traced
    SWARM_BUILD_DIR=$build "$here/test/system/in_netns.sh" bash -c '
        dir=$1 n=$2 sim=$3; shift 3
        start=$(date +%s.%N)
        "$@" >"$dir.out" 2>&1 &
        launch=$!
        # Ready: the world traced tick 0.
        until [ "$(ticks_traced "$dir" "$n")" -ge 1 ] || ! kill -0 $launch 2>/dev/null; do sleep 0.1; done
        echo "ready $(awk -v a="$start" -v b="$(date +%s.%N)" "BEGIN { print b - a }")" >"$dir.bench"
        # RSS at a third of the run, when every process has long been up.
        third=$(( sim * 10 / 3 ))
        until [ "$(ticks_traced "$dir" "$n")" -ge $third ] || ! kill -0 $launch 2>/dev/null; do sleep 0.1; done
        echo "rss $(node_rss "$dir")" >>"$dir.bench"
        wait $launch
        echo "status $?" >>"$dir.bench"
    ' bench "$dir" "$n" "$sim" "$here/launch/swarm.sh" --runs "$runs" --name "$name" ${pack_arg[@]+"${pack_arg[@]}"} \
        --set swarm.robots="$n" --set arena.area="$area" --set clock.duration="$sim" \
        --set clock.startup_timeout="$startup" --set dds.discovery="$discovery" \
        --set dds.domain=$((RANDOM % 200 + 10)) ${sets[@]+"${sets[@]}"} || true
    local status wall per
    status=$(awk '$1 == "status" { print $2 }' "$dir.bench" 2>/dev/null)
    if [ "${status:-1}" != 0 ] || [ ! -s "$dir/world-summary.json" ]; then
        printf "%5d %5s %6s  failed (exit %s): %s\n" "$n" "$pack" "$discovery" "${status:-?}" \
            "$(grep -m1 -h -o 'did not come up within [0-9.]* s\|not ready.*\|error.*\|cannot.*' "$dir/logs/world.log" "$dir.out" 2>/dev/null | head -c 120)"
        return
    fi
    per=$(awk '$1 == "node" { n[$3]++ } END { for (p in n) if (n[p] > m) m = n[p]; print m }' "$dir/pids")
    local cpu_run
    cpu_run=$(node_cpu_run "$dir")
    wall=$(grep -o '"wall_seconds":[0-9.e+-]*' "$dir/world-summary.json" | cut -d: -f2)
    cat "$dir"/events/node-*.stats.json | tr ',{}' '\n\n\n' | awk -F: -v n="$n" -v pack="$per" -v disc="$discovery" -v wall="$wall" \
        -v sim="$sim" -v bench="$dir.bench" -v cpu_run="$cpu_run" '
        $1 == "\"chain_messages_out\"" { msgs += $2 }
        $1 == "\"chain_bytes_out\"" { bytes += $2 }
        END {
            while ((getline line < bench) > 0) {
                split(line, f, " ")
                if (f[1] == "ready") ready = f[2]
                if (f[1] == "rss") rss = f[2]
            }
            cpu = cpu_run / (sim * 10 * n) * 1e6
            # Per tick the world writes a tick, the links, the world state and N sensors, and
            # reads N actuations; chain messages are counted by the nodes that sent them.
            samples = (msgs + (3 + 2 * n) * sim * 10) / sim
            printf "%5d %5d %6s %8.1f %9.3f %10.0f %8.1f %12.0f %12.0f\n", n, pack, disc, ready, wall / sim, cpu,
                   rss / n / 1024, samples, bytes / sim
        }'
}

echo "lockstep over Fast DDS, $sim s of sim time, $(nproc) cores, $(date -u +%F)${sets[*]:+, ${sets[*]}}"
printf "%5s %5s %6s %8s %9s %10s %8s %12s %12s\n" N pack disc "ready s" "wall/sim" "µs CPU/rt" "MiB/rob" "samples/s" "chain B/s"
IFS=, read -r -a size_list <<<"$sizes"
IFS=, read -r -a pack_list <<<"$packs"
IFS=, read -r -a discovery_list <<<"$discoveries"
for n in "${size_list[@]}"; do
    for pack in "${pack_list[@]}"; do
        for discovery in "${discovery_list[@]}"; do
            bench_one "$n" "$pack" "$discovery"
        done
    done
done
echo "µs CPU/rt: node CPU per robot tick from each process's first tick to its end (its own getrusage); MiB/rob: node RSS per"
echo "robot at a third; samples/s: every DDS sample of the run per sim s; chain B/s: CDR bytes of chain messages."
