#!/usr/bin/env bash
# What DDS Security costs (issue 13): scale_bench.sh's table for a swarm without security over
# the default transports (shared memory + UDP), without security over UDP alone, and with
# dds.security on (data on the default transports, discovery and handshakes on one UDP port:
# docs/security.md). Figures only; needs root.
#   test/bench/security_bench.sh [--sizes 7,21] [--sim SECONDS]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
args=(--sizes 7,21 --sim 20)
[ $# -eq 0 ] || args=("$@")
"$here/test/bench/scale_bench.sh" "${args[@]}"
"$here/test/bench/scale_bench.sh" "${args[@]}" --set dds.profile=udp
"$here/test/bench/scale_bench.sh" "${args[@]}" --set dds.security=on
