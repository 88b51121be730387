#!/usr/bin/env bash
# swarm-monitor against a live 3-robot swarm started by launch/swarm.sh, every robot linked to
# every other (so that swarm/chain carries messages). Run inside test/system/in_netns.sh (root).
#   test/system/monitor_test.sh SOURCE_DIR BUILD_DIR verbs
#     list shows every topic; echo decodes a sample of every topic (and --robot filters);
#     hz reports a rate for each; chain tabulates every robot; record then replay round-trips;
#     ROS 2 habits: info -v with every endpoint's QoS, /topic, echo --once --field, behaviour
#     names, hz and bw of chosen topics, one-line usage errors.
#   test/system/monitor_test.sh SOURCE_DIR BUILD_DIR passive
#     a lockstep run's files are byte-identical with and without a monitor recording it.
#   test/system/monitor_test.sh SOURCE_DIR BUILD_DIR mcap CLIENTS
#     a lockstep run recorded from its first tick into MCAP: the MCAP project's own reader and
#     Foxglove's IDL decoder (npm, installed into CLIENTS by test/clients/install.sh) decode every
#     message against the schema in the file, and count what bag-info and record count; replayed
#     from the MCAP file, the samples come back byte for byte; echo on the ended run says it has
#     ended. Skips (77) without the clients.
#   test/system/monitor_test.sh SOURCE_DIR BUILD_DIR foxglove CLIENTS
#     swarm-monitor foxglove on a live swarm: Foxglove's own client (@foxglove/ws-protocol, npm)
#     sees every channel, subscribes to each and decodes what comes, the scene and the chain
#     heads included; and a lockstep run is byte-identical with the bridge attached. Skips (77)
#     without the clients.
#   test/system/monitor_test.sh SOURCE_DIR BUILD_DIR capture
#     under dds.profile udp, a capture on lo holds user DATA of every topic (tshark decodes it);
#     with dds.statistics, every participant writes Fast DDS's statistics topics.
set -euo pipefail
src=$1 build=$2 mode=$3
monitor=$build/run/swarm-monitor
tmp=$(mktemp -d "${TMPDIR:-/tmp}/monitor-test.XXXXXX")
pids=()
cleanup() {
    # TERM: a background bash ignores INT.
    for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
    wait 2>/dev/null || true
    rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
topics=(swarm/tick swarm/sensors swarm/links swarm/actuation swarm/world swarm/chain)
echo "0-: all" >"$tmp/all.links"

# Starts a 3-robot swarm named $1 (more --set in the rest); $run is its directory once it has an id.
start_swarm() {
    local name=$1
    shift
    SWARM_BUILD_DIR=$build "$src/launch/swarm.sh" --runs "$tmp" --name "$name" --links "$tmp/all.links" \
        --set swarm.robots=3 "$@" >"$tmp/$name.out" 2>&1 &
    swarm_pid=$!
    pids+=("$swarm_pid")
    run=$tmp/$name
    for _ in $(seq 300); do [ -s "$run/run-id" ] && return 0; sleep 0.1; done
    fail "the swarm wrote no run id: $(cat "$tmp/$name.out")"
}

# The URL a bridge (PID $2) says it listens on in its stderr $1, read as the line comes; empty
# when the bridge exits without saying it.
bridge_url() {
    grep -m1 -oE "ws://[^ ]+" < <(tail -n +1 -F --pid="$2" "$1" 2>/dev/null) || true
}

# Replays recording $1 at rate $2 into a run of its own on domain 77, recorded into
# $tmp/replayed.rec as JSON lines.
replay_recorded() {
    local replay_id=00000000000000ff replay_domain=77
    "$monitor" record "$tmp/replayed.rec" --domain $replay_domain --run-id $replay_id --seconds 20 &
    local recorder=$!
    pids+=("$recorder")
    "$monitor" replay "$1" --domain $replay_domain --run-id $replay_id --rate "$2"
    wait "$recorder"
}

case $mode in
verbs)
    # In real time the swarm runs long enough for every verb, however long a late joiner takes to
    # catch up on a busy machine (the cleanup ends it).
    start_swarm live --set clock.mode=realtime --set clock.duration=300
    "$monitor" list --run-dir "$run" --seconds 5 >"$tmp/list.txt"
    for t in "${topics[@]}"; do
        grep -q "^$t " "$tmp/list.txt" || fail "list shows no $t: $(cat "$tmp/list.txt")"
    done
    grep -q "^swarm/chain  *swarm_msgs::ChainMessage  *3  *3 " "$tmp/list.txt" ||
        fail "list does not show 3 chain writers and 3 inboxes: $(cat "$tmp/list.txt")"

    for t in "${topics[@]}"; do
        "$monitor" echo "$t" --run-dir "$run" --count 1 --seconds 20 >"$tmp/echo.txt"
        python3 - "$t" "$tmp/echo.txt" <<'EOF' || fail "echo $t: $(cat "$tmp/echo.txt")"
