#!/usr/bin/env bash
# Launch a swarm: one swarm-world and one swarm-node per robot, over Fast DDS on this machine.
#
# usage: launch/swarm.sh [CONFIG] [--set key=value ...] [--name NAME [--force]] [--runs DIR] [--links FILE]
#                        [--pack P] [--record FILE] [--start-when FILE]
#                        [--executor slurm [--nodes N] [--partition P] [--time T] [--account A]]
#
# --pack P puts P robots in each swarm-node process (swarm-node --ids A-B); logs/node-A-B.log is
# such a process's output. Default: a process per robot up to 16 robots per core, else two
# processes per core; under dds.security, always one (launch/security.sh makes the run's
# certificates and permissions in security/).
# --name NAME names the run directory; an existing one is refused (exit 2, untouched) unless
# --force is given, which replaces what a run wrote there (only in a run directory: a config.yaml
# beside a run-id or events/) and keeps anything else.
# --links FILE scripts the link mask (tests and experiments; format in world/io/link_script_file.hpp).
# --start-when FILE: the world holds its first tick, once every node is up, until FILE exists
# (a tool that must see the whole run: swarm-monitor --matched-file FILE), up to clock.startup_timeout.
# --record FILE records every sample of the run into FILE (swarm-monitor record, its output in
# logs/monitor.log), from the first tick: the world holds tick 0 until the monitor has matched
# every writer of the run.
# --executor slurm runs the swarm as one Slurm job of N nodes (default 1; launch/cluster/swarm_job.sh):
# the world on the first, the node processes on the others, over UDP between the nodes' addresses.
# RUNS must be on a file system the nodes share. --partition, --time and --account go to sbatch;
# Ctrl-C cancels the job (scancel). Not with --record or --start-when.
#
# Creates the run directory RUNS/NAME/ (default runs/<config>-<time>/; its files are listed in
# run/layout.hpp): the effective config, keys and genesis, one event log per node, the world's
# trace and fire log, each robot's final head and result.json (the GLBS milestones, printed as a
# timeline), and the run's picture (launch/picture.py: picture.html, frames/, timeline.png);
# logs/ (each process's output) and pids are this script's own. While it runs, stderr shows sim
# time, wall rate, ETA and the GLBS milestones (swarm-progress). Stops when the world
# has run clock.duration of sim time, or on Ctrl-C, and leaves no process and no /dev/shm segment
# of its own behind. Exits with the world's exit status (0 done, 1 error), 2 for a usage error.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SWARM_BUILD_DIR:-$here/build}
world_bin=$build/run/swarm-world
node_bin=$build/run/swarm-node
keygen_bin=$build/run/swarm-keygen
metrics_bin=$build/run/swarm-metrics
progress_bin=$build/run/swarm-progress
monitor_bin=$build/run/swarm-monitor

config=$here/config/default.yaml
sets=()
name=
runs=$here/runs
links=
force=
pack=
record=
start_when=
executor=local
slurm_nodes=1
slurm_options=()
slurm_job=
# An option's value, or a usage error naming the option when there is none.
need_value() {
    [ $# -ge 2 ] || { echo "swarm.sh: $1 needs a value (--help for the usage)" >&2; exit 2; }
}
while [ $# -gt 0 ]; do
    case $1 in
        --set|--name|--runs|--links|--pack|--record|--start-when|--executor|--nodes|--partition|--time|--account)
            need_value "$@" ;;
    esac
    case $1 in
        --set) sets+=(--set "$2"); shift 2 ;;
        --set=*) sets+=(--set "${1#--set=}"); shift ;;
        --name) name=$2; shift 2 ;;
        --runs) runs=$2; shift 2 ;;
        --links)
            [ -f "$2" ] || { echo "swarm.sh: --links $2: no such file" >&2; exit 2; }
            links=$(cd "$(dirname "$2")" && pwd)/$(basename "$2"); shift 2 ;;
        --force) force=1; shift ;;
        --pack) pack=$2; shift 2 ;;
        --record)
            [ ! -e "$2" ] || { echo "swarm.sh: --record $2: the file exists (a recording is never overwritten)" >&2; exit 2; }
            record=$(cd "$(dirname "$2")" && pwd)/$(basename "$2"); shift 2 ;;
        --start-when) start_when=$(cd "$(dirname "$2")" && pwd)/$(basename "$2"); shift 2 ;;
        --executor) executor=$2; shift 2 ;;
        --nodes) slurm_nodes=$2; slurm_options+=(--nodes "$2"); shift 2 ;;
        --partition|--time|--account) slurm_options+=("$1" "$2"); shift 2 ;;
        -h|--help) awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"; exit 0 ;;
        -*) echo "swarm.sh: unknown option $1" >&2; exit 2 ;;
        *) config=$1; shift ;;
    esac
