#!/usr/bin/env bash
# Every tool against misuse, as a new user would try it (issue 10, "Every tool"): --help and -h
# print the usage on stdout and exit 0; bad numbers, unknown options, missing values and missing
# required options exit 2 naming the option; out-of-bound config waits are refused; the default
# config is found from any directory. Runs from a scratch directory, so nothing here depends on
# the CWD being the source tree, and checks that no tool wrote into it.
#
#   cli_test.sh SOURCE_DIR BUILD_DIR          the checks that need no DDS (CTest label cli)
#   cli_test.sh SOURCE_DIR BUILD_DIR no-world a node without a world says so and exits 4 (root:
#                                             a private network namespace, test/system/in_netns.sh)
set -euo pipefail
src=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
mode=${3:-}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/cli-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/cwd"
cd "$tmp/cwd"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

world=$build/run/swarm-world
node=$build/run/swarm-node
keygen=$build/run/swarm-keygen
sim=$build/run/swarm-sim
metrics=$build/run/swarm-metrics
monitor=$build/run/swarm-monitor
inject=$build/test/system/swarm-inject

# expect RC NEEDLE SENTENCE -- CMD...: CMD exits RC and its stderr contains NEEDLE.
expect() {
    local want=$1 needle=$2 sentence=$3
    shift 4
    local rc=0
    timeout 60 "$@" >"$tmp/out" 2>"$tmp/err" </dev/null || rc=$?
    if [ "$rc" -ne "$want" ]; then
        fail "$sentence: exit $rc (want $want): $*"
        cat "$tmp/err" >&2
    elif [ -n "$needle" ] && ! grep -qF -- "$needle" "$tmp/err"; then
        fail "$sentence: no '$needle' in the message of: $*"
        cat "$tmp/err" >&2
    else
        pass "$sentence"
    fi
}

if [ "$mode" = no-world ]; then
    # A run directory whose config, keys and genesis exist, and no world on the domain.
    mkdir "$tmp/run"
    "$world" --set clock.startup_timeout=2 --write-config "$tmp/run/config.yaml"
    "$keygen" --config "$tmp/run/config.yaml" --out "$tmp/run" >/dev/null
    start=$SECONDS
    expect 4 "swarm-node 0: no world on domain" \
        "A node that sees no world within clock.startup_timeout says so and exits 4" -- \
        bash "$src/test/system/in_netns.sh" "$node" --id 0 --run-dir "$tmp/run"
    grep -qF "after 2 s (clock.startup_timeout): clock unmatched, sensors unmatched" "$tmp/err" \
        && pass "... naming the timeout and the start-up stages it did not reach" \
        || fail "the message names no timeout or stage: $(cat "$tmp/err")"
    [ $((SECONDS - start)) -lt 30 ] && pass "It gives up in about clock.startup_timeout" \
        || fail "the node took $((SECONDS - start)) s to give up"
    expect 1 "no live swarm for run $tmp/run: 0 of 21 nodes matched, clock not matched after 2 s (clock.startup_timeout)" \
        "swarm-inject without a live swarm says so within clock.startup_timeout" -- \
        bash "$src/test/system/in_netns.sh" "$inject" --run-dir "$tmp/run"
    # Under dds.chain: world no chain endpoint exists: the message says so, counting none.
    mkdir "$tmp/relay"
    "$world" --set clock.startup_timeout=2 --set dds.chain=world --write-config "$tmp/relay/config.yaml"
    "$keygen" --config "$tmp/relay/config.yaml" --out "$tmp/relay" >/dev/null
    expect 4 "swarm-node 0: no world on domain" "A node under dds.chain: world without a world" -- \
        bash "$src/test/system/in_netns.sh" "$node" --id 0 --run-dir "$tmp/relay"
    grep -qF "clock unmatched, sensors unmatched, chain endpoints matched (none: dds.chain: world relays)" "$tmp/err" \
        && pass "... names no chain endpoint counts, as none exist" \
        || fail "the message counts chain endpoints that do not exist: $(cat "$tmp/err")"
    # Its empty event log is no restart: tried again, it starts afresh (issue 24).
    expect 4 "swarm-node 0: no world on domain" "A node tried again after a failed start" -- \
        bash "$src/test/system/in_netns.sh" "$node" --id 0 --run-dir "$tmp/run"
    ! grep -q "restarting" "$tmp/err" && pass "... starts afresh, not as a restart at tick 0" \
        || fail "the retried node took its empty log for a restart: $(cat "$tmp/err")"
    # Under dds.discovery: server the world is the server: a node that never heard from it says
    # so, and where it looked (issue 25).
    mkdir "$tmp/server"
    "$world" --set clock.startup_timeout=2 --set dds.discovery=server --write-config "$tmp/server/config.yaml"
    "$keygen" --config "$tmp/server/config.yaml" --out "$tmp/server" >/dev/null
    expect 4 "the discovery server never answered (this node is its CLIENT of 127.0.0.1:" \
        "A node whose discovery server never answers says so within clock.startup_timeout" -- \
        bash "$src/test/system/in_netns.sh" "$node" --id 0 --run-dir "$tmp/server"

    # --force replaces a finished run: nothing of the old one is left beside the new one.
    mkdir -p "$tmp/runs/old/events"
    cp "$tmp/run/config.yaml" "$tmp/runs/old/"
    echo stale >"$tmp/runs/old/events/node-7.jsonl"
    rc=0
    bash "$src/test/system/in_netns.sh" "$src/launch/swarm.sh" --runs "$tmp/runs" --name old --force \
        --set swarm.robots=2 --set clock.duration=1 >"$tmp/out" 2>"$tmp/err" || rc=$?
    if [ "$rc" -eq 0 ] && [ -s "$tmp/runs/old/result.json" ] && [ ! -e "$tmp/runs/old/events/node-7.jsonl" ]; then
        pass "swarm.sh --force replaces a run directory, old files and all"
    else
        fail "swarm.sh --force: exit $rc, $(ls "$tmp/runs/old/events" 2>&1 | tr '\n' ' ')"
        cat "$tmp/err" >&2
    fi
    expect 1 "has ended (it has a world-summary.json): swarm-inject joins a running swarm" \
        "swarm-inject on a finished run says it has ended" -- "$inject" --run-dir "$tmp/runs/old"
    [ "$failures" -eq 0 ] || { echo "$failures check(s) failed" >&2; exit 1; }
    exit 0