import json, sys
topic, path = sys.argv[1], sys.argv[2]
lines = open(path).read().splitlines()
assert len(lines) == 1, f"{len(lines)} lines"
sample = json.loads(lines[0])
# One field each topic must have decoded, by its IDL name.
expect = {"swarm/tick": "alive", "swarm/sensors": "proximity", "swarm/links": "adjacency",
          "swarm/actuation": "left_speed", "swarm/world": "fire", "swarm/chain": "status"}[topic]
assert expect in sample, f"no {expect} in {sample}"
if topic == "swarm/world":
    assert len(sample["robots"]) == 3 and "burning" in sample["fire"], sample
EOF
    done
    "$monitor" echo swarm/chain --robot 2 --run-dir "$run" --count 5 --seconds 20 >"$tmp/echo2.txt"
    python3 - "$tmp/echo2.txt" <<'EOF' || fail "echo --robot 2: $(cat "$tmp/echo2.txt")"
import json, sys
samples = [json.loads(l) for l in open(sys.argv[1])]
assert len(samples) == 5 and all(2 in (s["sender"], s["receiver"]) for s in samples), samples
EOF

    "$monitor" info /swarm/chain -v --run-dir "$run" --seconds 20 >"$tmp/info.txt"
    python3 - "$tmp/info.txt" <<'EOF' || fail "info /swarm/chain -v: $(cat "$tmp/info.txt")"
import re, sys
text = open(sys.argv[1]).read()
assert text.startswith("Type: swarm_msgs::ChainMessage\nPublisher count: 3\n"), text[:200]
blocks = text.split("Participant name: ")[1:]
writers = [b for b in blocks if "Endpoint type: PUBLISHER" in b]
assert len(writers) == 3, f"{len(writers)} writers"
for b in writers:
    assert re.search(r"  Reliability: (RELIABLE|BEST_EFFORT)\n", b) and "  Durability: " in b, b
    assert not b.startswith("(not yet discovered)"), b
