#!/usr/bin/env bash
# launch/sweep.sh's executors against the local one (issue 29), on a real one-node Slurm cluster
# (test/cluster/slurm_local.sh) and Debian's GNU parallel. Run inside test/system/in_netns.sh: the
# cluster's ports are then the namespace's own.
#   executors_test.sh SOURCE_DIR BUILD_DIR slurm     a sweep through --executor slurm writes the
#       local executor's runs.csv (wall times aside) and the same result.json for every run, and
#       refuses to resume a sweep of other overrides as local does
#   executors_test.sh SOURCE_DIR BUILD_DIR resume    an array cancelled under a waiting sweep
#       (scancel) and one cancelled by Ctrl-C, each midway, then resumed: the same runs.csv
#   executors_test.sh SOURCE_DIR BUILD_DIR parallel  the same through --executor parallel
#   executors_test.sh SOURCE_DIR BUILD_DIR swarm     launch/swarm.sh --executor slurm: one DDS swarm
#       as a Slurm job (world and node processes as its steps) writes swarm-sim's bytes
# Exits 77 (skipped) when the Slurm or parallel binaries are absent, saying which.
set -euo pipefail
src=$1 build=$2 mode=$3
export SWARM_BUILD_DIR=$build SWARM_SWEEP_PROGRESS_EVERY=0
tmp=$(mktemp -d "${TMPDIR:-/tmp}/executors-test.XXXXXX")
cluster=$tmp/cluster
cleanup() {
    [ "$mode" = parallel ] || "$src/test/cluster/slurm_local.sh" stop "$cluster" || true
    rm -rf "$tmp"
}
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

if [ "$mode" = parallel ]; then
    command -v parallel >/dev/null || { echo "SKIP: GNU parallel is not installed (Debian's parallel)" >&2; exit 77; }
else
    "$src/test/cluster/slurm_local.sh" check || exit 77
    # Never the machine's own Slurm: the test stops here unless its cluster is up.
    started=$("$src/test/cluster/slurm_local.sh" start "$cluster") || { echo "FAIL: the cluster did not start" >&2; exit 1; }
    eval "$started"
fi

# A few runs of 0.5 to 2 s each: enough for an array of several tasks to be cut midway.
reps=$([ "$mode" = resume ] && echo 5 || echo 2)
cat >"$tmp/tiny.yaml" <<EOF
name: tiny
base: $src/config/default.yaml
seed: 11
arenas: [7]
densities: [2, 4]
repetitions: $reps
delays: {from: 2.0, to: 30.0, step: 0.1}
duration: {7: 150}
stop_after_ready: {margin: 10}
set:
  glbs.r_est: 4
EOF
sweep() { "$src/launch/sweep.sh" "$tmp/tiny.yaml" "$@"; }

