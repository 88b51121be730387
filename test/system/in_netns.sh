#!/usr/bin/env bash
# Runs a command in a private network namespace (loopback only, multicast on lo) with a private
# /dev/shm, so that a system test neither sees nor disturbs other DDS traffic on the machine.
# After the command, lists what it left in /dev/shm into $SWARM_SHM_REPORT (if set).
# $SWARM_SHM_SIZE (if set, e.g. 1M) bounds the private /dev/shm, to try a full one.
set -euo pipefail
exec unshare -n -m --propagation private bash -c '
    ip link set lo up
    ip link set lo multicast on
    ip route add 224.0.0.0/4 dev lo
    mount -t tmpfs ${SWARM_SHM_SIZE:+-o "size=$SWARM_SHM_SIZE"} tmpfs /dev/shm
    status=0
    "$@" || status=$?
    if [ -n "${SWARM_SHM_REPORT:-}" ]; then ls -A /dev/shm >"$SWARM_SHM_REPORT"; fi
    exit $status
' in_netns "$@"