print("info:", sorted({b.split(chr(10))[0] for b in writers}))
EOF
    # ROS 2 habits: a leading slash, --once and --field, behaviours by name, hz and bw of chosen
    # topics with the period's spread and the sizes.
    "$monitor" echo /swarm/world --once --field robots.1.behaviour --run-dir "$run" --seconds 20 >"$tmp/field.txt"
    grep -Eqx '"(detect_fire|navigate_to_fire|at_fire|extinguish|done)"' "$tmp/field.txt" ||
        fail "echo /swarm/world --once --field robots.1.behaviour: $(cat "$tmp/field.txt")"
    "$monitor" hz /swarm/tick swarm/world --run-dir "$run" --seconds 4 >"$tmp/hz2.txt"
    grep -Eq "^total swarm/tick +[1-9][0-9.]* Hz  [0-9]+ samples in 4.0 s  period min [0-9.]+ s max [0-9.]+ s std dev [0-9.]+ s$" \
        "$tmp/hz2.txt" || fail "hz /swarm/tick gives no rate with the period's spread: $(cat "$tmp/hz2.txt")"
    [ "$(grep -c '^total ' "$tmp/hz2.txt")" -eq 2 ] || fail "hz of two topics printed other totals: $(cat "$tmp/hz2.txt")"
    "$monitor" bw swarm/sensors --run-dir "$run" --seconds 3 >"$tmp/bw.txt"
    grep -Eq "^total swarm/sensors +[1-9][0-9.]* B/s  [0-9]+ samples in 3.0 s  size mean [0-9]+ B min [0-9]+ B max [0-9]+ B$" \
        "$tmp/bw.txt" || fail "bw swarm/sensors: $(cat "$tmp/bw.txt")"
    rc=0
    "$monitor" hz --run-dir "$run" --domain 3 2>"$tmp/usage.txt" || rc=$?
    [ $rc -eq 2 ] && [ "$(wc -l <"$tmp/usage.txt")" -eq 2 ] && grep -q "^Run 'swarm-monitor --help' for the usage.$" "$tmp/usage.txt" ||
        fail "a usage error is not one line and a pointer to --help: $(cat "$tmp/usage.txt")"
    rc=0
    "$monitor" echo swarm/tick 2>"$tmp/usage.txt" || rc=$?
    [ $rc -eq 2 ] && grep -q "which run? --run-dir DIR" "$tmp/usage.txt" || fail "no run named: $(cat "$tmp/usage.txt")"

    "$monitor" hz --run-dir "$run" --seconds 5 >"$tmp/hz.txt"
    for t in "${topics[@]}"; do
        grep -Eq "^total $t +[0-9.]+ Hz" "$tmp/hz.txt" || fail "hz has no total for $t: $(cat "$tmp/hz.txt")"
        grep -Eq "^total $t +0\.00 Hz" "$tmp/hz.txt" && fail "hz saw no sample of $t: $(cat "$tmp/hz.txt")"
    done

    # A table follows each second's. A monitor that joins a running swarm sees the world's state
    # once the world's writer and its reader have told each other where they stand, which on a
    # busy machine takes a heartbeat or more: the test waits for the first table with three heads.
    # Five joins in a row: a reader that Fast DDS leaves deaf to the world (about one join in
    # eight before dds::Reader::renew_if_silent) shows as behaviour "?" for good.
    head_row='^ +[0-9]+ +[a-z_]+ +[0-9]+ +[0-9a-f]{8} +[0-9]+ +[0-9,]+$'
    for join in 1 2 3 4 5; do
        "$monitor" chain --run-dir "$run" --seconds 60 >"$tmp/chain.txt" &
        chain_pid=$!
        table=$(tail -F --pid=$chain_pid "$tmp/chain.txt" 2>/dev/null | {
            t='' heads=0
            while IFS= read -r line; do
                [[ $line != tick\ * ]] || { t='' heads=0; }
                t+=$line$'\n'
                [[ ! $line =~ $head_row ]] || heads=$((heads + 1))
                [ "$heads" -lt 3 ] || { printf '%s' "$t"; kill $chain_pid; break; }
            done
        }) || true # tail may end on the pipe closed behind it
        wait $chain_pid 2>/dev/null || true
        [ -n "$table" ] || table=$(cat "$tmp/chain.txt")
        for r in 0 1 2; do
            grep -Eq "^ +$r +[a-z_]+ +[0-9]+ +[0-9a-f]{8} +[0-9]+ +[0-9,]+$" <<<"$table" ||
                fail "chain (join $join) shows no head for robot $r: $table"
        done
    done

    "$monitor" record "$tmp/live.rec" --run-dir "$run" --seconds 5
    replay_recorded "$tmp/live.rec" 0
    python3 - "$tmp/live.rec" "$tmp/replayed.rec" <<'EOF' || fail "record then replay does not round-trip"
import json, sys
def samples(path):
    lines = [json.loads(l) for l in open(path)]
    return sorted((s["topic"], s["cdr"]) for s in lines[1:])
live, replayed = samples(sys.argv[1]), samples(sys.argv[2])
topics = {t for t, _ in live}
assert len(topics) == 6, f"the live recording has only {sorted(topics)}"
assert live == replayed, f"{len(live)} samples recorded, {len(replayed)} replayed back"
print(f"record/replay: {len(live)} samples of {len(topics)} topics round-trip")
EOF
    ;;