# The runs.csv of DIR without its wall-time column; and every run's result.json, in run order.
table() { /usr/bin/python3 -c '
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/runs.csv")))
print(len(rows), "runs")
for r in rows:
    r.pop("wall_s")
    print(",".join(f"{k}={v}" for k, v in r.items()))' "$1"; }
results() { (cd "$1/runs" && for d in */; do echo "$d"; cat "$d/result.json"; done); }
same_as_local() {  # same_as_local DIR WHAT
    if diff <(table "$tmp/local") <(table "$1") >"$tmp/diff"; then pass "$2: runs.csv is the local executor's ($(table "$1" | sed -n 1p))"
    else fail "$2: runs.csv differs from the local executor's"; head -20 "$tmp/diff" >&2; fi
    if cmp -s <(results "$tmp/local") <(results "$1"); then pass "$2: every run's result.json is the local one's"
    else fail "$2: a result.json differs from the local one's"; fi
}

[ "$mode" = swarm ] || sweep --jobs 2 --out "$tmp/local" 2>"$tmp/local.err" \
    || { cat "$tmp/local.err" >&2; fail "the local sweep failed"; exit 1; }

case $mode in
slurm)
    sweep --executor slurm --task-runs 2 --out "$tmp/slurm" 2>"$tmp/slurm.err" || { cat "$tmp/slurm.err" >&2; fail "the Slurm sweep failed"; }
    grep -q "Slurm job [0-9]*: 4 runs in 2 tasks" "$tmp/slurm.err" && pass "one array of 2 tasks" \
        || { fail "no array of 2 tasks"; cat "$tmp/slurm.err" >&2; }
    grep -q '4/4 runs' "$tmp/slurm.err" && pass "the progress bar" || fail "no progress line"
    same_as_local "$tmp/slurm" "slurm"
    [ -s "$tmp/slurm/report.md" ] && [ -s "$tmp/slurm/fig4.png" ] && pass "the figures and the report" \
        || fail "no figures or report"
    rc=0
    sweep --executor slurm --set comm.line_of_sight=false --out "$tmp/slurm" 2>"$tmp/err" || rc=$?
    [ $rc -eq 2 ] && grep -q "another experiment or other overrides" "$tmp/err" && ! grep -q "Slurm job [0-9]" "$tmp/err" \
        && pass "another spec is refused before anything is submitted" || { fail "another spec: exit $rc"; cat "$tmp/err" >&2; }
    rc=0
    sweep --executor local --partition x --out "$tmp/x" 2>"$tmp/err" || rc=$?
    [ $rc -eq 2 ] && grep -q -- "--partition goes with another --executor than local" "$tmp/err" \
        && pass "a Slurm option without the Slurm executor is refused" || { fail "stray option: exit $rc"; cat "$tmp/err" >&2; }
    ;;
