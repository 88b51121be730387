"""launch/sweep.sh's body: runs an experiment's cells in parallel with swarm-sim, resumably, then
writes runs.csv, fig3/fig4 and report.md. Usage: see USAGE below or launch/sweep.sh --help.

Layout of DIR (--out):
  sweep-spec.json          the effective spec (experiment + command line); a resume must match it
  sessions.jsonl           one line per invocation: start, end, runs done, wall s
  runs/a<A>-d<D>-r<RR>/    one swarm-sim run directory per run (config.yaml, events/, fire.jsonl,
                           heads.txt, sim.log, sweep-run.json, result.json; trace.tsv only with
                           --keep-trace)
  runs.csv, fig3.png/.svg, fig4.png/.svg, report.md
An experiment with network axes (`networks:`) makes DIR/networks/<label>/ such a directory per
point, and DIR/delta-t.csv, delta-t.md, delta-t.png/.svg (launch/sweep/delta_t.py, delta_t_figure.py).
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import auto_delay  # noqa: E402
import collect  # noqa: E402
import delta_t  # noqa: E402
import delta_t_figure  # noqa: E402
import delta_t_model  # noqa: E402
import executors  # noqa: E402
import experiment  # noqa: E402
import figures  # noqa: E402
import report  # noqa: E402
from executors import ExecutorError  # noqa: E402
from experiment import ExperimentError  # noqa: E402
from plan import Run, finished, plan  # noqa: E402

USAGE = """usage: launch/sweep.sh [EXPERIMENT.yaml] [--arena A,...] [--density D,...] [--reps R]
                      [--set key=value ...] [--jobs J] [--keep-trace] [--executor E [...]] --out DIR
  EXPERIMENT.yaml  default config/experiments/paper.yaml (format: config/experiments/README.md)
  --arena, --density, --reps   replace the experiment's grid (comma-separated m², robots/m²)
  --set key=value  a config override for every run (after the experiment's set:; repeatable)
  --jobs J         parallel runs (default: nproc); with --executor parallel, on each host
  --keep-trace     keep each run's trace.tsv and block stores, chain/ (deleted by default: ~10 MB
                   and ~0.5 MB a run, unused by metrics)
  --out DIR        the sweep directory; rerun with the same DIR to resume
  --executor E     where the runs run (launch/sweep/executors.py; DIR, the source and the build
                   on a file system the machines share):
    local          this machine, --jobs at a time (the default)
    slurm          one Slurm job array, through sbatch; Ctrl-C cancels it (scancel)
      --task-runs K      runs per array task (default: a task per CPU, or up to 4 a CPU
                         on a large sweep: launch/sweep/executors.py says why)
      --cpus-per-task C  (default 1: a run is one thread)
      --partition P, --time T, --account A   passed to sbatch
    parallel       GNU parallel, --jobs at a time on each host
      --hosts H,...      its --sshlogin entries (default ':', this machine)"""

class UsageError(Exception):
    pass


class Progress:
    """done/total, runs per minute, ETA on stderr: one \\r-rewritten line on a TTY, a plain line
    every SWARM_SWEEP_PROGRESS_EVERY s (default 30) otherwise."""

    def __init__(self, total: int, skipped: int, cost_total: float, cost_skipped: float):
        self.total, self.done, self.skipped = total, skipped, skipped
        self.cost_total, self.cost_done = cost_total, cost_skipped
        self.cost_skipped = cost_skipped
        self.failed = 0
        self.start = time.monotonic()
        self.tty = sys.stderr.isatty()
        self.every = float(os.environ.get("SWARM_SWEEP_PROGRESS_EVERY", "30"))
        self.last_print = 0.0
        self.lock = threading.Lock()

    def line(self) -> str:
        elapsed = time.monotonic() - self.start
        ran = self.done - self.skipped
        rate = ran / elapsed * 60 if elapsed > 0 else 0.0
        # ETA by cost (robots × sim s), not by count: a 168-robot run costs ~50 of a 7-robot one.
        cost_ran = self.cost_done - self.cost_skipped
        left = self.cost_total - self.cost_done
        eta = "?" if cost_ran <= 0 else fmt_duration(elapsed * left / cost_ran)
        width = 24
        filled = int(width * self.done / self.total) if self.total else width
        bar = "#" * filled + "." * (width - filled)
        extra = f", {self.skipped} resumed" if self.skipped else ""
        extra += f", {self.failed} FAILED" if self.failed else ""
        return (f"sweep [{bar}] {self.done}/{self.total} runs{extra} | {rate:.1f} runs/min | "
                f"elapsed {fmt_duration(elapsed)} | ETA {eta}")

    def update(self, cost: float, ok: bool, force: bool = False) -> None:
        with self.lock:
            if cost:
                self.done += 1
                self.cost_done += cost
                if not ok:
                    self.failed += 1
            now = time.monotonic()
            if self.tty:
                sys.stderr.write("\r\033[K" + self.line())
                if force:
                    sys.stderr.write("\n")
                sys.stderr.flush()
            elif force or now - self.last_print >= self.every:
                self.last_print = now
                sys.stderr.write(self.line() + "\n")
                sys.stderr.flush()


def fmt_duration(s: float) -> str:
    s = int(round(s))
    if s < 60:
        return f"{s}s"
    if s < 3600:
        return f"{s // 60}m{s % 60:02d}s"
    return f"{s // 3600}h{s % 3600 // 60:02d}m"


class Runner:
    """A sweep's runs as jobs (launch/sweep/jobs.py): their commands, seeds and overrides."""

    def __init__(self, spec, out: str, build: str, keep_trace: bool):
        self.spec, self.out, self.build, self.keep_trace = spec, out, build, keep_trace
        self.sim = os.path.join(build, "run", "swarm-sim")
        self.auto_delay_max = experiment.auto_delay_max(spec)  # None: a Δt set by hand
        self.metrics = os.path.join(build, "run", "swarm-metrics")
        self.delays_arg = "{:g}:{:g}:{:g}".format(*spec.delays)

    def sim_command(self, run: Run, run_dir: str) -> list[str]:
        # A sweep's runs are figures' rows, not pictures: --no-picture keeps ~2 s per run off.
        # Its own swarm-metrics call below replays the experiment's delays.
        cmd = [self.sim, "--run-dir", run_dir, "--config", self.spec.base, "--no-picture", "--no-metrics"]
        for k, v in run.overrides(self.spec):
            cmd += ["--set", f"{k}={v}"]
        # by_delay is exact only up to the run's own first shot (docs/metrics.md, "Every Δt from
        # one run"): a run that shot at 10 s has put the fire out before a 30 s shot would come,
        # so it cannot tell what 30 s would have done. Each run therefore runs at the largest Δt
        # it is replayed at, last, so that no override undercuts it.
        # A swarm that chooses its own Δt (glbs.imposed_delay: auto) has nothing to replay: it runs
        # as it is, stopped no sooner than its largest Δt allows.
        if self.auto_delay_max is None:
            cmd += ["--set", f"glbs.imposed_delay={self.spec.delays[1]:g}"]
        stop = self.spec.stop_after_ready
        if stop is not None and self.auto_delay_max is not None:
            stop = self.auto_delay_max + (self.spec.stop_margin or 0.0)
        if stop is not None:
            cmd += ["--stop-after-ready", f"{stop:g}"]
        return cmd

    def job(self, run: Run) -> dict:
        run_dir = os.path.join(self.out, "runs", run.name)
        return {"name": run.name, "run_dir": run_dir, "keep_trace": self.keep_trace,
                "sim": self.sim_command(run, run_dir),
                "metrics": [self.metrics, run_dir, "--quiet", "--delays", self.delays_arg],
                "info": {"name": run.name, "area": run.area, "density": run.density, "rep": run.rep,
                         "seed": run.seed, "robots": run.robots, "overrides": run.overrides(self.spec),
                         "stop_after_ready": self.spec.stop_after_ready}}


