"""Experiment files (config/experiments/*.yaml) and the effective sweep spec.

The format is documented in config/experiments/README.md. Everything here is pure: a file's
text and the command line in, a validated `Spec` out, or an `ExperimentError` naming the key.
"""
from __future__ import annotations

import dataclasses
import hashlib
import itertools
import math
import os
from dataclasses import dataclass, field

import yaml

SPEC_VERSION = 1
# The sweep's own variables: set per run, never by an experiment's `set:` or --set.
SWEEP_KEYS = ("seed", "arena.area", "swarm.density", "swarm.robots")
TOP_KEYS = ("name", "base", "seed", "arenas", "densities", "repetitions", "delays", "duration",
            "stop_after_ready", "set", "networks")


class ExperimentError(Exception):
    """A malformed experiment file or command line; the message names the file and key."""


@dataclass(frozen=True)
class Network:
    """One point of an experiment's network axes: the overrides that make it, and the name of
    its sweep directory (networks/<label>/)."""
    label: str
    overrides: tuple[tuple[str, str], ...]

    def auto_delay(self) -> bool:
        """glbs.imposed_delay: auto: the swarm chooses Δt, and there is none to replay."""
        return dict(self.overrides).get("glbs.imposed_delay") == "auto"


@dataclass
class Spec:
    name: str
    experiment_path: str         # informational only
    base: str                    # absolute path of the base config
    base_sha256: str
    seed: int
    arenas: list[float]
    densities: list[float]
    repetitions: int
    delays: tuple[float, float, float]      # from, to, step
    duration: dict[str, float]              # arena label -> clock.duration (s)
    stop_after_ready: float | None          # s passed to swarm-sim, or None (off)
    stop_margin: float | None
    overrides: list[tuple[str, str]] = field(default_factory=list)  # in order, later wins
    networks: list[Network] = field(default_factory=list)  # empty: one sweep, no network axes

    # The parts a resumed sweep must share with the first one: the grid (arenas, densities,
    # repetitions) and the network points may grow or shrink, the experiment's meaning may not
    # (each point's own sweep directory checks its overrides).
    def identity(self) -> dict:
        return {"version": SPEC_VERSION, "name": self.name, "base_sha256": self.base_sha256,
                "seed": self.seed, "delays": list(self.delays), "duration": self.duration,
                "stop_after_ready": self.stop_after_ready,
                "overrides": [list(o) for o in self.overrides]}

    def to_json(self) -> dict:
        d = self.identity()
        d.update({"experiment": self.experiment_path, "base": self.base, "arenas": self.arenas,
                  "densities": self.densities, "repetitions": self.repetitions,
                  "stop_margin": self.stop_margin})
        if self.networks:
            d["networks"] = [{"label": n.label, "overrides": [list(o) for o in n.overrides]} for n in self.networks]
        return d

    def at(self, network: Network) -> "Spec":
        """The sweep of one network point: this one's with the point's overrides last (they win)."""
        return dataclasses.replace(self, name=f"{self.name} / {network.label}",
                                   overrides=list(self.overrides) + list(network.overrides), networks=[])

    def delay_values(self) -> list[float]:
        return delay_values(*self.delays)

    def delay_labels(self) -> list[str]:
        decimals = step_decimals(self.delays[2])
        return [f"{d:.{decimals}f}" for d in self.delay_values()]


def label(x: float) -> str:
    """7.0 -> '7', 2.5 -> '2.5': how areas and densities are written in names and tables."""
    return f"{x:g}"


def step_decimals(step: float) -> int:
    for decimals in range(0, 7):
        if abs(round(step, decimals) - step) < 1e-9:
            return max(decimals, 1)
    return 6


def delay_values(start: float, stop: float, step: float) -> list[float]:
    """The Δt grid, as swarm-metrics' delay_range (run/metrics/metrics.cpp) computes it."""
    n = math.floor((stop - start) / step + 1e-6)
    return [round((start + i * step) * 1e9) / 1e9 for i in range(n + 1)]


def seed_of(base_seed: int, area: float, density: float, rep: int) -> int:
    """Repetition `rep` (0-based) of cell (area, density): the first 8 bytes of
    SHA-256("swarmswitch-sweep|<seed>|<area>|<density>|<rep>"), big-endian, top bit cleared
    (63 bits). Independent of which other cells or repetitions the sweep has, so growing a
    sweep never changes a run, and two experiments with the same seed share their seeds
    (common random numbers when only an override differs)."""
    text = f"swarmswitch-sweep|{base_seed}|{label(area)}|{label(density)}|{rep}"
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "big") >> 1


