"""fig3 and fig4 of the paper from a sweep's rows, with matplotlib (Agg) on /usr/bin/python3.

  fig3: A-GLBS time (t_a1 -> t_a3) per density, one panel per arena; box plots with whiskers at
        min and max and a black median line (paper, Fig. 3).
  fig4: per arena a column of three panels (paper, Fig. 4): top, % failed experiments vs Δt for
        every density; middle, S-GLBS time vs Δt for densities <= 3 (median line, IQR shaded);
        bottom, the same for densities > 3. S-GLBS time only over the runs that succeeded at
        that Δt.

Standalone: /usr/bin/python3 launch/sweep/figures.py DIR (redraws from DIR's runs).
"""
from __future__ import annotations

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analysis  # noqa: E402
from experiment import label  # noqa: E402

# One colour per density, the same in every panel (1..6 as in the paper; others by position).
PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"]


def colour(spec, density: float) -> str:
    if float(density).is_integer() and 1 <= density <= 6:
        return PALETTE[int(density) - 1]
    return PALETTE[spec.densities.index(density) % len(PALETTE)]


def save(fig, out: str, name: str) -> None:
    # Each whole or not at all: a sweep stopped (Ctrl-C, a full disk) while drawing leaves the
    # figures of its last finish, never a truncated one.
    for ext, options in (("png", {"dpi": 130}), ("svg", {})):
        path = os.path.join(out, f"{name}.{ext}")
        try:
            fig.savefig(path + ".tmp", format=ext, **options)
            os.replace(path + ".tmp", path)
        finally:
            if os.path.exists(path + ".tmp"):
                os.remove(path + ".tmp")
    plt.close(fig)


def fig3(out: str, spec, cs) -> None:
    n = len(spec.arenas)
    fig, axes = plt.subplots(1, n, figsize=(max(3.6 * n + 0.6, 5.0), 4.0), squeeze=False)
    for j, area in enumerate(spec.arenas):
        ax = axes[0][j]
        data, positions, missing = [], [], []
        for k, d in enumerate(spec.densities):
            v = [r["a_glbs_time"] for r in analysis.cell(cs, area, d).rows if r["a_glbs_time"] is not None]
            if v:
                data.append(v)
                positions.append(k)
            else:
                missing.append(k)
        if data:
            bp = ax.boxplot(data, positions=positions, whis=(0, 100), widths=0.6, patch_artist=True,
                            medianprops={"color": "black", "linewidth": 1.6}, showfliers=False)
            for patch, k in zip(bp["boxes"], positions):
                patch.set_facecolor(colour(spec, spec.densities[k]))
                patch.set_alpha(0.55)
        for k in missing:
            ax.text(k, 0.5, "no run\nswitched", transform=ax.get_xaxis_transform(), ha="center",
                    va="center", fontsize=7, color="grey")
        ax.set_xticks(range(len(spec.densities)))
        ax.set_xticklabels([label(d) for d in spec.densities])
        ax.set_xlim(-0.6, len(spec.densities) - 0.4)
        ax.set_title(f"{label(area)} m²")
        ax.set_xlabel("density (robots/m²)")
        if j == 0:
            ax.set_ylabel("A-GLBS time (s)")
        ax.grid(axis="y", alpha=0.3)
    reps = spec.repetitions
    fig.suptitle(f"A-GLBS time ($t_{{a1}} \\rightarrow t_{{a3}}$) vs swarm density\n"
                 f"{reps} repetitions per cell; whiskers min–max, black line median", fontsize=9)
    fig.tight_layout()
    save(fig, out, "fig3")


def fig4(out: str, spec, cs) -> None:
    delays = np.array(spec.delay_values())
    nd = len(delays)
    n = len(spec.arenas)
    low = [d for d in spec.densities if d <= analysis.LOW_DENSITY_MAX]
    high = [d for d in spec.densities if d > analysis.LOW_DENSITY_MAX]
    fig, axes = plt.subplots(3, n, figsize=(max(3.8 * n + 0.6, 5.0), 8.6), squeeze=False, sharex=True,
                             sharey="row")
    for j, area in enumerate(spec.arenas):
        top = axes[0][j]
        for d in spec.densities:
            c = analysis.cell(cs, area, d)
            top.plot(delays, analysis.failure_curve(c, nd), color=colour(spec, d), lw=1.4, label=f"{label(d)}")
        top.set_ylim(-3, 103)
        top.set_title(f"{label(area)} m²")
        top.grid(alpha=0.3)
        for row, group, what in ((1, low, "≤ 3"), (2, high, "≥ 4")):
            ax = axes[row][j]
            drawn, empty = 0, []
            for d in group:
                c = analysis.cell(cs, area, d)
                cur = analysis.s_glbs_curves(c, nd)
                if not np.any(cur["n"] > 0):
                    empty.append(label(d))
                    continue
                ax.plot(delays, cur["median"], color=colour(spec, d), lw=1.4, label=f"{label(d)}")
                ax.fill_between(delays, cur["q1"], cur["q3"], color=colour(spec, d), alpha=0.25, lw=0)
                drawn += 1
            note = (f"no density {what} in this sweep" if not group else
                    f"no successful run at density {', '.join(empty)}" if empty else "")
            if note:
                ax.text(0.5, 0.92 if drawn else 0.5, note, transform=ax.transAxes, ha="center", va="center",
                        fontsize=7, color="grey")
            ax.grid(alpha=0.3)
            if j == 0:
                ax.set_ylabel(f"S-GLBS time (s)\ndensity {what} robots/m²")
            if drawn:
                ax.legend(title="robots/m²", fontsize=7, title_fontsize=7, loc="lower right")
        axes[2][j].set_xlabel("imposed delay Δt (s)")
    axes[0][0].set_ylabel("failed experiments (%)")
    axes[0][n - 1].legend(title="robots/m²", fontsize=7, title_fontsize=7, ncol=2, loc="center right")
    fig.suptitle("S-GLBS: failed experiments and S-GLBS time vs imposed delay Δt\n"
                 f"{spec.repetitions} repetitions per cell; S-GLBS time over the successful runs: "
                 "median, IQR shaded", fontsize=9)
    fig.tight_layout()
    save(fig, out, "fig4")


def draw(out: str, spec, rows) -> None:
    cs = analysis.cells(spec, rows)
    fig3(out, spec, cs)
    fig4(out, spec, cs)


if __name__ == "__main__":
    import collect  # only to redraw a sweep by hand: collect does not import figures
    d = sys.argv[1]
    spec, rows = collect.load_sweep(d)
    draw(d, spec, rows)