def parse_args(argv):
    p = argparse.ArgumentParser(prog="launch/sweep.sh", add_help=False, usage=argparse.SUPPRESS)
    p.add_argument("experiment", nargs="?")
    p.add_argument("--arena")
    p.add_argument("--density")
    p.add_argument("--reps")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--jobs")
    p.add_argument("--out")
    p.add_argument("--keep-trace", action="store_true")
    p.add_argument("--executor", choices=("local", "slurm", "parallel"), default="local")
    for option in SLURM_OPTIONS + PARALLEL_OPTIONS:
        p.add_argument(option)
    p.add_argument("-h", "--help", action="store_true")

    def error(message):
        raise UsageError(message)
    p.error = error
    return p.parse_args(argv)


SLURM_OPTIONS = ("--task-runs", "--cpus-per-task", "--partition", "--time", "--account")
PARALLEL_OPTIONS = ("--hosts",)


def make_executor(a, jobs: int):
    """The executor the command line names, once its options and its programs are checked."""
    given = {o for o in SLURM_OPTIONS + PARALLEL_OPTIONS if getattr(a, o[2:].replace("-", "_")) is not None}
    own = {"local": (), "slurm": SLURM_OPTIONS, "parallel": PARALLEL_OPTIONS}[a.executor]
    stray = sorted(given - set(own))
    if stray:
        raise UsageError(f"{', '.join(stray)} {'goes' if len(stray) == 1 else 'go'} with another --executor "
                         f"than {a.executor}")
    programs = {"local": (), "slurm": ("sbatch", "squeue", "scancel"), "parallel": ("parallel",)}[a.executor]
    missing = [p for p in programs if shutil.which(p) is None]
    if missing:
        package = "slurm-wlm (or your cluster's Slurm)" if a.executor == "slurm" else "parallel"
        raise UsageError(f"--executor {a.executor} needs {', '.join(missing)}: install Debian's {package}")
    if a.executor == "slurm":
        return executors.Slurm(positive_int("--task-runs", a.task_runs) if a.task_runs else None,
                               positive_int("--cpus-per-task", a.cpus_per_task) if a.cpus_per_task else 1,
                               a.partition, a.time, a.account)
    if a.executor == "parallel":
        hosts = [h for h in (a.hosts or ":").split(",") if h]
        if not hosts:
            raise UsageError("--hosts: name at least one host (':' is this machine)")
        return executors.Parallel(jobs, hosts)
    return executors.Local(jobs)


