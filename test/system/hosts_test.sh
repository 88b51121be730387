#!/usr/bin/env bash
# A swarm spread over three hosts (issue 11): three network namespaces joined by veth pairs and a
# bridge, as this project's own test hosts. The world runs on host 1, robots 0-1 on host 2 and
# 2-3 on host 3; DDS goes over UDP between them. The run must write the bytes of a one-host run
# (swarm-sim's, which a one-host DDS run matches). Run inside test/system/in_netns.sh (root).
# With `server` (issue 25), the run has dds.discovery: server: the world is the discovery server
# on host 1, and each other host is given only the address and port the world's log names, not
# every host's address.
#   test/system/hosts_test.sh SOURCE_DIR BUILD_DIR [server]
set -euo pipefail
src=$1 build=$2 mode=${3:-peers}
bin=$build/run
tmp=$(mktemp -d "${TMPDIR:-/tmp}/hosts-test.XXXXXX")
hosts=(1 2 3)
cleanup() {
    for h in "${hosts[@]}"; do ip netns del "swarm-h$h" 2>/dev/null || true; done
    rm -rf "$tmp"
}
trap cleanup EXIT

ip link add swarm-br type bridge
ip link set swarm-br up
peers=
for h in "${hosts[@]}"; do
    ip netns add "swarm-h$h"
    ip link add "veth$h" type veth peer name "veth$h-br"
    ip link set "veth$h" netns "swarm-h$h"
    ip link set "veth$h-br" master swarm-br
    ip link set "veth$h-br" up
    ip netns exec "swarm-h$h" ip addr add "10.77.0.$h/24" dev "veth$h"
    ip netns exec "swarm-h$h" ip link set "veth$h" up
    ip netns exec "swarm-h$h" ip link set lo up
    peers+=${peers:+,}10.77.0.$h
done

# The run is prepared once and seen by every host (here one file system; on real machines, copy
# the run directory to each and gather events/ afterwards).
sets=(--set swarm.robots=4 --set arena.area=2 --set clock.duration=30 --set seed=3)
run=$tmp/run
mkdir -p "$run/logs"
discovery=()
[ "$mode" = peers ] || discovery=(--set dds.discovery=server)
"$bin/swarm-world" "${sets[@]}" "${discovery[@]}" --write-config "$run/config.yaml"
"$bin/swarm-keygen" --config "$run/config.yaml" --out "$run" >/dev/null
on() { local h=$1; shift; ip netns exec "swarm-h$h" "$@"; }
status=0
if [ "$mode" = peers ]; then
    on 2 "$bin/swarm-node" --ids 0-1 --run-dir "$run" --interface 10.77.0.2 --peers "$peers" >"$run/logs/node-0-1.log" 2>&1 &
    n2=$!
    on 3 "$bin/swarm-node" --ids 2-3 --run-dir "$run" --interface 10.77.0.3 --peers "$peers" >"$run/logs/node-2-3.log" 2>&1 &
    n3=$!
    on 1 "$bin/swarm-world" --run-dir "$run" --interface 10.77.0.1 --peers "$peers" >"$run/logs/world.log" 2>&1 || status=$?
else
    # The world first: the other hosts take the server's address and port from its log.
    on 1 "$bin/swarm-world" --run-dir "$run" --interface 10.77.0.1 >"$run/logs/world.log" 2>&1 &
    world=$!
    server=$(grep -m1 -o 'discovery: SERVER on [0-9.:]*' < <(tail -F --pid=$world "$run/logs/world.log" 2>/dev/null) |
        awk '{ print $4 }') || true
    echo "the world's discovery server: ${server:-none}"
    [[ "$server" == 10.77.0.1:* ]] || { echo "FAIL: the world's log names no server on 10.77.0.1" >&2; cat "$run/logs/world.log" >&2; exit 1; }
    on 2 "$bin/swarm-node" --ids 0-1 --run-dir "$run" --interface 10.77.0.2 --discovery-server "$server" >"$run/logs/node-0-1.log" 2>&1 &
    n2=$!
    on 3 "$bin/swarm-node" --ids 2-3 --run-dir "$run" --interface 10.77.0.3 --discovery-server "$server" >"$run/logs/node-2-3.log" 2>&1 &
    n3=$!
    wait $world || status=$?
    for log in node-0-1 node-2-3; do
        grep -q "discovery: CLIENT of $server" "$run/logs/$log.log" && echo "ok: $log is a client of $server" ||
            { echo "FAIL: $log is no client of $server" >&2; status=1; }
    done
fi
wait $n2 || status=$?
wait $n3 || status=$?
cat "$run/logs/world.log"
[ "$status" -eq 0 ] || { echo "FAIL: a process exited $status" >&2; tail -n 5 "$run"/logs/*.log >&2; exit 1; }

"$bin/swarm-sim" "${sets[@]}" --run-dir "$tmp/sim" >/dev/null
"$bin/swarm-metrics" --heads "$run" >/dev/null
failures=0
for f in events/node-0.jsonl events/node-1.jsonl events/node-2.jsonl events/node-3.jsonl trace.tsv fire.jsonl heads.txt; do
    if cmp -s "$run/$f" "$tmp/sim/$f"; then echo "ok: $f is the one-host run's"; else echo "FAIL: $f differs" >&2; failures=$((failures + 1)); fi
done
# The traffic crossed the bridge: every host sent UDP to the others.
for h in "${hosts[@]}"; do
    bytes=$(ip -s link show dev "veth$h-br" | awk 'rx { print $1; exit } /RX:/ { rx = 1 }')
    if [ "$bytes" -gt 100000 ]; then echo "ok: host $h sent $bytes bytes over the bridge"
    else echo "FAIL: host $h sent only $bytes bytes over the bridge" >&2; failures=$((failures + 1)); fi
done
[ "$(wc -l <"$run/events/node-0.jsonl")" -gt 20 ] || { echo "FAIL: robot 0 logged almost nothing" >&2; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] || exit 1
echo "hosts: every check passed"
