"""DIR/report.md: what was run, the figures' data as tables, the outcomes, t_s3 - t_s2, and the
paper's findings (Sections 5.1 and 5.2) held against ours, each verdict computed from the data.

Standalone: /usr/bin/python3 launch/sweep/report.py DIR (rewrites DIR/report.md).
"""
from __future__ import annotations

import json
import math
import os
import sys
import time
import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analysis  # noqa: E402
import collect  # noqa: E402
import plan  # noqa: E402
from experiment import label  # noqa: E402

REPORT_DELAYS = (2.0, 5.0, 10.0, 20.0, 30.0)
FAILURES = ("too_few_robots", "fire_not_found", "async_not_switched", "sync_not_ready", "s_glbs_missed",
            "fire_not_out")
# "falls"/"grows": Spearman's rank correlation with the variable at most -0.5 (at least +0.5) and
# the last value below (above) the first: a trend, not a strict monotony, over noisy medians.
RHO = 0.5
# Below this many runs per cell a cell's failure share moves in steps of more than 10 points and
# the verdicts on its trends are noise (2 repetitions gave firm "yes" and "no" before): the
# findings then say they have too few runs instead of a verdict.
MIN_RUNS_FOR_VERDICT = 10


def f1(x: float, digits: int = 1) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def iqr_text(s: dict) -> str:
    return "–" if s["n"] == 0 else f"{f1(s['q1'])}–{f1(s['q3'])}"


def pct(k: int, n: int) -> str:
    return "–" if n == 0 else f"{100.0 * k / n:.0f}%"


def table(header, rows) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return out + [""]


def verdict(hits: int, total: int) -> str:
    if total == 0:
        return "n/a"
    return "yes" if hits == total else ("no" if hits == 0 else "partly")


def trend(xs, ys, sign: int) -> bool | None:
    """sign -1: ys fall with xs; +1: they grow. None when fewer than 2 points have data."""
    pts = [(x, y) for x, y in zip(xs, ys) if not math.isnan(y)]
    if len(pts) < 2:
        return None
    rho = analysis.spearman([p[0] for p in pts], [p[1] for p in pts])
    first, last = pts[0][1], pts[-1][1]
    if math.isnan(rho):
        return False
    return (rho <= -RHO and last < first) if sign < 0 else (rho >= RHO and last > first)


def mean_finite(v) -> float:
    v = [x for x in v if not math.isnan(x)]
    return float(np.mean(v)) if v else math.nan