def positive_int(option: str, text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        v = 0
    if v < 1:
        raise UsageError(f"{option}: '{text}' is not a whole number >= 1")
    return v


def check_spec(out: str, spec) -> None:
    """Refuses to resume into a DIR made with another experiment or other overrides."""
    path = os.path.join(out, "sweep-spec.json")
    if os.path.exists(out) and not os.path.isdir(out):
        raise UsageError(f"--out {out} is a file, not a directory: --out names the sweep directory")
    if os.path.exists(path):
        try:
            with open(path, encoding="utf-8") as f:
                old = json.load(f)
        except (OSError, UnicodeDecodeError, ValueError) as e:
            raise UsageError(f"--out {out}: its sweep-spec.json cannot be read ({e}); it is not this sweep's: "
                             f"use a new --out (or remove {out})") from None
        if not isinstance(old, dict):
            raise UsageError(f"--out {out}: its sweep-spec.json is not a sweep spec (not a JSON object); "
                             f"use a new --out (or remove {out})")
        old_identity = {k: old.get(k) for k in spec.identity()}
        new_identity = json.loads(json.dumps(spec.identity()))
        diffs = [k for k in new_identity if old_identity.get(k) != new_identity[k] and
                 not (k == "duration" and same_durations(old_identity[k], new_identity[k]))]
        if diffs:
            lines = [f"  {k}: was {json.dumps(old_identity.get(k))}, now {json.dumps(new_identity[k])}" for k in diffs]
            raise UsageError(f"--out {out} holds a sweep of another experiment or other overrides; "
                             f"use a new --out (or remove {out}):\n" + "\n".join(lines))
    elif os.path.isdir(out) and os.listdir(out):
        raise UsageError(f"--out {out} exists and is not a sweep directory (no sweep-spec.json)")
    os.makedirs(out, exist_ok=True)
    written = spec.to_json()
    if os.path.exists(path) and isinstance(old.get("duration"), dict) and old["duration"] and written["duration"]:
        # Arenas this invocation leaves out keep their duration: their runs are still in DIR.
        written["duration"] = {**old["duration"], **written["duration"]}
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(written, f, indent=1)
    os.replace(tmp, path)


def same_durations(old, new) -> bool:
    """The duration table holds the grid's arenas only, and the grid may grow: two tables agree
    when every arena both have has the same duration (an empty table, a clock.duration override,
    agrees only with an empty one)."""
    if not isinstance(old, dict) or not old or not new:
        return old == new
    return all(old[a] == new[a] for a in old.keys() & new.keys())


def preflight(runner: Runner, run: Run) -> None:
    """Checks the base config and every override once with swarm-sim (0.1 s of sim time), so a
    bad --set fails before the sweep starts, with swarm-sim's own message."""
    import tempfile
    with tempfile.TemporaryDirectory(prefix="sweep-check-") as tmp:
        cmd = runner.sim_command(run, tmp) + ["--set", "clock.duration=0.1"]
        p = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL)
        if p.returncode != 0:
            msg = p.stderr.strip().splitlines()
            raise UsageError("the experiment's config is refused by swarm-sim:\n  " + (msg[0] if msg else f"exit {p.returncode}"))


