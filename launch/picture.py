"""A picture of one run, from its directory's files (run/layout.hpp), into the same directory:

  picture.html   a self-contained page: the arena's walls, the fire patch (burning, then out),
                 every robot coloured by behaviour with its id and heading, the links
                 (comm.range), a time slider and a play/pause button, and the milestones (with
                 result.json's). The SVG holds the first frame, so it shows without JavaScript too.
  frames/        a PNG of the arena at each GLBS milestone (the first time any robot reported
                 the fire, held the switch block, arrived, held the ready block, shot; fire out),
                 with a legend beside it.
  timeline.png   each robot's head height over time, with the milestones (and, once
                 swarm-metrics has written result.json, its t_a1 ... t_s3).

launch/swarm.sh and swarm-sim run it at the end of a run; by hand:
  /usr/bin/python3 launch/picture.py RUN_DIR
Each file is written whole (FILE.tmp, then renamed): a failed write leaves the old one or none.
Exit 0 done, 1 a run directory it cannot read or a file it cannot write, 2 usage error.
"""
from __future__ import annotations

import contextlib
import json
import math
import os
import sys

import yaml

# common/robot_io.hpp's names, as the trace writes them.
BEHAVIOURS = ["detect_fire", "navigate_to_fire", "at_fire", "extinguish", "done", "dead"]
COLOURS = {"detect_fire": "#1f77b4", "navigate_to_fire": "#ff7f0e", "at_fire": "#9467bd", "extinguish": "#d62728",
           "done": "#2ca02c", "dead": "#7f7f7f"}
MAX_FRAMES = 600  # the page's frames: every k-th tick, so that 168 robots stay a few MB
# The log lines' fields as swarm-metrics exports them (run/metrics/schema.json, from the records the
# programs write and read: node/robot/event_record.hpp, world/io/fire_record.hpp). A field the
# records rename fails here, at once, instead of leaving a picture without it.
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "run", "metrics", "schema.json"),
          encoding="utf-8") as _f:
    _SCHEMA = json.load(_f)


def field(log: str, *path: str) -> str:
    """The last name of `path` (a field, then a field of its records ...) of `log`'s lines."""
    fields = _SCHEMA[log]
    for name in path:
        match = [f for f in fields if f["key"] == name]
        if not match:
            raise SystemExit(f"picture.py: run/metrics/schema.json has no field {'.'.join(path)} in {log}")
        fields = match[0].get("fields", [])
    return path[-1]


EVENTS, FIRE = "events/node-K.jsonl", "fire.jsonl"
TICK, HEAD, HEIGHT = field(EVENTS, "tick"), field(EVENTS, "head"), field(EVENTS, "head", "height")
GLBS, REQUEST = field(EVENTS, "glbs"), field(EVENTS, "request")
FIRE_TICK, FIRE_OUT = field(FIRE, "tick"), field(FIRE, "fire_out")
# The event log's names (node/robot/event_fields.hpp) of the milestones, in GLBS order.
MILESTONES = [("report_fire", "fire reported"), ("async_switched", "switch block held"),
              ("arrived", "arrived"), ("sync_ready", "ready block held"), ("extinguisher", "extinguishing")]