done
[ -z "$pack" ] || [[ "$pack" =~ ^[1-9][0-9]{0,3}$ ]] || { echo "swarm.sh: --pack: '$pack' is not a number of robots per process in [1, 9999]" >&2; exit 2; }
[ -z "$record" ] || [ -z "$start_when" ] || { echo "swarm.sh: --record holds the first tick for its own monitor: no --start-when with it" >&2; exit 2; }
[ -z "$force" ] || [ -n "$name" ] || { echo "swarm.sh: --force replaces a named run: it needs --name" >&2; exit 2; }
case $executor in
    local) [ ${#slurm_options[@]} -eq 0 ] || { echo "swarm.sh: ${slurm_options[0]} goes with --executor slurm" >&2; exit 2; } ;;
    slurm)
        [[ "$slurm_nodes" =~ ^[1-9][0-9]{0,3}$ ]] || { echo "swarm.sh: --nodes: '$slurm_nodes' is not a number of nodes in [1, 9999]" >&2; exit 2; }
        [ -z "$record$start_when$links" ] || { echo "swarm.sh: --record, --start-when and --links go with the local executor" >&2; exit 2; }
        for tool in sbatch squeue scancel; do
            command -v $tool >/dev/null || { echo "swarm.sh: --executor slurm needs $tool: install Debian's slurm-wlm (or your cluster's Slurm)" >&2; exit 2; }
        done ;;
    *) echo "swarm.sh: --executor: '$executor' is not local or slurm" >&2; exit 2 ;;
esac
for bin in "$world_bin" "$node_bin" "$keygen_bin" "$metrics_bin" "$progress_bin" ${record:+"$monitor_bin"}; do
    [ -x "$bin" ] || { echo "swarm.sh: $bin is missing: build first (see README)" >&2; exit 2; }
done
# Validate once, up front, before any directory is touched; every process gets this snapshot.
mkdir -p "$runs"
validated=$(mktemp "$runs/.config.XXXXXX")
trap 'rm -f "$validated"' EXIT
"$world_bin" --config "$config" ${sets[@]+"${sets[@]}"} ${links:+--links "$links"} --write-config "$validated"
security=$("$world_bin" --config "$validated" --print dds.security)
if [ "$security" = on ]; then
    # A participant presents one robot's permissions: one robot per node process.
    [ -z "$pack" ] || [ "$pack" -eq 1 ] || { echo "swarm.sh: dds.security is on: --pack must be 1 (one robot's permissions per process)" >&2; exit 2; }
    pack=1
fi

# Claim the run directory: mkdir fails when it exists, even when two launches race for it.
if [ -n "$name" ]; then
    run=$runs/$name
    if [ -e "$run" ] && [ -n "$force" ]; then
        # A run's directory: its config.yaml beside a run id or event logs (run/claim.hpp, as
        # swarm-sim --force). Only what a run writes goes (run/layout.hpp); anything else stays.
        [ -f "$run/config.yaml" ] && { [ -f "$run/run-id" ] || [ -d "$run/events" ]; } || {
            echo "swarm.sh: $run is not a run directory (no config.yaml beside a run-id or events/): not replaced" >&2
            exit 2
        }
        for entry in config.yaml run-id keys genesis.yaml events chain trace.tsv fire.jsonl arena.json security \
            world-summary.json heads.txt result.json up logs pids picture.html frames timeline.png; do
            rm -rf "${run:?}/$entry"
        done
    elif ! mkdir "$run" 2>/dev/null; then
        echo "swarm.sh: run directory $run exists: --force replaces it" >&2
        exit 2
    fi
else
    # The default name, made unique when two launches start within one second.
    base=$runs/$(basename "$config" .yaml)-$(date +%Y%m%d-%H%M%S)
    run=$base
    for ((n = 2; ; n++)); do
        mkdir "$run" 2>/dev/null && break
        [ "$n" -le 100 ] || { echo "swarm.sh: cannot create a run directory $base-N in $runs" >&2; exit 1; }
        run=$base-$n
    done
