#!/usr/bin/env bash
# The README's single-host swarm examples, run as a user would paste them (issue 24). The lines
# are read from README.md itself, so an example that is edited or added is tested as it reads:
# every `launch/swarm.sh --set ...` line of its code blocks.
# - Over DDS, each must end with exit 0 and print its timeline. One that sets no clock.duration
#   runs SHORT_S of sim time instead of the scenario's 300 s, to stay under a minute; its fire
#   is not out yet, and its timeline must say so by a named failure.
# - At its full length, in swarm-sim (which writes a DDS run's bytes, system.Chain.*), each must
#   succeed, and the README's own claim in the line's comment ("fire out at T s") must hold.
#   readme_test.sh SOURCE_DIR BUILD_DIR        (root: each run in a private network namespace)
set -euo pipefail
src=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
short_s=10
tmp=$(mktemp -d "${TMPDIR:-/tmp}/readme-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

# The examples: lines of code blocks that start a swarm with settings (not the synopsis).
mapfile -t examples < <(awk '/^```/ { code = !code; next } code && /^launch\/swarm\.sh --set/' "$src/README.md")
[ "${#examples[@]}" -ge 5 ] || { echo "FAIL: only ${#examples[@]} swarm examples found in README.md" >&2; exit 1; }

n=0
for line in "${examples[@]}"; do
    n=$((n + 1))
    command=${line%%#*}   # the comment is the README's claim, not the command
    claim=${line#"$command"}
    command=${command%&*} # a line backgrounded with & in the README runs in the foreground here
    read -ra words <<<"$command"
    args=("${words[@]:1}")
    [[ " ${args[*]} " == *" --name "* ]] || args+=(--name "example-$n")
    [[ " ${args[*]} " == *"clock.duration="* ]] || args+=(--set "clock.duration=$short_s")
    rc=0
    SWARM_BUILD_DIR=$build timeout 240 bash "$src/test/system/in_netns.sh" \
        "$src/launch/swarm.sh" --runs "$tmp/runs" "${args[@]}" >"$tmp/out" 2>"$tmp/err" || rc=$?
    what="README example '${line}'"
    if [ "$rc" -ne 0 ]; then
        fail "$what: exit $rc"
        tail -20 "$tmp/err" >&2
        continue
    fi
    if ! grep -q '^run: seed' "$tmp/out" || ! grep -q '^  success: ' "$tmp/out"; then
        fail "$what printed no timeline"
        cat "$tmp/out" >&2
        continue
    fi
    shortened=
    [[ " ${words[*]} " == *"clock.duration="* ]] || shortened=1
    if grep -q '^  success: criterion yes / ground truth yes' "$tmp/out"; then
        pass "$what: succeeds over DDS"
    elif [ -n "$shortened" ] && grep -q '^  failure: [a-z_]' "$tmp/out"; then
        pass "$what: ${short_s} s over DDS end cleanly, and say why the fire is not out yet ($(grep -o 'failure: [a-z_]*' "$tmp/out"))"
    else
        fail "$what: over DDS, neither a success nor (shortened) a named failure"
        cat "$tmp/out" >&2
    fi
    # The whole run, as the user gets it: swarm-sim with the line's settings.
    sets=()
    for ((i = 0; i < ${#words[@]}; i++)); do
        [ "${words[i]}" != --set ] || sets+=(--set "${words[i + 1]}")
    done
    sim=$tmp/sim-$n
    "$build/run/swarm-sim" --run-dir "$sim" --no-picture "${sets[@]}" >"$tmp/sim.out" 2>&1 ||
        { fail "$what: swarm-sim failed"; cat "$tmp/sim.out" >&2; continue; }
    grep -q '^  success: criterion yes / ground truth yes' "$tmp/sim.out" && pass "$what: the whole run succeeds" ||
        { fail "$what: the whole run does not succeed"; cat "$tmp/sim.out" >&2; }
    if [[ "$claim" =~ fire\ out\ at\ ([0-9.]+)\ s ]]; then
        got=$(/usr/bin/python3 -c '
import json, sys, yaml
tick = yaml.safe_load(open(sys.argv[1] + "/config.yaml"))["clock"]["tick"]
out = [json.loads(l)["tick"] for l in open(sys.argv[1] + "/fire.jsonl") if "fire_out" in l]
print(f"{out[0] * tick:.1f}" if out else "never")' "$sim")
        if [ "$got" != never ] && awk -v a="$got" -v b="${BASH_REMATCH[1]}" 'BEGIN { exit !(a - b < 0.5 && b - a < 0.5) }'; then
            pass "$what: the fire goes out at $got s, as its comment says"
        else
            fail "$what: its comment says the fire goes out at ${BASH_REMATCH[1]} s; it went out: $got"
        fi
    fi
done
[ "$failures" -eq 0 ] || { echo "$failures check(s) failed" >&2; exit 1; }
echo "readme_test: ${#examples[@]} README examples ok"