fi

# 1. --help and -h: the usage on stdout, nothing on stderr, exit 0.
for tool in "$world" "$node" "$keygen" "$sim" "$metrics" "$monitor" "$inject" \
    "$src/launch/swarm.sh" "$src/launch/sweep.sh" "$src/launch/compare-triggers.sh"; do
    for flag in --help -h; do
        rc=0
        "$tool" "$flag" >"$tmp/out" 2>"$tmp/err" || rc=$?
        if [ "$rc" -eq 0 ] && grep -q 'usage' "$tmp/out" && [ ! -s "$tmp/err" ]; then
            pass "$(basename "$tool") $flag prints its usage on stdout and exits 0"
        else
            fail "$(basename "$tool") $flag: exit $rc, stdout '$(head -c 200 "$tmp/out")', stderr '$(head -c 200 "$tmp/err")'"
        fi
    done
done
expect 0 "" "Help wins over an unknown option before it" -- "$node" --bogus 1 --help

# A prepared run of 4 robots (config, keys, genesis, run id), with no process started.
mkdir "$tmp/four"
"$world" --set swarm.robots=4 --write-config "$tmp/four/config.yaml"
"$keygen" --config "$tmp/four/config.yaml" --out "$tmp/four" >/dev/null
mkdir "$tmp/noid" "$tmp/badid"
cp "$tmp/four/config.yaml" "$tmp/noid/"
cp "$tmp/four/config.yaml" "$tmp/badid/"
echo "../../etc" >"$tmp/badid/run-id"

# 2. Strict numbers, named in the message.
expect 2 "--id: '1x' is not an integer in [0, 3]" "A node id with trailing garbage is refused" -- \
    "$node" --id 1x --run-dir "$tmp/four"
expect 2 "--id: 'abc' is not an integer in [0, 3]" "A node id that is no number is refused naming --id" -- \
    "$node" --id abc --run-dir "$tmp/four"