passive)
    # Lockstep: the same config and seed twice, once recorded from its first tick by a monitor
    # (launch/swarm.sh --record: the world holds tick 0 until the monitor has matched every writer).
    sets=(--set clock.duration=200 --set seed=5)
    start_swarm alone "${sets[@]}"
    wait "$swarm_pid" || fail "the run without a monitor failed: $(cat "$tmp/alone.out")"
    start_swarm watched "${sets[@]}" --record "$tmp/watched.rec"
    wait "$swarm_pid" || fail "the run with a monitor failed: $(cat "$tmp/watched.out")"
    grep -q "the first tick waits for" "$run/logs/world.log" || fail "the world did not wait: $(cat "$run/logs/world.log")"
    for f in trace.tsv fire.jsonl heads.txt result.json events/node-0.jsonl events/node-1.jsonl events/node-2.jsonl; do
        cmp "$tmp/alone/$f" "$tmp/watched/$f" || fail "$f differs with a monitor attached"
    done
    python3 - "$tmp/watched.rec" <<'EOF' || fail "--record did not record every topic from tick 0"
import json, sys
samples = [json.loads(l) for l in open(sys.argv[1]) if l.strip()][1:]  # after the header
assert len({s["topic"] for s in samples}) == 6, {s["topic"] for s in samples}
# ClockTick's CDR: a 4-byte encapsulation header, then the tick (uint64, little-endian).
ticks = [int.from_bytes(bytes.fromhex(s["cdr"])[4:12], "little") for s in samples if s["topic"] == "swarm/tick"]
assert ticks[0] == 0, f"its first tick is {ticks[0]}"
print(f"passive: {len(samples)} samples of every topic recorded, ticks from {ticks[0]} to {max(ticks)}; "
      "the run's files are identical")
EOF
    # launch/swarm.sh drew the run: one robot element per robot.
    robots=$(grep -o '<circle class="robot" data-robot="[0-9]*"' "$tmp/watched/picture.html" | sort -u | wc -l)
    [ "$robots" -eq 3 ] || fail "launch/swarm.sh's picture.html has $robots robot elements, not 3"
    grep -q "swarm.sh: t .* / 200.0 s " "$tmp/watched.out" || fail "launch/swarm.sh showed no progress line"
    ;;
mcap)
    clients=$4
    [ ! -e "$clients/SKIP" ] || { echo "SKIP: $(cat "$clients/SKIP")"; exit 77; }
    start_swarm recorded --set clock.duration=60 --set seed=5 --record "$tmp/run.mcap"
    wait "$swarm_pid" || fail "the recorded run failed: $(cat "$tmp/recorded.out")"
    rc=0
    "$monitor" echo swarm/tick --run-dir "$run" --seconds 30 2>"$tmp/ended.txt" || rc=$?
    [ $rc -eq 1 ] && grep -q "has ended (its world-summary.json is written)" "$tmp/ended.txt" ||
        fail "echo on a run that has ended does not say so: $(cat "$tmp/ended.txt")"
    recorded=$(sed -nE 's/^swarm-monitor: recorded ([0-9]+) samples.*/\1/p' "$run/logs/monitor.log")
    [ -n "$recorded" ] || fail "the recorder said nothing: $(cat "$run/logs/monitor.log")"
    "$monitor" bag-info "$tmp/run.mcap" >"$tmp/info.txt" || fail "bag-info: $(cat "$tmp/info.txt")"
    cat "$tmp/info.txt"
    node "$clients/read_mcap.mjs" "$tmp/run.mcap" --cdr >"$tmp/read.json" || fail "@mcap/core could not read it"
    # At the recorded pace, which the recorder kept up with live (at once, a burst of a thousand
    # samples overruns the readers' history).
    replay_recorded "$tmp/run.mcap" 1
    python3 - "$tmp/read.json" "$tmp/info.txt" "$recorded" "$(cat "$run/run-id")" "$tmp/replayed.rec" <<'EOF' ||
