"""A model of Δt_q from the network (issue 27), fitted on a network experiment's one-factor points
and judged on the points it did not see.

Usage: /usr/bin/python3 launch/sweep/delta_t_model.py DIR
  DIR is the --out of a sweep of config/experiments/network.yaml (or any experiment with
  `networks:`). Writes DIR/delta-t-model.md and DIR/delta-t-model.csv, running nothing.

Per point, every cell pooled (the runs whose A-GLBS completed), Δt_q for q = 90, 95 and 99 %
(launch/sweep/delta_t.py, with its interval). The model is linear in what a hop costs:

    Δt_q = w0 + w1 transit + w2 jitter + w3 setup + w4 loss / (1 - loss) + w5 kB / bandwidth

transit the mean one-hop transit (comm.latency + comm.jitter / 2, s), setup comm.setup_delay (s),
loss comm.loss, and kB / bandwidth the seconds a 1 kB block takes on a link (0: unlimited). w0
holds what the network does not set: a block period to seal the last arrival, the hops at the
fire, the reorgs. The weights are least squares over the points that set one factor alone (and
the base); the points that set several at once (the profiles, the two other networks) are left
out, and the model's error on them is the test. Goal: within 20 % or 1 s, whichever is larger.
A point whose Δt_q is beyond the grid is left out of the fit and said so.
"""
from __future__ import annotations

import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import delta_t  # noqa: E402
import delta_t_figure  # noqa: E402

SHARES = (0.90, 0.95, 0.99)
KEYS = ("comm.latency", "comm.jitter", "comm.setup_delay", "comm.loss", "comm.bandwidth")
FEATURES = ("1", "transit", "jitter", "setup", "loss odds", "kB/bandwidth")
GOAL_SHARE, GOAL_FLOOR_S = 0.20, 1.0


def features(config: dict) -> list[float]:
    latency, jitter, setup, loss, bandwidth = (float(config[k]) for k in KEYS)
    return [1.0, latency + jitter / 2, jitter, setup, loss / (1 - loss), 1000.0 / bandwidth if bandwidth > 0 else 0.0]


def fit(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Least-squares weights; a feature no training point varies gets weight 0 (lstsq's minimum norm)."""
    w, *_ = np.linalg.lstsq(x, y, rcond=None)
    return w


def within_goal(predicted: float, observed: float) -> bool:
    return abs(predicted - observed) <= max(GOAL_SHARE * observed, GOAL_FLOOR_S) + 1e-9


def pooled(spec, rows, q):
    done = [r for r in rows if r["t_a3"] is not None]
    delays = spec.delay_values()
    ok = np.array([[x["ground_truth"] is True for x in r["by_delay"]] for r in done], dtype=bool)
    ok = ok.reshape(len(done), len(delays))
    return len(done), delta_t.threshold(ok, delays, q), delta_t.interval(ok, delays, q)


def one_factor(network) -> bool:
    return len(network.overrides) <= 1 and all(k != "comm.profile" for k, _ in network.overrides)


def table(out: str, points) -> list[dict]:
    rows = []
    for network, spec, found in points:
        if network.auto_delay() or not found:
            continue
        x = features(delta_t_figure.effective(out, network.label, list(KEYS)))
        row = {"network": network.label, "fitted": one_factor(network), "x": x}
        for q in SHARES:
            n, est, ci = pooled(spec, found, q)
            row["runs"] = n
            row[q] = (est, ci)
        rows.append(row)
    for q in SHARES:
        train = [r for r in rows if r["fitted"] and r[q][0] is not None]
        w = fit(np.array([r["x"] for r in train]), np.array([r[q][0] for r in train])) if train else None
        for r in rows:
            r[f"w{q}"] = w
            r[f"pred{q}"] = float(np.dot(w, r["x"])) if w is not None else None
    return rows


def write(out: str, j: dict, points) -> list[dict]:
    rows = table(out, points)
    to = j["delays"][1]
    cols = ["network", "fitted", "runs"] + [f"{c}{round(q * 100)}" for q in SHARES
                                            for c in ("dt", "dt_lo_", "dt_hi_", "predicted_", "within_goal_")]
    with open(os.path.join(out, "delta-t-model.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            line = [r["network"], int(r["fitted"]), r["runs"]]
            for q in SHARES:
                est, ci = r[q]
                pred = r[f"pred{q}"]
                line += [delta_t.text(est, to), delta_t.text(ci[0] if ci else None, to),
                         delta_t.text(ci[1] if ci else None, to), "" if pred is None else f"{pred:.2f}",
                         "" if est is None or pred is None else int(within_goal(pred, est))]
            w.writerow(line)

    def shown(est, ci):
        if est is None:
            return f"> {to:g}"
        hi = "> " + format(to, "g") if ci is None or math.isinf(ci[1]) else format(ci[1], "g")
        return f"{est:g} [{'?' if ci is None else format(ci[0], 'g')}, {hi}]"

    lines = [f"# A model of Δt_q from the network: {j['name']}", "",
             "Δt_q of each point, every cell pooled, with its 95 % interval; the model's prediction, fitted on the "
             "one-factor points (fit) and judged on the others (test). Definitions: launch/sweep/delta_t_model.py. "
             f"Goal: within {round(GOAL_SHARE * 100)} % or {GOAL_FLOOR_S:g} s.", ""]
    for q in SHARES:
        w = rows[0][f"w{q}"] if rows else None
        lines += [f"## Δt_{round(q * 100)}", ""]
        if w is not None:
            lines += ["Weights: " + ", ".join(f"{name} {v:+.2f}" for name, v in zip(FEATURES, w)), ""]
        lines += ["| network | role | runs | measured s | predicted s | error s | within goal |", "|---|---|---|---|---|---|---|"]
        for r in rows:
            est, ci = r[q]
            pred = r[f"pred{q}"]
            err = "" if est is None or pred is None else f"{pred - est:+.1f}"
            ok = "" if est is None or pred is None else ("yes" if within_goal(pred, est) else "no")
            lines.append(f"| {r['network']} | {'fit' if r['fitted'] else 'test'} | {r['runs']} | {shown(est, ci)} | "
                         f"{'' if pred is None else format(pred, '.1f')} | {err} | {ok} |")
        tests = [r for r in rows if not r["fitted"] and r[q][0] is not None and r[f"pred{q}"] is not None]
        met = sum(within_goal(r[f"pred{q}"], r[q][0]) for r in tests)
        lines += ["", f"Left-out points within the goal: {met} of {len(tests)}.", ""]
    with open(os.path.join(out, "delta-t-model.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    return rows


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
        sys.exit(2)
    write(sys.argv[1], *delta_t.load(sys.argv[1]))