expect 2 "--id: '4' is not an integer in [0, 3]" "A node id beyond the swarm is refused" -- \
    "$node" --id 4 --run-dir "$tmp/four"
expect 2 "--at: 'soon' is not an integer" "The injector refuses a tick that is no number" -- \
    "$inject" --run-dir "$tmp/none" --at soon
expect 2 "--target: '4' is not an integer in [0, 3]" "The injector refuses a target beyond the swarm" -- \
    "$inject" --run-dir "$tmp/four" --target 4
expect 2 "--stop-after-ready: '1e9' is not a number in [0, 1000000]" "swarm-sim bounds --stop-after-ready" -- \
    "$sim" --run-dir "$tmp/sim" --stop-after-ready 1e9
expect 2 "--delays: bad number 'x'" "swarm-metrics refuses a --delays that is no range" -- \
    "$metrics" "$tmp/none" --delays 0:x:1

# 3. No uncaught exception: a message and a pointer to --help, not the whole usage, exit 2.
expect 2 "swarm-inject: --run-dir is required" "The injector without arguments says what it needs" -- "$inject"
if grep -q "^Run 'swarm-inject --help' for the usage.$" "$tmp/err" && [ "$(wc -l <"$tmp/err")" -eq 2 ]; then
    pass "... in one line, and points to --help"
else
    fail "swarm-inject's usage error is not one line and a pointer to --help: $(cat "$tmp/err")"
fi
expect 2 "swarm-metrics: RUN is required" "swarm-metrics without a run says so" -- "$metrics"
expect 2 "--schema takes nothing else" "swarm-metrics --schema refuses a run beside it" -- "$metrics" --schema "$tmp/none"
expect 2 "swarm-node: give --id K or --ids A-B" "A node without --id or --ids says so" -- "$node" --run-dir "$tmp/four"
expect 2 "give --id K or --ids A-B" "A node refuses both --id and --ids" -- "$node" --run-dir "$tmp/four" --id 0 --ids 0-1
expect 2 "--ids: '3' is not a range A-B" "A node refuses --ids that is no range" -- "$node" --run-dir "$tmp/four" --ids 3
expect 2 "--ids: '9' is not an integer in [2, 3]" "A node refuses --ids beyond the swarm" -- \
    "$node" --run-dir "$tmp/four" --ids 2-9
expect 2 "--interface and --peers go together" "A node on a host of a spread swarm needs both addresses" -- \
    "$node" --run-dir "$tmp/four" --id 0 --interface 10.0.0.1
expect 2 "--peers: 'host2' is not an IPv4 address" "A peer that is no IPv4 address is refused" -- \
    "$node" --run-dir "$tmp/four" --id 0 --interface 10.0.0.1 --peers 10.0.0.1,host2
expect 2 "--ids: '1' is not an integer in [3, 3]" "A node refuses a backwards --ids" -- "$node" --run-dir "$tmp/four" --ids 3-1
expect 1 "none/config.yaml: missing" "A node whose run directory has no config names the missing file, exit 1" -- \
    "$node" --id 0 --run-dir "$tmp/none"
expect 1 "genesis.yaml" "A node whose run directory has no genesis names the missing file, exit 1" -- \
    "$node" --id 0 --run-dir "$tmp/noid"
expect 1 "contradict the run's $tmp/four/config.yaml: chain.period: 2.0, not 1.0" \
    "A node refuses a --set that contradicts the run's snapshot, naming the key and both values" -- \
    "$node" --id 0 --run-dir "$tmp/four" --set chain.period=1
expect 1 "seed: 1, not 9; swarm.robots: 4, not 21" \
    "A world refuses a --config and --set that contradict the run's snapshot, naming every key" -- \
    "$world" --run-dir "$tmp/four" --config "$src/config/default.yaml" --set seed=9

# 4. Bounded ranges and unknown options.
expect 2 "--seconds: '-1' is not a number in [0, 1000000]" "The monitor refuses negative seconds" -- \
    "$monitor" --run-dir "$tmp/four" --seconds -1
expect 2 "unknown option '--bogus'" "The monitor refuses an unknown option" -- "$monitor" --run-dir "$tmp/four" --bogus 1
expect 2 "unknown option '--config'" "The monitor, which takes its run's scenario, refuses --config" -- \
    "$monitor" --run-dir "$tmp/four" --config x.yaml
