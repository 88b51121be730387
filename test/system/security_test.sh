#!/usr/bin/env bash
# DDS Security end to end: a secured swarm (dds.security: on, launch/security.sh) completes the
# fire scenario while four intruders try to read and write every topic, and its files are those
# of swarm-sim's run of the same config, byte for byte, so that nothing an intruder wrote reached
# a robot or the world. Run inside test/system/in_netns.sh (root).
#   test/system/security_test.sh SOURCE_DIR BUILD_DIR
# The intruders (swarm-intruder), each writing as robot 2:
#   plain     no DDS Security at all
#   outsider  a whole PKI of its own for the same run id (its own CA; the world's identity)
#   robot-1   robot 1's genuine certificate and permissions
#   forged    robot 1's genuine certificate and key, with permissions that grant everything,
#             signed by a CA of its own
# The monitor, with its read-only certificate, records every topic, and its replay is refused.
set -euo pipefail
src=$1 build=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/security-test.XXXXXX")
pids=()
cleanup() {
    for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
    wait 2>/dev/null || true
    rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A small swarm that reaches every GLBS milestone and puts the fire out (as isolation_test.cpp's), run
# for 120 s of sim time (some 3 wall s) so that the intruders are in place for most of it.
sets=(swarm.robots=4 arena.area=1 clock.duration=120 seed=1 glbs.r_est=2 glbs.delta_r_sync=1 glbs.delta_r_async=0
      glbs.imposed_delay=2 dds.security=on)
args=()
for s in "${sets[@]}"; do args+=(--set "$s"); done
# The monitor, with its read-only certificate, records from the first tick: the world holds it
# until the monitor has matched every writer of the run.
SWARM_BUILD_DIR=$build "$src/launch/swarm.sh" --runs "$tmp" --name secured --record "$tmp/monitor.jsonl" "${args[@]}" \
    >"$tmp/secured.out" 2>&1 &
swarm_pid=$!
pids+=("$swarm_pid")
run=$tmp/secured
# launch/security.sh writes the monitor's permissions last.
for _ in $(seq 300); do [ -s "$run/security/monitor.permissions.p7s" ] && break; sleep 0.05; done
[ -s "$run/security/monitor.permissions.p7s" ] || fail "no security documents: $(cat "$tmp/secured.out")"

# The outsider: the same names and grants, from a CA the swarm does not trust.
mkdir "$tmp/other"
cp "$run/config.yaml" "$run/run-id" "$tmp/other/"
SWARM_BUILD_DIR=$build "$src/launch/security.sh" "$tmp/other" 2>/dev/null
# The forger: robot 1's real identity, and permissions for everything signed by its own CA.
forged=$tmp/forged
mkdir "$forged"
cp "$run/security/ca.pem" "$run/security/robot-1.pem" "$run/security/robot-1.key" "$forged/"
openssl req -x509 -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 -subj "/CN=forger" \
    -keyout "$tmp/forger.key" -out "$forged/permissions_ca.pem" 2>/dev/null
openssl smime -verify -noverify -text -in "$run/security/governance.p7s" -out "$tmp/governance.xml" 2>/dev/null
subject=$(openssl x509 -in "$forged/robot-1.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
everything='<topics><topic>*</topic></topics><partitions><partition>*</partition></partitions>'
cat >"$tmp/forged.xml" <<EOF
<?xml version="1.0" encoding="utf-8"?>
<dds><permissions><grant name="robot-1"><subject_name>$subject</subject_name>
<validity><not_before>2000-01-01T00:00:00</not_before><not_after>2100-01-01T00:00:00</not_after></validity>
<allow_rule><domains><id_range><min>0</min><max>232</max></id_range></domains>
<publish>$everything</publish><subscribe>$everything</subscribe></allow_rule>
<default>DENY</default></grant></permissions></dds>
EOF
for doc in governance:governance forged:robot-1.permissions; do
    openssl smime -sign -text -in "$tmp/${doc%%:*}.xml" -out "$forged/${doc#*:}.p7s" -signer "$forged/permissions_ca.pem" \
        -inkey "$tmp/forger.key" 2>/dev/null
done

intruder() { # NAME [--security-dir D --identity I]
    local name=$1
    shift
    "$build/test/system/swarm-intruder" --run-dir "$run" --as-robot 2 --seconds 300 "$@" >"$tmp/$name.json" \
        2>"$tmp/$name.err" &
    pids+=($!)
    intruders+=($!)
}
intruders=()
intruder plain
intruder outsider --security-dir "$tmp/other/security" --identity world
intruder robot-1 --security-dir "$run/security" --identity robot-1
intruder forged --security-dir "$forged" --identity robot-1

wait "$swarm_pid" || fail "the secured swarm failed: $(tail -30 "$tmp/secured.out")"
sleep 1 # the intruders go on writing after the swarm's last tick
for pid in "${intruders[@]}"; do kill -TERM "$pid"; done
for pid in "${intruders[@]}"; do wait "$pid" || fail "an intruder failed: $(cat "$tmp"/*.err)"; done
grep -q "matched every writer of the run" "$run/logs/monitor.log" || fail "the monitor: $(cat "$run/logs/monitor.log")"

# The fire went out, and every file is swarm-sim's.
grep -q '"fire_out":true' "$run/fire.jsonl" || fail "the fire did not go out: $(tail -20 "$tmp/secured.out")"
"$build/run/swarm-sim" --config "$run/config.yaml" --run-dir "$tmp/sim" --no-picture >"$tmp/sim.out" 2>&1 ||
    fail "swarm-sim failed: $(cat "$tmp/sim.out")"
"$build/run/swarm-metrics" "$tmp/sim" >/dev/null 2>&1 || fail "swarm-metrics failed on swarm-sim's run"
for f in trace.tsv fire.jsonl heads.txt result.json; do
    cmp "$run/$f" "$tmp/sim/$f" || fail "$f of the secured swarm differs from swarm-sim's"
done
for f in "$tmp"/sim/events/*.jsonl; do
    cmp "$f" "$run/events/$(basename "$f")" || fail "$(basename "$f") differs from swarm-sim's"
done
grep -q '"invalid_actuations":0' "$run/world-summary.json" || fail "the world refused commands: $(cat "$run/world-summary.json")"

python3 - "$tmp" <<'EOF' || fail "an intruder got through (above)"
import json, sys
tmp = sys.argv[1]
every = ["swarm/tick", "swarm/sensors", "swarm/links", "swarm/actuation", "swarm/world", "swarm/chain"]
def report(name):
    # Fast DDS logs its refusals on stdout too: the report is the last line.
    r = json.loads(open(f"{tmp}/{name}.json").read().splitlines()[-1])
    print(name, r)
    return r
ok = True
def expect(cond, what):
    global ok
    if not cond:
        print("  not so:", what)
        ok = False
for name in ["plain", "outsider", "forged"]:
    r = report(name)
    if name == "outsider":
        # Its own CA's world identity: the world's writers (tick, links, world, sensors).
        expect(r["writers"] == 4 and r["writers_refused"] == ["swarm/actuation", "swarm/chain"], "the world's writers")
    else:
        # No security, or forged permissions: its own DDS let it create every endpoint.
        expect(r["readers"] == 6 and r["writers"] == 6, "it created all its endpoints")
    expect(r["matched_writers"] == 0 and r["matched_readers"] == 0, "the swarm matched none of its endpoints")
    expect(r["samples_read"] == 0, "it read nothing")
r = report("robot-1")
# Robot 1's own permissions refuse every writer as robot 2, and every reader robot 1 may not have.
expect(r["writers"] == 0 and r["writers_refused"] == every, "every writer as robot 2 refused")
expect(sorted(r["readers_refused"]) == sorted(["swarm/sensors", "swarm/links", "swarm/actuation", "swarm/world"]),
       "readers beyond robot 1's grants refused")
expect(r["matched_readers"] == 0, "nothing it wrote matched")
expect(r["samples_read"] > 0, "it read what robot 1 may read (the clock and the chain)")
sys.exit(0 if ok else 1)
EOF

# The monitor read every topic from the first tick on, and may write none.
python3 - "$tmp/monitor.jsonl" <<'EOF' || fail "the monitor did not record every topic from tick 0"
import json, sys
samples = [json.loads(l) for l in open(sys.argv[1]) if l.strip()][1:]  # after the header
topics = {s["topic"] for s in samples}
print("monitor recorded", sorted(topics))
assert len(topics) == 6, topics
# ClockTick's CDR: a 4-byte encapsulation header, then the tick (uint64, little-endian).
first = next(int.from_bytes(bytes.fromhex(s["cdr"])[4:12], "little") for s in samples if s["topic"] == "swarm/tick")
assert first == 0, f"its first tick is {first}"
EOF
if "$build/run/swarm-monitor" replay "$tmp/monitor.jsonl" --run-dir "$run" --wait 1 >"$tmp/replay.out" 2>&1; then
    fail "the monitor's replay was allowed: $(cat "$tmp/replay.out")"
fi
grep -q "cannot create a writer" "$tmp/replay.out" || fail "replay failed for another reason: $(cat "$tmp/replay.out")"
echo "PASS: a secured swarm put the fire out, as in swarm-sim, byte for byte; no intruder read or wrote"