class RunFiles:
    def __init__(self, run: str):
        self.run = run
        with open(os.path.join(run, "config.yaml")) as f:
            try:
                config = yaml.safe_load(f)
            except yaml.YAMLError as e:
                raise ValueError(f"config.yaml is not YAML: {e}") from None
        if not isinstance(config, dict) or not all(isinstance(config.get(k), dict) for k in ("clock", "comm", "robot")):
            raise ValueError("config.yaml is not a run's config (it needs clock, comm and robot sections)")
        self.tick_s = float(config["clock"]["tick"])
        self.range = float(config["comm"]["range"])
        with open(os.path.join(run, "arena.json")) as f:
            arena = json.load(f)
        self.half = float(arena["half_side"])
        self.fire = arena["fire"]
        self.body = float(config["robot"]["body_radius"])
        self.frames = self._trace()
        self.robots = max((len(f["robots"]) for f in self.frames), default=0)
        self.fire_out_tick = self._fire_out()
        self.milestones, self.heights = self._events()
        self.result = self._result()

    def _trace(self) -> list[dict]:
        by_tick: dict[int, list] = {}
        with open(os.path.join(self.run, "trace.tsv")) as f:
            next(f, None)  # the header (an empty trace: a world that never ticked)
            for line in f:
                tick, robot, x, y, theta, behaviour = line.rstrip("\n").split("\t")
                robots = by_tick.setdefault(int(tick), [])
                robots.append((int(robot), float(x), float(y), float(theta), behaviour))
        ticks = sorted(by_tick)
        step = max(1, math.ceil(len(ticks) / MAX_FRAMES))
        frames = []
        for i, tick in enumerate(ticks):
            if i % step and i != len(ticks) - 1:
                continue
            robots = sorted(by_tick[tick])
            frames.append({"tick": tick, "robots": robots})
        return frames

    def _fire_out(self):
        path = os.path.join(self.run, "fire.jsonl")
        if not os.path.exists(path):
            return None
        with open(path) as f:
            for line in f:
                event = json.loads(line)
                if event.get(FIRE_OUT):
                    return int(event[FIRE_TICK])
        return None

    def _events(self):
        first: dict[str, tuple[int, int]] = {}  # name -> (tick, robot)
        heights: dict[int, list[tuple[float, int]]] = {}
        events = os.path.join(self.run, "events")
        for name in sorted(os.listdir(events)) if os.path.isdir(events) else []:
            if not (name.startswith("node-") and name.endswith(".jsonl")):
                continue
            robot = int(name[len("node-"):-len(".jsonl")])
            series = heights.setdefault(robot, [])
            with open(os.path.join(events, name)) as f:
                for line in f:
                    if not line.endswith("\n"):
                        break  # a torn last line: the node was killed while writing it
                    event = json.loads(line)
                    tick = event.get(TICK)
                    if tick is None:
                        continue
                    for head in event.get(HEAD, []):
                        series.append((tick * self.tick_s, int(head[HEIGHT])))
                    for key, _ in MILESTONES:
                        if key in event.get(GLBS, []) or key in event.get(REQUEST, []):
                            if key not in first or tick < first[key][0]:
                                first[key] = (tick, robot)
        milestones = [(first[key][0], label, first[key][1]) for key, label in MILESTONES if key in first]
        if self.fire_out_tick is not None:
            milestones.append((self.fire_out_tick, "fire out", None))
        return sorted(milestones), heights

    def _result(self):
        path = os.path.join(self.run, "result.json")
        if not os.path.exists(path):
            return {}
        with open(path) as f:
            result = json.load(f)
        # swarm-metrics writes t_a1 ... t_s3 under "milestones" (run/metrics/schema.json).
        times = result.get("milestones") or {}
        return {k: v for k, v in times.items() if k.startswith("t_") and isinstance(v, (int, float))}

    def burning(self, tick: int) -> bool:
        return self.fire_out_tick is None or tick < self.fire_out_tick


def links(robots, reach):
    out = []
    for i in range(len(robots)):
        for j in range(i + 1, len(robots)):
            a, b = robots[i], robots[j]
            if a[4] != "dead" and b[4] != "dead" and math.hypot(a[1] - b[1], a[2] - b[2]) <= reach:
                out.append((a[0], b[0]))
    return out


