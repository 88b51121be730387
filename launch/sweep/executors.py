"""Where a sweep's pending runs are executed (launch/sweep.sh --executor):

  local     this machine's cores, a pool of --jobs runs in this process (the default)
  slurm     one Slurm job array (sbatch --array), each task running its share of the runs
  parallel  GNU parallel, --jobs runs at a time on each of --hosts (its --sshlogin)

All three run the same job list (launch/sweep/jobs.py). slurm and parallel write it to
DIR/jobs.jsonl and start launch/sweep/worker.py on its lines; the sweep then follows the runs'
files for its progress bar, as local does, so DIR must be on a file system that the machines
share, and so must the build and the source (their paths are in the jobs). Each executor is one
`run()`; a new one is a few lines: start workers on the lines, say whether they still run, stop
them.
"""
from __future__ import annotations

import math
import os
import shlex
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from typing import Callable

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jobs  # noqa: E402

WORKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "worker.py")
# How often slurm and parallel look at the runs' files, and how many looks between two asks
# whether their workers still run (squeue is a call to slurmctld: a few a minute at most).
POLL_S = 0.25
ASK_EVERY = 8
# How long after its workers ended the sweep still waits for a run's last files.
SETTLE_S = 5.0
# The default MaxArraySize of a Slurm cluster is 1001 (indexes 0-1000): a larger sweep puts
# several runs in a task rather than fail on a cluster nobody configured for it.
SLURM_MAX_TASKS = 1000


class ExecutorError(Exception):
    pass


