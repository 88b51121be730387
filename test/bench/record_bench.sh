#!/usr/bin/env bash
# Does swarm-monitor record keep up with a large swarm (issue 28)? One run of the paper's largest
# swarm (168 robots: 28 m² at density 6, packed as launch/swarm.sh packs them) in real time,
# SIM seconds, over Fast DDS in a private network namespace (test/system/in_netns.sh), recorded
# from its first tick into MCAP (launch/swarm.sh --record). For each topic whose writers publish a
# known number of samples (a tick, the link mask and the world state per tick; a sensors sample
# per robot per tick while the world deems it alive; the actuations the nodes say they wrote), the samples published and
# recorded, per wall second and in all, and how many the recording lacks. swarm/chain has as many samples as the nodes chose
# to send; its recorded count is printed beside the chain messages the nodes say they sent (a
# sample may carry several). A benchmark: it prints figures and exits 0; it asserts nothing.
#
#   test/bench/record_bench.sh [--sim SIM] [--set key=value ...]     SIM 30 s
# Needs root (unshare) and a build (launch/build.sh). KEEP=1 keeps its scratch directory.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
sim=30 sets=()
while [ $# -gt 0 ]; do
    case $1 in
        --sim) sim=$2; shift 2 ;;
        --set) sets+=(--set "$2"); shift 2 ;;
        *) echo "usage: record_bench.sh [--sim SIM] [--set key=value ...]" >&2; exit 2 ;;
    esac
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/record-bench.XXXXXX")
trap '[ -n "${KEEP:-}" ] || rm -rf "$tmp"' EXIT

timeout 900 "$here/test/system/in_netns.sh" env SWARM_BUILD_DIR="$build" "$here/launch/swarm.sh" --runs "$tmp" \
    --name run --set arena.area=28 --set swarm.density=6 --set clock.mode=realtime --set clock.duration="$sim" \
    ${sets[@]+"${sets[@]}"} --record "$tmp/run.mcap" >"$tmp/out" 2>&1 || { tail -5 "$tmp/out"; exit 1; }
"$build/run/swarm-monitor" bag-info "$tmp/run.mcap" >"$tmp/info.txt"
/usr/bin/python3 - "$tmp/run" "$tmp/info.txt" <<'PY'
import glob, json, re, sys
run, info = sys.argv[1], open(sys.argv[2]).read()
world = json.load(open(f"{run}/world-summary.json"))
ticks, robots, wall = world["ticks"], len(world["acknowledged"]), world["wall_seconds"]
recorded = {m[0]: int(m[1]) for m in re.findall(r"Topic: /(\S+) \| Type: \S+ \| Count: (\d+)", info)}
duration = float(re.search(r"Duration: +([0-9.]+)s", info).group(1))
stats = [json.load(open(f)) for f in glob.glob(f"{run}/events/node-*.stats.json")]
# A realtime node that falls behind steps only the latest readings: count what the nodes wrote.
# The world stops sending a robot's readings after the tick it declared the robot dead at.
died = dict(zip(world["dead"], world["died_at"]))
readings = sum(died[r] + 1 if r in died else ticks for r in range(robots))
# The clock and the world state also go out for the final tick; the link mask does not.
published = {"swarm/tick": ticks + 1, "swarm/sensors": readings, "swarm/links": ticks,
             "swarm/actuation": sum(s["actuations_out"] for s in stats), "swarm/world": ticks + 1}
sent = sum(s["chain_messages_out"] for s in stats)
print(f"record_bench: {robots} robots ({len(died)} declared dead), {ticks} ticks in {wall:.1f} wall s; "
      f"the recording spans {duration:.1f} s")
print(f"{'topic':18} {'published':>10} {'recorded':>10} {'pub/s':>9} {'rec/s':>9} {'missing':>8}")
for topic, n in published.items():
    r = recorded.get(topic, 0)
    print(f"{topic:18} {n:10d} {r:10d} {n / wall:9.1f} {r / wall:9.1f} {n - r:8d}")
r = recorded.get("swarm/chain", 0)
print(f"{'swarm/chain':18} {'(' + str(sent) + ' msgs)':>10} {r:10d} {'':>9} {r / wall:9.1f}")
total_pub, total_rec = sum(published.values()), sum(recorded.get(t, 0) for t in published)
print(f"total of the counted topics: {total_rec} of {total_pub} recorded ({100 * total_rec / total_pub:.2f} %), "
      f"{total_rec / wall:.0f} samples/s")
PY
