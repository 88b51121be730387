"""A sweep's plan: its runs, each with its seed and overrides, and which of them are finished.
The executor (sweep.py) runs them; collect.py and report.py read them back."""
from __future__ import annotations

import json
import os
import sys
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import experiment  # noqa: E402
from experiment import label  # noqa: E402

# The keys every complete result.json has, as swarm-metrics writes them: its export
# (`swarm-metrics --schema`, kept in run/metrics/schema.json and held equal to it by a test),
# not a list of the sweep's own.
_RESULT_KEYS_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "run", "metrics",
                                 "schema.json")
with open(_RESULT_KEYS_FILE, encoding="utf-8") as _f:
    RESULT_KEYS = tuple(k["key"] for k in json.load(_f)["result.json"] if k["always"])


@dataclass
class Run:
    area: float
    density: float
    rep: int
    seed: int
    robots: int
    duration: float | None   # None: a clock.duration override decides

    @property
    def name(self) -> str:
        return f"a{label(self.area)}-d{label(self.density)}-r{self.rep:02d}".replace(".", "p")

    def overrides(self, spec) -> list[tuple[str, str]]:
        out = [("seed", str(self.seed)), ("arena.area", repr(self.area)), ("swarm.density", repr(self.density))]
        if self.duration is not None:
            out.append(("clock.duration", repr(self.duration)))
        return out + list(spec.overrides)


def robots_of(area: float, density: float) -> int:
    # config/loader: N = round(area × density) (C++ llround: halves away from zero)
    x = area * density
    return int(x + 0.5)


def plan(spec) -> list[Run]:
    # The duration table is sized for the largest Δt replayed. A swarm that picks its own Δt may
    # pick up to its largest bound: a run cut off before that shot would count as the swarm's
    # failure, not the cap's, so it gets the difference on top.
    extra = max(0.0, (experiment.auto_delay_max(spec) or 0.0) - spec.delays[1])
    runs = []
    for a in spec.arenas:
        for d in spec.densities:
            for r in range(spec.repetitions):
                runs.append(Run(a, d, r, experiment.seed_of(spec.seed, a, d, r), robots_of(a, d),
                                None if label(a) not in spec.duration else spec.duration[label(a)] + extra))
    return runs


def load_result(path: str, n_delays: int):
    """The run's result.json when it is complete (parses, has every key and every Δt), else None."""
    try:
        with open(path, encoding="utf-8") as f:
            result = json.load(f)
    except (OSError, ValueError):
        return None
    if not isinstance(result, dict) or any(k not in result for k in RESULT_KEYS):
        return None
    # A trigger other than the paper's has no Δt to replay (docs/metrics.md), nor has a swarm that
    # chose its own (glbs.imposed_delay: auto): no by_delay.
    expected = n_delays if result.get("trigger", "paper") == "paper" and not result.get("auto_delay") else 0
    if not isinstance(result["by_delay"], list) or len(result["by_delay"]) != expected:
        return None
    return result


def finished(run_dir: str, n_delays: int) -> bool:
    return os.path.exists(os.path.join(run_dir, "sweep-run.json")) and \
        load_result(os.path.join(run_dir, "result.json"), n_delays) is not None
