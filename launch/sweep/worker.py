"""Runs jobs of a sweep's job list (launch/sweep/jobs.py), one after another, wherever an executor
started it: a Slurm array task, or a GNU parallel job on another machine over a shared file system.

  worker.py JOBS.jsonl INDEX...                 the jobs at these 0-based lines
  worker.py JOBS.jsonl --slurm-tasks T          the lines task $SLURM_ARRAY_TASK_ID of T is dealt
                                                (executors.snake_task)

A run that fails leaves its message in its directory's sweep-error.txt for the sweep to report,
and the worker goes on with the next; it exits 1 if any failed. TERM or INT (scancel, parallel's
--termseq, Ctrl-C) ends the run in flight, by pid, and the worker with 143: the sweep redoes that
run when resumed.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import executors  # noqa: E402
import jobs  # noqa: E402

child: subprocess.Popen | None = None
stopping = False


def call(cmd: list[str], log: str) -> int:
    global child
    with open(log, "ab") as f:
        if stopping:
            return -signal.SIGTERM
        child = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        if stopping:  # the signal came while it started
            child.terminate()
        try:
            return child.wait()
        finally:
            child = None


def on_signal(signum, frame):
    global stopping
    stopping = True
    if child is not None:
        child.terminate()


def indexes(argv: list[str], count: int) -> list[int]:
    if len(argv) == 2 and argv[0] == "--slurm-tasks":
        task, tasks = int(os.environ["SLURM_ARRAY_TASK_ID"]), int(argv[1])
        return [i for i in range(count) if executors.snake_task(i, tasks) == task]
    return [int(i) for i in argv]


def main(argv: list[str]) -> int:
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    job_list = jobs.read(argv[0])
    failed = 0
    for i in indexes(argv[1:], len(job_list)):
        job = job_list[i]
        try:
            ok, message = jobs.execute(job, call)
        except Exception as e:  # noqa: BLE001 - the task's other runs still run
            ok, message = False, f"{job['name']}: the worker failed: {type(e).__name__}: {e}"
        if stopping:
            sys.stderr.write(f"worker: stopped during {job['name']}; a resumed sweep redoes it\n")
            return 143
        if not ok:
            failed += 1
            sys.stderr.write(f"worker: {message}\n")
            os.makedirs(job["run_dir"], exist_ok=True)
            with open(os.path.join(job["run_dir"], jobs.ERROR_FILE), "w", encoding="utf-8") as f:
                f.write(message + "\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
