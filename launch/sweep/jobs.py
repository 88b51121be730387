"""A sweep's job list: one JSON object per line of DIR/jobs.jsonl, one per pending run, longest
first. A job holds everything a run needs, as absolute paths: its directory, the swarm-sim and
swarm-metrics commands with their seeds and overrides, and what sweep-run.json records. Every
executor (launch/sweep/executors.py) runs the same jobs through execute() below, here or in
launch/sweep/worker.py on another machine, so a run is the same bytes wherever it ran.
"""
from __future__ import annotations

import json
import os
import shutil
import time
from typing import Callable

# Written beside a run that failed under an executor other than local, for the sweep to report.
ERROR_FILE = "sweep-error.txt"


def write(path: str, jobs: list[dict]) -> None:
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        for job in jobs:
            f.write(json.dumps(job) + "\n")  # in insertion order: sweep-run.json keeps its key order
    os.replace(tmp, path)


def read(path: str) -> list[dict]:
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def execute(job: dict, call: Callable[[list[str], str], int]) -> tuple[bool, str]:
    """One run from scratch: a half-written directory from an earlier attempt is removed.
    `call(cmd, log)` runs a command with its output appended to `log` and returns its status."""
    run_dir = job["run_dir"]
    if os.path.exists(run_dir):
        shutil.rmtree(run_dir)
    os.makedirs(run_dir)
    log = os.path.join(run_dir, "sim.log")
    t0 = time.monotonic()
    rc = call(job["sim"], log)
    t_sim = time.monotonic() - t0
    if rc != 0:
        return False, f"{job['name']}: swarm-sim exited {rc} (see {log})"
    ticks = None
    with open(log, encoding="utf-8", errors="replace") as f:
        for line in f:
            if " ticks in " in line and line.startswith("swarm-sim: "):
                ticks = int(line.split(" robots, ")[1].split(" ticks")[0])
    if not job["keep_trace"]:
        os.remove(os.path.join(run_dir, "trace.tsv"))
        shutil.rmtree(os.path.join(run_dir, "chain"), ignore_errors=True)
    info = {**job["info"], "ticks_run": ticks, "sim_wall_s": round(t_sim, 3)}
    t1 = time.monotonic()
    rc = call(job["metrics"], os.path.join(run_dir, "metrics.log"))
    info["metrics_wall_s"] = round(time.monotonic() - t1, 3)
    info["wall_s"] = round(time.monotonic() - t0, 3)
    if rc != 0:
        return False, f"{job['name']}: swarm-metrics exited {rc} (see {run_dir}/metrics.log)"
    # sweep-run.json last: with result.json it marks the run finished.
    tmp = os.path.join(run_dir, "sweep-run.json.tmp")
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(info, f, indent=1)
    os.replace(tmp, os.path.join(run_dir, "sweep-run.json"))
    return True, ""
