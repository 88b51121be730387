"""delta-t.png/.svg of a network experiment: Δt_95 (top row) and Δt_99 (bottom row) against each
factor that a design varies alone (one column per factor), one line per cell (colour: density,
line style: arena), with their 95 % intervals as bars. A factor's line holds the base point (`- {}`)
and the points that differ from it in that factor only, at their effective values (the run's
config.yaml: a profile's value where the point sets none). Points that change several factors at
once, like another profile, are in delta-t.md, not here. An interval open above (the runs cannot
show the share at any Δt of the grid) is drawn up to the grid's top with an arrow head.

Standalone: /usr/bin/python3 launch/sweep/delta_t_figure.py DIR (after delta_t.py DIR).
"""
from __future__ import annotations

import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import collect  # noqa: E402
import figures  # noqa: E402
from experiment import label  # noqa: E402

LINESTYLES = ["-", "--", ":", "-."]


def effective(out: str, network_label: str, keys: list[str]) -> dict:
    """The values of config keys `keys` in the point's first run (its config.yaml)."""
    runs = os.path.join(out, "networks", network_label, "runs")
    config = collect.run_config(os.path.join(runs, sorted(os.listdir(runs))[0]))
    values = {}
    for key in keys:
        value = config
        for part in key.split("."):
            value = value[part]
        values[key] = value
    return values


def factors(networks) -> list[str]:
    """Keys that some point sets alone, in the experiment's order; a profile is not a factor."""
    out: list[str] = []
    for n in networks:
        if len(n.overrides) == 1 and n.overrides[0][0] not in out and n.overrides[0][0] != "comm.profile":
            out.append(n.overrides[0][0])
    return out


def draw(out: str, spec_json: dict, points, rows: list[dict]) -> bool:
    """Draws the figure; False (and nothing drawn) without a base point or a factor."""
    networks = [n for n, _, found in points if found]  # a point with no finished run has no config to read
    keys = factors(networks)
    if not keys or not any(n.label == "base" for n in networks):
        return False
    values = {n.label: effective(out, n.label, keys) for n in networks}
    base = values["base"]
    top = spec_json["delays"][1]
    arenas = sorted({r["arena"] for r in rows})
    fig, axes = plt.subplots(2, len(keys), figsize=(3.2 * len(keys), 6.4), squeeze=False, sharey="row")
    for col, key in enumerate(keys):
        line = [n.label for n in networks if all(values[n.label][k] == base[k] for k in keys if k != key)]
        for row_index, q in enumerate(("dt95", "dt99")):
            ax = axes[row_index][col]
            for a in arenas:
                for d in sorted({r["density"] for r in rows if r["arena"] == a}):
                    cell = {r["network"]: r for r in rows if r["arena"] == a and r["density"] == d}
                    pts = sorted(((float(values[n][key]), cell[n]) for n in line if n in cell and cell[n][q] is not None),
                                 key=lambda p: p[0])
                    if not pts:
                        continue
                    xs = [x for x, _ in pts]
                    ys = [r[q] for _, r in pts]
                    lows = [y - r[f"{q}_lo"] for y, (_, r) in zip(ys, pts)]
                    highs = [min(r[f"{q}_hi"], top) - y for y, (_, r) in zip(ys, pts)]
                    style = LINESTYLES[arenas.index(a) % len(LINESTYLES)]
                    c = figures.PALETTE[int(d) - 1] if float(d).is_integer() and 1 <= d <= 6 else "k"
                    ax.errorbar(xs, ys, yerr=[lows, highs], color=c, linestyle=style, marker="o", ms=3, capsize=2,
                                label=f"{label(a)} m², {label(d)}/m²")
                    for x, r in pts:
                        if math.isinf(r[f"{q}_hi"]):
                            ax.plot([x], [top], marker="^", color=c, ms=5)
            unlimited = ", 0: unlimited" if key.endswith("bandwidth") else ""  # config/comm: 0 is no limit
            ax.set_xlabel(f"{key} (base {base[key]:g}{unlimited})" if isinstance(base[key], (int, float)) else key)
            if col == 0:
                ax.set_ylabel(f"Δt_{q[2:]} s")
            ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7, loc="upper left")
    fig.suptitle(f"{spec_json['name']}: Δt_95 and Δt_99 against each factor (95 % intervals)")
    fig.tight_layout()
    figures.save(fig, out, "delta-t")
    plt.close(fig)
    return True


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__.split("\n\n")[-1] + "\n")
        sys.exit(2)
    import delta_t
    draw(sys.argv[1], *delta_t.write(sys.argv[1], *delta_t.load(sys.argv[1])))
