#!/usr/bin/env bash
# What Byzantine robots cost the switch, and what the defence costs (issue 13): the default
# scenario in swarm-sim, SEEDS seeds per row, with 0, 1 and 2 Byzantine robots of each kind (robots
# 0 and 1), with glbs.witnesses 1 (the paper) and 2 (the defence). Prints per row the success
# rate (criterion), the fires put out (ground truth), the median A-GLBS and S-GLBS times of the
# runs that succeeded, how many of the liars were in R_sync over all runs, and in how many runs
# the swarm acted on a fire a lie created (result.json final_chain.fire_made_up). No DDS.
#   test/bench/byzantine_bench.sh [SEEDS [DURATION_S [KIND,KIND...]]] [--set key=value ...]
#                                 [--csv FILE] [--jobs J]
# The options come after SEEDS and DURATION_S (default 10 and 200). KINDS: the kinds to run
# (default: all, and none); --set changes the scenario of every run; --csv writes one line per
# run (a run that wrote no result.json has none, and counts as a failure); --jobs runs J seeds
# at once (default 1).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
seeds=${1:-10} duration=${2:-200}
[[ "$seeds" =~ ^[1-9][0-9]*$ && "$duration" =~ ^[0-9]+([.][0-9]+)?$ ]] || {
    echo "byzantine_bench: SEEDS and DURATION_S come first (got '$seeds' '$duration')" >&2
    exit 2
}
kinds=(none forged_seal out_of_turn spam withhold equivocate false_fire false_arrival)
[ $# -lt 3 ] || [[ "$3" == --* ]] || IFS=, read -r -a kinds <<<"$3"
sets=() csv= jobs=1
for ((i = 3; i <= $#; i++)); do
    j=$((i + 1))
    case "${!i}" in
    --set) sets+=(--set "${!j}") ;;
    --csv) csv=${!j} ;;
    --jobs) jobs=${!j} ;;
    esac
done
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "byzantine_bench: --jobs takes a positive count (got '$jobs')" >&2; exit 2; }
for tool in swarm-sim swarm-metrics; do
    [ -x "$build/run/$tool" ] || { echo "byzantine_bench: no $build/run/$tool (launch/build.sh)" >&2; exit 2; }
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/byzantine-bench.XXXXXX")
# Background runs ignore SIGINT: end them (each job's swarm-sim or swarm-metrics, then the job)
# before their folder goes.
stop_runs() {
    local job
    for job in $(jobs -p); do
        pkill -P "$job" 2>/dev/null || true
        kill "$job" 2>/dev/null || true
    done
    wait || true
    rm -rf "$tmp"
}
trap stop_runs EXIT
trap 'exit 130' INT TERM
[ -z "$csv" ] || echo "kind,liars,witnesses,seed,criterion,fire_out,a_glbs_time,s_glbs_time,liars_in_r_async,liars_in_r_sync,fire_made_up" >"$csv"

# One run: its result.json, or nothing when the run wrote none.
one_run() { # KIND N W BYZ SEED
    local run=$tmp/$1-$2-$3-$5
    "$build/run/swarm-sim" --no-picture --run-dir "$run" --set seed="$5" --set clock.duration="$duration" \
        --set glbs.witnesses="$3" --set "byzantine=$4" ${sets[@]+"${sets[@]}"} >/dev/null 2>&1 || true
    "$build/run/swarm-metrics" "$run" --quiet --partial >/dev/null 2>&1 || true
    [ ! -f "$run/result.json" ] || cp "$run/result.json" "$tmp/result-$1-$2-$3-$5.json"
    rm -rf "$run"
    return 0
}

printf "%-13s %-3s %-9s %8s %8s %10s %10s %9s %8s\n" kind n witnesses success "fire out" "A-GLBS s" "S-GLBS s" "in R_sync" "made up"
for kind in "${kinds[@]}"; do
    for n in 1 2; do
        [ "$kind" = none ] && [ "$n" = 2 ] && continue
        liars=$([ "$kind" = none ] && echo 0 || echo "$n")
        for w in 1 2; do
            byz="[]" second=
            [ "$n" = 1 ] || second=", {robot: 1, kind: $kind}"
            [ "$kind" = none ] || byz="[{robot: 0, kind: $kind}$second]"
            for ((s = 1; s <= seeds; s++)); do
                one_run "$kind" "$n" "$w" "$byz" "$s" &
                while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
            done
            wait
            /usr/bin/python3 - "$tmp" "$kind" "$n" "$liars" "$w" "$seeds" "$csv" <<'PY'
import json, os, statistics, sys
tmp, kind, n, liars, w, seeds, csv = sys.argv[1:]
liars, seeds = int(liars), int(seeds)
rows = []
for s in range(1, seeds + 1):
    path = os.path.join(tmp, f"result-{kind}-{n}-{w}-{s}.json")
    if os.path.exists(path):
        rows.append((s, json.load(open(path))))
        os.remove(path)
def role(r, key):
    return sum(1 for p in r["per_robot"] if p["id"] < liars and p[key])
ok = [r for _, r in rows if r["success"]["criterion"]]
out = sum(1 for _, r in rows if r["success"]["ground_truth"])
def med(k):
    values = [r[k] for r in ok if r[k] is not None]
    return f"{statistics.median(values):.1f}" if values else "-"
in_sync = sum(role(r, "in_r_sync") for _, r in rows)
made_up = sum(1 for _, r in rows if r["final_chain"].get("fire_made_up"))
print(f"{kind:<13} {liars:<3} {w:<9} {len(ok):>4}/{seeds:<3} {out:>4}/{seeds:<3} {med('a_glbs_time'):>10} "
      f"{med('s_glbs_time'):>10} {in_sync:>9} {made_up:>8}", flush=True)
if csv:
    def num(v):
        return "" if v is None else f"{v:.1f}"
    with open(csv, "a") as f:
        for s, r in rows:
            made_up = r["final_chain"].get("fire_made_up")
            f.write(f"{kind},{liars},{w},{s},{int(r['success']['criterion'])},{int(r['success']['ground_truth'])},"
                    f"{num(r['a_glbs_time'])},{num(r['s_glbs_time'])},{role(r, 'in_r_async')},{role(r, 'in_r_sync')},"
                    f"{'' if made_up is None else int(made_up)}\n")
PY
        done
    done
done