fi
mkdir "$run/logs"
snapshot=$run/config.yaml # run/layout.hpp's RunDir::config()
chmod 644 "$validated"
mv "$validated" "$snapshot"
trap - EXIT
robots=$("$world_bin" --config "$snapshot" --print swarm.robots)
# Every robot's key and the genesis exist before any process starts (node/chain/genesis.hpp).
"$keygen_bin" --config "$snapshot" --out "$run"
# dds.security: on: the run's CA, certificates and signed permissions, before any participant.
[ "$security" != on ] || SWARM_BUILD_DIR=$build "$here/launch/security.sh" "$run"

pids=()
world_pid=
progress_pid=
monitor_pid=
cleanup() {
    trap - INT TERM EXIT
    [ -z "$progress_pid" ] || kill -TERM "$progress_pid" 2>/dev/null || true
    [ -z "$slurm_job" ] || scancel "$slurm_job" 2>/dev/null || true
    # The world, asked to stop, publishes a final tick so that nodes exit on their own.
    [ -n "$world_pid" ] && kill -TERM "$world_pid" 2>/dev/null || true
    local deadline=$((SECONDS + 10))
    for pid in "${pids[@]}"; do
        while kill -0 "$pid" 2>/dev/null && [ $SECONDS -lt $deadline ]; do sleep 0.1; done
    done
    # The monitor records until asked to stop: once the swarm has written its last sample.
    [ -z "$monitor_pid" ] || { pids+=("$monitor_pid"); kill -TERM "$monitor_pid" 2>/dev/null || true; }
    deadline=$((SECONDS + 10))
    while [ -n "$monitor_pid" ] && kill -0 "$monitor_pid" 2>/dev/null && [ $SECONDS -lt $deadline ]; do sleep 0.1; done
    for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
    sleep 0.5
    for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
    wait 2>/dev/null || true
    clean_shm
}