def svg_first_frame(run: RunFiles) -> str:
    """The arena at the first frame, as SVG elements (y up: the group flips the axis)."""
    h = run.half
    parts = [f'<rect id="walls" x="{-h}" y="{-h}" width="{2 * h}" height="{2 * h}" fill="#fafafa" '
             f'stroke="#333" stroke-width="{h / 100:.4f}"/>']
    fire_class = "burning" if run.burning(run.frames[0]["tick"] if run.frames else 0) else "out"
    parts.append(f'<circle id="fire" class="{fire_class}" cx="{run.fire["x"]}" cy="{run.fire["y"]}" '
                 f'r="{run.fire["radius"]}"/>')
    parts.append('<g id="links">')
    robots = run.frames[0]["robots"] if run.frames else []
    by_id = {r[0]: r for r in robots}
    for a, b in links(robots, run.range):
        parts.append(f'<line x1="{by_id[a][1]}" y1="{by_id[a][2]}" x2="{by_id[b][1]}" y2="{by_id[b][2]}"/>')
    parts.append("</g>")
    for robot, x, y, theta, behaviour in robots:
        parts.append(f'<circle class="robot" data-robot="{robot}" cx="{x}" cy="{y}" r="{run.body}" '
                     f'fill="{COLOURS.get(behaviour, "#000")}"><title>robot {robot}</title></circle>')
        hx, hy = heading_tip(run, x, y, theta)
        parts.append(f'<line class="heading" data-robot="{robot}" x1="{x}" y1="{y}" x2="{hx:.4f}" y2="{hy:.4f}"/>')
        # The group flips y; a label flipped back reads upright.
        parts.append(f'<text class="robot-id" data-robot="{robot}" transform="{label_transform(run, x, y)}">'
                     f'{robot}</text>')
    return "\n".join(parts)


def heading_tip(run: RunFiles, x: float, y: float, theta: float) -> tuple[float, float]:
    """Where a robot's heading mark ends: twice its radius ahead of its centre."""
    return x + 2 * run.body * math.cos(theta), y + 2 * run.body * math.sin(theta)


def label_transform(run: RunFiles, x: float, y: float) -> str:
    return f"translate({x + 1.2 * run.body:.4f},{y + 1.2 * run.body:.4f}) scale(1,-1)"


