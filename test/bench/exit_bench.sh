#!/usr/bin/env bash
# Clean exits, counted (issue 24): the README's default swarm N times, each over Fast DDS in a
# private network namespace and /dev/shm (test/system/in_netns.sh), optionally under load, and
# for each run: processes that aborted or crashed (an "Aborted"/"Segmentation fault" line from
# the launcher, an assertion in a process's log, a core file), runs that hung (no end within
# the timeout), and runs whose result.json differs from swarm-sim's of the same config (every
# milestone, success, failure). A benchmark: it prints figures and exits 0; it asserts nothing.
#
#   test/bench/exit_bench.sh [N] [--stress]     N runs (default 10); --stress runs
#                                               `stress-ng --cpu 2` beside them (Debian stress-ng)
# Needs root (unshare) and a build (launch/build.sh).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
n=10 stress=
for a in "$@"; do
    case $a in
        --stress) stress=1 ;;
        *[!0-9]*|'') echo "usage: exit_bench.sh [N] [--stress]" >&2; exit 2 ;;
        *) n=$a ;;
    esac
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/exit-bench.XXXXXX")
stress_pid=
cleanup() { [ -z "$stress_pid" ] || kill "$stress_pid" 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
if [ -n "$stress" ]; then
    command -v stress-ng >/dev/null || { echo "exit_bench: --stress needs stress-ng (apt-get install stress-ng)" >&2; exit 2; }
    stress-ng --cpu 2 --quiet &
    stress_pid=$!
fi

"$build/run/swarm-sim" --run-dir "$tmp/sim" --no-picture >/dev/null 2>&1
key() { # the result's facts that must not depend on the transport
    /usr/bin/python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(json.dumps([r["milestones"], r["success"], r["failure"]], sort_keys=True))' "$1"
}
want=$(key "$tmp/sim/result.json")

aborts=0 crashes=0 hangs=0 differ=0 litter=0
for ((i = 1; i <= n; i++)); do
    rc=0
    SWARM_SHM_REPORT=$tmp/shm-$i timeout 300 "$here/test/system/in_netns.sh" \
        "$here/launch/swarm.sh" --runs "$tmp" --name "run-$i" >"$tmp/out-$i" 2>&1 || rc=$?
    run=$tmp/run-$i
    a=$( { grep -c 'Aborted\|Assertion' "$tmp/out-$i" "$run"/logs/*.log 2>/dev/null || true; } | awk -F: '{ s += $NF } END { print s + 0 }')
    c=$(grep -c 'Segmentation fault\|core dumped' "$tmp/out-$i" 2>/dev/null || true)
    [ "$rc" -ne 124 ] || hangs=$((hangs + 1))
    aborts=$((aborts + a)) crashes=$((crashes + c))
    if [ ! -s "$run/result.json" ] || [ "$(key "$run/result.json")" != "$want" ]; then differ=$((differ + 1)); fi
    [ ! -s "$tmp/shm-$i" ] || litter=$((litter + 1))
    printf 'run %d: exit %d, aborts %d, crashes %d\n' "$i" "$rc" "$a" "$c"
done
printf 'exit_bench: %d runs%s: %d aborts, %d crashes, %d hangs, %d results unlike swarm-sim, %d runs left /dev/shm files\n' \
    "$n" "${stress:+ under stress-ng --cpu 2}" "$aborts" "$crashes" "$hangs" "$differ" "$litter"