# Fast DDS removes its shared-memory files on a clean exit, but a killed process leaves its own
# and keeps its peers from removing theirs (it still counted as a user). Remove the fastrtps
# files that appeared during this run and that no live process maps or holds open; files that
# were there before are someone else's.
shm_before=$(ls -A /dev/shm 2>/dev/null | grep fastrtps_ || true)
clean_shm() {
    local in_use
    in_use=$( { cat /proc/[0-9]*/maps; ls -l /proc/[0-9]*/fd; } 2>/dev/null | grep -o '/dev/shm/[^ ]*fastrtps_[^ ]*' | sort -u || true)
    for f in /dev/shm/*fastrtps_*; do
        [ -e "$f" ] || continue
        grep -qxF "${f#/dev/shm/}" <<<"$shm_before" && continue
        grep -qxF "$f" <<<"$in_use" && continue
        rm -f "$f"
    done
}
trap 'cleanup; exit 130' INT TERM
trap cleanup EXIT

if [ "$executor" = slurm ]; then
    # The job's steps find each other through --peers, which dds.discovery: server replaces.
    [ "$("$world_bin" --config "$snapshot" --print dds.discovery)" = simple ] ||
        { echo "swarm.sh: --executor slurm needs dds.discovery: simple (its steps are given every node's address)" >&2; exit 2; }
    # Two node processes on each node but the world's (on it too when the job has one node), or
    # --pack robots each.
    hosts=$(( slurm_nodes > 1 ? slurm_nodes - 1 : 1 ))
    per=${pack:-$(( (robots + 2 * hosts - 1) / (2 * hosts) ))}
    # sbatch --wait exits as the job does, with its status (the world's); --parsable prints its id first.
    # --exclusive: whole nodes, so that the steps sharing a node (srun --overlap) have all its CPUs.
    sbatch --wait --parsable --exclusive --job-name="swarm-$(basename "$run")" --output="$run/logs/slurm-%j.out" \
        ${slurm_options[@]+"${slurm_options[@]}"} "$here/launch/cluster/swarm_job.sh" "$build" "$run" "$per" \
        >"$run/logs/slurm.job" 2>"$run/logs/sbatch.log" &
    sbatch_pid=$!
    until [ -s "$run/logs/slurm.job" ] || ! kill -0 "$sbatch_pid" 2>/dev/null; do sleep 0.1; done
    slurm_job=$(head -n 1 "$run/logs/slurm.job" | cut -d';' -f1 | tr -dc 0-9)  # ID or ID;CLUSTER
    [ -n "$slurm_job" ] || { cat "$run/logs/sbatch.log" >&2; echo "swarm.sh: sbatch refused the job" >&2; exit 1; }
    echo "swarm.sh: Slurm job $slurm_job: $robots robots, $per per node process, on $slurm_nodes node(s), run directory $run" >&2
    "$progress_bin" --run-dir "$run" &
    progress_pid=$!
    status=0
    wait "$sbatch_pid" || status=$?
    slurm_job=
else
    # Robots per swarm-node process: --pack, or one each while the machine has at most 16 robots per
    # core; beyond, two processes per core (scale_bench.sh measured fewer, bigger processes faster
    # there: 84 robots on 2 cores ran at 0.27 wall s per sim s one process each, 0.08 in four).
    cores=$(nproc)
    per=${pack:-$(( robots <= 16 * cores ? 1 : (robots + 2 * cores - 1) / (2 * cores) ))}
    # The monitor's readers exist before any writer of the run, and the world's first tick waits for
    # it to have matched every one of them.
    if [ -n "$record" ]; then
        start_when=$run/logs/monitor.matched
        "$monitor_bin" record "$record" --run-dir "$run" --matched-file "$start_when" >"$run/logs/monitor.log" 2>&1 &
        monitor_pid=$!
        echo "monitor - $monitor_pid" >>"$run/pids"
    fi
    "$world_bin" --config "$snapshot" --run-dir "$run" ${links:+--links "$links"} ${start_when:+--start-when "$start_when"} \
        >"$run/logs/world.log" 2>&1 &
    world_pid=$!
    pids+=("$world_pid")
    echo "world - $world_pid" >>"$run/pids"
    # Sim time, wall rate, ETA and the GLBS milestones as they happen, from the run's files (stderr).
    "$progress_bin" --run-dir "$run" --world-pid "$world_pid" &
    progress_pid=$!

    # Node processes start in waves of 16 per core, each once every robot of the one before has found
    # the world, its clock and its sensors, which its node says by creating RUN/up/node-K (or once a
    # process of it, or the world, has exited). Every participant
    # discovers every other: started all at once, 168 processes starved each other of the
    # acknowledgements discovery waits for, and the world had not heard from 130 of them after 300 s
    # (docs/decisions.md). A node announces ready only once every robot's chain endpoints matched.
    wave=$((16 * cores))
    wave_pids=() wave_ups=()
    wave_is_up() {
        local up
        for up in "${wave_ups[@]}"; do [ -e "$up" ] || return 1; done
    }
    await_wave() {
        while kill -0 "$world_pid" 2>/dev/null; do
            wave_is_up && break
            for pid in "${wave_pids[@]}"; do kill -0 "$pid" 2>/dev/null || break 2; done
            sleep 0.1
        done
        wave_pids=() wave_ups=()
    }
    for ((first = 0; first < robots; first += per)); do
        last=$((first + per - 1 < robots - 1 ? first + per - 1 : robots - 1))
        if [ "$first" -eq "$last" ]; then ids=(--id "$first") log=node-$first; else ids=(--ids "$first-$last") log=node-$first-$last; fi
        "$node_bin" "${ids[@]}" --config "$snapshot" --run-dir "$run" >"$run/logs/$log.log" 2>&1 &
        pids+=($!)
        for ((id = first; id <= last; id++)); do
            echo "node $id $!" >>"$run/pids"
            wave_ups+=("$run/up/node-$id") # run/layout.hpp's RunDir::found_world
        done
        wave_pids+=($!)
        [ "${#wave_pids[@]}" -lt "$wave" ] || await_wave
    done
    echo "swarm.sh: $robots robots, $per per node process, run directory $run" >&2

    status=0
    wait "$world_pid" || status=$?
    world_pid=
fi
# The progress ends by itself once the world's summary is written; a world that failed wrote none.
kill -TERM "$progress_pid" 2>/dev/null || true
wait "$progress_pid" 2>/dev/null || true
progress_pid=
cat "$run/logs/world.log" >&2
cleanup
# Each robot's final head (heads.txt), from the last line of its event log.
"$metrics_bin" --heads "$run" >&2 || status=$?
# The run's GLBS milestones (result.json) and its timeline, from the logs.
if [ "$status" -eq 0 ]; then
    "$metrics_bin" "$run" || status=$?
fi
# The run drawn (picture.html, frames/, timeline.png): a run whose picture fails is still a run.
if /usr/bin/python3 "$here/launch/picture.py" "$run"; then
    echo "swarm.sh: picture of the run: $run/picture.html" >&2
else
    echo "swarm.sh: no picture of the run: launch/picture.py $run failed (see above)" >&2
fi
exit "$status"