import json, re, sys
read = json.load(open(sys.argv[1]))
info = open(sys.argv[2]).read()
recorded, run_id = int(sys.argv[3]), sys.argv[4]
counts = read["counts"]
assert len(counts) == 6, f"the recording has only {sorted(counts)}"
assert sum(counts.values()) == recorded, f"@mcap/core decoded {sum(counts.values())}, record wrote {recorded}"
listed = {m[0]: int(m[1]) for m in re.findall(r"Topic: (\S+) \| Type: \S+ \| Count: (\d+)", info)}
assert listed == counts, f"bag-info counts {listed}, @mcap/core {counts}"
assert f"Messages:          {recorded}\n" in info and f"Run:               {run_id} " in info, info
assert read["run"]["run"] == run_id, read["run"]
assert read["types"]["/swarm/tick"] == "swarm_msgs::ClockTick", read["types"]
assert read["first"]["/swarm/tick"]["tick"] == 0, "recorded from the first tick"
assert len(read["first"]["/swarm/world"]["robots"]) == 3, read["first"]["/swarm/world"]
lines = [json.loads(l) for l in open(sys.argv[5])][1:]
replayed = sorted((s["topic"], s["cdr"]) for s in lines)
live = sorted((t[1:], c) for t, c in read["cdr"])
assert live == replayed, f"{len(live)} samples in the MCAP file, {len(replayed)} replayed back"
print(f"mcap: {recorded} samples of 6 topics decoded by @mcap/core and @foxglove/omgidl-serialization, "
      "counted alike by bag-info, replayed back byte for byte")
EOF
        fail "the MCAP recording does not hold what was recorded"
    ;;
foxglove)
    clients=$4
    [ ! -e "$clients/SKIP" ] || { echo "SKIP: $(cat "$clients/SKIP")"; exit 77; }
    # A live swarm, the bridge on a free port, and Foxglove's own client subscribed to everything.
    start_swarm live --set clock.mode=realtime --set clock.duration=300
    "$monitor" foxglove --port 0 --run-dir "$run" 2>"$tmp/bridge.err" &
    bridge=$!
    pids+=("$bridge")
    url=$(bridge_url "$tmp/bridge.err" "$bridge")
    [ -n "$url" ] || fail "the bridge did not say where it listens: $(cat "$tmp/bridge.err")"
    node "$clients/foxglove_ws.mjs" "$url" 60 >"$tmp/ws.json" || fail "@foxglove/ws-protocol failed: $(cat "$tmp/ws.json")"
    python3 - "$tmp/ws.json" <<'EOF' || fail "the bridge did not serve what Foxglove needs: $(cat "$tmp/ws.json")"
import json, sys
got = json.load(open(sys.argv[1]))
assert not got["errors"], got["errors"]
assert got["serverInfo"] and got["serverInfo"]["op"] == "serverInfo", got["serverInfo"]
topics = {c["topic"]: c for c in got["advertised"]}
for t in ("tick", "sensors", "links", "actuation", "world", "chain"):
    c = topics[f"/swarm/{t}"]
    assert c["encoding"] == "cdr" and c["schemaEncoding"] == "omgidl", c
