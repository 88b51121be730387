"""The numbers behind fig3, fig4 and report.md, from runs.csv's rows (collect.row_of). Pure."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

LOW_DENSITY_MAX = 3.0   # the paper's split: densities 1-3 (middle row of Fig. 4) and 4-6 (bottom row)


@dataclass
class Cell:
    area: float
    density: float
    rows: list

    @property
    def n(self) -> int:
        return len(self.rows)


def cells(spec, rows) -> list[Cell]:
    out = []
    for a in spec.arenas:
        for d in spec.densities:
            out.append(Cell(a, d, [r for r in rows if r["arena"] == a and r["density"] == d]))
    return out


def cell(cs, area, density) -> Cell:
    return next(c for c in cs if c.area == area and c.density == density)


def stats(values) -> dict:
    """median, quartiles (linear interpolation, as matplotlib's box plots), min, max, n."""
    v = np.asarray([x for x in values if x is not None], dtype=float)
    if v.size == 0:
        return {"n": 0, "median": math.nan, "q1": math.nan, "q3": math.nan, "iqr": math.nan,
                "min": math.nan, "max": math.nan}
    q1, med, q3 = np.percentile(v, [25, 50, 75])
    return {"n": int(v.size), "median": float(med), "q1": float(q1), "q3": float(q3),
            "iqr": float(q3 - q1), "min": float(v.min()), "max": float(v.max())}


def a_glbs(c: Cell) -> dict:
    return stats(r["a_glbs_time"] for r in c.rows)


def delay_index(spec, delay: float) -> int | None:
    for i, d in enumerate(spec.delay_values()):
        if abs(d - delay) < 1e-6:
            return i
    return None


def success_at(row, i) -> bool:
    return row["by_delay"][i]["ground_truth"] is True


def failure_pct(c: Cell, i: int) -> float:
    """% of the cell's runs in which the fire did not go out with the i-th Δt (every run counts:
    one that never reached the S-GLBS failed at every Δt)."""
    if c.n == 0:
        return math.nan
    return 100.0 * sum(1 for r in c.rows if not success_at(r, i)) / c.n


def not_monotone(row) -> bool:
    """The fire went out at some Δt and not at a larger one: waiting longer made the run fail."""
    ok = [d["ground_truth"] is True for d in row["by_delay"]]
    return any(ok[i] and not all(ok[i:]) for i in range(len(ok)))


def a_glbs_completed(c: Cell) -> list:
    """The runs whose R_async all switched (t_a3 reached): what the S-GLBS is judged on."""
    return [r for r in c.rows if r["t_a3"] is not None]


def failure_curve(c: Cell, n_delays: int) -> np.ndarray:
    return np.array([failure_pct(c, i) for i in range(n_delays)])


def s_glbs(c: Cell, i: int) -> dict:
    """S-GLBS time at the i-th Δt over the runs that succeeded at it (paper, Section 5.2)."""
    return stats(r["by_delay"][i]["s_glbs_time"] for r in c.rows if success_at(r, i))


def s_glbs_curves(c: Cell, n_delays: int) -> dict:
    per = [s_glbs(c, i) for i in range(n_delays)]
    return {k: np.array([p[k] for p in per]) for k in ("median", "q1", "q3", "iqr", "n")}


def reached_ready(c: Cell) -> list:
    return [r for r in c.rows if r["t_s2"] is not None]


def outcome_shares(c: Cell) -> dict:
    """Per outcome at the run's own Δt: 'completed' or the failure reason (docs/metrics.md), or
    'fire_not_out' when the criterion held but the world did not put the fire out."""
    out: dict[str, int] = {}
    for r in c.rows:
        if r["switch_completed"]:
            k = "completed"
        elif r["failure"] is not None:
            k = r["failure"]
        else:
            k = "fire_not_out"
        out[k] = out.get(k, 0) + 1
    return out


def spearman(x, y) -> float:
    """Spearman's rank correlation (ties get average ranks); nan with < 2 finite points or no spread."""
    pts = [(a, b) for a, b in zip(x, y) if not (math.isnan(a) or math.isnan(b))]
    if len(pts) < 2:
        return math.nan

    def ranks(v):
        order = sorted(range(len(v)), key=lambda k: v[k])
        r = [0.0] * len(v)
        i = 0
        while i < len(v):
            j = i
            while j + 1 < len(v) and v[order[j + 1]] == v[order[i]]:
                j += 1
            for k in range(i, j + 1):
                r[order[k]] = (i + j) / 2.0
            i = j + 1
        return r
    rx, ry = ranks([p[0] for p in pts]), ranks([p[1] for p in pts])
    if len(set(rx)) < 2 or len(set(ry)) < 2:
        return math.nan
    return float(np.corrcoef(rx, ry)[0, 1])
