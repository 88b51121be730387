"""The trigger comparison (issue 14) from the sweeps launch/compare-triggers.sh ran.

Usage: /usr/bin/python3 launch/sweep/triggers.py DIR
  DIR holds one sweep directory per configuration, named PROFILE-CLOCK-TRIGGER (CLOCK: shared or
  drift), each with its runs.csv. Writes DIR/triggers.md and DIR/triggers.png/.svg.

Per configuration: runs; fire out (the world's ground truth at the run's own settings; the paper's
trigger at Δt = 10 s, replayed from its by_delay columns); the runs in which R_est robots shot at all (the others never got
that far: A-GLBS, navigation and the chain, which no trigger changes, or too few extinguishers);
S-GLBS time over the runs that put the fire out (the paper's: t_s1 -> t_s2 + Δt; another
trigger's: t_s1 -> the first switch); the spread of the first R_est shots (swarm-metrics
shot_spread), and how often they came in one tick, within 0.5 s and within 1 s (what a
fire.shot_window that wide would need). Every configuration runs the same seeds.
"""
from __future__ import annotations

import csv
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TRIGGERS = ("paper", "chain_paced", "local")
CLOCKS = ("shared", "drift")
COLOURS = {"paper": "#7f7f7f", "chain_paced": "#1f77b4", "local": "#2ca02c"}
PAPER_DELAYS = (2.0, 5.0, 10.0, 20.0, 30.0)
PAPER_DELAY = 10.0  # the paper's trigger is compared at Table 1's default Δt


def number(v: str):
    return float(v) if v not in ("", None) else None


def load(dir_: str) -> dict:
    """{(profile, clock, trigger): rows} for every PROFILE-CLOCK-TRIGGER/runs.csv under dir_."""
    out = {}
    for name in sorted(os.listdir(dir_)):
        parts = name.rsplit("-", 2)
        path = os.path.join(dir_, name, "runs.csv")
        if len(parts) != 3 or parts[1] not in CLOCKS or parts[2] not in TRIGGERS or not os.path.exists(path):
            continue
        with open(path, encoding="utf-8") as f:
            out[tuple(parts)] = list(csv.DictReader(f))
    return out


def quartiles(xs: list[float]) -> str:
    if not xs:
        return "-"
    if len(xs) == 1:
        return f"{xs[0]:.1f}"
    q = statistics.quantiles(xs, n=4, method="inclusive")
    return f"{statistics.median(xs):.1f} ({q[0]:.1f}-{q[2]:.1f})"


def outcome(r: dict) -> tuple[str, str]:
    """(fire out, S-GLBS time) of one run. The paper's trigger is judged at PAPER_DELAY from its
    by_delay columns: a sweep runs it at its largest replayed Δt (launch/sweep/sweep.py)."""
    key = f"{PAPER_DELAY:.1f}"
    if r.get("trigger_kind") == "paper" and f"ok_{key}" in r:
        return r[f"ok_{key}"], r[f"s_glbs_{key}"]
    return r["ground_truth"], r["s_glbs_time"]


def summary(rows: list[dict]) -> dict:
    spreads = [number(r["shot_spread"]) for r in rows if r["shot_spread"] != ""]
    outs = [outcome(r) for r in rows]
    return {
        "runs": len(rows),
        "out": sum(1 for ok, _ in outs if ok == "1"),
        "shot": len(spreads),
        "s_glbs": [number(t) for ok, t in outs if ok == "1" and t != ""],
        "spreads": spreads,
        "one_tick": sum(1 for x in spreads if x == 0.0),
    }


def within(s: dict, window: float) -> int:
    """Runs whose first R_est shots came within `window` s: those a fire.shot_window that wide
    would judge together (the world also wants them at the patch)."""
    return sum(1 for x in s["spreads"] if x <= window + 1e-9)


def pct(a: int, b: int) -> str:
    return f"{a}/{b} ({100.0 * a / b:.0f} %)" if b else "-"


def cell_rows(rows: list[dict]):
    cells = {}
    for r in rows:
        cells.setdefault((float(r["arena"]), float(r["density"])), []).append(r)
    return cells