assert topics["/swarm/scene"]["schemaName"] == "foxglove.SceneUpdate", topics["/swarm/scene"]
assert len(topics) == 8, sorted(topics)
missing = [t for t, n in got["counts"].items() if n == 0]
assert not missing, f"nothing decoded on {missing}"
assert len(got["first"]["/swarm/world"]["robots"]) == 3, got["first"]["/swarm/world"]
scene = got["first"]["/swarm/scene"]["entities"][0]
assert len(scene["spheres"]) == 3 and len(scene["texts"]) == 3 and len(scene["arrows"]) == 3, scene
assert len(got["first"]["/swarm/chain_heads"]["heights"]) == 3, got["first"]["/swarm/chain_heads"]
print("foxglove:", {t: n for t, n in sorted(got["counts"].items())})
EOF
    kill -TERM "$bridge"
    wait "$bridge" || fail "the bridge did not leave cleanly: $(cat "$tmp/bridge.err")"
    # Passive: a lockstep run is byte-identical with the bridge matched before its first tick and
    # a client subscribed to every channel.
    sets=(--set clock.duration=100 --set seed=5)
    start_swarm alone "${sets[@]}"
    wait "$swarm_pid" || fail "the run without a bridge failed: $(cat "$tmp/alone.out")"
    start_swarm bridged "${sets[@]}" --start-when "$tmp/bridge.matched"
    "$monitor" foxglove --port 0 --run-dir "$run" --matched-file "$tmp/bridge.matched" 2>"$tmp/bridge2.err" &
    bridge=$!
    pids+=("$bridge")
    url=$(bridge_url "$tmp/bridge2.err" "$bridge")
    node "$clients/foxglove_ws.mjs" "$url" 120 >"$tmp/ws2.json" &
    pids+=("$!")
    wait "$swarm_pid" || fail "the run with a bridge failed: $(cat "$tmp/bridged.out")"
    for f in trace.tsv fire.jsonl heads.txt result.json events/node-0.jsonl events/node-1.jsonl events/node-2.jsonl; do
        cmp "$tmp/alone/$f" "$tmp/bridged/$f" || fail "$f differs with the bridge attached"
    done
    kill -TERM "$bridge"
    ;;
capture)
    tshark -i lo -w "$tmp/lo.pcapng" -q 2>"$tmp/tshark.err" &
    tshark=$!
    pids+=("$tshark")
    for _ in $(seq 100); do grep -q "Capturing on" "$tmp/tshark.err" && break; sleep 0.1; done
    start_swarm captured --set dds.profile=udp --set dds.statistics=true --set clock.mode=realtime \
        --set clock.duration=12
    # A reader of every topic: the world state and the link mask have no other.
    "$monitor" hz --run-dir "$run" --seconds 6 >/dev/null
    # dds.statistics: every participant has Fast DDS's statistics writers, for Fast DDS Monitor.
    "$monitor" list --run-dir "$run" --seconds 3 >"$tmp/list.txt"
    grep -Eq "^_fastdds_statistics_data_count +eprosima::fastdds::statistics::EntityCount +[4-9] " "$tmp/list.txt" ||
        fail "dds.statistics: no statistics writer of every participant: $(cat "$tmp/list.txt")"
    wait "$swarm_pid" || fail "the udp run failed: $(cat "$tmp/captured.out")"
    kill -INT "$tshark"
    wait "$tshark" || true
    # DATA submessages (0x15) of application writers (entity kinds 0x02, 0x03), by the topic
    # tshark's RTPS dissector names from the discovery it captured too.
    tshark -r "$tmp/lo.pcapng" -Y rtps -T json --no-duplicate-keys 2>/dev/null >"$tmp/lo.json"
    python3 - "$tmp/lo.json" "${topics[@]}" <<'EOF' || fail "the capture lacks user DATA"
import json, sys
packets = json.load(open(sys.argv[1]))
def listify(v):
    return v if isinstance(v, list) else [v]
seen = {}
for p in packets:
    for rtps in listify(p["_source"]["layers"].get("rtps", [])):
        for sm_id, tree in zip(listify(rtps.get("rtps.sm.id", [])), listify(rtps.get("rtps.sm.id_tree", []))):
            if sm_id != "0x15" or "rtps.sm.wrEntityId_tree" not in tree:
                continue
            kind = listify(tree["rtps.sm.wrEntityId_tree"]["rtps.sm.wrEntityId.entityKind"])[0]
            info = tree.get("[Topic Information (from Discovery)]")
            if kind in ("0x02", "0x03") and info:
                topic = listify(info["rtps.param.topicName"])[0]
                seen[topic] = seen.get(topic, 0) + 1
missing = [t for t in sys.argv[2:] if t not in seen]
assert not missing, f"no user DATA of {missing}; seen {seen}"
print("capture: user DATA per topic", seen)
EOF
    ;;
*) fail "no mode $mode" ;;
esac
echo "monitor_test $mode: ok"
