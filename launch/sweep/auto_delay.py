"""A swarm that picks its own Δt against the best Δt chosen by hand (issue 27): the comparison of
a network experiment's `glbs.imposed_delay: auto` points with their fixed twins.

Usage: /usr/bin/python3 launch/sweep/auto_delay.py DIR
  DIR is the --out of a sweep whose experiment has `networks:`; a point whose overrides set
  glbs.imposed_delay to auto is compared with the point that has the same overrides without it
  (its twin, whose runs replay every Δt of the grid: the same seeds). Writes DIR/auto-delay.csv and
  DIR/auto-delay.md, running nothing.

Per pair, over every cell's runs whose A-GLBS completed (t_a3 reached), pooled:
  fixed  Δt_99 of the twin (launch/sweep/delta_t.py, with its 95 % interval), the success share and
         the S-GLBS time (median, IQR) at it;
  auto   the success share at the Δt each run chose, its S-GLBS time, and the chosen Δt (median,
         IQR, min, max; runs.csv's imposed_delay).
Goals (issue 27): auto succeeds in >= 99 % of those runs, with a median S-GLBS time within 1.5 x
the twin's at its Δt_99.
"""
from __future__ import annotations

import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analysis  # noqa: E402
import delta_t  # noqa: E402

SUCCESS_GOAL, TIME_GOAL = 0.99, 1.5


def twin_overrides(network) -> tuple:
    return tuple(o for o in network.overrides if o[0] != "glbs.imposed_delay")


def pairs(points):
    """[(auto point, its fixed twin or None)] of delta_t.load()'s points, in the experiment's order."""
    fixed = {p[0].overrides: p for p in points if not p[0].auto_delay()}
    return [(p, fixed.get(twin_overrides(p[0]))) for p in points if p[0].auto_delay()]


def completed(rows) -> list:
    return [r for r in rows if r["t_a3"] is not None]


def fixed_side(point) -> dict:
    network, spec, rows = point
    done = completed(rows)
    delays = spec.delay_values()
    ok = np.array([[x["ground_truth"] is True for x in r["by_delay"]] for r in done], dtype=bool)
    ok = ok.reshape(len(done), len(delays))
    best = delta_t.threshold(ok, delays, SUCCESS_GOAL)
    ci = delta_t.interval(ok, delays, SUCCESS_GOAL)
    out = {"fixed_runs": len(done), "fixed_dt99": best, "fixed_dt99_lo": ci[0] if ci else None,
           "fixed_dt99_hi": ci[1] if ci else None}
    if best is not None and done:
        i = analysis.delay_index(spec, best)
        out["fixed_success"] = float(ok[:, i].mean())
        times = analysis.stats(r["by_delay"][i]["s_glbs_time"] for r in done)
        out.update({"fixed_s_glbs_median": times["median"], "fixed_s_glbs_iqr": times["iqr"]})
    return out


def auto_side(point) -> dict:
    _, _, rows = point
    done = completed(rows)
    times = analysis.stats(r["s_glbs_time"] if r["ground_truth"] is True else None for r in done)
    chosen = analysis.stats(r["imposed_delay"] for r in done)
    return {"auto_runs": len(done),
            "auto_success": sum(1 for r in done if r["ground_truth"] is True) / len(done) if done else None,
            "auto_s_glbs_median": times["median"], "auto_s_glbs_iqr": times["iqr"],
            "chosen_median": chosen["median"], "chosen_q1": chosen["q1"], "chosen_q3": chosen["q3"],
            "chosen_min": chosen["min"], "chosen_max": chosen["max"]}


def compare(auto, twin) -> dict:
    row = {"network": twin[0].label if twin else auto[0].label, **auto_side(auto)}
    if twin:
        row.update(fixed_side(twin))
    success = row.get("auto_success")
    row["success_goal"] = success is not None and success >= SUCCESS_GOAL
    fixed_time, auto_time = row.get("fixed_s_glbs_median"), row.get("auto_s_glbs_median")
    row["time_goal"] = (fixed_time is not None and auto_time is not None and not math.isnan(auto_time)
                        and auto_time <= TIME_GOAL * fixed_time)
    return row


COLUMNS = ("network", "auto_runs", "auto_success", "auto_s_glbs_median", "auto_s_glbs_iqr", "chosen_median",
           "chosen_q1", "chosen_q3", "chosen_min", "chosen_max", "fixed_runs", "fixed_dt99", "fixed_dt99_lo",
           "fixed_dt99_hi", "fixed_success", "fixed_s_glbs_median", "fixed_s_glbs_iqr", "success_goal", "time_goal")


def write(out: str, j: dict, points) -> list[dict]:
    """auto-delay.csv and .md of DIR's auto points (none: nothing written); returns the rows."""
    rows = [compare(a, t) for a, t in pairs(points)]
    if not rows:
        return rows
    to = j["delays"][1]
    with open(os.path.join(out, "auto-delay.csv.tmp"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([delta_t.text(r.get(c), to) for c in COLUMNS])
    os.replace(os.path.join(out, "auto-delay.csv.tmp"), os.path.join(out, "auto-delay.csv"))

    def pct(x):
        return "–" if x is None else f"{100 * x:.1f} %"

    def sec(x):
        return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.1f}"

    def best(r):
        if r.get("fixed_runs") is None:
            return "no twin"
        if r.get("fixed_dt99") is None:
            return f"> {to:g} (none)"
        hi = r["fixed_dt99_hi"]
        return f"{r['fixed_dt99']:g} [{r['fixed_dt99_lo']:g}, {'> ' + format(to, 'g') if hi is None or math.isinf(hi) else format(hi, 'g')}]"

    lines = [f"# glbs.imposed_delay: auto against the best fixed Δt: {j['name']}", "",
             "Per network, over the runs whose A-GLBS completed, every cell pooled (launch/sweep/auto_delay.py). "
             "Fixed: the twin point's Δt_99 with its 95 % interval, and its success and S-GLBS time there. Auto: "
             "success at the Δt each run's R_sync chose, its S-GLBS time (successful runs), the chosen Δt. "
             f"Goals: auto ≥ {100 * SUCCESS_GOAL:g} % and a median S-GLBS time ≤ {TIME_GOAL:g} × the fixed one.", "",
             "| network | runs | auto success | auto S-GLBS s, median (IQR) | chosen Δt s, median [q1, q3] (min–max) "
             "| fixed Δt_99 s | fixed success | fixed S-GLBS s, median (IQR) | success goal | time goal |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(
            f"| {r['network']} | {r['auto_runs']} / {r.get('fixed_runs', '–')} | {pct(r['auto_success'])} | "
            f"{sec(r['auto_s_glbs_median'])} ({sec(r['auto_s_glbs_iqr'])}) | {sec(r['chosen_median'])} "
            f"[{sec(r['chosen_q1'])}, {sec(r['chosen_q3'])}] ({sec(r['chosen_min'])}–{sec(r['chosen_max'])}) | "
            f"{best(r)} | {pct(r.get('fixed_success'))} | {sec(r.get('fixed_s_glbs_median'))} "
            f"({sec(r.get('fixed_s_glbs_iqr'))}) | {'met' if r['success_goal'] else 'not met'} | "
            f"{'met' if r['time_goal'] else 'not met'} |")
    with open(os.path.join(out, "auto-delay.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return rows


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
        sys.exit(2)
    j, points = delta_t.load(sys.argv[1])
    write(sys.argv[1], j, points)
