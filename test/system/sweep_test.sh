#!/usr/bin/env bash
# launch/sweep.sh end to end (CTest label `sweep`, no root): a tiny sweep (7 m², densities 2 and 4,
# 2 repetitions, 150 s) writes runs.csv with the right rows and columns, both figures and the
# report; a rerun skips finished runs (their result.json untouched) and redoes a deleted and a
# half-written one; another experiment into the same DIR and bad arguments fail with a clear
# message; swarm-sim --stop-after-ready gives the same result.json as the full run; and
# launch/compare-triggers.sh on one cell writes a sweep per configuration and the comparison; an
# experiment with network axes runs the same seeds at every point and writes delta-t.csv, and a
# point whose swarm chooses its own Δt runs beside its fixed twin (auto-delay.csv).
# usage: sweep_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
py=/usr/bin/python3
export SWARM_BUILD_DIR=$build SWARM_SWEEP_PROGRESS_EVERY=0
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sweep-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
# expect_fail NEEDLE CMD...: CMD exits 2 and its stderr contains NEEDLE
expect_fail() {
    local needle=$1; shift
    local rc=0
    "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
    if [ "$rc" -ne 2 ]; then fail "exit $rc (want 2): $*"; cat "$tmp/err" >&2; return; fi
    if ! grep -qF -- "$needle" "$tmp/err"; then fail "no '$needle' in the message of: $*"; cat "$tmp/err" >&2; return; fi
    pass "refused with '$needle': ${*: -4}"
}

cat >"$tmp/tiny.yaml" <<EOF
name: tiny
base: $src/config/default.yaml
seed: 7
arenas: [7]
densities: [2, 4]
repetitions: 2
delays: {from: 2.0, to: 30.0, step: 0.1}
duration: {7: 150}
stop_after_ready: {margin: 10}
set:
  glbs.r_est: 4
  comm.line_of_sight: true
EOF
out=$tmp/sweep
sweep=("$src/launch/sweep.sh" "$tmp/tiny.yaml" --jobs 2 --out "$out")

# 1. The sweep end to end.
"${sweep[@]}" 2>"$tmp/err1" || { cat "$tmp/err1" >&2; fail "the sweep failed"; exit 1; }
grep -q '4/4 runs' "$tmp/err1" && grep -q 'runs/min' "$tmp/err1" && grep -q 'ETA' "$tmp/err1" \
    && pass "progress lines" || { fail "no progress lines"; cat "$tmp/err1" >&2; }
for f in fig3 fig4; do
    [ -s "$out/$f.svg" ] || fail "$f.svg missing"
    # a real picture: the PNG signature and more than a blank canvas's bytes
    if [ "$(head -c 8 "$out/$f.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] \
        && [ "$(stat -c %s "$out/$f.png")" -gt 20000 ]; then pass "$f.png ($(stat -c %s "$out/$f.png") bytes)"
    else fail "$f.png missing or trivial"; fi
done
grep -q '## The paper' "$out/report.md" && grep -q '| A-GLBS time falls' "$out/report.md" \
    && pass "report.md" || fail "report.md lacks the findings"
# Two repetitions a cell judge nothing; the runs not monotone in Δt are counted per cell and in all.
grep -q 'Too few runs for a verdict: the smallest cell has 2 run(s)' "$out/report.md" \
    && ! grep -qE '\| (yes|no|partly) \|$' "$out/report.md" \
    && grep -qE '^\| all \|  \| 4 \| [0-4] \([0-9]+%\) \| [0-4]/[0-4] ' "$out/report.md" \
    && pass "report.md: no verdict from 2 runs a cell; the runs not monotone in Δt" \
    || fail "report.md gives verdicts on 2 runs a cell or lacks the monotony table"

"$py" - "$out" <<'EOF' || fail "runs.csv"
import csv, hashlib, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/runs.csv")))
cols = list(rows[0].keys())
assert len(rows) == 4, f"{len(rows)} rows"
assert sorted((r["arena"], r["density"], r["rep"]) for r in rows) == \
    [("7", "2", "0"), ("7", "2", "1"), ("7", "4", "0"), ("7", "4", "1")], rows
