#!/usr/bin/env bash
# Interop: a Cyclone DDS subscriber (test/interop/cyclone_reader.c, built by idlc from
# msgs/Swarm.idl alone) reads every topic of a live 3-robot Fast DDS swarm, every robot linked
# to every other. Run inside test/system/in_netns.sh (root).
#   test/system/interop_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/interop-test.XXXXXX")
swarm_pid=
cleanup() {
    [ -z "$swarm_pid" ] || kill -TERM "$swarm_pid" 2>/dev/null || true
    wait 2>/dev/null || true
    rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

echo "0-: all" >"$tmp/all.links"
SWARM_BUILD_DIR=$build "$src/launch/swarm.sh" --runs "$tmp" --name live --links "$tmp/all.links" \
    --set swarm.robots=3 --set clock.mode=realtime --set clock.duration=40 >"$tmp/swarm.out" 2>&1 &
swarm_pid=$!
run=$tmp/live
# The world's first line names the run and its domain (README "Reading a swarm from another DDS").
for _ in $(seq 300); do grep -qs " on domain " "$run/logs/world.log" && break; sleep 0.1; done
read -r id domain < <(sed -nE 's/.* run ([0-9a-f]{16}) on domain ([0-9]+).*/\1 \2/p' "$run/logs/world.log")
[ -n "${domain:-}" ] || fail "the world log names no run and domain: $(cat "$tmp/swarm.out")"

# Cyclone on loopback, unicast discovery of the ports of participant indices 0-20 (the swarm's
# world is 0, robot k is k + 1).
export CYCLONEDDS_URI='<CycloneDDS><Domain Id="any"><General><Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>'
"$build/test/interop/swarm-cyclone-reader" "$domain" "$id" 25 >"$tmp/cyclone.txt" 2>&1 ||
    fail "the Cyclone subscriber did not read every topic: $(cat "$tmp/cyclone.txt")"
cat "$tmp/cyclone.txt"
# The samples decode: the world state holds the 3 robots, and chain messages go between them.
grep -Eq "^swarm/world [0-9]+ samples; last: tick [0-9]+ robots 3 fire " "$tmp/cyclone.txt" ||
    fail "swarm/world did not decode to 3 robots"
grep -Eq "^swarm/chain [0-9]+ samples; last: sender [0-2] receiver [0-2] kind [0-4] " "$tmp/cyclone.txt" ||
    fail "swarm/chain did not decode to a message between robots 0-2"
echo "interop_test: ok"