expect 2 "swarm-monitor: which run? --run-dir DIR" "The monitor without a run says what it needs" -- "$monitor"
expect 2 "no verb 'bogus'" "The monitor names its verbs" -- "$monitor" bogus --run-dir "$tmp/four"
expect 2 "echo: no topic 'swarm/nope'" "The monitor's echo names the topics" -- \
    "$monitor" echo swarm/nope --run-dir "$tmp/four"
expect 2 "--robot applies to swarm/sensors" "echo --robot on a topic of the whole swarm is refused" -- \
    "$monitor" echo swarm/tick --robot 1 --run-dir "$tmp/four"
expect 2 "replay writes into one run" "replay into every run of a domain is refused" -- \
    "$monitor" replay "$tmp/none.rec" --domain 5
expect 2 "--matched-file needs --run-dir" "record --matched-file without a run's config is refused" -- \
    "$monitor" record "$tmp/none.rec" --domain 5 --matched-file "$tmp/m"
printf '{"swarm_recording":1,"run":"*","domain":5}\n{"t":0,"topic":"swarm/tick","cdr":"0001"}\n' >"$tmp/short.rec"
expect 1 "short.rec:2: \"cdr\" is not a sample of swarm/tick" "A recording with a sample that is no sample is refused, naming its line" -- \
    "$monitor" replay "$tmp/short.rec" --domain 5 --run-id 00000000000000ff
expect 1 "dds.profile: no profile 'nope'" "A DDS profile that does not exist is refused, naming the key" -- \
    "$world" --set dds.profile=nope --write-config "$tmp/c.yaml"
expect 1 "run-id: missing" "A run directory without a run id is refused, naming the file" -- \
    "$monitor" --run-dir "$tmp/noid"
expect 1 "run-id: not a run id" "A run id that is no id is refused" -- "$monitor" --run-dir "$tmp/badid"
expect 2 "more than 10000 values" "swarm-metrics refuses a --delays range of a billion values" -- \
    "$metrics" "$tmp/none" --delays 0:1e9:1e-9
expect 2 "unknown option '--bogus'" "swarm-metrics refuses an unknown option" -- "$metrics" "$tmp/none" --bogus
expect 2 "unexpected argument 'b'" "swarm-metrics refuses a second run" -- "$metrics" a b
expect 1 "clock.dead_robot_timeout: must be in (0, 3600]" "A dead-robot timeout beyond an hour is refused" -- \
    "$world" --set clock.dead_robot_timeout=1e300 --write-config "$tmp/c.yaml"
expect 1 "clock.startup_timeout: must be in (0, 3600]" "A startup timeout beyond an hour is refused" -- \
    "$world" --set clock.startup_timeout=1e9 --write-config "$tmp/c.yaml"

# 5. A live world needs its run directory.
expect 2 "swarm-world: --run-dir is required" "swarm-world without arguments starts nothing" -- "$world"
expect 2 "--write-config takes no --run-dir, --interface, --peers or --start-when" "swarm-world refuses --write-config with a run" -- \
    "$world" --write-config "$tmp/c.yaml" --run-dir "$tmp/w"
expect 2 "--print takes only --config and --set, not --run-dir" "swarm-world refuses --print with a run" -- \
    "$world" --print swarm.robots --run-dir "$tmp/w"
expect 2 "--print: 'swarm.robot' is no key of the config" "swarm-world --print names a key it does not have" -- \
    "$world" --print swarm.robot
[ "$("$world" --set arena.area=14 --print swarm.robots 2>/dev/null)" = 42 ] \
    && pass "swarm-world --print gives the effective value (14 m² at 3 robots/m²: 42)" \
    || fail "swarm-world --print swarm.robots is not 42 for 14 m²"
[ "$("$world" --set dds.security=on --print dds.security 2>/dev/null)" = on ] \
    && pass "swarm-world --print gives a value that is no number" || fail "swarm-world --print dds.security"

# 6. The default config from any directory; a given relative one relative to the CWD.
expect 0 "" "swarm-world --write-config finds the default config from another directory" -- \
    "$world" --write-config "$tmp/c.yaml"
