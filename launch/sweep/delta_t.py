"""Δt_95 and Δt_99 of a network experiment (issue 27): for every network point and cell, the
smallest imposed delay from which on the swarm switches reliably.

Usage: /usr/bin/python3 launch/sweep/delta_t.py DIR
  DIR is the --out of a sweep whose experiment has `networks:` (config/experiments/README.md):
  one sweep directory per point in DIR/networks/<label>/. Writes DIR/delta-t.csv and
  DIR/delta-t.md from their finished runs, running nothing.

Δt_q of a set of runs: the smallest Δt of the experiment's grid such that at it and at every larger
Δt of the grid the fire went out (by_delay ground truth) in at least a share q of the runs whose
A-GLBS completed (t_a3 reached; a run that never got that far says nothing about Δt). None when
even the largest Δt falls short. Its 95 % interval inverts the Wilson score interval of the success
share at each Δt: the low end is Δt_q with every share at its interval's upper bound (the most
favourable shares the runs allow), the high end with every share at its lower bound (None there:
the runs cannot show q at any Δt; with no failure at all that takes n >= z² q / (1 - q) runs,
381 for 99 % and 73 for 95 %). Closed form and deterministic. A percentile bootstrap was the first
choice and was dropped: its upper end can never pass the worst run it resampled, so for Δt_99
from a hundred runs it reports the tail itself as certain.
"""
from __future__ import annotations

import csv
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import collect  # noqa: E402
from experiment import Network, label  # noqa: E402

SHARES = (0.95, 0.99)
Z = 1.959964  # two-sided 95 %
# The model's goal (issue 27): within 20 % or 1 s, whichever is larger. An interval is narrow
# enough when its half-width is within that of its own estimate.
GOAL_SHARE, GOAL_FLOOR_S = 0.20, 1.0


def threshold(ok: np.ndarray, delays: list[float], q: float) -> float | None:
    """Δt_q of the runs whose rows are `ok` (runs × Δt, True: the fire went out at that Δt)."""
    if ok.shape[0] == 0:
        return None
    index = _threshold_index(ok.mean(axis=0)[np.newaxis, :], q)[0]
    return None if index < 0 else delays[index]


def _threshold_index(share: np.ndarray, q: float) -> np.ndarray:
    """Per row of success shares (rows × Δt): the first Δt index from which every later one
    reaches q, or -1."""
    good = share >= q - 1e-12
    from_here = np.logical_and.accumulate(good[:, ::-1], axis=1)[:, ::-1]
    first = np.argmax(from_here, axis=1)
    return np.where(from_here[:, -1], first, -1)


def wilson(successes: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The 95 % Wilson score interval of each success share (successes out of n)."""
    p = successes / n
    centre = (p + Z * Z / (2 * n)) / (1 + Z * Z / n)
    half = Z / (1 + Z * Z / n) * np.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n))
    return centre - half, centre + half


def interval(ok: np.ndarray, delays: list[float], q: float) -> tuple[float, float] | None:
    """The 95 % interval of Δt_q; inf stands for "above every Δt"."""
    n = ok.shape[0]
    if n == 0:
        return None
    low, high = wilson(ok.sum(axis=0).astype(float), n)
    ends = []
    for share in (high, low):
        index = _threshold_index(share[np.newaxis, :], q)[0]
        ends.append(math.inf if index < 0 else delays[index])
    return ends[0], ends[1]


def narrow_enough(estimate: float | None, ci: tuple[float, float] | None) -> bool:
    if estimate is None or ci is None or not all(map(math.isfinite, ci)):
        return False
    return (ci[1] - ci[0]) / 2 <= max(GOAL_SHARE * estimate, GOAL_FLOOR_S) + 1e-9


def cell_rows(network: Network, spec, rows) -> list[dict]:
    """One row of delta-t.csv per cell of a point's sweep."""
    delays = spec.delay_values()
    out = []
    for a in spec.arenas:
        for d in spec.densities:
            cell = [r for r in rows if r["arena"] == a and r["density"] == d]
            done = [r for r in cell if r["t_a3"] is not None]
            ok = np.array([[x["ground_truth"] is True for x in r["by_delay"]] for r in done], dtype=bool)
            ok = ok.reshape(len(done), len(delays))
            row = {"network": network.label, **dict(network.overrides), "arena": a, "density": d,
                   "robots": cell[0]["robots"] if cell else None, "runs": len(cell), "a_glbs_completed": len(done)}
            for q in SHARES:
                key = f"dt{round(q * 100)}"
                est, ci = threshold(ok, delays, q), interval(ok, delays, q)
                row[key] = est
                row[f"{key}_lo"], row[f"{key}_hi"] = ci if ci else (None, None)
                row[f"{key}_narrow"] = narrow_enough(est, ci)
            out.append(row)
    return out


def load(out: str):
    """(spec, [(network, point spec, rows)]) for the points of DIR that have a sweep directory."""
    with open(os.path.join(out, "sweep-spec.json"), encoding="utf-8") as f:
        j = json.load(f)
    networks = [Network(n["label"], tuple(tuple(o) for o in n["overrides"])) for n in j.get("networks", [])]
    points = []
    for network in networks:
        d = os.path.join(out, "networks", network.label)
        if os.path.exists(os.path.join(d, "sweep-spec.json")):
            spec, rows = collect.load_sweep(d)
            points.append((network, spec, rows))
    return j, points


def text(v, to: float) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float) and math.isinf(v):
        return f">{to:g}"
    return f"{v:g}" if isinstance(v, float) else str(v)


