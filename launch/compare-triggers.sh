#!/usr/bin/env bash
# usage: launch/compare-triggers.sh [--reps R] [--profiles P,...] [--arena A,...] [--density D,...]
#                                   [--jobs J] [--executor E [its options]] --out DIR
# The trigger comparison (issue 14, docs/triggers.md): for every comm profile (default geth,radio),
# with the shared clock and with drifted clocks (clock.drift: offsets in ±0.5 s, rates ±100 ppm),
# for each trigger (paper, chain_paced, local), one launch/sweep.sh of the Table 1 grid
# (config/experiments/paper.yaml; R repetitions, default 5; --arena and --density narrow it) into
# DIR/PROFILE-CLOCK-TRIGGER; then launch/sweep/triggers.py DIR writes DIR/triggers.md and
# DIR/triggers.png/.svg. Resumable: run it again with the same --out and finished runs are kept.
# --executor local|slurm|parallel and its options (--task-runs, --cpus-per-task, --partition,
# --time, --account; --hosts) go to every launch/sweep.sh (launch/sweep.sh --help).
# Uses $SWARM_BUILD_DIR (default build/).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
reps=5 profiles=geth,radio jobs=$(nproc) out=
grid=() executor=()
usage() { sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
misuse() { echo "compare-triggers: $1" >&2; usage >&2; exit 2; }
while [ $# -gt 0 ]; do
    case $1 in
        -h|--help) usage; exit 0 ;;
        --reps|--profiles|--arena|--density|--jobs|--out|--executor|--task-runs|--cpus-per-task|--partition|--time|--account|--hosts)
            [ $# -ge 2 ] || misuse "$1 needs a value" ;;&
        --reps) reps=$2; shift 2 ;;
        --profiles) profiles=$2; shift 2 ;;
        --arena|--density) grid+=("$1" "$2"); shift 2 ;;
        --jobs) jobs=$2; shift 2 ;;
        --executor|--task-runs|--cpus-per-task|--partition|--time|--account|--hosts) executor+=("$1" "$2"); shift 2 ;;
        --out) out=$2; shift 2 ;;
        *) misuse "unknown option $1" ;;
    esac
done
[ -n "$out" ] || misuse "--out DIR is required"
mkdir -p "$out"
IFS=, read -r -a profile_list <<< "$profiles"
for profile in "${profile_list[@]}"; do
    for clock in shared drift; do
        for trigger in local chain_paced paper; do
            sets=(--set "comm.profile=$profile" --set "glbs.trigger=$trigger")
            [ "$clock" = drift ] && sets+=(--set clock.drift=true)
            echo "compare-triggers: $profile, $clock clock, $trigger trigger" >&2
            "$here/sweep.sh" --reps "$reps" "${grid[@]}" "${sets[@]}" --jobs "$jobs" ${executor[@]+"${executor[@]}"} \
                --out "$out/$profile-$clock-$trigger"
        done
    done
done
exec /usr/bin/python3 "$here/sweep/triggers.py" "$out"