def set_value(value) -> str:
    """A YAML value as the text of `--set key=value`."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return value
    if isinstance(value, list):
        return "[" + ",".join(set_value(v) for v in value) + "]"
    raise ExperimentError(f"cannot pass {value!r} as --set")


def effective(spec: Spec, key: str):
    """The value of config key `key` (a.b) that the spec's runs get: the last override, else the
    base config's; None when neither has it (the config's built-in default then)."""
    for k, v in reversed(spec.overrides):
        if k == key:
            return v
    try:
        with open(spec.base, encoding="utf-8") as f:
            value = yaml.safe_load(f) or {}
    except OSError:
        return None
    for part in key.split("."):
        value = value.get(part) if isinstance(value, dict) else None
    return value


def auto_delay_max(spec: Spec) -> float | None:
    """Under glbs.imposed_delay: auto, the largest Δt the swarm may choose (glbs.delay_bounds,
    120 s by default, config/default.yaml); None for a Δt set by hand."""
    if str(effective(spec, "glbs.imposed_delay")) != "auto":
        return None
    bounds = effective(spec, "glbs.delay_bounds")
    if isinstance(bounds, str):
        bounds = yaml.safe_load(bounds)
    return float(bounds[1]) if isinstance(bounds, list) and len(bounds) == 2 else 120.0


def _flatten(prefix: str, value, out: list[tuple[str, str]]) -> None:
    if isinstance(value, dict):
        for k, v in value.items():
            _flatten(f"{prefix}.{k}" if prefix else str(k), v, out)
    else:
        out.append((prefix, set_value(value)))


def _number(where: str, v, positive: bool = True) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ExperimentError(f"{where}: expected a number, got {v!r}")
    if positive and v <= 0:
        raise ExperimentError(f"{where}: must be > 0, got {v!r}")
    return float(v)


def _numbers(where: str, v) -> list[float]:
    if not isinstance(v, list) or not v:
        raise ExperimentError(f"{where}: expected a non-empty list of numbers, got {v!r}")
    out = [_number(f"{where}[{i}]", x) for i, x in enumerate(v)]
    if len(set(out)) != len(out):
        raise ExperimentError(f"{where}: repeated value in {v!r}")
    return out


def parse_list(option: str, text: str) -> list[float]:
    """--arena 7,14 / --density 1,2.5"""
    out = []
    for part in text.split(","):
        try:
            out.append(_number(option, float(part)))
        except ValueError:
            raise ExperimentError(f"{option}: '{part}' is not a number (expected e.g. {option} 7,14)") from None
    if len(set(out)) != len(out):
        raise ExperimentError(f"{option}: repeated value in '{text}'")
    return out


def parse_override(text: str) -> tuple[str, str]:
    key, eq, value = text.partition("=")
    if not eq or not key or not value:
        raise ExperimentError(f"--set {text}: expected key=value, e.g. --set chain.period=2.0")
    return key.strip(), value.strip()


def load(path: str, *, arenas=None, densities=None, reps=None, cli_overrides=()) -> Spec:
    """The effective spec of experiment file `path` with the command line's changes."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise ExperimentError(f"{path}: cannot read: {e.strerror}") from None
    except UnicodeDecodeError as e:
        raise ExperimentError(f"{path}: not a text file (byte {e.start} is not UTF-8): "
                              "an experiment is a YAML file") from None
    except yaml.YAMLError as e:
        raise ExperimentError(f"{path}: not YAML: {e}") from None
    if not isinstance(doc, dict):
        raise ExperimentError(f"{path}: expected a mapping of keys ({', '.join(TOP_KEYS)})")
    for k in doc:
        if k not in TOP_KEYS:
            raise ExperimentError(f"{path}: {k}: unknown key (known: {', '.join(TOP_KEYS)})")
    where = lambda k: f"{path}: {k}"  # noqa: E731

    name = doc.get("name", os.path.splitext(os.path.basename(path))[0])
    if not isinstance(name, str) or not name:
        raise ExperimentError(f"{where('name')}: expected a string")
    base_rel = doc.get("base")
    if not isinstance(base_rel, str):
        raise ExperimentError(f"{where('base')}: expected the path of a scenario config (e.g. ../default.yaml)")
    base = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), base_rel))
    try:
        with open(base, "rb") as f:
            base_sha = hashlib.sha256(f.read()).hexdigest()
    except OSError as e:
        raise ExperimentError(f"{where('base')}: cannot read {base}: {e.strerror}") from None

    seed = doc.get("seed", 1)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ExperimentError(f"{where('seed')}: expected an integer >= 0, got {seed!r}")
    file_arenas = _numbers(where("arenas"), doc.get("arenas"))
    file_densities = _numbers(where("densities"), doc.get("densities"))
    file_reps = doc.get("repetitions")
    if isinstance(file_reps, bool) or not isinstance(file_reps, int) or file_reps < 1:
        raise ExperimentError(f"{where('repetitions')}: expected an integer >= 1, got {file_reps!r}")

    d = doc.get("delays")
    if not isinstance(d, dict) or set(d) != {"from", "to", "step"}:
        raise ExperimentError(f"{where('delays')}: expected {{from: S, to: S, step: S}}, got {d!r}")
    delays = (_number(where("delays.from"), d["from"], positive=False),
              _number(where("delays.to"), d["to"], positive=False),
              _number(where("delays.step"), d["step"]))
    if delays[0] < 0 or delays[1] < delays[0]:
        raise ExperimentError(f"{where('delays')}: need 0 <= from <= to, got {d!r}")

    overrides: list[tuple[str, str]] = []
    _flatten("", doc.get("set") or {}, overrides)
    for k, v in cli_overrides:
        overrides.append((k, v))
    for k, _ in overrides:
        if k in SWEEP_KEYS:
            raise ExperimentError(f"set {k}: is the sweep's own variable (use --arena, --density, "
                                  f"--reps or the experiment's seed:)")
    duration_set = any(k == "clock.duration" for k, _ in overrides)

    out_arenas = arenas if arenas is not None else file_arenas
    out_densities = densities if densities is not None else file_densities
    out_reps = reps if reps is not None else file_reps

    dur = doc.get("duration")
    duration: dict[str, float] = {}
    if isinstance(dur, dict):
        table = {label(_number(where("duration key"), k)): _number(where(f"duration.{k}"), v) for k, v in dur.items()}
        for a in out_arenas:
            if label(a) in table:
                duration[label(a)] = table[label(a)]
            elif not duration_set:
                raise ExperimentError(f"{where('duration')}: no clock.duration for arena {label(a)} m² "
                                      f"(add it, or pass --set clock.duration=S)")
    elif dur is not None:
        value = _number(where("duration"), dur)
        duration = {label(a): value for a in out_arenas}
    elif not duration_set:
        raise ExperimentError(f"{where('duration')}: missing (a number of s, or one per arena: {{7: 300, ...}})")
    if duration_set:  # a clock.duration override wins over the table: say so in the spec
        duration = {}

    stop = doc.get("stop_after_ready", "off")
    stop_after, margin = None, None
    if stop is False or stop == "off":
        pass
    elif isinstance(stop, dict) and set(stop) == {"margin"}:
        margin = _number(where("stop_after_ready.margin"), stop["margin"], positive=False)
        if margin < 0:
            raise ExperimentError(f"{where('stop_after_ready.margin')}: must be >= 0")
        stop_after = round(delays[1] + margin, 6)
    else:
        raise ExperimentError(f"{where('stop_after_ready')}: expected off or {{margin: S}}, got {stop!r}")

    return Spec(name=name, experiment_path=os.path.abspath(path), base=base, base_sha256=base_sha,
                seed=seed, arenas=out_arenas, densities=out_densities, repetitions=out_reps,
                delays=delays, duration=duration, stop_after_ready=stop_after, stop_margin=margin,
                overrides=overrides, networks=networks(where("networks"), doc.get("networks")))