def write(out: str, j: dict, points):
    """delta-t.csv and delta-t.md of load()'s points (those with a Δt to replay: not auto's, which
    launch/sweep/auto_delay.py compares); returns (the spec's JSON, the points, the rows) for the figure."""
    points = [p for p in points if not p[0].auto_delay()]
    rows = [r for network, point, found in points for r in cell_rows(network, point, found)]
    keys = []
    for network, _, _ in points:
        keys += [k for k, _ in network.overrides if k not in keys]
    shares = [f"dt{round(q * 100)}{s}" for q in SHARES for s in ("", "_lo", "_hi", "_narrow")]
    cols = ["network"] + keys + ["arena", "density", "robots", "runs", "a_glbs_completed"] + shares
    to = j["delays"][1]
    tmp = os.path.join(out, "delta-t.csv.tmp")
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([text(r.get(c), to) for c in cols])
    os.replace(tmp, os.path.join(out, "delta-t.csv"))
    write_report(out, j, rows, to)
    return j, points, rows


def write_report(out: str, j: dict, rows: list[dict], to: float) -> None:
    def shown(r, key):
        est = r[key]
        if est is None:
            return f"> {to:g}" if r["a_glbs_completed"] else "–"
        lo, hi = r[f"{key}_lo"], r[f"{key}_hi"]
        hi_text = f"> {to:g}" if math.isinf(hi) else f"{hi:g}"
        return f"{est:g} [{lo:g}, {hi_text}]" + ("" if r[f"{key}_narrow"] else " (wide)")

    lines = [f"# Δt by network: {j['name']}", "",
             "Δt_95 and Δt_99 with 95 % intervals (the Wilson score interval of each Δt's success share, inverted), "
             "per network point and cell, "
             f"over the runs whose A-GLBS completed; Δt from {j['delays'][0]:g} to {to:g} s in steps of "
             f"{j['delays'][2]:g} s; {j['repetitions']} repetitions per cell. \"(wide)\": the interval's half-width "
             f"is more than {round(GOAL_SHARE * 100)} % of the estimate or {GOAL_FLOOR_S:g} s, whichever is larger "
             "(more repetitions needed). The definitions are at the top of launch/sweep/delta_t.py; every row is in "
             "delta-t.csv, each point's own Fig. 4 in networks/<label>/.", "",
             "| network | arena m² | density | N | runs | A-GLBS completed | Δt_95 s | Δt_99 s |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['network']} | {label(r['arena'])} | {label(r['density'])} | {r['robots'] or '–'} | "
                     f"{r['runs']} | {r['a_glbs_completed']} | {shown(r, 'dt95')} | {shown(r, 'dt99')} |")
    with open(os.path.join(out, "delta-t.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
        sys.exit(2)
    write(sys.argv[1], *load(sys.argv[1]))
