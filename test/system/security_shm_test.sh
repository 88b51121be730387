#!/usr/bin/env bash
# Secured swarms over shared memory (issue 24): RUNS secured runs of 8 robots in a row, each
# authenticating every pair (it finishes, and its logs are swarm-sim's, byte for byte) while its
# nodes map Fast DDS's shared-memory segments (data on shared memory, not UDP alone). Before the
# fix (discovery and handshakes on one UDP port, docs/security.md), 3 of 9 such runs finished.
# Run inside test/system/in_netns.sh (root: its own /dev/shm).
#   test/system/security_shm_test.sh SOURCE_DIR BUILD_DIR [RUNS]
set -euo pipefail
src=$1 build=$2 runs=${3:-3}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/security-shm-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

sets=(--set swarm.robots=8 --set clock.duration=20)
"$build/run/swarm-sim" --run-dir "$tmp/sim" --no-picture --no-metrics "${sets[@]}" >/dev/null 2>&1 ||
    fail "swarm-sim failed"
for ((i = 1; i <= runs; i++)); do
    run=$tmp/secured-$i
    SWARM_BUILD_DIR=$build "$src/launch/swarm.sh" --runs "$tmp" --name "secured-$i" "${sets[@]}" \
        --set dds.security=on --start-when "$tmp/go-$i" >"$tmp/out-$i" 2>&1 &
    swarm=$!
    # Robot 0's maps once its log says it matched its sensors: the world holds its first tick, and
    # so robot 0's end, until go-i exists. tail ends with the launcher at the latest.
    mapped=
    if grep -q -m1 'start-up: matched its sensors' < <(tail -n +1 -F --pid="$swarm" "$run/logs/node-0.log" 2>/dev/null); then
        pid=$(awk '$1 == "node" && $2 == 0 { print $3 }' "$run/pids")
        ! grep -q '/dev/shm/fastrtps_' "/proc/$pid/maps" 2>/dev/null || mapped=1
    fi
    touch "$tmp/go-$i"
    rc=0
    wait "$swarm" || rc=$?
    [ "$rc" -eq 0 ] || fail "secured run $i: exit $rc: $(tail -5 "$tmp/out-$i")"
    [ -n "$mapped" ] || fail "secured run $i: its node mapped no shared-memory segment (UDP alone)"
    for f in "$tmp/sim/events/"node-*.jsonl "$tmp/sim/trace.tsv"; do
        cmp -s "$f" "$run/${f#"$tmp/sim/"}" || fail "secured run $i: ${f#"$tmp/sim/"} differs from swarm-sim's"
    done
    echo "ok: secured run $i of 8 robots over shared memory authenticated every pair, its logs are swarm-sim's"
done
echo "security_shm_test: $runs of $runs secured runs ok"