def on_term(signum, frame):
    raise KeyboardInterrupt


def main(argv) -> int:
    # Ctrl-C or kill (TERM): stop the runs in flight, by pid; a rerun redoes them. SIGINT is set
    # explicitly because a shell starts background jobs with it ignored.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, on_term)
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.normpath(os.path.join(here, "..", ".."))
    # Absolute: the job list's commands run on other machines, from other directories.
    build = os.path.abspath(os.environ.get("SWARM_BUILD_DIR", os.path.join(root, "build")))
    try:
        a = parse_args(argv)
        if a.help:
            print(USAGE)
            return 0
        if not a.out:
            raise UsageError("--out DIR is required (the sweep directory; rerun with it to resume)")
        path = a.experiment or os.path.join(root, "config", "experiments", "paper.yaml")
        spec = experiment.load(
            path,
            arenas=experiment.parse_list("--arena", a.arena) if a.arena is not None else None,
            densities=experiment.parse_list("--density", a.density) if a.density is not None else None,
            reps=positive_int("--reps", a.reps) if a.reps is not None else None,
            cli_overrides=[experiment.parse_override(s) for s in a.set])
        jobs = positive_int("--jobs", a.jobs) if a.jobs is not None else len(os.sched_getaffinity(0))  # = nproc
        executor = make_executor(a, jobs)
        for tool in ("swarm-sim", "swarm-metrics"):
            if not os.access(os.path.join(build, "run", tool), os.X_OK):
                raise UsageError(f"{build}/run/{tool} not found: build first (launch/build.sh) "
                                 f"or set SWARM_BUILD_DIR")
        out = os.path.abspath(a.out)
        if os.path.exists(out) and not os.path.isdir(out):
            raise UsageError(f"--out {out} is a file, not a directory: --out names the sweep directory")
        if spec.networks:
            # Every point's config is checked before the first run: a bad value fails at once.
            for network in spec.networks:
                point = spec.at(network)
                preflight(Runner(point, out, build, a.keep_trace), plan(point)[0])
            check_spec(out, spec)
    except (UsageError, ExperimentError) as e:
        return usage_failed(e)
    if not spec.networks:
        return sweep(spec, out, build, a.keep_trace, executor, checked=False)
    # One sweep per network point, each a sweep directory of its own (its runs.csv, figures and
    # report), in networks/<label>/; then Δt_95 and Δt_99 of every point and cell.
    failed = 0
    for i, network in enumerate(spec.networks):
        sys.stderr.write(f"sweep: network {i + 1} of {len(spec.networks)}: {network.label}\n")
        rc = sweep(spec.at(network), os.path.join(out, "networks", network.label), build, a.keep_trace, executor,
                   checked=True)
        if rc in (2, 130):
            return rc
        failed = failed or rc
    j, points = delta_t.load(out)
    drawn = delta_t_figure.draw(out, *delta_t.write(out, j, points))
    delta_t_model.write(out, j, points)
    compared = auto_delay.write(out, j, points)
    sys.stderr.write(f"sweep: wrote {out}/delta-t.csv, delta-t.md{', delta-t.png/.svg' if drawn else ''}, "
                     f"delta-t-model.csv, delta-t-model.md{', auto-delay.csv, auto-delay.md' if compared else ''} "
                     f"({len(spec.networks)} networks)\n")
    return failed


def usage_failed(e: Exception) -> int:
    hint = "\n(launch/sweep.sh --help for usage)" if isinstance(e, UsageError) and "\n" not in str(e) else ""
    sys.stderr.write(f"sweep: {e}{hint}\n")
    return 2