[ -s "$tmp/c.yaml" ] && pass "... and writes the snapshot" || fail "no snapshot written"
expect 1 "default.yaml" "A relative --config is relative to the CWD, not to the source tree" -- \
    "$world" --config default.yaml --write-config "$tmp/c2.yaml"
"$keygen" --out "$tmp/keys" >/dev/null 2>"$tmp/err" && [ -s "$tmp/keys/genesis.yaml" ] \
    && pass "swarm-keygen without --config uses the shipped default" || { fail "swarm-keygen default"; cat "$tmp/err" >&2; }

# 7. launch/swarm.sh: an option without its value.
for opt in --set --name --runs --links --record; do
    expect 2 "swarm.sh: $opt needs a value" "swarm.sh $opt without a value is a usage error" -- \
        bash "$src/launch/swarm.sh" "$opt"
done
expect 2 "the file exists (a recording is never overwritten)" "swarm.sh --record never overwrites a file" -- \
    bash "$src/launch/swarm.sh" --record "$tmp/c.yaml"

# 8. launch/swarm.sh never mixes two runs' files: a reused --name is refused unless --force.
mkdir -p "$tmp/runs/old/events" "$tmp/runs/other"
cp "$tmp/four/config.yaml" "$tmp/runs/old/"
echo stale >"$tmp/runs/old/events/node-7.jsonl"
expect 2 "swarm.sh: run directory $tmp/runs/old exists: --force replaces it" \
    "swarm.sh refuses to reuse a run directory" -- bash "$src/launch/swarm.sh" --runs "$tmp/runs" --name old
[ -s "$tmp/runs/old/events/node-7.jsonl" ] && [ -z "$(ls -A "$tmp/runs" | grep -v '^old$\|^other$')" ] \
    && pass "... and leaves it, and the runs directory, as they were" || fail "the refused launch touched $tmp/runs"
expect 2 "not a run directory (no config.yaml beside a run-id or events/): not replaced" \
    "--force replaces only a run directory" -- bash "$src/launch/swarm.sh" --runs "$tmp/runs" --name other --force
mkdir -p "$tmp/runs/project/src" && cp "$tmp/four/config.yaml" "$tmp/runs/project/" && echo code >"$tmp/runs/project/src/main.c"
expect 2 "not a run directory" "--force refuses a project folder that merely has a config.yaml" -- \
    bash "$src/launch/swarm.sh" --runs "$tmp/runs" --name project --force
[ -s "$tmp/runs/project/src/main.c" ] && pass "... and its src/ stays" || fail "--force deleted a project's src/"
expect 2 "--force replaces a named run: it needs --name" "--force without --name is a usage error" -- \
    bash "$src/launch/swarm.sh" --force
expect 1 "chain.period" "A bad config is refused before a run directory is claimed" -- \
    bash "$src/launch/swarm.sh" --runs "$tmp/runs" --name new --set chain.period=-1
[ ! -e "$tmp/runs/new" ] && pass "... and none is" || fail "a refused config left $tmp/runs/new"

# 8b. A links file is checked before anything starts (issue 24): a missing one by its own path,
# a bad one with its line, and no run directory is claimed.
expect 2 "swarm.sh: --links /nonexist/x.links: no such file" "swarm.sh names a missing links file" -- \
    bash "$src/launch/swarm.sh" --runs "$tmp/runs" --name linked --links /nonexist/x.links
printf '0-99999999999999999999999: all\n' >"$tmp/huge.links"
expect 1 "huge.links:1: tick 99999999999999999999999 is out of range" \
    "swarm.sh refuses a links file with a tick out of range before it starts" -- \
    bash "$src/launch/swarm.sh" --runs "$tmp/runs" --name linked --links "$tmp/huge.links"
[ ! -e "$tmp/runs/linked" ] && pass "... and claims no run directory" || fail "a refused links file left $tmp/runs/linked"

# 9. swarm-sim never overwrites a run either (issue 24), says what a config cannot do, and ends
# with the timeline as swarm.sh does.
"$sim" --run-dir "$tmp/simrun" --set clock.duration=1 --no-picture >"$tmp/sim.out" 2>/dev/null
grep -q '^  t_a1 ' "$tmp/sim.out" && [ -s "$tmp/simrun/result.json" ] \
    && pass "swarm-sim prints the run's timeline and writes result.json" || fail "swarm-sim printed no timeline"
