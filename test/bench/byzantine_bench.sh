#!/usr/bin/env bash
# What Byzantine robots cost the switch, and what the defence costs (issue 13): the default
# scenario in swarm-sim, SEEDS seeds per row, with 0, 1 and 2 Byzantine robots of each kind (robots
# 0 and 1), with glbs.witnesses 1 (the paper) and 2 (the defence). Prints per row the success
# rate (criterion) and the median A-GLBS and S-GLBS times of the runs that succeeded. No DDS.
#   test/bench/byzantine_bench.sh [SEEDS] [DURATION_S] [KIND,KIND...] [--set key=value ...]
# KINDS: the kinds to run (default: all, and none); --set changes the scenario of every run.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
seeds=${1:-10} duration=${2:-200}
kinds=(none forged_seal out_of_turn spam withhold equivocate false_fire false_arrival)
[ $# -lt 3 ] || [[ "$3" == --* ]] || IFS=, read -r -a kinds <<<"$3"
sets=()
for ((i = 3; i <= $#; i++)); do
    [ "${!i}" != --set ] || { j=$((i + 1)); sets+=(--set "${!j}"); }
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/byzantine-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
printf "%-12s %-3s %-9s %8s %10s %10s\n" kind n witnesses success "A-GLBS s" "S-GLBS s"
for kind in "${kinds[@]}"; do
    for n in 1 2; do
        [ "$kind" = none ] && [ "$n" = 2 ] && continue
        for w in 1 2; do
            byz="[]" second=
            [ "$n" = 1 ] || second=", {robot: 1, kind: $kind}"
            [ "$kind" = none ] || byz="[{robot: 0, kind: $kind}$second]"
            rows=$tmp/rows
            : >"$rows"
            for ((s = 1; s <= seeds; s++)); do
                run=$tmp/$kind-$n-$w-$s
                "$build/run/swarm-sim" --no-picture --run-dir "$run" --set seed=$s --set clock.duration=$duration \
                    --set glbs.witnesses=$w --set "byzantine=$byz" ${sets[@]+"${sets[@]}"} >/dev/null 2>&1
                "$build/run/swarm-metrics" "$run" --quiet --partial >/dev/null 2>&1 || true
                [ -f "$run/result.json" ] && cat "$run/result.json" >>"$rows" && echo >>"$rows"
                rm -rf "$run"
            done
            /usr/bin/python3 - "$rows" "$kind" "$([ "$kind" = none ] && echo 0 || echo "$n")" "$w" "$seeds" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
ok = [r for r in rows if r["success"]["criterion"]]
def med(k):
    values = [r[k] for r in ok if r[k] is not None]
    return f"{statistics.median(values):.1f}" if values else "-"
print(f"{sys.argv[2]:<12} {sys.argv[3]:<3} {sys.argv[4]:<9} {len(ok):>4}/{int(sys.argv[5]):<3} {med('a_glbs_time'):>10} {med('s_glbs_time'):>10}")
PY
        done
    done
done