def sweep(spec, out: str, build: str, keep_trace: bool, executor, checked: bool) -> int:
    """One sweep directory: its pending runs, then runs.csv, the figures and the report.
    `checked`: swarm-sim has already accepted the spec's config (preflight)."""
    try:
        runner = Runner(spec, out, build, keep_trace)
        runs = plan(spec)
        if not checked:
            preflight(runner, runs[0])
        check_spec(out, spec)
    except (UsageError, ExperimentError) as e:
        return usage_failed(e)

    n_delays = len(spec.delay_values())
    todo = [r for r in runs if not finished(os.path.join(out, "runs", r.name), n_delays)]
    cost = lambda r: r.robots * (r.duration or 300.0)  # noqa: E731
    # Longest first, so the last runs to finish are short ones and every core stays busy.
    todo.sort(key=cost, reverse=True)
    skipped = len(runs) - len(todo)
    sys.stderr.write(f"sweep: {spec.name}: {len(spec.arenas)} arenas × {len(spec.densities)} densities × "
                     f"{spec.repetitions} reps = {len(runs)} runs; {skipped} already finished; "
                     f"{len(todo)} to run {executor.describe()} -> {out}\n")
    progress = Progress(len(runs), skipped, sum(map(cost, runs)), sum(map(cost, runs)) - sum(map(cost, todo)))
    progress.update(0, True)
    started = time.time()
    errors: list[str] = []
    by_name = {r.name: r for r in todo}

    def done(job, ok: bool, message: str) -> None:
        if job is None:
            progress.update(0, True)
            return
        if not ok:
            errors.append(message)
        progress.update(cost(by_name[job["name"]]), ok)

    try:
        interrupted = not executor.run(out, [runner.job(r) for r in todo], done,
                                       lambda job: finished(job["run_dir"], n_delays))
    except ExecutorError as e:
        sys.stderr.write(f"sweep: {e}\n")
        return 2  # ends a sweep of network points too: the next would fail alike
    progress.update(0, True, force=True)
    session = {"start": started, "end": time.time(), "wall_s": round(time.time() - started, 3),
               "runs_run": progress.done - skipped, "jobs": getattr(executor, "jobs", None),
               "interrupted": interrupted}
    if not isinstance(executor, executors.Local):
        session["executor"] = executor.name
    with open(os.path.join(out, "sessions.jsonl"), "a", encoding="utf-8") as f:
        f.write(json.dumps(session) + "\n")
    if interrupted:
        sys.stderr.write(f"sweep: interrupted; rerun with --out {out} to resume\n")
        return 130
    for e in errors:
        sys.stderr.write(f"sweep: {e}\n")

    try:
        return finish(out, spec, runs, n_delays, errors)
    except KeyboardInterrupt:
        sys.stderr.write(f"sweep: interrupted while writing runs.csv, the figures or the report; every run is "
                         f"kept: rerun with --out {out} to write them\n")
        return 130
    except OSError as e:
        sys.stderr.write(f"sweep: cannot write {e.filename or 'the results'}: {e.strerror or e}; every run is kept: "
                         f"rerun with --out {out} to write them\n")
        return 1


def finish(out: str, spec, runs, n_delays: int, errors: list[str]) -> int:
    """runs.csv, the figures and the report from the finished runs."""
    rows = collect.write_runs_csv(out, spec, [r for r in runs if finished(os.path.join(out, "runs", r.name), n_delays)])
    if any(r["trigger_kind"] != "paper" for r in rows):
        # Figure 4 and the report are about Δt; launch/sweep/triggers.py compares triggers.
        sys.stderr.write(f"sweep: wrote {out}/runs.csv ({len(rows)} runs); no Δt figures for another trigger "
                         "than the paper's (launch/sweep/triggers.py compares triggers)\n")
    elif experiment.auto_delay_max(spec) is not None:
        sys.stderr.write(f"sweep: wrote {out}/runs.csv ({len(rows)} runs); no Δt figures for a swarm that chose its "
                         "own Δt (launch/sweep/auto_delay.py compares it with its fixed twin)\n")
    else:
        figures.draw(out, spec, rows)
        report.write(out, spec, rows)
        sys.stderr.write(f"sweep: wrote {out}/runs.csv ({len(rows)} runs), fig3.png/.svg, fig4.png/.svg, report.md\n")
    if errors:
        sys.stderr.write(f"sweep: {len(errors)} runs failed; rerun with --out {out} to retry them\n")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