assert [r["robots"] for r in rows] == ["14", "14", "28", "28"], [r["robots"] for r in rows]
want = ["arena", "density", "robots", "rep", "seed", "clock.duration", "glbs.r_est", "comm.line_of_sight",
        "t_a1", "t_a2", "t_a3", "t_s1", "t_s2", "t_s3", "trigger", "a_glbs_time", "navigation_time",
        "dissemination_time", "s_glbs_time", "criterion", "ground_truth", "failure", "r_async",
        "async_completed", "switch_completed", "sync_delay", "trigger_kind", "shot_spread", "shooters",
        "shot_on_final_chain", "contradicted", "imposed_delay", "ticks_run", "sim_s", "wall_s"]
delays = [f"{2.0 + i / 10:.1f}" for i in range(281)]
want += [f"ok_{d}" for d in delays] + [f"s_glbs_{d}" for d in delays]
assert cols == want, [c for c in want if c not in cols] or [c for c in cols if c not in want]
for r in rows:
    text = f"swarmswitch-sweep|7|{r['arena']}|{r['density']}|{r['rep']}"
    assert int(r["seed"]) == int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "big") >> 1, r["seed"]
    assert float(r["clock.duration"]) == 150 and r["glbs.r_est"] == "4" and r["comm.line_of_sight"] == "true", r
    assert float(r["sim_s"]) <= 150 and float(r["wall_s"]) > 0
    # none yet, or R_est + ΔR_sync + ΔR_async = 7 (more when a reorg changed the set)
    assert r["r_async"] == "0" or int(r["r_async"]) >= 7, r["r_async"]
    assert all(r[f"ok_{d}"] in ("0", "1") for d in delays)
    if r["t_s2"]:
        # stop-after-ready: the run ended 40 s (max Δt + margin) after the best chain's ready
        # block was first held: t_s2, or later when a reorg brought the state in a later block
        assert float(r["sim_s"]) >= min(150.0, float(r["t_s2"]) + 40.1) - 1e-6, (r["sim_s"], r["t_s2"])
        # ready_on: state: Δt counts from t_s1, or a block period from t_s2 if that is later
        assert abs(float(r["s_glbs_30.0"]) - max(30.0, float(r["dissemination_time"]) + 2.0)) < 1e-6
