#!/usr/bin/env bash
# The Slurm batch job of `launch/swarm.sh --executor slurm` (issue 29): one DDS swarm over the
# job's nodes. The world runs on the first node, and the robots' node processes (swarm-node --ids
# A-B, PER robots each) are dealt to the others in turn (to the first as well when the job has one
# node). Each is a job step (srun --overlap: steps share the allocation's CPUs), over UDP between
# the nodes' addresses (--interface / --peers, as README's "A swarm over several machines"): shared
# memory reaches no other node. RUN must be on a file system every node sees; swarm.sh has written
# its config, keys and genesis there, and reads the results once the job has ended.
#
#   sbatch [...] launch/cluster/swarm_job.sh BUILD RUN PER
#
# Exits with the world's exit status. scancel signals every step: the world then publishes its
# final tick, so the nodes end on their own, as under swarm.sh's Ctrl-C.
set -uo pipefail
build=$1 run=$2 per=$3
bin=$build/run
robots=$("$bin/swarm-world" --config "$run/config.yaml" --print swarm.robots)

nodes=()
while read -r n; do nodes+=("$n"); done < <(scontrol show hostnames "$SLURM_JOB_NODELIST")
# A node's IPv4 address: its NodeAddr as slurmctld knows it (127.0.0.1 on
# test/cluster/slurm_local.sh's cluster), resolved when it is a host name (by default it is the
# node's name).
address() {
    local a
    a=$(scontrol show node "$1" | sed -n 's/.*NodeAddr=\([^ ]*\).*/\1/p')
    [[ "$a" =~ ^[0-9]+\.[0-9]+\.[0-9]+\.[0-9]+$ ]] || a=$(getent ahostsv4 "$a" | awk '{ print $1; exit }')
    [ -n "$a" ] || { echo "swarm_job: node $1 has no IPv4 address" >&2; exit 1; }
    echo "$a"
}
addresses=() peers=
for n in "${nodes[@]}"; do
    a=$(address "$n") || exit 1
    addresses+=("$a")
    [[ ",$peers," == *",$a,"* ]] || peers+=${peers:+,}$a
done
echo "swarm_job: $robots robots, $per a process, on ${nodes[*]} (${addresses[*]}); world on ${nodes[0]}"

step() { # step NODE_INDEX LOG COMMAND...: a job step on that node, its output in logs/LOG.log
    local i=$1 log=$2
    shift 2
    srun --overlap --nodes=1 --ntasks=1 --nodelist="${nodes[$i]}" "$@" --interface "${addresses[$i]}" \
        --peers "$peers" >"$run/logs/$log.log" 2>&1 &
}
step 0 world "$bin/swarm-world" --run-dir "$run"
world=$!
# All at once: swarm.sh starts a machine's processes in waves of 16 per core, which a few
# processes per node (its default) never reach; one robot each (dds.security) on a big swarm
# would want them too.
steps=()
k=0
for ((first = 0; first < robots; first += per)); do
    last=$((first + per - 1 < robots - 1 ? first + per - 1 : robots - 1))
    i=$(( ${#nodes[@]} == 1 ? 0 : 1 + k % (${#nodes[@]} - 1) ))
    step "$i" "node-$first-$last" "$bin/swarm-node" --ids "$first-$last" --run-dir "$run"
    steps+=($!)
    k=$((k + 1))
done
status=0
wait $world || status=$?
for s in "${steps[@]}"; do wait "$s" || true; done
exit $status
