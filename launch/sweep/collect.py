"""runs.csv: one row per finished run, from its sweep-run.json and result.json.

Columns (in this order; empty = not reached / unknown; booleans are 1/0):
  arena, density, robots, rep, seed
  one column per config override the sweep passed, named by its key (clock.duration, glbs.r_est, ...)
  t_a1, t_a2, t_a3, t_s1, t_s2, t_s3, trigger        milestones, s of sim time (docs/metrics.md)
  a_glbs_time, navigation_time, dissemination_time, s_glbs_time   (s_glbs_time at the run's own Δt)
  criterion, ground_truth, failure                   at the run's own Δt (glbs.imposed_delay: the sweep
                                                     runs every run at the largest Δt of delays)
  r_async             |R_async| as the metrics see it: robots that per_robot marks in_r_async (ever in
                      R_async on their own head; more than R_est + ΔR_sync + ΔR_async when a reorg
                      changed the set)
  async_completed     1 iff every robot of R_async switched (t_a3 reached)
  switch_completed    1 iff the whole GLBS completed at the run's own Δt: failure is empty and the
                      fire went out (ground truth)
  sync_delay          t_s3 - t_s2. Under glbs.ready_on: block the criterion at Δt = d holds iff
                      sync_delay <= d (1e-9 s tolerance), so this one column replaces a criterion
                      column per Δt (281 more columns would make the file unreadable); empty when
                      t_s3 was not reached. Under state: docs/metrics.md
  trigger_kind        glbs.trigger: paper, chain_paced or local (docs/triggers.md); another than paper
                      has no Δt, so its criterion is "the first R_est shots within fire.shot_window" and
                      its ok_ and s_glbs_ columns are empty
  shot_spread         s from the first to the R_est-th robot's first water-on (fire.jsonl): the synchrony
                      of the shot that could put the fire out (empty: fewer than R_est shot)
  shooters            how many robots turned their water on
  shot_on_final_chain 1 iff the robots that put the fire out shot on the final chain's ready block
                      (glbs.ready_on: state: its ready state); empty unless the fire went out
  contradicted        glbs.ready_on: state: robots whose held ready state a reorg took away or
                      replaced (empty under block)
  imposed_delay       the run's own Δt, s: the one it ran at, or under glbs.imposed_delay: auto the one
                      its final chain's R_sync chose (empty: none chosen, or another trigger)
  ticks_run, sim_s    how much sim time swarm-sim ran (less than clock.duration with stop_after_ready)
  wall_s              wall seconds of swarm-sim + swarm-metrics for this run
  ok_<Δt>             for each Δt of the experiment: 1 iff the fire went out with that Δt
                      (by_delay ground_truth: the paper's success); empty under glbs.imposed_delay: auto
  s_glbs_<Δt>         for each Δt: S-GLBS time = dissemination time + Δt (empty if t_s2 not reached)
"""
from __future__ import annotations

import csv
import json
import os
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import experiment  # noqa: E402
import plan  # noqa: E402

MILESTONES = ("t_a1", "t_a2", "t_a3", "t_s1", "t_s2", "t_s3", "trigger")
TIMES = ("a_glbs_time", "navigation_time", "dissemination_time", "s_glbs_time")
OWN_KEYS = ("seed", "arena.area", "swarm.density")
TAIL = ("criterion", "ground_truth", "failure", "r_async", "async_completed", "switch_completed",
        "sync_delay", "trigger_kind", "shot_spread", "shooters", "shot_on_final_chain", "contradicted",
        "imposed_delay", "ticks_run",
        "sim_s", "wall_s")


def columns(spec, override_keys):
    labels = spec.delay_labels()
    return (["arena", "density", "robots", "rep", "seed"] + list(override_keys) + list(MILESTONES)
            + list(TIMES) + list(TAIL) + [f"ok_{d}" for d in labels] + [f"s_glbs_{d}" for d in labels])


def override_keys(infos) -> list[str]:
    keys: list[str] = []
    for info in infos:
        for k, _ in info["overrides"]:
            if k not in OWN_KEYS and k not in keys:
                keys.append(k)
    return keys


