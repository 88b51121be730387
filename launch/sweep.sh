#!/usr/bin/env bash
# launch/sweep.sh [EXPERIMENT.yaml] [--arena A,...] [--density D,...] [--reps R] [--set key=value ...]
#                 [--jobs J] [--keep-trace] --out DIR
# Runs an experiment (default config/experiments/paper.yaml: the paper's Table 1) in-process with
# swarm-sim, nproc runs at a time, resumably (rerun with the same --out), then writes DIR/runs.csv,
# DIR/fig3.png/.svg, DIR/fig4.png/.svg and DIR/report.md. Uses $SWARM_BUILD_DIR (default build/).
# The work is in launch/sweep/ (Debian's /usr/bin/python3 with python3-yaml and python3-matplotlib;
# `python3` on PATH may be another Python without them).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
py=/usr/bin/python3
if ! "$py" -c 'import yaml, matplotlib' 2>/dev/null; then
    echo "sweep: $py lacks python3-yaml or python3-matplotlib (launch/build.sh installs them)" >&2
    exit 2
fi
exec "$py" "$here/sweep/sweep.py" "$@"