def findings(spec, cs, period: float) -> list[list[str]]:
    delays = spec.delay_values()
    nd = len(delays)
    low = [d for d in spec.densities if d <= analysis.LOW_DENSITY_MAX]
    high = [d for d in spec.densities if d > analysis.LOW_DENSITY_MAX]
    out = []

    # 5.1: A-GLBS time falls with density in every arena; so does its spread (IQR).
    for what, key, text in (("median", "median", "A-GLBS time falls as the density grows, in every arena (5.1, Fig. 3)"),
                            ("IQR", "iqr", "the A-GLBS time's spread falls as the density grows, in every arena (5.1)")):
        hits, total, notes = 0, 0, []
        for a in spec.arenas:
            # a spread needs two runs; a median one
            vals = [(st[key] if st["n"] >= (2 if key == "iqr" else 1) else math.nan)
                    for st in (analysis.a_glbs(analysis.cell(cs, a, d)) for d in spec.densities)]
            t = trend(spec.densities, vals, -1)
            if t is None:
                continue
            total += 1
            hits += bool(t)
            notes.append(f"{label(a)} m²: {' → '.join(f1(v) for v in vals)} s {'(falls)' if t else '(does not fall)'}")
        out.append([text, "yes", f"{what} by density: " + "; ".join(notes) if notes else "fewer than 2 densities with data",
                    verdict(hits, total)])

    # 5.2: failures fall as Δt grows.
    hits, total, notes = 0, 0, []
    for c in cs:
        curve = analysis.failure_curve(c, nd)
        if c.n == 0 or nd < 2:
            continue
        notes.append(f"{label(c.area)}/{label(c.density)}: {f1(curve[0], 0)}→{f1(curve[-1], 0)}%")
        if np.all(curve == curve[0]):
            continue  # the same at every Δt: nothing for Δt to change
        total += 1
        hits += bool(curve[-1] < curve[0])
    out.append(["failed experiments fall as Δt grows (5.2, Fig. 4 top)", "yes",
                f"of the cells whose failure % depends on Δt at all, those with fewer failures "
                f"at Δt = {delays[-1]:g} s: {hits} of {total} (failed % first→last Δt, area/density: "
                f"{', '.join(notes)})", verdict(hits, total)])

    # 5.2: ... at the cost of a longer S-GLBS time.
    hits, total, notes = 0, 0, []
    for c in cs:
        med = analysis.s_glbs_curves(c, nd)["median"]
        t = trend(delays, list(med), +1)
        if t is None:
            continue
        total += 1
        hits += bool(t)
    out.append(["S-GLBS time grows with Δt (5.2, Fig. 4 middle and bottom)", "yes",
                f"cells whose median S-GLBS time grows with Δt: {hits} of {total} (by definition it is "
                "dissemination time + Δt; only the choice of successful runs can bend it)", verdict(hits, total)])

    # 5.2: S-GLBS time varies much at densities <= 3 in 14 and 28 m², less in 7 m².
    spread = {}
    for c in cs:
        spread[(c.area, c.density)] = mean_finite(list(analysis.s_glbs_curves(c, nd)["iqr"]))
    small = min(spec.arenas)
    bigger = [a for a in spec.arenas if a > small]
    hits, total, notes = 0, 0, []
    for d in low:
        base = spread[(small, d)]
        for a in bigger:
            v = spread[(a, d)]
            if math.isnan(base) or math.isnan(v):
                continue
            total += 1
            hits += v > base
            notes.append(f"density {label(d)}: {label(a)} m² {f1(v)} s vs {label(small)} m² {f1(base)} s")
    out.append([f"at densities ≤ 3 the S-GLBS time varies much in larger arenas (14, 28 m²), less in the small one "
                f"(5.2, Fig. 4 middle)", "yes",
                "mean IQR of S-GLBS time over Δt (successful runs): " + ("; ".join(notes) if notes else
                f"needs a density ≤ 3 in {label(small)} m² and a larger arena"), verdict(hits, total)])

    # 5.2: higher densities (>= 4): lower variability than densities <= 3, in every arena.
    hits, total, notes = 0, 0, []
    for a in spec.arenas:
        lo = mean_finite([spread[(a, d)] for d in low])
        hi = mean_finite([spread[(a, d)] for d in high])
        if math.isnan(lo) or math.isnan(hi):
            continue
        total += 1
        hits += hi < lo
        notes.append(f"{label(a)} m²: ≥ 4 {f1(hi)} s vs ≤ 3 {f1(lo)} s")
    out.append(["at densities ≥ 4 the S-GLBS time varies less than at ≤ 3, in every arena (5.2)", "yes",
                "mean IQR of S-GLBS time over Δt and densities: " + ("; ".join(notes) if notes else
                "needs densities on both sides of 3"), verdict(hits, total)])

    # Fig. 4 caption: in the small arena, or at densities >= 4, little difference in S-GLBS time
    # between densities: medians within one block period of each other (averaged over Δt).
    def median_gap(a, ds):
        if len(ds) < 2:
            return math.nan
        meds = np.array([analysis.s_glbs_curves(analysis.cell(cs, a, d), nd)["median"] for d in ds])
        # A Δt at which no density has a success is a column of NaN: numpy warns (a warning, not
        # a floating-point error, so errstate does not silence it), and mean_finite skips it.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            gap = np.nanmax(meds, axis=0) - np.nanmin(meds, axis=0)
        return mean_finite(list(gap))
    hits, total, notes = 0, 0, []
    for a in spec.arenas:
        g = median_gap(a, high)
        if math.isnan(g):
            continue
        total += 1
        hits += g < period
        notes.append(f"{label(a)} m²: {f1(g)} s")
    out.append([f"little difference in S-GLBS time between densities ≥ 4 (Fig. 4 caption)", "yes",
                f"mean gap between the densities' medians over Δt, little = below one block period ({period:g} s): "
                + ("; ".join(notes) if notes else "needs two densities ≥ 4"), verdict(hits, total)])
    g = median_gap(small, spec.densities)
    out.append([f"in the small arena little difference in S-GLBS time between densities (Fig. 4 caption)", "yes",
                f"{label(small)} m²: mean gap between the densities' medians {f1(g)} s (little: < {period:g} s)"
                if not math.isnan(g) else "needs two densities", "n/a" if math.isnan(g) else ("yes" if g < period else "no")])
    return out