def row_of(info: dict, result: dict, tick: float) -> dict:
    m = result["milestones"]
    row = {"arena": info["area"], "density": info["density"], "robots": result["robots"], "rep": info["rep"],
           "seed": info["seed"]}
    for k, v in info["overrides"]:
        if k not in OWN_KEYS:
            row[k] = v   # later overrides win, as in swarm-sim
    for k in MILESTONES:
        row[k] = m.get(k)
    for k in TIMES:
        row[k] = result.get(k)
    row["criterion"] = result["success"].get("criterion")
    row["ground_truth"] = result["success"].get("ground_truth")
    row["failure"] = result.get("failure")
    row["r_async"] = sum(1 for r in result["per_robot"] if r.get("in_r_async"))
    row["async_completed"] = m.get("t_a3") is not None
    row["switch_completed"] = row["failure"] is None and row["ground_truth"] is True
    row["sync_delay"] = (round(m["t_s3"] - m["t_s2"], 6)
                         if m.get("t_s3") is not None and m.get("t_s2") is not None else None)
    row["trigger_kind"] = result.get("trigger", "paper")
    row["shot_spread"] = result["success"].get("shot_spread")
    row["shooters"] = result["success"].get("shooters")
    row["shot_on_final_chain"] = result["success"].get("shot_on_final_chain")
    row["contradicted"] = result["success"].get("contradicted")
    row["imposed_delay"] = result.get("imposed_delay") if row["trigger_kind"] == "paper" else None
    row["ticks_run"] = info.get("ticks_run")
    row["sim_s"] = round(info["ticks_run"] * tick, 6) if info.get("ticks_run") is not None else None
    row["wall_s"] = info.get("wall_s")
    row["by_delay"] = result["by_delay"]
    return row


def run_config(run_dir: str) -> dict:
    """The run's effective config (config.yaml, written by swarm-sim)."""
    with open(os.path.join(run_dir, "config.yaml"), encoding="utf-8") as f:
        return yaml.safe_load(f)


def tick_of(run_dir: str) -> float:
    return float(run_config(run_dir)["clock"]["tick"])


def load_sweep(out: str):
    """(spec, rows) of sweep directory `out` from its sweep-spec.json and finished runs, for
    redrawing or re-reporting without running anything."""
    with open(os.path.join(out, "sweep-spec.json"), encoding="utf-8") as f:
        j = json.load(f)
    spec = experiment.Spec(name=j["name"], experiment_path=j["experiment"], base=j["base"],
                           base_sha256=j["base_sha256"], seed=j["seed"], arenas=j["arenas"],
                           densities=j["densities"], repetitions=j["repetitions"], delays=tuple(j["delays"]),
                           duration=j["duration"], stop_after_ready=j["stop_after_ready"],
                           stop_margin=j["stop_margin"], overrides=[tuple(o) for o in j["overrides"]])
    n = len(spec.delay_values())
    runs = [r for r in plan.plan(spec) if plan.finished(os.path.join(out, "runs", r.name), n)]
    return spec, read_rows(out, runs)[0]


def read_rows(out: str, runs) -> tuple[list[dict], list[dict]]:
    infos, rows = [], []
    for run in runs:
        run_dir = os.path.join(out, "runs", run.name)
        with open(os.path.join(run_dir, "sweep-run.json"), encoding="utf-8") as f:
            info = json.load(f)
        with open(os.path.join(run_dir, "result.json"), encoding="utf-8") as f:
            result = json.load(f)
        infos.append(info)
        rows.append(row_of(info, result, tick_of(run_dir)))
    return rows, infos


def fmt(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return f"{round(v, 6):g}" if abs(v) < 1e15 else repr(v)
    return str(v)


def write_runs_csv(out: str, spec, runs) -> list[dict]:
    """Writes DIR/runs.csv for `runs` (finished ones, in plan order); returns the rows."""
    rows, infos = read_rows(out, runs)
    keys = override_keys(infos)
    labels = spec.delay_labels()
    cols = columns(spec, keys)
    tmp = os.path.join(out, "runs.csv.tmp")
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for row in rows:
            by = row["by_delay"]
            for i, d in enumerate(labels):  # empty for another trigger than the paper's: no Δt
                row[f"ok_{d}"] = by[i]["ground_truth"] if by else None
                row[f"s_glbs_{d}"] = by[i]["s_glbs_time"] if by else None
            w.writerow([fmt(row.get(c)) for c in cols])
    os.replace(tmp, os.path.join(out, "runs.csv"))
    return rows