def write_report(dir_: str, data: dict) -> None:
    profiles = sorted({k[0] for k in data})
    lines = ["# Triggers compared: the paper's, chain-paced and local agreement", "",
             "Written by `launch/sweep/triggers.py` from the sweeps of `launch/compare-triggers.sh` "
             "(the Table 1 grid, every comm profile, with the shared clock and with drifted clocks; "
             "docs/triggers.md says what each trigger does).", ""]
    for profile in profiles:
        lines += [f"## {profile}", "",
                  "| clock | trigger | runs | fire out | R_est robots shot | S-GLBS time, s: median (IQR) "
                  "| spread of the first R_est shots, s: median (IQR), max | in one tick | within 0.5 s | within 1 s |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for clock in CLOCKS:
            for trigger in TRIGGERS:
                rows = data.get((profile, clock, trigger))
                if not rows:
                    continue
                s = summary(rows)
                spread = (f"{quartiles(s['spreads'])}, {max(s['spreads']):.1f}" if s["spreads"] else "-")
                lines.append(f"| {clock} | {trigger} | {s['runs']} | {pct(s['out'], s['runs'])} | "
                             f"{pct(s['shot'], s['runs'])} | {quartiles(s['s_glbs'])} | {spread} | "
                             f"{pct(s['one_tick'], s['shot'])} | {pct(within(s, 0.5), s['shot'])} | "
                             f"{pct(within(s, 1.0), s['shot'])} |")
        lines.append("")
        for clock in CLOCKS:
            present = [t for t in TRIGGERS if data.get((profile, clock, t))]
            if not present:
                continue
            lines += [f"Per cell ({profile}, {clock} clock), the same seeds for every trigger: fire out, then the "
                      "median S-GLBS time (s) of the runs that put it out:", "",
                      "| arena m² | density | " + " | ".join(present) + " |",
                      "|---|---|" + "---|" * len(present)]
            cells = {t: cell_rows(data[(profile, clock, t)]) for t in present}
            for key in sorted(cells[present[0]]):
                vals = []
                for t in present:
                    s = summary(cells[t].get(key, []))
                    median = f", {statistics.median(s['s_glbs']):.1f}" if s["s_glbs"] else ""
                    vals.append(f"{s['out']}/{s['runs']}{median}")
                lines.append(f"| {key[0]:g} | {key[1]:g} | " + " | ".join(vals) + " |")
            lines.append("")
    lines += ["## The paper's trigger at other delays", "",
              "From each paper run's Δt replay (swarm-metrics `by_delay`, columns `ok_Δt` and `s_glbs_Δt`): "
              "fire out, then the median S-GLBS time (s) of the runs that put it out.", "",
              "| profile | clock | " + " | ".join(f"Δt {d:g} s" for d in PAPER_DELAYS) + " |",
              "|---|---|" + "---|" * len(PAPER_DELAYS)]
    for profile in profiles:
        for clock in CLOCKS:
            rows = data.get((profile, clock, "paper"))
            if not rows:
                continue
            vals = []
            for d in PAPER_DELAYS:
                ok = [r for r in rows if r.get(f"ok_{d:.1f}") == "1"]
                times = [number(r[f"s_glbs_{d:.1f}"]) for r in ok if r.get(f"s_glbs_{d:.1f}")]
                median = f", {statistics.median(times):.1f}" if times else ""
                vals.append(f"{len(ok)}/{len(rows)}{median}")
            lines.append(f"| {profile} | {clock} | " + " | ".join(vals) + " |")
    lines.append("")
    with open(os.path.join(dir_, "triggers.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines))


def draw(dir_: str, data: dict) -> None:
    profiles = sorted({k[0] for k in data})
    fig, axes = plt.subplots(3, len(profiles), figsize=(5.5 * len(profiles), 11), squeeze=False)
    for col, profile in enumerate(profiles):
        configs = [(c, t) for c in CLOCKS for t in TRIGGERS if data.get((profile, c, t))]
        labels = [f"{t}\n{c}" for c, t in configs]
        colours = [COLOURS[t] for _, t in configs]
        sums = [summary(data[(profile, c, t)]) for c, t in configs]
        ax = axes[0][col]
        ax.bar(range(len(configs)), [100.0 * s["out"] / s["runs"] if s["runs"] else 0 for s in sums], color=colours)
        ax.set_xticks(range(len(configs)), labels, fontsize=7)
        ax.set_ylim(0, 100)
        ax.set_ylabel("fire out (% of runs)")
        ax.set_title(f"{profile}: success")
        ax = axes[1][col]
        ax.boxplot([s["s_glbs"] or [float("nan")] for s in sums], whis=(0, 100))
        ax.set_xticks(range(1, len(configs) + 1), labels, fontsize=7)
        ax.set_ylabel("S-GLBS time (s), runs that put the fire out")
        ax.set_title(f"{profile}: S-GLBS time")
        ax = axes[2][col]
        ax.boxplot([s["spreads"] or [float("nan")] for s in sums], whis=(0, 100))
        ax.set_xticks(range(1, len(configs) + 1), labels, fontsize=7)
        ax.set_ylabel("spread of the first R_est shots (s)")
        ax.set_title(f"{profile}: synchrony")
    fig.tight_layout()
    fig.savefig(os.path.join(dir_, "triggers.png"), dpi=110)
    fig.savefig(os.path.join(dir_, "triggers.svg"))
    plt.close(fig)


def main(argv: list[str]) -> int:
    if len(argv) != 2 or argv[1].startswith("-"):
        sys.stderr.write("usage: launch/sweep/triggers.py DIR (the --out of launch/compare-triggers.sh)\n")
        return 2
    data = load(argv[1])
    if not data:
        sys.stderr.write(f"triggers: no PROFILE-CLOCK-TRIGGER/runs.csv under {argv[1]}\n")
        return 1
    write_report(argv[1], data)
    draw(argv[1], data)
    sys.stderr.write(f"triggers: wrote {argv[1]}/triggers.md, triggers.png/.svg ({len(data)} configurations)\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