PAGE = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>swarmswitch run %(name)s</title>
<style>
body { font-family: sans-serif; margin: 1em; }
svg { width: min(90vw, 80vh); height: min(90vw, 80vh); border: 1px solid #ccc; }
#fire.burning { fill: #222; } #fire.out { fill: #bbb; }
#links line { stroke: #17becf; stroke-width: %(link_width)s; stroke-opacity: 0.6; }
line.heading { stroke: #000; stroke-width: %(link_width)s; }
text.robot-id { font-size: %(label_size)spx; fill: #333; }
.legend span { display: inline-block; width: 1em; height: 1em; margin: 0 0.3em 0 1em; vertical-align: middle; }
#slider { width: min(90vw, 80vh); }
</style></head><body>
<h3>swarmswitch run %(name)s: %(robots)d robots</h3>
<div class="legend">%(legend)s <span style="background:#222"></span>fire burning
<span style="background:#bbb"></span>fire out <span style="background:#17becf"></span>link</div>
<svg viewBox="%(view)s"><g transform="scale(1,-1)">
%(svg)s
</g></svg>
<div><button id="play">play</button> <input id="slider" type="range" min="0" max="%(last)d" value="0">
<span id="time"></span></div>
<div id="milestones">%(milestones)s</div>
<script>
const data = %(data)s;
const svg = document.querySelector("svg g");
const byRobot = sel => new Map([...document.querySelectorAll(sel)].map(e => [Number(e.dataset.robot), e]));
const robots = byRobot("circle.robot"), headings = byRobot("line.heading"), ids = byRobot("text.robot-id");
const linkGroup = document.getElementById("links"), fire = document.getElementById("fire");
const slider = document.getElementById("slider"), label = document.getElementById("time");
function draw(i) {
  const f = data.frames[i];
  let lines = "";
  for (const [id, x, y, b, theta] of f.r) {
    const e = robots.get(id), h = headings.get(id);
    e.setAttribute("cx", x); e.setAttribute("cy", y); e.setAttribute("fill", data.colours[b]);
    h.setAttribute("x1", x); h.setAttribute("y1", y);
    h.setAttribute("x2", x + 2 * data.body * Math.cos(theta)); h.setAttribute("y2", y + 2 * data.body * Math.sin(theta));
    ids.get(id).setAttribute("transform", `translate(${x + 1.2 * data.body},${y + 1.2 * data.body}) scale(1,-1)`);
  }
  for (let a = 0; a < f.r.length; ++a) for (let b = a + 1; b < f.r.length; ++b) {
    const p = f.r[a], q = f.r[b];
    if (data.behaviours[p[3]] != "dead" && data.behaviours[q[3]] != "dead" && Math.hypot(p[1] - q[1], p[2] - q[2]) <= data.range)
      lines += `<line x1="${p[1]}" y1="${p[2]}" x2="${q[1]}" y2="${q[2]}"/>`;
  }
  linkGroup.innerHTML = lines;
  fire.setAttribute("class", data.fireOut === null || f.t < data.fireOut ? "burning" : "out");
  label.textContent = `t ${(f.t * data.tick).toFixed(1)} s (tick ${f.t})`;
}
slider.oninput = () => draw(Number(slider.value));
let timer = null;
const play = document.getElementById("play");
play.onclick = () => {
  if (timer) { clearInterval(timer); timer = null; play.textContent = "play"; return; }
  timer = setInterval(() => {
    slider.value = (Number(slider.value) + 1) %% data.frames.length; draw(Number(slider.value));
  }, 50);
  play.textContent = "pause";
};
draw(0);
</script></body></html>
"""


def write_page(run: RunFiles, path: str):
    index = {b: i for i, b in enumerate(BEHAVIOURS)}
    data = {
        "tick": run.tick_s, "range": run.range, "fireOut": run.fire_out_tick, "body": run.body,
        "behaviours": BEHAVIOURS, "colours": [COLOURS[b] for b in BEHAVIOURS],
        "frames": [{"t": f["tick"], "r": [[r[0], round(r[1], 4), round(r[2], 4), index.get(r[4], 0), round(r[3], 3)]
                                          for r in f["robots"]]} for f in run.frames],
    }
    h = run.half * 1.05
    legend = " ".join(f'<span style="background:{COLOURS[b]}"></span>{b}' for b in BEHAVIOURS)
    milestones = "<br>".join(f"t {t * run.tick_s:.1f} s: {what}" + (f" (robot {robot})" if robot is not None else "")
                             for t, what, robot in run.milestones)
    if run.result:
        milestones += "<br>result.json: " + ", ".join(f'<span class="result">{name} {t:.1f} s</span>'
                                                      for name, t in sorted(run.result.items(), key=lambda kv: kv[1]))
    with whole_file(path) as tmp, open(tmp, "w") as f:
        f.write(PAGE % {
            "name": os.path.basename(os.path.abspath(run.run)), "robots": run.robots, "legend": legend,
            "view": f"{-h} {-h} {2 * h} {2 * h}", "svg": svg_first_frame(run), "last": max(0, len(run.frames) - 1),
            "milestones": milestones, "data": json.dumps(data, separators=(",", ":")),
            "link_width": f"{run.half / 200:.4f}", "label_size": f"{run.half / 25:.4f}",
        })


def draw_arena(ax, run: RunFiles, frame: dict):
    from matplotlib.patches import Circle, Rectangle
    h = run.half
    ax.add_patch(Rectangle((-h, -h), 2 * h, 2 * h, fill=False, edgecolor="#333"))
    ax.add_patch(Circle((run.fire["x"], run.fire["y"]), run.fire["radius"],
                        color="#222" if run.burning(frame["tick"]) else "#bbb"))
    robots = frame["robots"]
    by_id = {r[0]: r for r in robots}
    for a, b in links(robots, run.range):
        ax.plot([by_id[a][1], by_id[b][1]], [by_id[a][2], by_id[b][2]], color="#17becf", alpha=0.6, lw=0.8)
    for robot, x, y, _, behaviour in robots:
        ax.add_patch(Circle((x, y), run.body, color=COLOURS.get(behaviour, "#000")))
    legend_of_arena(ax)
    ax.set_xlim(-h * 1.05, h * 1.05)
    ax.set_ylim(-h * 1.05, h * 1.05)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def legend_of_arena(ax):
    """What the colours mean, beside the arena so that it hides no robot."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles = [Patch(color=COLOURS[b], label=b.replace("_", " ")) for b in BEHAVIOURS]
    handles += [Patch(color="#222", label="fire burning"), Patch(color="#bbb", label="fire out"),
                Line2D([], [], color="#17becf", alpha=0.6, label="link")]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=7, frameon=False)


def label_levels(times: list[float], span: float, levels: int = 3) -> list[int]:
    """For labels at sorted `times` on an axis `span` wide: a level each, 0 at the top, so that two
    labels closer than 3 % of the span do not print over each other."""
    out = []
    for i, t in enumerate(times):
        near = i > 0 and t - times[i - 1] < 0.03 * span
        out.append((out[-1] + 1) % levels if near else 0)
    return out


def write_frames(run: RunFiles, folder: str, plt):
    os.makedirs(folder, exist_ok=True)
    for name in os.listdir(folder):
        if name.endswith(".png"):
            os.remove(os.path.join(folder, name))
    ticks = [f["tick"] for f in run.frames]
    shots = [(0, "start", None)] + run.milestones + [(ticks[-1], "end", None)]
    for n, (tick, what, robot) in enumerate(shots):
        frame = min(run.frames, key=lambda f: abs(f["tick"] - tick))
        fig, ax = plt.subplots(figsize=(5, 5))
        draw_arena(ax, run, frame)
        who = f", robot {robot}" if robot is not None else ""
        ax.set_title(f"t {tick * run.tick_s:.1f} s: {what}{who}", fontsize=10)
        with whole_file(os.path.join(folder, f"{n:02d}-{what.replace(' ', '-')}.png")) as tmp:
            fig.savefig(tmp, dpi=100, bbox_inches="tight", format="png")
        plt.close(fig)


def write_timeline(run: RunFiles, path: str, plt):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for robot in sorted(run.heights):
        series = run.heights[robot]
        if series:
            ax.step([t for t, _ in series], [h for _, h in series], where="post", lw=0.8, alpha=0.7)
    span = max([run.frames[-1]["tick"] * run.tick_s] + list(run.result.values()) + [1.0])
    times = [tick * run.tick_s for tick, _, _ in run.milestones]
    for t, (_, what, _), level in zip(times, run.milestones, label_levels(times, span)):
        ax.axvline(t, color="#999", ls=":", lw=0.8)
        ax.text(t, 1.0 - 0.3 * level, " " + what, rotation=90, va="top", fontsize=7,
                transform=ax.get_xaxis_transform())
    result = sorted(run.result.items(), key=lambda kv: kv[1])
    for (name, t), level in zip(result, label_levels([t for _, t in result], span)):
        ax.axvline(t, color="#d62728", lw=0.8, alpha=0.6)
        ax.text(t, 0.02 + 0.1 * level, " " + name, rotation=90, va="bottom", fontsize=7, color="#d62728",
                transform=ax.get_xaxis_transform())
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel("head height (blocks), one line per robot")
    ax.set_title("GLBS milestones and head heights")
    with whole_file(path) as tmp:
        fig.savefig(tmp, dpi=100, bbox_inches="tight", format="png")
    plt.close(fig)


@contextlib.contextmanager
def whole_file(path: str):
    """Yields PATH.tmp to write; renames it to PATH when the block succeeds, else removes it."""
    tmp = path + ".tmp"
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.remove(tmp)
        raise


def main(argv):
    if len(argv) == 2 and argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    if len(argv) != 2 or argv[1].startswith("-"):
        what = "takes one RUN_DIR" if len(argv) != 2 else f"unknown option {argv[1]}"
        sys.stderr.write(f"picture.py: {what}\nusage: /usr/bin/python3 launch/picture.py RUN_DIR (--help for more)\n")
        return 2
    if not os.path.isdir(argv[1]):
        sys.stderr.write(f"picture.py: {argv[1]}: not a directory\n")
        return 1
    try:
        run = RunFiles(argv[1])
    except (OSError, KeyError, ValueError, TypeError) as e:
        sys.stderr.write(f"picture.py: {argv[1]}: cannot read the run: {e}\n")
        return 1
    if not run.frames:
        sys.stderr.write(f"picture.py: {argv[1]}: the trace has no tick\n")
        return 1
    try:
        write_page(run, os.path.join(run.run, "picture.html"))
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        write_frames(run, os.path.join(run.run, "frames"), plt)
        write_timeline(run, os.path.join(run.run, "timeline.png"), plt)
    except OSError as e:
        sys.stderr.write(f"picture.py: {argv[1]}: cannot write {e.filename or 'a picture'}: {e.strerror or e}\n")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