resume)
    out=$tmp/slurm
    finished_runs() { local f=("$out"/runs/*/sweep-run.json); [ -e "${f[0]}" ] && echo ${#f[@]} || echo 0; }
    # Cut twice: once from outside (scancel, as a cluster's time limit would), once by Ctrl-C.
    for cut in scancel ctrl-c; do
        before=$(finished_runs)
        setsid "$src/launch/sweep.sh" "$tmp/tiny.yaml" --executor slurm --task-runs 1 --out "$out" \
            >/dev/null 2>"$tmp/$cut.err" &
        pid=$!
        # Midway: the progress bar counts a run of this attempt (done/10 beyond the finished ones).
        while read -r done_runs; do
            [ "$done_runs" -gt "$before" ] && break
        done < <(tail -n +1 -F --pid=$pid "$tmp/$cut.err" 2>/dev/null | grep --line-buffered -o ' [0-9]*/10 runs' |
            sed -u 's#/.*##')
        job=$(sed -n 's/^sweep: Slurm job \([0-9]*\):.*/\1/p' "$tmp/$cut.err")
        if [ -z "$job" ] || [ -z "$(squeue -h -j "$job" 2>/dev/null)" ]; then
            fail "$cut: the array had ended before the cut"; kill -INT $pid 2>/dev/null; wait $pid; continue
        fi
        if [ $cut = scancel ]; then scancel "$job"; else kill -INT $pid; fi
        rc=0; wait $pid || rc=$?
        want=$([ $cut = scancel ] && echo 1 || echo 130)
        [ $rc -eq "$want" ] && pass "$cut midway: the sweep exits $rc" || { fail "$cut: exit $rc, not $want"; cat "$tmp/$cut.err" >&2; }
        [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && pass "$cut: no task of the array is left" || fail "$cut: tasks left"
    done
    grep -q "its Slurm worker ended before the run did" "$tmp/scancel.err" && grep -q "rerun with --out" "$tmp/scancel.err" \
        && pass "the cut runs are named, and how to resume" || { fail "no word on the cut runs"; cat "$tmp/scancel.err" >&2; }
    grep -q "interrupted; rerun with --out" "$tmp/ctrl-c.err" && pass "Ctrl-C: interrupted, rerun to resume" \
        || { fail "Ctrl-C said nothing of resuming"; cat "$tmp/ctrl-c.err" >&2; }
    sweep --executor slurm --out "$out" 2>"$tmp/resume.err" || { cat "$tmp/resume.err" >&2; fail "the resumed sweep failed"; }
    done_before=$(sed -n 's/.*runs; \([0-9]*\) already finished.*/\1/p' "$tmp/resume.err")
    [ "${done_before:-0}" -ge 2 ] && [ "$done_before" -lt 10 ] && pass "the resume kept the $done_before finished runs" \
        || fail "the resume kept ${done_before:-no} runs"
    same_as_local "$out" "resumed"
    sweep --executor slurm --out "$out" 2>"$tmp/again.err" && grep -q "10 already finished; 0 to run" "$tmp/again.err" \
        && ! grep -q "Slurm job [0-9]" "$tmp/again.err" && pass "a finished sweep submits nothing" \
        || { fail "a finished sweep"; cat "$tmp/again.err" >&2; }
    ;;
parallel)
    sweep --executor parallel --jobs 2 --hosts : --out "$tmp/parallel" 2>"$tmp/parallel.err" \
        || { cat "$tmp/parallel.err" >&2; fail "the GNU parallel sweep failed"; }
    grep -q "with GNU parallel, 2 jobs on each of :" "$tmp/parallel.err" && pass "GNU parallel ran it" || fail "not GNU parallel"
    same_as_local "$tmp/parallel" "parallel"
    [ "$(tail -n +2 "$tmp/parallel/parallel.log" | wc -l)" -eq 4 ] && pass "its joblog has the 4 jobs" || fail "joblog"
    ;;
swarm)
    sets=(--set swarm.robots=4 --set arena.area=2 --set clock.duration=30 --set seed=3)
    rc=0
    "$src/launch/swarm.sh" --executor slurm --runs "$tmp/runs" --name run "${sets[@]}" >"$tmp/swarm.out" 2>&1 || rc=$?
    run=$tmp/runs/run
    [ $rc -eq 0 ] && pass "the swarm's Slurm job ended with the world's status 0" || { fail "swarm.sh exited $rc"; tail -20 "$tmp/swarm.out" >&2; }
    grep -q "swarm.sh: Slurm job [0-9]*: 4 robots, 2 per node process, on 1 node(s)" "$tmp/swarm.out" \
        && [ -s "$run/logs/node-0-1.log" ] && [ -s "$run/logs/node-2-3.log" ] && pass "the world and two node processes as its steps" \
        || { fail "not one job of a world and two node processes"; cat "$tmp/swarm.out" >&2; }
    "$build/run/swarm-sim" "${sets[@]}" --run-dir "$tmp/sim" >/dev/null 2>&1
    for f in events/node-0.jsonl events/node-1.jsonl events/node-2.jsonl events/node-3.jsonl trace.tsv fire.jsonl heads.txt; do
        cmp -s "$run/$f" "$tmp/sim/$f" && pass "$f is swarm-sim's" || fail "$f differs from swarm-sim's"
    done
    [ -s "$run/result.json" ] && [ -s "$run/picture.html" ] && pass "its result and picture, as a local run's" || fail "no result.json or picture"
    [ -z "$(squeue -h)" ] && pass "no job left" || fail "a job is left"
    rc=0
    "$src/launch/swarm.sh" --executor slurm --record "$tmp/r.mcap" --runs "$tmp/runs" >/dev/null 2>"$tmp/err" || rc=$?
    [ $rc -eq 2 ] && grep -q "go with the local executor" "$tmp/err" && pass "--record is refused with the Slurm executor" \
        || { fail "--record with slurm: exit $rc"; cat "$tmp/err" >&2; }
    ;;
*) echo "usage: executors_test.sh SOURCE_DIR BUILD_DIR slurm|resume|parallel|swarm" >&2; exit 2 ;;
esac

[ $failures -eq 0 ] || { echo "$failures failure(s)" >&2; exit 1; }
echo "executors_test $mode: all passed"