def network_label(overrides) -> str:
    """comm.latency=0.5, comm.loss=0.1 -> 'latency_0.5-loss_0.1'; no overrides -> 'base'."""
    if not overrides:
        return "base"
    return "-".join(f"{k.rsplit('.', 1)[-1]}_{v}" for k, v in overrides).replace("/", "_")


def networks(where: str, designs) -> list[Network]:
    """`networks:` is a list of designs, each a mapping of config keys to a value or a list of
    values; a design's lists are crossed (in its keys' order), and the points of all designs are
    joined in order, a point that an earlier design already has counting once. So one factor at
    a time around a base is a design per factor, and a full factorial is one design."""
    if designs is None:
        return []
    if not isinstance(designs, list) or not designs:
        raise ExperimentError(f"{where}: expected a non-empty list of designs, each a mapping "
                              f"key.path: value or [values] (e.g. - {{comm.latency: [0.1, 0.5]}})")
    out: list[Network] = []
    seen: dict[str, tuple] = {}
    for i, design in enumerate(designs):
        at = f"{where}[{i}]"
        if design is None:
            design = {}
        if not isinstance(design, dict):
            raise ExperimentError(f"{at}: expected a mapping key.path: value or [values], got {design!r}")
        axes = []
        for key, values in design.items():
            key = str(key)
            if key in SWEEP_KEYS:
                raise ExperimentError(f"{at}: {key}: is the sweep's own variable, not a network axis")
            values = values if isinstance(values, list) else [values]
            if not values:
                raise ExperimentError(f"{at}: {key}: an empty list of values")
            try:
                texts = [set_value(v) for v in values]
            except ExperimentError as e:
                raise ExperimentError(f"{at}: {key}: {e} (a design's keys are whole paths, e.g. comm.latency)") from None
            if len(set(texts)) != len(texts):
                raise ExperimentError(f"{at}: {key}: repeated value in {values!r}")
            axes.append([(key, t) for t in texts])
        for combo in itertools.product(*axes):
            point = Network(network_label(combo), tuple(combo))
            if point.label in seen:
                if seen[point.label] != point.overrides:
                    raise ExperimentError(f"{at}: two points are both named {point.label}")
                continue
            seen[point.label] = point.overrides
            out.append(point)
    return out