print("ok: runs.csv: 4 rows,", len(cols), "columns, seeds as documented")
EOF
# Every run runs at the largest Δt it is replayed at: by_delay is exact only up to its own shot.
for cfg in "$out"/runs/*/config.yaml; do
    grep -qE '^  imposed_delay: 30(\.0)?( |$)' "$cfg" || fail "$cfg does not run at Δt = 30 s: $(grep imposed_delay "$cfg")"
done

# 2. Resume: finished runs are skipped, a deleted and a half-written run are redone.
stamp() { stat -c '%i %Y %s' "$out/runs/$1/result.json"; }
keep1=$(stamp a7-d2-r00) keep2=$(stamp a7-d4-r01)
csv_before=$(cut -d, -f1-20 "$out/runs.csv" | sort)
sleep 1.1   # so that a rewritten file would show another mtime
rm -rf "$out/runs/a7-d2-r01"
head -c 100 "$out/runs/a7-d4-r00/result.json" >"$tmp/half" && cp "$tmp/half" "$out/runs/a7-d4-r00/result.json"
"${sweep[@]}" 2>"$tmp/err2" || { cat "$tmp/err2" >&2; fail "the resumed sweep failed"; }
grep -q '2 already finished; 2 to run' "$tmp/err2" && pass "resume runs only the 2 unfinished runs" \
    || { fail "resume did not skip"; cat "$tmp/err2" >&2; }
[ "$(stamp a7-d2-r00)" = "$keep1" ] && [ "$(stamp a7-d4-r01)" = "$keep2" ] \
    && pass "finished runs' result.json untouched" || fail "a finished run was redone"
[ "$(cut -d, -f1-20 "$out/runs.csv" | sort)" = "$csv_before" ] \
    && pass "redone runs give the same rows (deterministic)" || fail "redone runs differ"

# 3. Refusals.
expect_fail "another experiment or other overrides" "${sweep[@]}" --set chain.period=3.0
expect_fail "--reps: '0' is not a whole number" "${sweep[@]}" --reps 0
expect_fail "--arena: 'x' is not a number" "${sweep[@]}" --arena 7,x
expect_fail "--out DIR is required" "$src/launch/sweep.sh" "$tmp/tiny.yaml"
expect_fail "unrecognized arguments: --bogus" "${sweep[@]}" --bogus
expect_fail "glbs.nope" "$src/launch/sweep.sh" "$tmp/tiny.yaml" --set glbs.nope=1 --out "$tmp/other"
expect_fail "seed: is the sweep's own variable" "$src/launch/sweep.sh" "$tmp/tiny.yaml" --set seed=3 --out "$tmp/other"
expect_fail "no clock.duration for arena 14" "$src/launch/sweep.sh" "$tmp/tiny.yaml" --arena 14 --out "$tmp/other"
expect_fail "cannot read" "$src/launch/sweep.sh" "$tmp/missing.yaml" --out "$tmp/other"
head -c 64 /dev/urandom | tr '\n' '\377' >"$tmp/binary.yaml"
printf '\377\376' >>"$tmp/binary.yaml"
expect_fail "not a text file (byte" "$src/launch/sweep.sh" "$tmp/binary.yaml" --out "$tmp/other"
touch "$tmp/a-file"
expect_fail "--out $tmp/a-file is a file, not a directory" "$src/launch/sweep.sh" "$tmp/tiny.yaml" --out "$tmp/a-file"
[ ! -e "$tmp/other" ] && pass "nothing written for a refused sweep" || fail "a refused sweep wrote $tmp/other"
cp -r "$out" "$tmp/corrupt"
echo '{"name": "tiny", ' >"$tmp/corrupt/sweep-spec.json"
expect_fail "its sweep-spec.json cannot be read" "$src/launch/sweep.sh" "$tmp/tiny.yaml" --out "$tmp/corrupt"
echo '[1, 2]' >"$tmp/corrupt/sweep-spec.json"
expect_fail "its sweep-spec.json is not a sweep spec" "$src/launch/sweep.sh" "$tmp/tiny.yaml" --out "$tmp/corrupt"
for f in "$tmp"/err*; do ! grep -q Traceback "$f" || fail "a traceback in $f: $(cat "$f")"; done

# 4. swarm-sim --stop-after-ready: the same outcome as the full run in fewer ticks. Equal: every
# milestone, the A-GLBS and dissemination times, success, failure, and ground truth and criterion
# at every Δt. Not compared: per-robot times after the stop (robots that learn of the switch or
# readiness later), and in general a reorg after the stop could still move the final chain
# (sim_main.cpp); this seed has none.
sim=$build/run/swarm-sim metrics=$build/run/swarm-metrics
set_args=(--config "$src/config/default.yaml" --set seed=8 --set swarm.density=2 --set clock.duration=200)
"$sim" "${set_args[@]}" --run-dir "$tmp/full" 2>/dev/null
"$sim" "${set_args[@]}" --run-dir "$tmp/stop" --stop-after-ready 40 2>"$tmp/stop.err"
"$metrics" "$tmp/full" --quiet && "$metrics" "$tmp/stop" --quiet
if "$py" - "$tmp/full/result.json" "$tmp/stop/result.json" <<'EOF'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
assert a["milestones"]["t_s2"] is not None, "this seed should reach t_s2 within 200 s"
for k in ("t_a1", "t_a2", "t_a3", "t_s1", "t_s2", "t_s3", "trigger"):
    assert a["milestones"][k] == b["milestones"][k], k
for k in ("a_glbs_time", "dissemination_time", "success", "failure"):
    assert a[k] == b[k], k
for x, y in zip(a["by_delay"], b["by_delay"]):
    assert (x["ground_truth"], x["criterion"]) == (y["ground_truth"], y["criterion"]), x["delay"]
EOF
then pass "stop-after-ready: same outcome ($(grep -o 'tick [0-9]* of [0-9]*' "$tmp/stop.err"))"
else fail "stop-after-ready changes the outcome"; fi
grep -q 'stopped at tick' "$tmp/stop.err" || fail "stop-after-ready did not stop early"
expect_fail "--stop-after-ready: 'soon' is not a number" "$sim" --config "$src/config/default.yaml" --run-dir "$tmp/bad" --stop-after-ready soon

# The trigger comparison on one cell, one run per configuration: six sweeps and the report.
"$src/launch/compare-triggers.sh" --profiles ideal --reps 1 --arena 7 --density 3 --jobs 2 \
    --out "$tmp/compare" >/dev/null 2>"$tmp/compare.err" || { fail "compare-triggers.sh failed"; cat "$tmp/compare.err" >&2; }
if "$py" - "$tmp/compare" <<'EOF'
import csv, os, sys
d = sys.argv[1]
report = open(os.path.join(d, "triggers.md")).read()
seed = next(csv.DictReader(open(os.path.join(d, "ideal-shared-paper", "runs.csv"))))["seed"]
for clock in ("shared", "drift"):
    for trigger in ("paper", "chain_paced", "local"):
        rows = list(csv.DictReader(open(os.path.join(d, f"ideal-{clock}-{trigger}", "runs.csv"))))
        assert len(rows) == 1 and rows[0]["trigger_kind"] == trigger, (clock, trigger)
        assert rows[0]["glbs.trigger"] == trigger
        assert rows[0]["seed"] == seed, "paired: every configuration runs the same seed"
        assert f"| {clock} | {trigger} | 1 |" in report, (clock, trigger)
assert os.path.getsize(os.path.join(d, "triggers.png")) > 10000
EOF
then pass "compare-triggers: six sweeps of one seed, triggers.md and triggers.png"
else fail "compare-triggers: the report or a sweep is wrong"; fi

# 5. Network axes: one sweep per point of the same seeds, then Δt_95 and Δt_99 per point and cell.
sed -e 's/^name: tiny/name: tiny-net/' -e 's/^densities: \[2, 4\]/densities: [2]/' "$tmp/tiny.yaml" >"$tmp/net.yaml"
printf 'networks:\n  - {}\n  - {comm.latency: 1.0}\n' >>"$tmp/net.yaml"
net=("$src/launch/sweep.sh" "$tmp/net.yaml" --jobs 2 --out "$tmp/net")
"${net[@]}" 2>"$tmp/err-net" || { cat "$tmp/err-net" >&2; fail "the network sweep failed"; }
if "$py" - "$out" "$tmp/net" <<'EOF'
import csv, sys
plain, net = sys.argv[1:]
read = lambda p: list(csv.DictReader(open(p)))
base = read(f"{net}/networks/base/runs.csv")
slow = read(f"{net}/networks/latency_1.0/runs.csv")
same = [r for r in read(f"{plain}/runs.csv") if r["density"] == "2"]
drop = lambda r: {k: v for k, v in r.items() if k != "wall_s"}
# The empty point is the plain sweep: the same seeds and the same bytes but the wall time.
assert sorted(map(drop, base), key=lambda r: r["rep"]) == sorted(map(drop, same), key=lambda r: r["rep"])
assert [r["seed"] for r in slow] == [r["seed"] for r in base] and all(r["comm.latency"] == "1.0" for r in slow)
delays = [c[3:] for c in base[0] if c.startswith("ok_")]
def threshold(rows, q):
    done = [r for r in rows if r["t_a3"]]
    if not done:
        return ""
    good = [sum(r[f"ok_{d}"] == "1" for r in done) / len(done) >= q - 1e-12 for d in delays]
    if not good[-1]:
        return ""
    k = len(good)
    while k > 0 and good[k - 1]:
        k -= 1
    return f"{float(delays[k]):g}"
dt = read(f"{net}/delta-t.csv")
assert [r["network"] for r in dt] == ["base", "latency_1.0"], dt
assert list(dt[0])[:8] == ["network", "comm.latency", "arena", "density", "robots", "runs", "a_glbs_completed", "dt95"]
for row, rows in zip(dt, (base, slow)):
    assert row["runs"] == "2" and row["a_glbs_completed"] == str(sum(1 for r in rows if r["t_a3"])), row
    for q in (95, 99):
        assert row[f"dt{q}"] == threshold(rows, q / 100), (row["network"], q, row[f"dt{q}"], threshold(rows, q / 100))
md = open(f"{net}/delta-t.md").read()
assert "| base | 7 | 2 | 14 | 2 |" in md and "| latency_1.0 | 7 | 2 | 14 | 2 |" in md, md
EOF
then pass "network axes: the empty point is the plain sweep, Δt_95 and Δt_99 from the points' runs"
else fail "network axes: the points' sweeps or delta-t.csv are wrong"; fi
[ "$(head -c 8 "$tmp/net/delta-t.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] \
    && [ "$(stat -c %s "$tmp/net/delta-t.png")" -gt 20000 ] && grep -q 'comm.latency (base 0.25)' "$tmp/net/delta-t.svg" \
    && pass "network axes: delta-t.png/.svg against comm.latency, whose base is geth's 0.25 s" \
    || fail "network axes: delta-t.png or .svg missing, trivial, or without the factor's base value"
"${net[@]}" 2>"$tmp/err-net2" || fail "the resumed network sweep failed"
[ "$(grep -c '2 already finished; 0 to run' "$tmp/err-net2")" = 2 ] && pass "network axes: a rerun resumes every point" \
    || { fail "network axes: a rerun ran again"; cat "$tmp/err-net2" >&2; }
sed 's/comm.latency: 1.0/comm.latency: fast/' "$tmp/net.yaml" >"$tmp/net-bad.yaml"
expect_fail "comm.latency" "$src/launch/sweep.sh" "$tmp/net-bad.yaml" --out "$tmp/net-bad"
[ ! -e "$tmp/net-bad" ] && pass "network axes: a bad point is refused before any run" || fail "a refused network sweep wrote $tmp/net-bad"

# 6. A swarm that chooses its own Δt: an auto point runs as it is, beside its fixed twin.
sed -e 's/^name: tiny/name: tiny-auto/' -e 's/^densities: \[2, 4\]/densities: [2]/' "$tmp/tiny.yaml" >"$tmp/auto.yaml"
printf 'networks:\n  - {}\n  - {glbs.imposed_delay: auto}\n' >>"$tmp/auto.yaml"
auto=("$src/launch/sweep.sh" "$tmp/auto.yaml" --jobs 2 --out "$tmp/auto")
"${auto[@]}" 2>"$tmp/err-auto" || { cat "$tmp/err-auto" >&2; fail "the auto sweep failed"; }
if "$py" - "$tmp/auto" <<'EOF'
import csv, json, sys
d = sys.argv[1]
read = lambda p: list(csv.DictReader(open(p)))
fixed, auto = read(f"{d}/networks/base/runs.csv"), read(f"{d}/networks/imposed_delay_auto/runs.csv")
assert [r["seed"] for r in auto] == [r["seed"] for r in fixed], "the twin runs the same seeds"
assert all(float(r["imposed_delay"]) == 30.0 for r in fixed), "the twin runs at the largest Δt and replays the rest"
assert any(r["t_s2"] for r in auto), "no auto run got ready: the test says nothing"
for r in auto:
    run = json.load(open(f"{d}/networks/imposed_delay_auto/runs/a7-d2-r0{r['rep']}/result.json"))
    assert run["auto_delay"] is True and run["by_delay"] == []
    assert all(r[c] == "" for c in r if c.startswith("ok_")), "auto has no Δt to replay"
    assert (r["imposed_delay"] != "") == bool(r["t_s2"]), r
    if r["imposed_delay"]:
        assert 2.0 <= float(r["imposed_delay"]) <= 120.0, r["imposed_delay"]
assert [r["network"] for r in read(f"{d}/delta-t.csv")] == ["base"], "delta-t.csv is about Δt replayed"
cmp = read(f"{d}/auto-delay.csv")
assert [r["network"] for r in cmp] == ["base"] and cmp[0]["auto_runs"] == str(sum(1 for r in auto if r["t_a3"])), cmp
assert "| base |" in open(f"{d}/auto-delay.md").read()
EOF
then pass "auto: the swarm's own Δt in runs.csv, no replay, compared with its fixed twin in auto-delay.csv"
else fail "auto: the auto point or its comparison is wrong"; fi
"${auto[@]}" 2>"$tmp/err-auto2" || fail "the resumed auto sweep failed"
[ "$(grep -c '2 already finished; 0 to run' "$tmp/err-auto2")" = 2 ] && pass "auto: a rerun resumes both points" \
    || { fail "auto: a rerun ran again"; cat "$tmp/err-auto2" >&2; }

if [ "$failures" -ne 0 ]; then
    echo "$failures failed" >&2
    exit 1
fi
echo "sweep test: all passed"