def snake_task(index: int, tasks: int) -> int:
    """The task that job `index` of a longest-first list is dealt to: 0..T-1, then T-1..0, ..."""
    offset = index % tasks
    return offset if (index // tasks) % 2 == 0 else tasks - 1 - offset


class Local:
    """A pool of `jobs` runs at a time in this process: the sweep as it always ran."""

    def __init__(self, jobs: int):
        self.jobs = jobs
        self.procs: set[subprocess.Popen] = set()
        self.lock = threading.Lock()
        self.stopping = False

    def describe(self) -> str:
        return f"on {self.jobs} jobs"

    def call(self, cmd: list[str], log: str) -> int:
        with open(log, "ab") as f:
            with self.lock:
                if self.stopping:
                    return -signal.SIGINT
                p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
                self.procs.add(p)
            try:
                return p.wait()
            finally:
                with self.lock:
                    self.procs.discard(p)

    def stop(self) -> None:
        with self.lock:
            self.stopping = True
            for p in self.procs:
                p.terminate()   # only the processes this sweep started, by pid

    def run(self, out: str, job_list: list[dict], done: Callable[[dict | None, bool, str], None],
            finished: Callable[[dict], bool]) -> bool:
        """Runs every job; done(job, ok, message) after each, and done(None, ...) to redraw the
        progress. False when interrupted (Ctrl-C). (`finished` is for the executors that cannot
        see their runs end.)"""
        def one(job: dict):
            ok, msg = jobs.execute(job, self.call)
            if not self.stopping:  # interrupted, not failed: a rerun redoes it
                done(job, ok, msg)

        pool = ThreadPoolExecutor(max_workers=self.jobs)
        futures = [pool.submit(one, j) for j in job_list]
        try:
            for f in futures:
                while not f.done():
                    time.sleep(0.2)
                    done(None, True, "")
                f.result()
        except KeyboardInterrupt:
            self.stop()
            for f in futures:
                f.cancel()
            pool.shutdown(wait=True)
            return False
        pool.shutdown(wait=True)
        return True


class External:
    """An executor whose workers (launch/sweep/worker.py) run elsewhere: it knows a run is over
    from the run's files, finished() or the worker's sweep-error.txt, as the progress bar does."""

    name = "?"

    def start(self, out: str, jobs_path: str, count: int) -> None:
        raise NotImplementedError

    def running(self) -> bool:
        raise NotImplementedError

    def cancel(self) -> None:
        raise NotImplementedError

    def where(self, index: int) -> str:
        """Where the output of the worker of job `index` is."""
        raise NotImplementedError

    def run(self, out: str, job_list: list[dict], done: Callable[[dict | None, bool, str], None],
            finished: Callable[[dict], bool]) -> bool:
        if not job_list:
            return True  # a resumed sweep with every run finished submits nothing
        for job in job_list:  # a failure of an earlier attempt is not this one's
            error = os.path.join(job["run_dir"], jobs.ERROR_FILE)
            if os.path.exists(error):
                os.remove(error)
        jobs_path = os.path.join(out, "jobs.jsonl")
        jobs.write(jobs_path, job_list)
        pending = dict(enumerate(job_list))
        ended_at = None
        try:
            self.start(out, jobs_path, len(job_list))
            looks = 0
            while pending:
                looks += 1
                if ended_at is None and looks % ASK_EVERY == 0 and not self.running():
                    ended_at = time.monotonic()
                for i, job in list(pending.items()):
                    error = os.path.join(job["run_dir"], jobs.ERROR_FILE)
                    if finished(job):
                        done(pending.pop(i), True, "")
                    elif os.path.exists(error):
                        with open(error, encoding="utf-8", errors="replace") as f:
                            done(pending.pop(i), False, f.read().strip())
                # A network file system may show another machine's last files a little late.
                if ended_at is not None and time.monotonic() - ended_at > SETTLE_S:
                    for i, job in sorted(pending.items()):
                        done(job, False, f"{job['name']}: its {self.name} worker ended before the run did "
                                         f"(see {self.where(i)})")
                    break
                done(None, True, "")
                time.sleep(POLL_S)
        except KeyboardInterrupt:
            self.cancel()
            return False
        except BaseException:
            self.cancel()  # no array may outlive the sweep that follows it
            raise
        return True


class Slurm(External):
    """The pending runs as one job array, in as few tasks as keep every CPU busy. Slurm gives each
    task about a second that no run uses (on the one-node test cluster slurmctld starts the next
    task from its 1 s background loop), while the paper's runs take 5.2 s on average (0.1 to
    205 s: docs/results/geth/runs.csv). So there are as many tasks as the partition has CPUs for
    (fewer only when there are fewer runs), and only a sweep of 2 × MIN_TASK_RUNS runs a CPU or
    more gets more waves, up to MAX_WAVES, each task then holding MIN_TASK_RUNS runs or more (that
    second is ~1 % of it), so that a sweep of thousands of runs still ends on short tasks. The runs are dealt to the tasks like a snake draft, longest
    first (0, 1, .., T-1, T-1, .., 1, 0, 0, 1, ..): every task gets the same mix of long and
    short runs, so the tasks of a wave end together, as a pool's jobs would. --task-runs K
    sets the runs per task instead. Either way there are at most SLURM_MAX_TASKS tasks."""

    name = "Slurm"
    MIN_TASK_RUNS = 20
    MAX_WAVES = 4

    def __init__(self, task_runs: int | None, cpus_per_task: int, partition: str | None,
                 time_limit: str | None, account: str | None):
        self.task_runs, self.cpus_per_task = task_runs, cpus_per_task
        self.partition, self.time_limit, self.account = partition, time_limit, account
        self.job_id: str | None = None
        self.tasks = 1
        self.logs = ""

    def describe(self) -> str:
        return "as a Slurm job array"

    def slots(self) -> int:
        """How many tasks the partition can run at once: its CPUs over --cpus-per-task."""
        cmd = ["sinfo", "--noheader", "--format", "%C"] + ([f"--partition={self.partition}"] if self.partition else [])
        p = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL)
        total = 0
        for line in p.stdout.split():  # allocated/idle/other/total
            parts = line.split("/")
            total += int(parts[3]) if len(parts) == 4 and parts[3].isdigit() else 0
        return max(1, total // self.cpus_per_task)

    def task_count(self, count: int) -> int:
        if self.task_runs:
            tasks = math.ceil(count / self.task_runs)
        else:
            slots = self.slots()
            waves = min(self.MAX_WAVES, max(1, count // (slots * self.MIN_TASK_RUNS)))
            tasks = min(count, slots * waves)
        return max(1, min(tasks, SLURM_MAX_TASKS))

    def start(self, out: str, jobs_path: str, count: int) -> None:
        self.job_id = None
        name = f"sweep-{os.path.basename(out)}"
        # Two arrays on one DIR would remove each other's runs: the last one may still be cancelling.
        alive = self.squeue(["--name", name, "--me"])
        if alive:
            raise ExecutorError(f"Slurm job {alive.split()[0]} ({name}) is still queued or running: wait for it or "
                                f"scancel it, then rerun")
        self.tasks = self.task_count(count)
        self.logs = os.path.join(out, "slurm")
        os.makedirs(self.logs, exist_ok=True)
        # --no-requeue: a requeued task would run its runs again, over the ones it had finished.
        cmd = ["sbatch", "--parsable", "--no-requeue", f"--array=0-{self.tasks - 1}", f"--job-name={name}",
               f"--output={self.logs}/%A_%a.out", f"--cpus-per-task={self.cpus_per_task}", "--ntasks=1"]
        for option, value in (("--partition", self.partition), ("--time", self.time_limit),
                              ("--account", self.account)):
            if value:
                cmd.append(f"{option}={value}")
        cmd += ["--wrap", shlex.join([sys.executable, WORKER, jobs_path, "--slurm-tasks", str(self.tasks)])]
        p = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL)
        if p.returncode != 0:
            raise ExecutorError(f"sbatch refused the array: {p.stderr.strip() or f'exit {p.returncode}'}")
        self.job_id = p.stdout.strip().split(";")[0]
        sys.stderr.write(f"sweep: Slurm job {self.job_id}: {count} runs in {self.tasks} tasks; "
                         f"their output in {self.logs}/\n")

    @staticmethod
    def squeue(selection: list[str]) -> str:
        """squeue's job ids for `selection`, asked up to 5 times over 20 s: a busy slurmctld may
        not answer at once."""
        for attempt in range(5):
            p = subprocess.run(["squeue", "--noheader", "--format", "%i"] + selection,
                               capture_output=True, text=True, stdin=subprocess.DEVNULL)
            if p.returncode == 0:
                return p.stdout.strip()
            if "Invalid job id" in p.stderr:
                return ""  # gone from slurmctld's memory: it ended a while ago
            time.sleep(5 * attempt)
        raise ExecutorError(f"squeue failed: {p.stderr.strip() or f'exit {p.returncode}'}")

    def running(self) -> bool:
        # squeue lists a job while any of its tasks is pending or running.
        return bool(self.squeue(["--jobs", self.job_id]))

    def cancel(self) -> None:
        if self.job_id is None:
            return
        subprocess.run(["scancel", self.job_id], stdin=subprocess.DEVNULL)
        while self.running():
            try:
                time.sleep(POLL_S * ASK_EVERY)
            except KeyboardInterrupt:
                pass  # a second Ctrl-C: the array is being cancelled; a rerun must not meet it

    def where(self, index: int) -> str:
        return f"{self.logs}/{self.job_id}_{snake_task(index, self.tasks)}.out"


class Parallel(External):
    """GNU parallel: every job a line of its input, --jobs at a time on each of --hosts."""

    name = "GNU parallel"

    def __init__(self, jobs_per_host: int, hosts: list[str]):
        self.jobs_per_host, self.hosts = jobs_per_host, hosts
        self.process: subprocess.Popen | None = None
        self.log = ""

    def describe(self) -> str:
        return f"with GNU parallel, {self.jobs_per_host} jobs on each of {', '.join(self.hosts)}"

    def start(self, out: str, jobs_path: str, count: int) -> None:
        self.log = os.path.join(out, "parallel.log")
        cmd = ["parallel", "--will-cite", "--jobs", str(self.jobs_per_host), "--joblog", self.log]
        for host in self.hosts:
            cmd += ["--sshlogin", host]
        cmd += [sys.executable, WORKER, jobs_path, "{}"]
        # Its own process group: Ctrl-C reaches it through cancel(), after the sweep has seen it.
        self.process = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=open(self.log + ".out", "ab"),
                                        stderr=subprocess.STDOUT, text=True, start_new_session=True)
        self.process.stdin.write("".join(f"{i}\n" for i in range(count)))
        self.process.stdin.close()

    def running(self) -> bool:
        return self.process is not None and self.process.poll() is None

    def cancel(self) -> None:
        # parallel ends its jobs by its --termseq on TERM, but ignores TERM until it has started
        # them (while it probes its hosts, say): then TERM again, and at last KILL.
        for signum in (signal.SIGTERM, signal.SIGTERM, signal.SIGKILL):
            if not self.running():
                return
            self.process.send_signal(signum)
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                pass

    def where(self, index: int) -> str:
        return f"{self.log} and {self.log}.out"