cp "$tmp/simrun/result.json" "$tmp/result.before"
expect 2 "$tmp/simrun holds a run already: --force replaces it" "swarm-sim refuses a run directory that holds a run" -- \
    "$sim" --run-dir "$tmp/simrun" --set clock.duration=0.5 --no-picture
cmp -s "$tmp/simrun/result.json" "$tmp/result.before" && pass "... and leaves its result as it was" \
    || fail "the refused swarm-sim touched the old run"
mkdir "$tmp/simrun/notes" && echo mine >"$tmp/simrun/notes/keep.txt"
expect 0 "" "swarm-sim --force replaces a run" -- "$sim" --run-dir "$tmp/simrun" --set clock.duration=0.5 --no-picture --force
[ -s "$tmp/simrun/notes/keep.txt" ] && grep -q '"duration": 0.5\|duration: 0.5' "$tmp/simrun/config.yaml" \
    && pass "... keeping what no run wrote there" || fail "--force lost notes/ or kept the old config"
expect 0 "warning: 5 robots cannot switch: |R_async| = glbs.r_est + glbs.delta_r_sync + glbs.delta_r_async = 7" \
    "swarm-sim says before the run that 5 robots cannot switch" -- \
    "$sim" --run-dir "$tmp/few" --set swarm.robots=5 --set clock.duration=0.5 --no-picture --no-metrics
expect 0 "warning: 5 robots cannot switch" "... and so does swarm.sh's config check" -- \
    "$world" --set swarm.robots=5 --write-config "$tmp/few.yaml"

# 10. A program that adds its files to a run refuses a run that has them (issue 24): a second
# world emptied a finished run's trace, a second keygen replaced its keys and run id.
cp -r "$tmp/four" "$tmp/done" && echo kept >"$tmp/done/trace.tsv"
expect 2 "$tmp/done holds trace.tsv already: a world has run there" "swarm-world refuses a run a world has written" -- \
    "$world" --run-dir "$tmp/done"
[ "$(cat "$tmp/done/trace.tsv")" = kept ] && pass "... and leaves its trace" || fail "swarm-world touched the old trace"
run_id=$(cat "$tmp/four/run-id")
expect 2 "$tmp/four holds run-id already: swarm-keygen has run there" "swarm-keygen refuses a run it has written" -- \
    "$keygen" --config "$tmp/four/config.yaml" --out "$tmp/four"
[ "$(cat "$tmp/four/run-id")" = "$run_id" ] && pass "... and keeps its run id" || fail "swarm-keygen replaced the run id"
expect 2 "$tmp/four/config.yaml is a run's config" "--write-config refuses a run's config.yaml" -- \
    "$world" --write-config "$tmp/four/config.yaml"
"$world" --write-config "$tmp/plain.yaml" 2>/dev/null && "$world" --write-config "$tmp/plain.yaml" 2>/dev/null \
    && pass "... and writes any other file again" || fail "--write-config refused a plain file"

# 11. swarm-progress ends when its world is gone, as after kill -9 of the launcher and the world
# (issue 24): it waited for a summary nobody would write.
tail -f /dev/null & # a stand-in world: a process that lives until it is killed
fake_world=$!
"$build/run/swarm-progress" --run-dir "$tmp/four" --world-pid "$fake_world" 2>/dev/null &
progress=$!
kill -9 "$fake_world"; wait "$fake_world" 2>/dev/null || true
if timeout 30 tail --pid="$progress" -f /dev/null; then
    rc=0; wait "$progress" || rc=$?
    [ "$rc" -eq 0 ] && pass "swarm-progress ends when its world is gone" || fail "swarm-progress --world-pid exited $rc"
else fail "swarm-progress outlived its world"; kill "$progress"; fi

# Nothing above wrote into the CWD.
if [ -z "$(ls -A "$tmp/cwd")" ]; then pass "No tool wrote into the current directory"
else fail "the CWD holds $(ls -A "$tmp/cwd" | tr '\n' ' ')"; fi

[ "$failures" -eq 0 ] || { echo "$failures check(s) failed" >&2; exit 1; }
echo "cli: every check passed"