def where(session: dict) -> str:
    """How the last invocation ran its runs: "2 jobs" here, or the executor (Slurm, GNU parallel)."""
    return f"through {session['executor']}" if session.get("executor") else f"{session['jobs']} jobs"

def write(out: str, spec, rows) -> None:
    cs = analysis.cells(spec, rows)
    delays = spec.delay_values()
    nd = len(delays)
    lines = [f"# Sweep report: {spec.name}", "",
             f"Generated {time.strftime('%Y-%m-%d %H:%M:%S %Z')} by launch/sweep.sh from `{out}`. "
             "Figures: `fig3.png` (A-GLBS time), `fig4.png` (failures and S-GLBS time vs Δt); "
             "every run's numbers: `runs.csv`.", ""]

    # What was run.
    sessions = []
    if os.path.exists(os.path.join(out, "sessions.jsonl")):
        with open(os.path.join(out, "sessions.jsonl"), encoding="utf-8") as f:
            sessions = [json.loads(line) for line in f if line.strip()]
    wall = sum(s["wall_s"] for s in sessions)
    ran = sum(s["runs_run"] for s in sessions)
    run_wall = sum(r["wall_s"] or 0.0 for r in rows)
    first_cfg = collect.run_config(os.path.join(out, "runs", next(iter(_names(spec, rows)), ""))) if rows else {}
    period = float(first_cfg.get("chain", {}).get("period", 2.0)) if first_cfg else 2.0
    own_delay = first_cfg.get("glbs", {}).get("imposed_delay") if first_cfg else None
    n_runs = len(spec.arenas) * len(spec.densities) * spec.repetitions
    sim_run = sum(r["sim_s"] or 0.0 for r in rows)
    sim_full = sum(float(r.get("clock.duration") or 0.0) for r in rows)
    lines += ["## What was run", ""]
    lines += [f"- experiment `{spec.experiment_path}`; base config `{spec.base}` (sha256 {spec.base_sha256[:12]}…)",
              f"- cells: arenas {', '.join(label(a) for a in spec.arenas)} m² × densities "
              f"{', '.join(label(d) for d in spec.densities)} robots/m² = {len(cs)} cells × {spec.repetitions} "
              f"repetitions = {n_runs} runs; finished: {len(rows)}",
              f"- Δt: {delays[0]:g} to {delays[-1]:g} s step {spec.delays[2]:g} ({nd} values, all from each run: "
              f"`by_delay`); the runs' own Δt (glbs.imposed_delay, used by `failure` and the outcome table): {own_delay}",
              "- clock.duration per arena: " + (", ".join(f"{k} m²: {v:g} s" for k, v in spec.duration.items())
                                               or "set by an override"),
              "- stop after ready: " + (f"{spec.stop_after_ready:g} s after the first S-GLBS-ready head "
                                        f"(max Δt + {spec.stop_margin:g} s)" if spec.stop_after_ready is not None else "off"),
              "- network (comm, as the runs' config.yaml has it): " + (", ".join(
                  f"{k} {v}" for k, v in first_cfg.get("comm", {}).items()) if first_cfg else "–"),
              "- overrides (in order, the later wins): " + (", ".join(f"`{k}={v}`" for k, v in spec.overrides) or "none"),
              f"- seeds: repetition r of cell (area, density) runs with seed = SHA-256(\"swarmswitch-sweep|{spec.seed}|"
              "<area>|<density>|<r>\")[0:8] >> 1 (runs.csv, column seed)"]
    if sessions:
        rate = ran / (wall / 3600.0) if wall > 0 else math.nan
        lines.append(f"- wall time: {wall:.0f} s over {len(sessions)} invocation(s) ({ran} runs run, "
                     f"{where(sessions[-1])}): {rate:.0f} runs per hour; sum of the runs' own wall time "
                     f"{run_wall:.0f} s")
    if sim_full > 0:
        lines.append(f"- sim time simulated: {sim_run:.0f} s of the {sim_full:.0f} s the durations allow "
                     f"({100 * sim_run / sim_full:.0f}%): the rest was cut by stop-after-ready")
    lines.append("")

    # Fig. 3 data.
    lines += ["## A-GLBS time (Fig. 3)", "", "Over the runs whose R_async all switched (t_a3 reached).", ""]
    trs = []
    for c in cs:
        s = analysis.a_glbs(c)
        trs.append([label(c.area), label(c.density), c.rows[0]["robots"] if c.rows else "–", f"{s['n']}/{c.n}",
                    f1(s["median"]), iqr_text(s), f1(s["iqr"]), f1(s["min"]), f1(s["max"])])
    lines += table(["arena m²", "density", "N", "n", "median s", "IQR s", "IQR width", "min", "max"], trs)

    # Fig. 4 data.
    shown = [(d, analysis.delay_index(spec, d)) for d in REPORT_DELAYS]
    shown = [(d, i) for d, i in shown if i is not None]
    lines += ["## Failed experiments and S-GLBS time (Fig. 4)", "",
              "Failed = the fire did not go out with that Δt (by_delay ground truth), over all the cell's runs; "
              "S-GLBS time = dissemination time + Δt, median (IQR) over the runs that succeeded at that Δt.", ""]
    trs = []
    for c in cs:
        trs.append([label(c.area), label(c.density), c.n] + [f1(analysis.failure_pct(c, i), 0) for _, i in shown])
    lines += table(["arena m²", "density", "runs"] + [f"failed % Δt={d:g}" for d, _ in shown], trs)
    trs = []
    for c in cs:
        cells = []
        for _, i in shown:
            s = analysis.s_glbs(c, i)
            cells.append("–" if s["n"] == 0 else f"{f1(s['median'])} ({iqr_text(s)})")
        trs.append([label(c.area), label(c.density)] + cells)
    lines += table(["arena m²", "density"] + [f"S-GLBS s Δt={d:g}" for d, _ in shown], trs)

    # Outcomes.
    lines += ["## Outcomes at the runs' own Δt", "",
              f"Completed = the whole GLBS went through (no `failure`, fire out) with Δt = {own_delay} s; the others by "
              "the first failure that applies (docs/metrics.md); `fire_not_out`: the criterion held but the "
              "world's fire did not go out.", ""]
    trs = []
    for c in cs:
        o = analysis.outcome_shares(c)
        trs.append([label(c.area), label(c.density), c.n, pct(o.get("completed", 0), c.n)]
                   + [pct(o.get(k, 0), c.n) for k in FAILURES])
    lines += table(["arena m²", "density", "runs", "completed"] + list(FAILURES), trs)

    # t_s3 - t_s2.
    lines += ["## t_s3 − t_s2", "",
              "How long after the first robot held the ready chain the R_est-th robot of R_sync held it "
              "(runs.csv `sync_delay`); the criterion at Δt holds iff t_s3 − t_s2 ≤ Δt.", ""]
    trs = []
    every = []
    for c in cs:
        v = [r["sync_delay"] for r in c.rows if r["sync_delay"] is not None]
        every += v
        s = analysis.stats(v)
        trs.append([label(c.area), label(c.density), f"{s['n']}/{c.n}", f1(s["median"]), iqr_text(s),
                    f1(s["min"]), f1(s["max"])] + [pct(sum(1 for x in v if x <= d + 1e-9), len(v)) for d in (0.0, 2.0, 5.0, 10.0)])
    lines += table(["arena m²", "density", "n", "median s", "IQR s", "min", "max", "= 0", "≤ 2 s", "≤ 5 s", "≤ 10 s"], trs)
    if every:
        edges = [0, 0.05, 1, 2, 5, 10, 20, 30, math.inf]
        hist = []
        for lo, hi in zip(edges, edges[1:]):
            k = sum(1 for x in every if lo <= x < hi) if lo > 0 else sum(1 for x in every if x < hi)
            hist.append([f"[{lo:g}, {hi:g})" if lo > 0 else "0", k, pct(k, len(every))])
        lines += ["All runs that reached t_s3:", ""] + table(["t_s3 − t_s2 (s)", "runs", "share"], hist)

    # Monotone in Δt.
    lines += ["## Waiting longer never makes a run fail", "",
              "Not monotone = the fire went out at some Δt and not at a larger one (by_delay ground truth, "
              "runs.csv `ok_` columns in Δt order); failed at the largest Δt is over the runs whose A-GLBS "
              "completed (t_a3 reached), which is what the S-GLBS is judged on.", ""]
    trs = []
    total_nm = total_done = total_last = 0
    for c in cs:
        nm = sum(1 for r in c.rows if r["by_delay"] and analysis.not_monotone(r))
        done = analysis.a_glbs_completed(c)
        last = sum(1 for r in done if r["by_delay"] and not analysis.success_at(r, nd - 1))
        total_nm, total_done, total_last = total_nm + nm, total_done + len(done), total_last + last
        trs.append([label(c.area), label(c.density), c.n, nm, f"{last}/{len(done)}"])
    trs.append(["all", "", sum(c.n for c in cs), f"{total_nm} ({pct(total_nm, sum(c.n for c in cs))})",
                f"{total_last}/{total_done} ({pct(total_last, total_done)})"])
    lines += table(["arena m²", "density", "runs", "not monotone", f"failed at Δt={delays[-1]:g} s"], trs)

    # Findings.
    lines += ["## The paper's findings and ours", "",
              f"Each verdict is computed from the data above: \"falls\"/\"grows\" = Spearman's ρ ≤ −{RHO} (≥ +{RHO}) "
              "and the last value below (above) the first; yes = in every arena/cell checked, partly = in some, "
              "no = in none, n/a = this sweep's grid cannot show it.", ""]
    found = findings(spec, cs, period)
    fewest = min((c.n for c in cs), default=0)
    if fewest < MIN_RUNS_FOR_VERDICT:
        lines += [f"Too few runs for a verdict: the smallest cell has {fewest} run(s), and a verdict needs at least "
                  f"{MIN_RUNS_FOR_VERDICT} per cell (`--reps {MIN_RUNS_FOR_VERDICT}`); the data are shown, not judged.",
                  ""]
        found = [f[:3] + ["too few runs"] for f in found]
    lines += table(["finding", "paper", "ours", "agrees"], found)
    with open(os.path.join(out, "report.md.tmp"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    os.replace(os.path.join(out, "report.md.tmp"), os.path.join(out, "report.md"))


def _names(spec, rows):
    by = {(r["arena"], r["density"], r["rep"]) for r in rows}
    return [r.name for r in plan.plan(spec) if (r.area, r.density, r.rep) in by]


if __name__ == "__main__":
    d = sys.argv[1]
    spec, rows = collect.load_sweep(d)
    write(d, spec, rows)
